// What the worker does for each request, given the wasm module (the real one in the worker,
// the same package loaded in Node by the unit tests). Routing only: all geometry is wasm's.
import type * as Wasm from '../../pkg/glide_wasm.js';
import { apply, distance } from '../motion/poses';
import { dragKey } from '../scene/commands';
import { isCutterScene } from '../scene/tool';
import type { ResultJson, SceneJson, SurfaceJson, Vec2, Vec3 } from '../scene/types';
import type { ContactCurves, KeyEntry, Params, RequestKind, Result } from './protocol';

export type GlideWasm = Pick<
  typeof Wasm,
  | 'solve'
  | 'validate'
  | 'validate_surface'
  | 'suggest_moving'
  | 'tessellate'
  | 'contact_pose'
  | 'surface_point'
  | 'surface_points'
  | 'surface_domain'
  | 'project'
  | 'example'
  | 'example_names'
  | 'debug_panic'
  | 'cam_tool'
  | 'export_apt'
  | 'export_cl'
>;

export type Handlers = { [K in RequestKind]: (p: Params<K>) => Result<K> };

export function errorMessage(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

const json = (x: unknown) => JSON.stringify(x);
const vec3 = (a: ArrayLike<number>, at: number): Vec3 => [a[at], a[at + 1], a[at + 2]];

function points(flat: ArrayLike<number>): Vec3[] {
  const out: Vec3[] = [];
  for (let i = 0; i + 2 < flat.length; i += 3) out.push(vec3(flat, i));
  return out;
}

/** The final level's contact points on both surfaces and the gap of each pose; the baseline's contact points. */
export function contactCurves(wasm: GlideWasm, scene: SceneJson, result: ResultJson): ContactCurves | null {
  const level = result.levels[result.levels.length - 1];
  if (result.mode !== 'glide' || !level?.contacts || !level.poses || !scene.moving) return null;
  const flat = (pick: (c: { fixed_uv: Vec2; moving_uv: Vec2 }) => Vec2) => level.contacts!.flatMap(pick);
  const fixed = points(
    wasm.surface_points(
      json(scene.fixed),
      flat((c) => c.fixed_uv),
    ),
  );
  const moving = points(
    wasm.surface_points(
      json(scene.moving),
      flat((c) => c.moving_uv),
    ),
  );
  const gaps = level.poses.map((p, i) => distance(fixed[i], apply(p, moving[i])));
  const ghost = result.baseline?.contacts;
  if (!ghost) return { fixed, moving, gaps };
  const baseline = points(
    wasm.surface_points(
      json(scene.fixed),
      ghost.flatMap((c) => c.fixed_uv),
    ),
  );
  return { fixed, moving, gaps, baseline };
}

export function makeHandlers(wasm: GlideWasm, now: () => number = () => performance.now()): Handlers {
  function keys(scene: SceneJson): KeyEntry[] {
    const fixed = json(scene.fixed);
    const entry = (f: () => KeyEntry): KeyEntry => {
      try {
        return f();
      } catch (e) {
        return { ok: false, error: errorMessage(e) };
      }
    };
    const onFixed = (u: number, v: number) => wasm.surface_point(fixed, u, v);
    if (scene.mode === 'glide') {
      const moving = json(scene.moving);
      return (scene.contacts ?? []).map((c) =>
        entry(() => {
          const pose = wasm.contact_pose(fixed, moving, ...c.fixed_uv, ...c.moving_uv, c.angle);
          const movingPoint = wasm.surface_point(moving, ...c.moving_uv).point;
          return { ok: true, pose, ...onFixed(...c.fixed_uv), movingPoint };
        }),
      );
    }
    if (scene.mode === 'curve') {
      return (scene.points ?? []).map((uv) => entry(() => ({ ok: true, ...onFixed(...uv) })));
    }
    return (scene.poses ?? []).map((pose) => ({ ok: true, pose }));
  }

  function project({ surface, point, seed }: Params<'project'>): Result<'project'> {
    return wasm.project(json(surface), ...point, ...seed);
  }

  function solve(scene: SceneJson): Result<'solve'> {
    const t0 = now();
    const result = JSON.parse(wasm.solve(json(scene))) as ResultJson;
    const ms = now() - t0;
    return { result, ms, curves: contactCurves(wasm, scene, result) };
  }

  /** The scene's tool (null, with the solver's reason, where it has none). */
  function tool(scene: SceneJson): Result<'tool'> {
    try {
      return { tool: wasm.cam_tool(json(scene)), error: null };
    } catch (e) {
      if (e instanceof WebAssembly.RuntimeError) throw e;
      return { tool: null, error: errorMessage(e) };
    }
  }

  return {
    surface: ({ surface, nu, nv }) => {
      const text = json(surface);
      const m = wasm.tessellate(text, nu, nv);
      try {
        const mesh = { positions: m.positions, normals: m.normals, uvs: m.uvs, indices: m.indices, nu, nv };
        return { surface, mesh, domain: JSON.parse(wasm.surface_domain(text)) };
      } finally {
        m.free();
      }
    },
    keys: ({ scene }) => ({ entries: keys(scene), tool: isCutterScene(scene) && scene.tool ? tool(scene).tool : null }),
    validate: ({ scene }) => ({ error: wasm.validate(json(scene)) ?? null }),
    validateText: ({ text }) => ({ error: wasm.validate(text) ?? null }),
    validateSurface: ({ surface, path }) => ({ error: wasm.validate_surface(json(surface), path) ?? null }),
    suggestMoving: ({ fixed, preset }) => ({ surface: JSON.parse(wasm.suggest_moving(json(fixed), preset)) as SurfaceJson }),
    solve: ({ scene }) => solve(scene),
    drag: ({ scene, index, point, seed, on = 'fixed' }) => {
      const { fixed } = scene;
      if (!fixed) throw new Error(`a ${scene.mode} scene has no fixed surface to drag on`);
      const surface = on === 'moving' ? (scene.mode === 'glide' ? scene.moving : undefined) : fixed;
      if (!surface) throw new Error(`no contact ${index + 1} to move on the moving surface`);
      const { uv } = project({ surface, point, seed });
      // The app's own edit, so that the scene solved here is the one the app commits.
      const next = dragKey(scene.mode, index, uv, on).apply({ ...scene, fixed });
      const entries = keys(next);
      try {
        return { uv, scene: next, entries, solve: { ok: true, ...solve(next) } };
      } catch (e) {
        if (e instanceof WebAssembly.RuntimeError) throw e;
        return { uv, scene: next, entries, solve: { ok: false, error: errorMessage(e) } };
      }
    },
    project,
    example: ({ name }) => {
      const text = name === null ? undefined : wasm.example(name);
      return { names: JSON.parse(wasm.example_names()) as string[], scene: text ? (JSON.parse(text) as SceneJson) : null };
    },
    tool: ({ scene }) => tool(scene),
    exportApt: ({ scene, tolerance, feed }) => wasm.export_apt(json(scene), tolerance, feed ?? undefined),
    exportCl: ({ scene, tolerance }) => wasm.export_cl(json(scene), tolerance),
    crash: ({ message }) => {
      wasm.debug_panic(message);
      throw new Error('the solver did not stop');
    },
  };
}

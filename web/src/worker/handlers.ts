// What the worker does for each request, given the wasm module (the real one in the worker,
// the same package loaded in Node by the unit tests). Routing only: all geometry is wasm's.
import type * as Wasm from '../../pkg/glide_wasm.js';
import type { SceneJson, Vec3 } from '../scene/types';
import type { KeyEntry, Params, RequestKind, Result } from './protocol';

export type GlideWasm = Pick<
  typeof Wasm,
  'solve' | 'validate' | 'tessellate' | 'contact_pose' | 'surface_point' | 'surface_domain'
>;

export type Handlers = { [K in RequestKind]: (p: Params<K>) => Result<K> };

export function errorMessage(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

const json = (x: unknown) => JSON.stringify(x);
const vec3 = (a: ArrayLike<number>, at: number): Vec3 => [a[at], a[at + 1], a[at + 2]];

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
    const onFixed = (u: number, v: number) => {
      const s = wasm.surface_point(fixed, u, v);
      return { point: vec3(s, 0), normal: vec3(s, 3) };
    };
    if (scene.mode === 'glide') {
      const moving = json(scene.moving);
      return (scene.contacts ?? []).map((c) =>
        entry(() => {
          const p = wasm.contact_pose(fixed, moving, ...c.fixed_uv, ...c.moving_uv, c.angle);
          return { ok: true, pose: { q: [p[0], p[1], p[2], p[3]], t: vec3(p, 4) }, ...onFixed(...c.fixed_uv) };
        }),
      );
    }
    if (scene.mode === 'curve') {
      return (scene.points ?? []).map((uv) => entry(() => ({ ok: true, ...onFixed(...uv) })));
    }
    return (scene.poses ?? []).map((pose) => ({ ok: true, pose }));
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
    keys: ({ scene }) => ({ entries: keys(scene) }),
    validate: ({ scene }) => ({ error: wasm.validate(json(scene)) ?? null }),
    solve: ({ scene }) => {
      const t0 = now();
      const result = JSON.parse(wasm.solve(json(scene)));
      return { result, ms: now() - t0 };
    },
  };
}

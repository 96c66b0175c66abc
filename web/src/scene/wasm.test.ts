// The scene logic against the real solver (the wasm package loaded in Node): every scene the
// panel can produce is one the solver accepts, and the worker's handlers answer correctly.
import { beforeAll, describe, expect, it } from 'vitest';
import { loadWasm } from '../testing/load-wasm';
import { rotate } from '../motion/poses';
import { makeHandlers } from '../worker/handlers';
import { GRIPPER, SOLVER } from './solver';
import { DEFAULT_FEATURES, DEFAULT_POSES, MOTION_OFFSET, defaultScene, toScene, withFixed, withMode, withMoving } from './state';
import { PRESETS } from './presets';
import { PRESET_NAMES, type DomainJson, type PresetName, type ResultJson, type Vec3 } from './types';

let wasm: ReturnType<typeof loadWasm>;
let handlers: ReturnType<typeof makeHandlers>;
beforeAll(() => {
  wasm = loadWasm();
  handlers = makeHandlers(wasm);
});

const domain = (p: PresetName): DomainJson => JSON.parse(wasm.surface_domain(JSON.stringify({ preset: p })));

describe('presets', () => {
  it('the app offers exactly the presets the solver knows', () => {
    for (const p of PRESET_NAMES) expect(() => wasm.surface_domain(JSON.stringify({ preset: p }))).not.toThrow();
    let message = '';
    try {
      wasm.surface_domain(JSON.stringify({ preset: 'klein-bottle' }));
    } catch (e) {
      message = (e as Error).message;
    }
    const listed = /expected one of: (.*)\)/.exec(message)?.[1].split(', ');
    expect(listed).toEqual([...PRESET_NAMES]);
  });
});

describe('scenes the panel makes are valid', () => {
  it('the default scene validates', () => {
    expect(wasm.validate(JSON.stringify(toScene(defaultScene())))).toBeUndefined();
  });

  it.each(PRESET_NAMES)('every moving surface on fixed surface %s', (fixed) => {
    const base = withFixed(defaultScene(), { preset: fixed }, domain('wave'), domain(fixed));
    for (const moving of PRESET_NAMES) {
      const s = withMoving(base, { preset: moving });
      expect(wasm.validate(JSON.stringify(toScene(s))), `${moving} on ${fixed}`).toBeUndefined();
    }
    for (const mode of ['curve', 'motion'] as const) {
      const s = withMode(base, mode, domain(fixed));
      expect(wasm.validate(JSON.stringify(toScene(s))), `${mode} on ${fixed}`).toBeUndefined();
    }
  });
});

describe('worker handlers', () => {
  it('key poses put the moving contact point on the fixed contact point with opposite normals', () => {
    const scene = toScene(defaultScene());
    const { entries } = handlers.keys({ scene });
    expect(entries).toHaveLength(4);
    const moving = JSON.stringify(scene.moving);
    entries.forEach((e, i) => {
      if (!e.ok) throw new Error(e.error);
      const c = scene.contacts![i];
      const s = wasm.surface_point(moving, ...c.moving_uv);
      const q = rotate(e.pose!.q, s.point);
      const image = q.map((x, k) => x + e.pose!.t[k]);
      for (const [k, x] of image.entries()) expect(x).toBeCloseTo(e.point![k], 10);
      const m = rotate(e.pose!.q, s.normal);
      for (const [k, x] of m.entries()) expect(x).toBeCloseTo(-e.normal![k], 10);
      expect(Math.hypot(...e.pose!.q)).toBeCloseTo(1, 12);
    });
    // Distinct key poses are drawn at distinct places.
    const ts = entries.map((e) => (e.ok ? e.pose!.t.join() : ''));
    expect(new Set(ts).size).toBe(4);
  });

  it('a key pose that cannot be built is reported, the others still are', () => {
    const scene = toScene(withMoving(defaultScene(), { preset: 'sphere' }));
    scene.contacts![1].moving_uv = [0, -Math.PI / 2]; // the pole: no normal
    const { entries } = handlers.keys({ scene });
    expect(entries.map((e) => e.ok)).toEqual([true, false, true, true]);
    expect((entries[1] as { error: string }).error).toMatch(/normal/);
  });

  it('tessellation comes with the domain and the grid size', () => {
    const [nu, nv] = PRESETS.moebius.grid;
    const info = handlers.surface({ surface: { preset: 'moebius' }, nu, nv });
    expect(info.mesh.positions.length).toBe((nu + 1) * (nv + 1) * 3);
    expect(info.mesh.indices.length).toBe(nu * nv * 6);
    expect(info.domain.seam).toBe('moebius_flip');
    expect(info.domain.v).toEqual({ kind: 'bounded', min: -1, max: 1, open: false });
  });

  it('validate passes the solver’s message naming the field', () => {
    const scene = toScene(defaultScene());
    scene.contacts![2].fixed_uv = [7, 0];
    expect(handlers.validate({ scene }).error).toMatch(/contacts\[2\]\.fixed_uv/);
  });

  it('solve returns the result document or throws the solver’s message', () => {
    const scene = toScene(defaultScene());
    let outcome: unknown;
    try {
      outcome = handlers.solve({ scene }).result;
    } catch (e) {
      outcome = (e as Error).message;
    }
    if (typeof outcome === 'string') {
      // Until the glide solver lands, the one acceptable refusal is saying so.
      expect(outcome).toMatch(/mode `glide` has no solver yet/);
    } else {
      const r = outcome as ResultJson;
      expect(r).toMatchObject({ format: 'glide-result/1', mode: 'glide', closed: false });
      expect(r.levels).toHaveLength(scene.steps + 1);
      expect(r.levels[scene.steps].poses).toHaveLength(3 * 2 ** scene.steps + 1);
    }
  });
});

describe('adapters the app added', () => {
  it('project finds the foot point from a nearby seed and stops at the edge of a bounded domain', () => {
    const wave = JSON.stringify({ preset: 'wave' });
    const p = wasm.surface_point(wave, 0.6, -0.4);
    const above = p.point.map((x, k) => x + 0.2 * p.normal[k]) as Vec3;
    const { uv, point, distance, clamped } = handlers.project({ surface: { preset: 'wave' }, point: above, seed: [0.55, -0.35] });
    expect(uv[0]).toBeCloseTo(0.6, 10);
    expect(uv[1]).toBeCloseTo(-0.4, 10);
    expect(distance).toBeCloseTo(0.2, 10);
    expect(point[0]).toBeCloseTo(p.point[0], 10);
    expect(clamped).toBe(false);
    const past = handlers.project({ surface: { preset: 'wave' }, point: [3.5, 0.5, 0], seed: [2.9, 0.5] });
    expect(past.clamped).toBe(true);
    expect(past.uv[0]).toBe(3);
  });

  it('a drag step moves a contact point on the fixed or, on: moving, on the moving surface, and solves', () => {
    const scene = toScene(defaultScene());
    const cutter = JSON.stringify(scene.moving);
    // A point near the cutter's point (0.3, -0.9), in its own frame.
    const s = wasm.surface_point(cutter, 0.3, -0.9);
    const near = s.point.map((x, k) => x + 0.01 * s.normal[k]) as Vec3;
    const moved = handlers.drag({ scene, index: 1, point: near, seed: [0.28, -0.92], on: 'moving' });
    // The same point of the cutter (its parameters canonical: v′ in [0, 2π)).
    const foot = wasm.surface_point(cutter, ...moved.uv);
    for (const k of [0, 1, 2]) expect(foot.point[k]).toBeCloseTo(s.point[k], 9);
    expect(moved.uv[0]).toBeCloseTo(0.3, 9);
    expect(moved.scene.contacts![1]).toEqual({ ...scene.contacts![1], moving_uv: moved.uv });
    for (const i of [0, 2, 3]) expect(moved.scene.contacts![i]).toEqual(scene.contacts![i]);
    if (!moved.solve.ok) throw new Error(moved.solve.error);
    const final = moved.solve.result.levels[moved.solve.result.levels.length - 1];
    expect(final.contacts![16].moving_uv).toEqual(moved.uv);
    expect(moved.solve.result.stats.max_contact_gap!).toBeLessThan(1e-9);

    const wave = wasm.surface_point(JSON.stringify(scene.fixed), -0.5, 0.6);
    const onFixed = handlers.drag({ scene, index: 1, point: wave.point, seed: [-0.45, 0.62] });
    expect(onFixed.uv[0]).toBeCloseTo(-0.5, 9);
    expect(onFixed.scene.contacts![1].moving_uv).toEqual(scene.contacts![1].moving_uv);
    // Nothing to move on a moving surface outside glide mode.
    const curve = toScene(withMode(defaultScene(), 'curve', domain('wave')));
    expect(() => handlers.drag({ scene: curve, index: 0, point: near, seed: [0, 0], on: 'moving' })).toThrow(/moving surface/);
  });

  it('the solve answer carries the contact curves; their gaps are the result’s', () => {
    const scene = toScene(defaultScene());
    const { result, curves } = handlers.solve({ scene });
    const n = result.levels[4].poses!.length;
    expect(curves!.fixed).toHaveLength(n);
    expect(curves!.moving).toHaveLength(n);
    expect(Math.max(...curves!.gaps)).toBeLessThan(1e-12);
    expect(Math.max(...curves!.gaps)).toBeCloseTo(result.stats.max_contact_gap!, 14);
  });

  it('the motion mode default is the solver’s gripper example, moved over the fixed surface', () => {
    const { scene, names } = handlers.example({ name: 'gripper-open' });
    expect(names).toContain('cutter-torus-closed');
    expect(DEFAULT_FEATURES).toEqual(scene!.features);
    scene!.poses!.forEach((p, i) => {
      for (const [k, x] of p.q.entries()) expect(DEFAULT_POSES[i].q[k]).toBeCloseTo(x, 15);
      for (const [k, x] of p.t.entries()) expect(DEFAULT_POSES[i].t[k]).toBeCloseTo(x + MOTION_OFFSET[k], 15);
    });
    expect(handlers.example({ name: 'nope' }).scene).toBeNull();
  });

  it('the result has a time per level, increasing', () => {
    const { result } = handlers.solve({ scene: toScene(defaultScene()) });
    const times = result.levels.map((l) => l.time_ms ?? Number.NaN);
    expect(times).toHaveLength(5);
    expect(times[0]).toBe(0);
    for (let i = 1; i < times.length; i++) expect(times[i]).toBeGreaterThanOrEqual(times[i - 1]);
    expect(times[4]).toBeGreaterThan(0);
  });
  // Last: the trap leaves this file's shared wasm instance in an unknown state.
  it('a panic is reported with its message before the instance traps', () => {
    const reported: string[] = [];
    (globalThis as { __glidePanic?: (m: string) => void }).__glidePanic = (m) => reported.push(m);
    try {
      expect(() => handlers.crash({ message: 'unit-test panic' })).toThrow(WebAssembly.RuntimeError);
    } finally {
      delete (globalThis as { __glidePanic?: unknown }).__glidePanic;
    }
    expect(reported).toHaveLength(1);
    expect(reported[0]).toMatch(/^panicked at .*glide-wasm.*\nunit-test panic$/);
  });

  it('the solver facts the app was built with are the wasm’s (regenerated with each wasm build)', () => {
    expect(SOLVER).toEqual(wasm.facts());
    expect(GRIPPER).toEqual(JSON.parse(wasm.example('gripper-open')!));
  });
});

// The solver's module Web Worker: loads the wasm package and answers typed requests
// (see protocol.ts). All geometry comes from the wasm solver; this file only routes.
import init, * as wasm from '../../pkg/glide_wasm.js';
import type { SceneJson, Vec3 } from '../scene/types';
import type { FromWorker, KeyEntry, Params, Request, RequestKind, Result } from './protocol';
import { transferables } from './protocol';
import { takeNext } from './queue';

function post(msg: FromWorker, transfer: Transferable[] = []): void {
  self.postMessage(msg, { transfer });
}

function message(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

const started = performance.now();
let wasmReady = false;
const ready = init().then(
  () => {
    wasmReady = true;
    post({ type: 'ready', initMs: performance.now() - started });
  },
  (e: unknown) => post({ type: 'fatal', error: `the solver's WebAssembly did not load: ${message(e)}` }),
);

const json = (x: unknown) => JSON.stringify(x);
const vec3 = (a: ArrayLike<number>, at: number): Vec3 => [a[at], a[at + 1], a[at + 2]];

function keys(scene: SceneJson): KeyEntry[] {
  const fixed = json(scene.fixed);
  const entry = (f: () => KeyEntry): KeyEntry => {
    try {
      return f();
    } catch (e) {
      return { ok: false, error: message(e) };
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

type Handler<K extends RequestKind> = (p: Params<K>) => Result<K>;
const handlers: { [K in RequestKind]: Handler<K> } = {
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
    const t0 = performance.now();
    const result = JSON.parse(wasm.solve(json(scene)));
    return { result, ms: performance.now() - t0 };
  },
};

function run(req: Request): void {
  const t0 = performance.now();
  try {
    const result = (handlers[req.kind] as Handler<RequestKind>)(req.params);
    post({ type: 'response', id: req.id, kind: req.kind, ok: true, result, ms: performance.now() - t0 } as FromWorker,
      transferables(result));
  } catch (e) {
    post({ type: 'response', id: req.id, kind: req.kind, ok: false, error: message(e) });
    if (e instanceof WebAssembly.RuntimeError) {
      // A trap (a panic, with panic = "abort") leaves the instance unusable: say so, so that
      // the main thread can start a fresh worker.
      post({ type: 'fatal', error: `the solver stopped: ${message(e)}` });
    }
  }
}

const pending: Request[] = [];
let scheduled = false;

// One request per task: messages that arrived while a request ran are in the queue before
// the next one is chosen, so a newer request on the same channel overtakes a waiting one.
function pump(): void {
  scheduled = false;
  const { next, dropped } = takeNext(pending);
  for (const d of dropped) post({ type: 'dropped', id: d.id, kind: d.kind });
  if (next) run(next);
  schedule();
}

function schedule(): void {
  if (!scheduled && pending.length > 0 && wasmReady) {
    scheduled = true;
    setTimeout(pump, 0);
  }
}

self.addEventListener('message', (e: MessageEvent<Request>) => {
  if (e.data?.type !== 'request') return;
  pending.push(e.data);
  schedule();
});
void ready.then(schedule);

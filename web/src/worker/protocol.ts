// Messages between the main thread and the solver worker. Every request has an id, and its
// answer carries the same id. A request may name a `channel`: of several requests queued on
// one channel only the latest runs, the others are answered `dropped` (latest wins), so a
// drag that sends a solve per pointer move never queues up work.
import type { DomainJson, PoseJson, ResultJson, SceneJson, SurfaceJson, Vec3 } from '../scene/types';

/** A triangle mesh in three.js BufferGeometry layout (flat arrays). */
export interface MeshData {
  positions: Float32Array;
  normals: Float32Array;
  uvs: Float32Array;
  indices: Uint32Array;
  /** Quads along u and v: vertex (i, j) is at index i (nv + 1) + j. */
  nu: number;
  nv: number;
}

export interface SurfaceInfo {
  surface: SurfaceJson;
  mesh: MeshData;
  domain: DomainJson;
}

/** What is drawn at one key entry of a scene (contact pose, pose or curve point). */
export type KeyEntry =
  | {
      ok: true;
      /** The body's pose (glide, motion); curve points have none. */
      pose?: PoseJson;
      /** The point on the fixed surface (glide: the contact point; curve: the point). */
      point?: Vec3;
      /** The fixed surface's unit normal there. */
      normal?: Vec3;
    }
  | { ok: false; error: string };

/** Each request kind with its parameters and its answer. */
export interface Requests {
  /** Tessellation and parameter domain of a surface. */
  surface: { params: { surface: SurfaceJson; nu: number; nv: number }; result: SurfaceInfo };
  /** Poses and contact points of a scene's key entries (no solve). */
  keys: { params: { scene: SceneJson }; result: { entries: KeyEntry[] } };
  /** Validation only: `error` is the solver's message, or null for a good scene. */
  validate: { params: { scene: SceneJson }; result: { error: string | null } };
  /** Validation and solve; an error answer carries the solver's message. */
  solve: { params: { scene: SceneJson }; result: { result: ResultJson; ms: number } };
}
export type RequestKind = keyof Requests;
export type Params<K extends RequestKind> = Requests[K]['params'];
export type Result<K extends RequestKind> = Requests[K]['result'];

export type Request<K extends RequestKind = RequestKind> = K extends RequestKind
  ? { type: 'request'; id: number; kind: K; channel?: string; params: Params<K> }
  : never;

export type Response<K extends RequestKind = RequestKind> = K extends RequestKind
  ?
      | { type: 'response'; id: number; kind: K; ok: true; result: Result<K>; ms: number }
      | { type: 'response'; id: number; kind: K; ok: false; error: string }
      | { type: 'dropped'; id: number; kind: K }
  : never;

/** Unsolicited messages: the worker's wasm is ready, or it could not start. */
export type WorkerEvent = { type: 'ready'; initMs: number } | { type: 'fatal'; error: string };

export type FromWorker = Response | WorkerEvent;

/** Typed-array buffers of a result, to transfer rather than copy. */
export function transferables(result: unknown): Transferable[] {
  const info = result as Partial<SurfaceInfo> | null;
  const m = info?.mesh;
  return m ? [m.positions.buffer, m.normals.buffer, m.uvs.buffer, m.indices.buffer] : [];
}

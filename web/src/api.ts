// `window.glide`: the automation interface for course pages, headless scripts and the tests.
import type { App, AppEvent } from './app';
import type { ScreenBox } from './render/viewport';
import type { ResultJson, SceneJson } from './scene/types';

export interface GlideApi {
  /** Resolves once the solver worker has answered and the first scene is drawn. */
  ready(): Promise<void>;
  /** Resolves once every outstanding request is answered and its frame drawn. */
  idle(): Promise<void>;
  /** The current scene, in the scene format. */
  getScene(): SceneJson;
  /** Replaces the scene; rejects with the solver's validation message and keeps the current one. */
  setScene(scene: SceneJson): Promise<void>;
  /** The result of the current scene; rejects with the solver's message. */
  solved(): Promise<ResultJson>;
  /** Subscribes to `solved` (result), `solve-error` (message), `change` (scene), `drawn`. */
  on(event: AppEvent, fn: (detail: unknown) => void): () => void;
  /** Worker and solve state as the status line shows it. */
  status(): { worker: string; workerText: string; solve: string; solveText: string; initMs: number | null };
  /** For tests and benchmarks. */
  debug: {
    keyScreenBoxes(): ScreenBox[];
    frames(): number;
  };
}

declare global {
  interface Window {
    glide: GlideApi;
  }
}

export function installApi(app: App): GlideApi {
  const api: GlideApi = {
    ready: () => app.ready(),
    idle: () => app.idle(),
    getScene: () => app.getScene(),
    setScene: (scene) => app.setScene(scene),
    solved: () => app.solved(),
    on: (event, fn) => app.on(event, fn),
    status: () => ({ ...app.status.snapshot, initMs: app.client.initMs }),
    debug: {
      keyScreenBoxes: () => app.view.keyScreenBoxes(),
      frames: () => app.view.frames,
    },
  };
  window.glide = api;
  return api;
}

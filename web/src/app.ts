// The app controller: owns the scene state, asks the worker for what to draw and for the
// solve, and hands the answers to the view. Every change goes through `commit`.
import type { Panel } from './panels/panel';
import type { Viewport } from './render/viewport';
import { PRESETS, surfaceKey } from './scene/presets';
import {
  type SceneState,
  defaultScene,
  toScene,
  withDefaults,
  withFixed,
  withMode,
  withMoving,
} from './scene/state';
import type { Mode, PresetName, ResultJson, SceneJson, SurfaceJson } from './scene/types';
import type { StatusLine } from './status';
import { type SolverClient, Superseded } from './worker/client';
import type { SurfaceInfo } from './worker/protocol';

export type AppEvent = 'solved' | 'solve-error' | 'change' | 'drawn';
type Listener = (detail: unknown) => void;

function drawnKey(s: SceneState): string {
  return JSON.stringify([s.mode, surfaceKey(s.fixed), s.mode === 'glide' && s.moving ? surfaceKey(s.moving) : null]);
}

function describeResult(r: ResultJson, ms: number): string {
  const parts = [`solved in ${(r.stats.time_ms ?? ms).toFixed(1)} ms`];
  if (r.stats.max_contact_gap !== undefined) parts.push(`max gap ${r.stats.max_contact_gap.toExponential(1)}`);
  if (r.stats.converged === false) parts.push('not converged');
  return parts.join(' · ');
}

export class App {
  state: SceneState = defaultScene();
  panel: Panel | null = null;
  lastResult: ResultJson | null = null;
  private readonly surfaces = new Map<string, Promise<SurfaceInfo>>();
  private readonly work = new Set<Promise<unknown>>();
  private readonly listeners = new Map<AppEvent, Set<Listener>>();
  private generation = 0;
  private drawn: string | null = null;
  private drawnFixed: string | null = null;
  private currentSolve: Promise<ResultJson> = Promise.reject(new Error('nothing solved yet'));
  private firstDraw: Promise<void> | null = null;

  constructor(
    readonly client: SolverClient,
    readonly view: Viewport,
    readonly status: StatusLine,
  ) {
    this.currentSolve.catch(() => {});
    client.onChange((c) => {
      if (c.state === 'ready') status.setWorker('ready', `solver ready (WebAssembly in ${c.initMs?.toFixed(0)} ms)`);
      else if (c.state === 'failed') status.setWorker('failed', c.failure ?? 'the solver failed');
    });
  }

  /** Draws the initial scene; resolves once it is on screen. */
  start(initial: SceneState = defaultScene()): Promise<void> {
    this.state = initial;
    this.panel?.sync(initial);
    this.firstDraw = this.track(this.refresh(initial)).then(() => this.view.rendered());
    return this.firstDraw;
  }

  /** Resolves once the worker has answered and the first scene is drawn. */
  async ready(): Promise<void> {
    await this.client.ready;
    await this.firstDraw;
  }

  /** Resolves once no request is outstanding and the latest frame is drawn. */
  async idle(): Promise<void> {
    while (this.work.size > 0) await Promise.allSettled([...this.work]);
    await this.view.rendered();
  }

  /** The result of the current scene; rejects with the solver's message. */
  async solved(): Promise<ResultJson> {
    for (;;) {
      const p = this.currentSolve;
      try {
        const r = await p;
        if (p === this.currentSolve) return r;
      } catch (e) {
        // Overtaken by a newer scene: wait for that one instead.
        if (p === this.currentSolve) throw e;
      }
    }
  }

  on(event: AppEvent, fn: Listener): () => void {
    const set = this.listeners.get(event) ?? new Set();
    this.listeners.set(event, set);
    set.add(fn);
    return () => set.delete(fn);
  }

  private emit(event: AppEvent, detail: unknown): void {
    for (const fn of this.listeners.get(event) ?? []) fn(detail);
  }

  /** Tessellation and domain of a surface, from the worker, once per surface. */
  surfaceInfo(s: SurfaceJson, detail: 'full' | 'coarse' = 'full'): Promise<SurfaceInfo> {
    const key = `${surfaceKey(s)}|${detail}`;
    let p = this.surfaces.get(key);
    if (!p) {
      const [gu, gv] = PRESETS[s.preset].grid;
      const [nu, nv] = detail === 'full' ? [gu, gv] : [Math.max(8, gu >> 1), Math.max(4, gv >> 1)];
      p = this.client.request('surface', { surface: s, nu, nv });
      p.catch(() => this.surfaces.delete(key));
      this.surfaces.set(key, p);
    }
    return p;
  }

  // ---- edits (the panel and the automation interface call these) ----

  // Edits that wait for the worker are tracked from the start, so idle() waits for them too.

  setMode(mode: Mode): Promise<void> {
    return this.track(
      (async () => {
        const fixed = await this.surfaceInfo(this.state.fixed);
        this.commit(withMode(this.state, mode, fixed.domain));
      })(),
    );
  }

  setFixedPreset(preset: PresetName): Promise<void> {
    return this.track(
      (async () => {
        for (;;) {
          const current = this.state.fixed;
          const [from, to] = await Promise.all([this.surfaceInfo(current), this.surfaceInfo({ preset })]);
          // Another edit may have changed the fixed surface meanwhile: remap from that one.
          if (surfaceKey(this.state.fixed) !== surfaceKey(current)) continue;
          this.commit(withFixed(this.state, { preset }, from.domain, to.domain));
          return;
        }
      })(),
    );
  }

  setMovingPreset(preset: PresetName): void {
    this.commit(withMoving(this.state, { preset }));
  }

  setSteps(steps: number): void {
    this.commit({ ...this.state, steps });
  }

  setClosed(closed: boolean): void {
    this.commit({ ...this.state, closed });
  }

  /** Replaces the scene; rejects with the solver's validation message and keeps the current one. */
  async setScene(scene: SceneJson): Promise<void> {
    if (typeof scene !== 'object' || scene === null) throw new Error('(document): must be an object');
    const next = withDefaults(scene);
    const { error } = await this.track(this.client.request('validate', { scene: toScene(next) }));
    if (error) throw new Error(error);
    this.commit(next);
    await this.idle();
  }

  getScene(): SceneJson {
    return toScene(this.state);
  }

  commit(next: SceneState): void {
    this.state = next;
    this.panel?.sync(next);
    this.emit('change', toScene(next));
    void this.track(this.refresh(next));
  }

  private track<T>(p: Promise<T>): Promise<T> {
    this.work.add(p);
    const done = () => this.work.delete(p);
    p.then(done, done);
    return p;
  }

  /** Brings the view up to date with `s`: surfaces if they changed, key poses, then the solve. */
  private async refresh(s: SceneState): Promise<void> {
    const gen = ++this.generation;
    const stale = () => gen !== this.generation;
    const scene = toScene(s);
    // The solve is sent at once (latest wins in the worker); drawing does not wait for it.
    const solve = this.client.request('solve', { scene }, { channel: 'solve' });
    this.currentSolve = solve.then((r) => r.result);
    this.currentSolve.catch(() => {});
    this.status.setSolve('running', 'solving…');
    const keys = this.client.request('keys', { scene }, { channel: 'keys' });
    try {
      const key = drawnKey(s);
      if (key !== this.drawn) {
        const glide = s.mode === 'glide' && s.moving;
        const [fixed, moving, coarse] = await Promise.all([
          this.surfaceInfo(s.fixed),
          glide ? this.surfaceInfo(s.moving!) : Promise.resolve(null),
          glide ? this.surfaceInfo(s.moving!, 'coarse') : Promise.resolve(null),
        ]);
        if (stale()) return;
        const fixedKey = surfaceKey(s.fixed);
        this.view.setFixed(fixed.mesh, PRESETS[s.fixed.preset].lines, fixedKey !== this.drawnFixed);
        this.view.setBody(
          moving
            ? { kind: 'mesh', mesh: moving.mesh, coarse: coarse?.mesh }
            : s.mode === 'motion' && s.features
              ? { kind: 'features', points: s.features }
              : { kind: 'none' },
        );
        this.view.setResult(null);
        this.lastResult = null;
        this.drawn = key;
        this.drawnFixed = fixedKey;
      }
      const { entries } = await keys;
      if (stale()) return;
      this.view.setKeys(
        entries.flatMap((e) => (e.ok ? [e] : [])),
        s.mode === 'curve' ? 'curve' : 'contact',
      );
      const bad = entries.findIndex((e) => !e.ok);
      const keyError = bad >= 0 ? `key pose ${bad + 1}: ${(entries[bad] as { error: string }).error}` : null;
      this.emit('drawn', null);
      try {
        const { result, ms } = await solve;
        if (stale()) return;
        this.lastResult = result;
        const last = result.levels[result.levels.length - 1];
        this.view.setResult(last ? { poses: last.poses, points: last.points } : null);
        this.status.setSolve(keyError ? 'error' : 'ok', keyError ?? describeResult(result, ms));
        this.emit('solved', result);
      } catch (e) {
        if (e instanceof Superseded || stale()) return;
        // Bad input or a mode without a solver: say so, keep drawing the scene and the last motion.
        const msg = e instanceof Error ? e.message : String(e);
        this.status.setSolve('error', keyError ?? msg);
        this.emit('solve-error', msg);
      }
    } catch (e) {
      if (e instanceof Superseded || stale()) return;
      this.status.setSolve('error', e instanceof Error ? e.message : String(e));
    } finally {
      solve.catch(() => {});
      keys.catch(() => {});
    }
  }
}

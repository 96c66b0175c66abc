// The solver as the app sees it: one worker at a time, replaced by a fresh one when it crashes
// (a panic in the wasm leaves its instance unusable). Requests go to the current worker; the
// ones the crashed worker held are rejected with its message, and the app asks again.
import { SolverClient, SolverError, type WorkerLike } from './client';
import type { Params, RequestKind, Result } from './protocol';

export type ServiceState = 'starting' | 'ready' | 'restarting' | 'failed';

export interface ServiceEvent {
  state: ServiceState;
  /** What happened, for the status line and the notice. */
  text: string;
  /** Set on a crash: the worker's message (the panic's, where there was one). */
  crash?: string;
  /** Crashes so far. */
  restarts: number;
}

export interface ServiceOptions {
  /** Crashes within `windowMs` after which no new worker is started automatically. */
  maxCrashes: number;
  windowMs: number;
  /** Milliseconds before a crashed worker's replacement starts. */
  delayMs: number;
  now: () => number;
}

const DEFAULTS: ServiceOptions = { maxCrashes: 4, windowMs: 30_000, delayMs: 50, now: () => performance.now() };

export class SolverService {
  client: SolverClient;
  restarts = 0;
  state: ServiceState = 'starting';
  private readonly crashTimes: number[] = [];
  private readonly listeners = new Set<(e: ServiceEvent) => void>();
  private readonly opts: ServiceOptions;
  private readyWaiters: (() => void)[] = [];

  constructor(
    private readonly factory: () => WorkerLike,
    opts: Partial<ServiceOptions> = {},
  ) {
    this.opts = { ...DEFAULTS, ...opts };
    this.client = this.spawn();
  }

  /** Milliseconds the current worker took to load its wasm. */
  get initMs(): number | null {
    return this.client.initMs;
  }

  /** Resolves when a worker is ready (after a restart: the new one). */
  ready(): Promise<void> {
    if (this.state === 'ready') return Promise.resolve();
    if (this.state === 'failed') return Promise.reject(new SolverError(this.client.failure ?? 'the solver is not running', true));
    return new Promise((resolve) => this.readyWaiters.push(resolve));
  }

  request<K extends RequestKind>(kind: K, params: Params<K>, opts: { channel?: string } = {}): Promise<Result<K>> {
    return this.client.request(kind, params, opts);
  }

  get inFlight(): number {
    return this.client.inFlight;
  }

  onChange(fn: (e: ServiceEvent) => void): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  /** Starts a fresh worker now (the "restart" button after repeated crashes). */
  restart(reason = 'restarted on request'): void {
    const old = this.client;
    this.client = this.spawn();
    old.terminate();
    this.set('restarting', `restarting the solver (${reason})…`);
  }

  private spawn(): SolverClient {
    const c = new SolverClient(this.factory);
    c.onChange(() => {
      if (c !== this.client) return;
      if (c.state === 'ready') {
        this.set('ready', `solver ready (WebAssembly in ${c.initMs?.toFixed(0)} ms)`);
        for (const w of this.readyWaiters.splice(0)) w();
      } else if (c.state === 'failed') {
        if (c.crashed) this.crashed(c);
        else this.set('failed', c.failure ?? 'the solver failed');
      }
    });
    return c;
  }

  private crashed(c: SolverClient): void {
    const why = c.failure ?? 'the solver crashed';
    this.restarts++;
    const now = this.opts.now();
    this.crashTimes.push(now);
    while (this.crashTimes.length > 0 && this.crashTimes[0] < now - this.opts.windowMs) this.crashTimes.shift();
    if (this.crashTimes.length >= this.opts.maxCrashes) {
      this.set('failed', `${why} — it crashed ${this.crashTimes.length} times in a row; reload the page to try again`, why);
      return;
    }
    this.set('restarting', `${why} — restarting the solver…`, why);
    setTimeout(() => {
      if (this.client !== c) return;
      this.client = this.spawn();
      c.terminate();
    }, this.opts.delayMs);
  }

  private set(state: ServiceState, text: string, crash?: string): void {
    this.state = state;
    const e: ServiceEvent = { state, text, restarts: this.restarts, ...(crash ? { crash } : {}) };
    for (const fn of this.listeners) fn(e);
  }
}

import { describe, expect, it } from 'vitest';
import type { WorkerLike } from './client';
import type { FromWorker, Request } from './protocol';
import { type ServiceEvent, SolverService } from './service';

class FakeWorker implements WorkerLike {
  sent: Request[] = [];
  terminated = false;
  private onMessage: ((e: MessageEvent) => void)[] = [];
  postMessage(m: unknown): void {
    this.sent.push(m as Request);
  }
  addEventListener(type: 'message' | 'error', fn: (e: never) => void): void {
    if (type === 'message') this.onMessage.push(fn as never);
  }
  terminate(): void {
    this.terminated = true;
  }
  emit(msg: FromWorker): void {
    for (const fn of this.onMessage) fn({ data: msg } as MessageEvent);
  }
}

const tick = (ms = 5) => new Promise((r) => setTimeout(r, ms));

function setup(opts = {}) {
  const workers: FakeWorker[] = [];
  const events: ServiceEvent[] = [];
  let t = 0;
  const service = new SolverService(
    () => {
      const w = new FakeWorker();
      workers.push(w);
      return w;
    },
    { delayMs: 0, now: () => t, ...opts },
  );
  service.onChange((e) => events.push(e));
  return { service, workers, events, advance: (ms: number) => (t += ms) };
}

describe('SolverService', () => {
  it('replaces a crashed worker; what the old one held is rejected with its message', async () => {
    const { service, workers, events } = setup();
    workers[0].emit({ type: 'ready', initMs: 3 });
    await service.ready();
    const pending = service.request('solve', { scene: {} as never }, { channel: 'solve' });
    workers[0].emit({ type: 'fatal', error: 'the solver crashed: panicked at x.rs:1:1:\nboom', crashed: true });
    await expect(pending).rejects.toThrow('boom');
    expect(events.at(-1)).toMatchObject({ state: 'restarting', crash: 'the solver crashed: panicked at x.rs:1:1:\nboom', restarts: 1 });
    const again = service.ready();
    await tick();
    expect(workers).toHaveLength(2);
    expect(workers[0].terminated).toBe(true);
    workers[1].emit({ type: 'ready', initMs: 2 });
    await again;
    expect(service.state).toBe('ready');
    // Requests go to the new worker.
    void service.request('keys', { scene: {} as never });
    expect(workers[1].sent.map((r) => r.kind)).toEqual(['keys']);
  });

  it('a worker that never started is not restarted', async () => {
    const { service, workers, events } = setup();
    workers[0].emit({ type: 'fatal', error: 'the solver’s WebAssembly did not load' });
    await tick();
    expect(workers).toHaveLength(1);
    expect(events.at(-1)).toMatchObject({ state: 'failed' });
    await expect(service.ready()).rejects.toThrow('did not load');
  });

  it('stops restarting after repeated crashes, and restarts on request', async () => {
    const { service, workers, events, advance } = setup({ maxCrashes: 2, windowMs: 1000 });
    workers[0].emit({ type: 'ready', initMs: 1 });
    workers[0].emit({ type: 'fatal', error: 'crash 1', crashed: true });
    await tick();
    advance(100);
    workers[1].emit({ type: 'ready', initMs: 1 });
    workers[1].emit({ type: 'fatal', error: 'crash 2', crashed: true });
    await tick();
    expect(workers).toHaveLength(2);
    expect(events.at(-1)).toMatchObject({ state: 'failed', crash: 'crash 2' });
    service.restart();
    expect(workers).toHaveLength(3);
    expect(service.state).toBe('restarting');
  });

  it('holds a recovery until the new worker is ready, and poisons a scene whose solve crashed it twice', async () => {
    const { service, workers, events } = setup();
    const scene = { mode: 'curve' } as never;
    workers[0].emit({ type: 'ready', initMs: 1 });
    for (const [k, w] of [0, 1].entries()) {
      const solve = service.request('solve', { scene });
      workers[w].emit({ type: 'fatal', error: `crash ${k + 1}`, crashed: true });
      await expect(solve).rejects.toThrow(`crash ${k + 1}`);
      const recovery = service.recovery;
      expect(recovery).not.toBeNull();
      expect(service.poisoned(scene)).toBe(k === 1);
      await tick();
      workers[w + 1].emit({ type: 'ready', initMs: 1 });
      await recovery;
      expect(service.recovery).toBeNull();
      expect(events.at(-1)).toMatchObject({ state: 'ready', recovered: true });
    }
    expect(service.poisoned({ mode: 'glide' } as never)).toBe(false);
  });
});

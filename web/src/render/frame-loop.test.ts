import { describe, expect, it } from 'vitest';
import { FrameLoop, HOLD_MAX_MS } from './frame-loop';

/** A frame loop on a clock of its own: `frame(ms)` runs the animation frame due, `ms` later. */
function loop() {
  let time = 0;
  let due: (() => void)[] = [];
  const drawn: number[] = [];
  const l = new FrameLoop(
    () => {
      drawn.push(time);
      return false;
    },
    () => time,
    (tick) => due.push(tick),
  );
  const frame = (ms = 16) => {
    time += ms;
    const now = due;
    due = [];
    for (const t of now) t();
  };
  return { l, drawn, frame, pending: () => due.length };
}

/** A step answered when `answer()` is called, its microtasks run by `await settle()`. */
function step() {
  let answer = () => {};
  const p = new Promise<void>((resolve) => {
    answer = resolve;
  });
  return { p, answer };
}
const settle = () => new Promise((resolve) => setTimeout(resolve, 0));

describe('FrameLoop', () => {
  it('draws a requested frame at the next animation frame, once however often asked', () => {
    const { l, drawn, frame } = loop();
    l.request();
    l.request();
    frame();
    expect(drawn).toEqual([16]);
    expect(l.frames).toBe(1);
    expect(l.isStill).toBe(true);
  });

  it('holds the next frame until the step in flight is answered, then draws at the next animation frame', async () => {
    const { l, drawn, frame, pending } = loop();
    const s = step();
    l.hold(s.p);
    l.request();
    frame();
    frame();
    expect(drawn).toEqual([]);
    expect(pending()).toBe(1);
    expect(l.isStill).toBe(false);
    s.answer();
    await settle();
    frame();
    expect(drawn).toEqual([48]);
    // The hold is spent: the next request draws at once.
    l.request();
    frame();
    expect(drawn).toEqual([48, 64]);
  });

  it('draws anyway once HOLD_MAX_MS have passed without an answer', () => {
    const { l, drawn, frame } = loop();
    l.hold(step().p);
    l.request();
    for (let t = 16; t < HOLD_MAX_MS; t += 16) frame();
    expect(drawn).toEqual([]);
    frame();
    expect(drawn.length).toBe(1);
    expect(drawn[0]).toBeGreaterThanOrEqual(HOLD_MAX_MS);
  });

  it('a refused step releases the hold as an answer does', async () => {
    const { l, drawn, frame } = loop();
    const refused = Promise.reject(new Error('superseded'));
    l.hold(refused);
    l.request();
    await settle();
    frame();
    expect(drawn).toEqual([16]);
  });

  it('a newer step replaces the one held', async () => {
    const { l, drawn, frame } = loop();
    const first = step();
    const second = step();
    l.hold(first.p);
    l.hold(second.p);
    l.request();
    first.answer();
    await settle();
    frame();
    expect(drawn).toEqual([]);
    second.answer();
    await settle();
    frame();
    expect(drawn).toEqual([32]);
  });

  it('a newer step does not push the deadline back: steps sent one after another still let frames through', () => {
    const { l, drawn, frame } = loop();
    for (let t = 0; t < 4 * HOLD_MAX_MS; t += 16) {
      l.hold(step().p);
      l.request();
      frame();
    }
    expect(drawn.length).toBeGreaterThanOrEqual(3);
    expect(drawn[0]).toBeLessThanOrEqual(HOLD_MAX_MS + 16);
  });
});

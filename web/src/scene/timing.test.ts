// Key times and approximation in the app (docs/timing.md, "In the app"): the level times the
// worker decodes from the solver's answer, the commands of a time drag (one undo step, never
// past a neighbour), the timing rule, the stiffness and the pins, and the arrays kept in step
// with the key list; playback by the level times.
import { beforeAll, describe, expect, it } from 'vitest';
import { fractionAtParameter, parameterAtFraction, playbackTimes } from '../motion/playback-times';
import { keyEntryIndex } from '../render/ghosts';
import { loadWasm } from '../testing/load-wasm';
import { makeHandlers } from '../worker/handlers';
import { decodeSolution } from '../worker/solution';
import {
  addKey,
  removeKey,
  setClosed,
  setKeyTime,
  setPeriodEnd,
  setPin,
  setStiffness,
  setTiming,
  typeKeyTime,
  typePeriodEnd,
} from './commands';
import { History } from './history';
import { type SceneState, defaultScene, toScene } from './state';
import { clampedTimes, keyTimes, stiffnessOf, timeRange, timingOf } from './timing';
import type { ResultJson } from './types';

let handlers: ReturnType<typeof makeHandlers>;
beforeAll(() => {
  handlers = makeHandlers(loadWasm());
});

const solve = (s: SceneState): ResultJson => decodeSolution(handlers.solve({ scene: toScene(s) }).solution).result;

describe('level times from the worker', () => {
  it('decodes levels[l].times: the key times at level 0, midpoints inserted at each level', () => {
    const s: SceneState = { ...defaultScene(), steps: 2, times: [0, 0.4, 2, 3] };
    const r = solve(s);
    expect(r.levels.map((l) => l.times?.length)).toEqual([4, 7, 13]);
    expect(r.levels[0].times).toEqual([0, 0.4, 2, 3]);
    expect(r.levels[1].times).toEqual([0, 0.2, 0.4, 1.2, 2, 2.5, 3]);
    const last = r.levels[2].times!;
    for (let j = 0; j < last.length; j += 4) expect(last[j]).toBe(r.levels[0].times![j / 4]);
  });

  it('gives entry j of level l the time j 2^-l without times; chord times are the solver’s, shown on the timeline', () => {
    const plain = solve(defaultScene());
    for (const [l, level] of plain.levels.entries()) expect(level.times).toEqual(level.poses!.map((_, j) => j * 2 ** -l));
    const chord: SceneState = { ...defaultScene(), times: 'chord' };
    const r = solve(chord);
    const t = keyTimes(chord, r)!;
    expect(t).toEqual(r.levels[0].times);
    expect(t[0]).toBe(0);
    for (let i = 1; i < t.length; i++) expect(t[i]).toBeGreaterThan(t[i - 1]);
    expect(keyTimes(chord, null)).toBeNull();
    expect(keyTimes(defaultScene(), null)).toEqual([0, 1, 2, 3]);
  });

  it('gives a closed motion its period end one final step after its last entry', () => {
    const s: SceneState = { ...defaultScene(), closed: true, steps: 2, times: [0, 1, 3, 4, 6] };
    const r = solve(s);
    expect(r.levels[0].times).toEqual([0, 1, 3, 4]);
    expect(playbackTimes(r, toScene(s))?.end).toBe(6);
    const chord: SceneState = { ...s, times: 'chord' };
    const rc = solve(chord);
    const t = keyTimes(chord, rc)!;
    expect(t).toHaveLength(5);
    const final = rc.levels[2].times!;
    expect(t[4]).toBeCloseTo(final[final.length - 1] + (final[final.length - 1] - final[final.length - 2]), 12);
  });

  it('plays by the level times: entry j at its time, and back', () => {
    const s: SceneState = { ...defaultScene(), steps: 1, times: [0, 0.4, 2, 3] };
    const p = playbackTimes(solve(s), toScene(s))!;
    expect(p.times).toEqual([0, 0.2, 0.4, 1.2, 2, 2.5, 3]);
    // Entry 2 (key 1) at t = 0.4, a fraction 0.4 / 3 of the motion; parameters are j / 6.
    expect(parameterAtFraction(p, 0.4 / 3)).toBeCloseTo(2 / 6, 12);
    expect(parameterAtFraction(p, 1.6 / 3)).toBeCloseTo(3.5 / 6, 12);
    expect(fractionAtParameter(p, 3.5 / 6)).toBeCloseTo(1.6 / 3, 12);
    expect(playbackTimes(solve(defaultScene()), toScene(defaultScene()))).toBeNull();
  });
});

describe('the commands of key times', () => {
  const s0 = defaultScene();
  const shown = keyTimes(s0, null)!;

  it('a drag is one undo step, clamped to its neighbours, and makes the timing custom', () => {
    const h = new History();
    const gesture = { key: 'gesture 1: time of key pose 2', windowMs: Infinity };
    let s = s0;
    for (const [k, t] of [0.5, 1.5, 2.5, 7].entries()) {
      const next = setKeyTime('glide', 1, t, shown).apply(s);
      h.record('time of key pose 2', s, next, gesture, k * 10);
      s = next;
    }
    expect(timingOf(s)).toBe('custom');
    const [, hi] = timeRange(shown, 1);
    expect(s.times).toEqual([0, hi, 2, 3]);
    expect(hi).toBeLessThan(2);
    expect(h.toJSON().undo).toHaveLength(1);
    expect(h.undo()!.before).toBe(s0);
    expect(h.redo()!.after).toBe(s);
    expect(clampedTimes(shown, 0, -5)).toEqual([-5, 1, 2, 3]);
    expect(clampedTimes(shown, 2, 0)[2]).toBeGreaterThan(1);
  });

  it('a closed motion’s period end is dragged as one undo step, kept after the last key, and typed', () => {
    const closed: SceneState = { ...s0, closed: true };
    const times = keyTimes(closed, null)!;
    expect(times).toEqual([0, 1, 2, 3, 4]);
    const h = new History();
    const gesture = { key: 'gesture 1: time of the period’s end', windowMs: Infinity };
    let s = closed;
    for (const [k, t] of [5, 6.5, 2].entries()) {
      const next = setPeriodEnd(t, times).apply(s);
      h.record(setPeriodEnd(t, times).label, s, next, gesture, k * 10);
      s = next;
    }
    expect(setPeriodEnd(0, times).label).toBe('time of the period’s end');
    expect(timingOf(s)).toBe('custom');
    // Dragged before the last key, it stops short of it.
    const [lo, hi] = timeRange(times, 4);
    expect(s.times).toEqual([0, 1, 2, 3, lo]);
    expect(lo).toBeGreaterThan(3);
    expect(hi).toBe(Number.POSITIVE_INFINITY);
    expect(h.toJSON().undo).toHaveLength(1);
    expect(h.undo()!.before).toBe(closed);
    const later = setPeriodEnd(6.5, times).apply(closed);
    expect(later.times).toEqual([0, 1, 2, 3, 6.5]);
    expect(playbackTimes(solve(later), toScene(later))?.end).toBe(6.5);
    // Typed: taken as it is; the solver refuses one before the last key, naming it.
    const typed = typePeriodEnd(2.5, times).apply(closed);
    expect(typed.times).toEqual([0, 1, 2, 3, 2.5]);
    expect(handlers.validate({ scene: toScene(typed) }).error?.path).toMatch(/^times/);
    expect(() => setPeriodEnd(5, [0, 1, 2, 3]).apply(s0)).toThrow(/closed/);
  });

  it('a typed time is taken as it is, for the solver to judge', () => {
    const s = typeKeyTime('glide', 2, 0.5, shown).apply(s0);
    expect(s.times).toEqual([0, 1, 0.5, 3]);
    expect(handlers.validate({ scene: toScene(s) }).error?.path).toMatch(/^times/);
  });

  it('the timing rule: a word, uniform leaves no field, custom starts from the times shown', () => {
    expect(setTiming('chord', null).apply(s0).times).toBe('chord');
    expect('times' in setTiming('uniform', null).apply({ ...s0, times: 'chord' })).toBe(false);
    expect(setTiming('custom', [0, 1, 5, 6]).apply(s0).times).toEqual([0, 1, 5, 6]);
    expect(() => setTiming('custom', null).apply(s0)).toThrow(/wait for the solve/);
  });

  it('stiffness and pins: null interpolates, a pin is a null entry, the last free key stays free', () => {
    const a = setStiffness(10).apply(s0);
    expect(a.approximate).toBe(10);
    const pinned = setPin('glide', 0, true).apply(a);
    expect(pinned.approximate).toEqual([null, 10, 10, 10]);
    expect(setStiffness(100).apply(pinned).approximate).toEqual([null, 100, 100, 100]);
    expect(setPin('glide', 0, false).apply(pinned).approximate).toBe(10);
    expect(stiffnessOf(pinned)).toBe(10);
    expect('approximate' in setStiffness(null).apply(pinned)).toBe(false);
    const three = [1, 2].reduce((s, i) => setPin('glide', i, true).apply(s), pinned);
    expect(three.approximate).toEqual([null, null, null, 10]);
    expect(() => setPin('glide', 3, true).apply(three)).toThrow(/at least one key must stay free/);
    expect(() => setPin('glide', 0, true).apply(s0)).toThrow(/choose a stiffness/);
  });

  it('adding, deleting and closing keep times and stiffnesses in step with the keys', () => {
    const s: SceneState = { ...s0, times: [0, 1, 4, 5], approximate: [null, 3, 3, null] };
    const entry = s0.contacts![1];
    const added = addKey('glide', 2, entry).apply(s);
    expect(added.times).toEqual([0, 1, 2.5, 4, 5]);
    expect(added.approximate).toEqual([null, 3, 3, 3, null]);
    const removed = removeKey('glide', 1).apply(s);
    expect(removed.times).toEqual([0, 4, 5]);
    expect(removed.approximate).toEqual([null, 3, null]);
    const closed = setClosed(true).apply(s);
    expect(closed.times).toEqual([0, 1, 4, 5, 5 + 5 / 3]);
    expect(setClosed(false).apply(closed).times).toEqual([0, 1, 4, 5]);
    expect(handlers.validate({ scene: toScene(added) }).error).toBeNull();
    expect(handlers.validate({ scene: toScene(closed) }).error).toBeNull();
  });

  it('a pinned key is reproduced exactly; the others deviate (stats.key_deviation)', () => {
    const s: SceneState = { ...s0, steps: 2, approximate: [null, 1, 1, 1] };
    const d = solve(s).stats.key_deviation!;
    expect(d).toHaveLength(4);
    expect(d[0]).toBe(0);
    for (const x of d.slice(1)) expect(x).toBeGreaterThan(0);
  });
});

describe('ghost lines', () => {
  it('joins key i with entry i 2^l of the final level', () => {
    expect(keyEntryIndex(2, 4, 13, false)).toBe(8);
    expect(keyEntryIndex(3, 4, 16, true)).toBe(12);
    expect(keyEntryIndex(1, 4, 11, false)).toBeNull();
  });
});

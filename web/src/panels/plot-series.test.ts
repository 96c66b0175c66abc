// The diagnostics plot's x axis and series (panels/plot-series.ts) on the real solver's results:
// without key times x is s in [0, 1] as before; with them x is the scene's time, each entry at
// its level time, the key marks at the key times, a closed motion's last segment ending at its
// period's end, and the rates per unit time.
import { beforeAll, describe, expect, it } from 'vitest';
import { GRIPPER } from '../scene/solver';
import { type SceneState, defaultScene, toScene } from '../scene/state';
import type { ResultJson } from '../scene/types';
import { loadWasm } from '../testing/load-wasm';
import { makeHandlers } from '../worker/handlers';
import { decodeSolution } from '../worker/solution';
import { axisAt, baselineSeries, plotAxis, plotTimes, seriesData, yTitle } from './plot-series';

let handlers: ReturnType<typeof makeHandlers>;
beforeAll(() => {
  handlers = makeHandlers(loadWasm());
});

const solve = (s: SceneState): ResultJson => decodeSolution(handlers.solve({ scene: toScene(s) }).solution).result;
const axisOf = (s: SceneState, r: ResultJson) => plotAxis(r, plotTimes(r, toScene(s)));
const distance = (a: number[], b: number[]) => Math.hypot(...a.map((x, k) => x - b[k]));

describe('the diagnostics plot’s x axis', () => {
  it('without key times (or uniform ones) stays s in [0, 1] with the keys at i / (N0 - 1)', () => {
    for (const s of [defaultScene(), { ...defaultScene(), times: 'uniform' as const }]) {
      const r = solve(s);
      const axis = axisOf(s, r);
      expect(axis.times).toBeNull();
      expect(axis.range).toEqual([0, 1]);
      expect(axis.keys).toEqual([0, 1 / 3, 2 / 3, 1]);
      expect(axis.title).toMatch(/^s along the motion/);
      const [xs, ys] = seriesData(r, null, 'speed', axis);
      const poses = r.levels.at(-1)!.poses!;
      const segments = poses.length - 1;
      expect(xs[0]).toBeCloseTo(0.5 / segments, 15);
      expect(ys[0]).toBeCloseTo(distance(poses[0].t, poses[1].t) * segments, 12);
      expect(yTitle('speed', axis)).toBe('speed (length per unit s)');
      expect(axisAt(axis, 0.25)).toBe(0.25);
    }
  });

  it('with non-uniform times is time: entries at their level times, keys at the key times, rates per unit time', () => {
    const s: SceneState = { ...defaultScene(), steps: 2, times: [0, 0.4, 2, 3] };
    const r = solve(s);
    const axis = axisOf(s, r);
    const times = r.levels.at(-1)!.times!;
    expect(axis.times?.times).toEqual(times);
    expect(axis.range).toEqual([0, 3]);
    expect(axis.keys).toEqual([0, 0.4, 2, 3]);
    expect(axis.title).toBe('time · ▲ key poses');
    expect(yTitle('turning', axis)).toBe('turning (° per unit time)');
    const poses = r.levels.at(-1)!.poses!;
    const [xs, ys] = seriesData(r, null, 'speed', axis);
    expect(xs).toHaveLength(poses.length - 1);
    for (let j = 0; j < xs.length; j++) {
      expect(xs[j]).toBeCloseTo((times[j] + times[j + 1]) / 2, 14);
      expect(ys[j]).toBeCloseTo(distance(poses[j].t, poses[j + 1].t) / (times[j + 1] - times[j]), 10);
    }
    // The key poses sit at their entries' times (entry i 2^S), the glider's place in time.
    for (const [i, t] of axis.keys.entries()) expect(times[i * 4]).toBe(t);
    expect(axisAt(axis, 4 / 12)).toBeCloseTo(0.4, 12);
    // The contact gaps at the poses' times; the baseline on the same x.
    const gaps = new Array(poses.length).fill(1e-15);
    expect(seriesData(r, { gaps } as never, 'gap', axis)[0]).toEqual(times);
    const motion: SceneState = { ...s, mode: 'motion', features: GRIPPER.features, poses: r.levels[0].poses, baseline: 'spline' };
    const withSpline = solve(motion);
    const motionAxis = axisOf(motion, withSpline);
    const ghost = baselineSeries(withSpline, null, 'speed', motionAxis)!;
    expect(ghost).toHaveLength(seriesData(withSpline, null, 'speed', motionAxis)[0].length);
    expect(ghost[0]).toBeGreaterThan(0);
  });

  it('closed with given times: the last segment runs to the period’s end', () => {
    const s: SceneState = { ...defaultScene(), closed: true, steps: 1, times: [0, 1, 3, 4, 6] };
    const r = solve(s);
    const axis = axisOf(s, r);
    expect(axis.range).toEqual([0, 6]);
    expect(axis.keys).toEqual([0, 1, 3, 4]);
    const poses = r.levels.at(-1)!.poses!;
    const [xs, ys] = seriesData(r, null, 'speed', axis);
    expect(xs).toHaveLength(poses.length);
    // Level 1 ends at 5, the midpoint of the closing interval [4, 6].
    expect(xs.at(-1)).toBeCloseTo(5.5, 14);
    expect(ys.at(-1)).toBeCloseTo(distance(poses.at(-1)!.t, poses[0].t) / 1, 10);
  });
});

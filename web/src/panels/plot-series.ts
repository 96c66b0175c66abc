// The diagnostics plot's data (panels/diagnostics.ts draws it): its x axis and the series along
// it, measured on the final level. Without key times x is the parameter s in [0, 1] (entry j of
// n at j / segments, as motion/poses.ts samples); with them (docs/timing.md: a scene's `times`
// other than uniform) x is the scene's time, each entry at its `levels[l].times` and a closed
// motion ending at its period's end, and the key poses are marked at the key times. Rates are per
// unit of x, so in time the speed is the scene's speed (length per time unit).
import * as THREE from 'three';
import { type PlaybackTimes, fractionAtParameter, playbackTimes, span } from '../motion/playback-times';
import { entryParameter, rotationAngle } from '../motion/poses';
import type { ResultJson, SceneJson } from '../scene/types';
import type { ContactCurves } from '../worker/protocol';

export type Series = 'speed' | 'turning' | 'gap';

export const SERIES_LABELS: Record<Series, string> = {
  speed: 'speed of the contact point',
  turning: 'turning rate (° per unit of motion)',
  gap: 'contact gap per pose (log)',
};

/** The plot's x axis: where each entry of the final level lies, and where the key poses do. */
export interface PlotAxis {
  /** The final level's times (null: x is s in [0, 1]). */
  times: PlaybackTimes | null;
  /** x of entry `j` of the final level (`j = n` on a closed motion: its end, back at entry 0). */
  at(j: number): number;
  range: [number, number];
  /** x of each key pose (input entry i: entry `i 2^S` of the final level). */
  keys: number[];
  /** The axis' title under it. */
  title: string;
  /** What x is called in the key marks' titles and the y titles' units: `s` or `time`. */
  unit: 's' | 'time';
  /** The key marks' letter: `s` or `t`. */
  symbol: 's' | 't';
}

/** The y axis' title and unit for each series, per unit of x. */
export function yTitle(which: Series, axis: Pick<PlotAxis, 'unit'>): string {
  const per = axis.unit === 'time' ? 'per unit time' : 'per unit s';
  if (which === 'speed') return `speed (length ${per})`;
  if (which === 'turning') return `turning (° ${per})`;
  return 'gap (length, log)';
}

const entries = (r: ResultJson) => {
  const last = r.levels[r.levels.length - 1];
  return (last?.poses ?? last?.points ?? []).length;
};

/** Where the input entries (the key poses) lie along the final level: s of entry i · 2^S. */
export function keyParameters(result: ResultJson): number[] {
  const first = result.levels[0];
  if (!first || !result.levels.at(-1)) return [];
  const keys = (first.poses ?? first.points ?? []).length;
  const stride = 2 ** (result.levels.length - 1);
  return Array.from({ length: keys }, (_, i) => entryParameter(i * stride, entries(result), result.closed));
}

/**
 * The final level's times when the plot is in time: the scene has key times other than uniform
 * and the result tells them (else null: x is s, as without times).
 */
export function plotTimes(result: ResultJson, scene: Pick<SceneJson, 'times'>): PlaybackTimes | null {
  if (scene.times === undefined || scene.times === 'uniform') return null;
  return playbackTimes(result, scene);
}

/** The x axis of `result`'s plot, in time where `times` are given (plotTimes). */
export function plotAxis(result: ResultJson, times: PlaybackTimes | null): PlotAxis {
  const n = entries(result);
  if (!times) {
    return {
      times: null,
      at: (j) => entryParameter(j, n, result.closed),
      range: [0, 1],
      keys: keyParameters(result),
      title: 's along the motion (0 to 1) · ▲ key poses',
      unit: 's',
      symbol: 's',
    };
  }
  const keys = (result.levels[0]?.times ?? []).slice();
  return {
    times,
    at: (j) => (j < times.times.length ? times.times[j] : times.end),
    range: [times.times[0], span(times) > 0 ? times.end : times.times[0] + 1],
    keys,
    title: 'time · ▲ key poses',
    unit: 'time',
    symbol: 't',
  };
}

/** x of entry parameter `e` along the final level (the glider's place) on `axis`. */
export function axisAt(axis: PlotAxis, e: number): number {
  const t = axis.times;
  return t ? t.times[0] + fractionAtParameter(t, e) * span(t) : e;
}

/** The plot's data along the final level: x on `axis`, y the series per unit of x. */
export function seriesData(result: ResultJson, curves: ContactCurves | null, which: Series, axis: PlotAxis): [number[], number[]] {
  const last = result.levels[result.levels.length - 1];
  const closed = result.closed;
  if (!last) return [[], []];
  const n = entries(result);
  if (which === 'gap') {
    const gaps = curves?.gaps ?? [];
    // One gap per final pose; a list of another length is spread over the axis' range.
    const [a, b] = axis.range;
    const x = (i: number) => (gaps.length === n ? axis.at(i) : a + entryParameter(i, gaps.length, closed) * (b - a));
    return [gaps.map((_, i) => x(i)), gaps.map((g) => Math.max(g, 1e-18))];
  }
  const segments = closed ? n : n - 1;
  if (segments <= 0) return [[], []];
  const xs: number[] = [];
  const ys: number[] = [];
  for (let j = 0; j < segments; j++) {
    const k = (j + 1) % n;
    let y: number;
    if (which === 'turning') {
      if (!last.poses) return [[], []];
      y = (rotationAngle(last.poses[j].q, last.poses[k].q) * 180) / Math.PI;
    } else {
      const pts = curves?.fixed ?? last.points ?? last.poses?.map((p) => p.t) ?? [];
      y = new THREE.Vector3(...pts[j]).distanceTo(new THREE.Vector3(...pts[k]));
    }
    const a = axis.at(j);
    const b = axis.at(j + 1);
    xs.push((a + b) / 2);
    ys.push(b > a ? y / (b - a) : 0);
  }
  return [xs, ys];
}

/** The same series measured on the result's baseline (same entries, same x), or null without one. */
export function baselineSeries(result: ResultJson, curves: ContactCurves | null, which: Series, axis: PlotAxis): number[] | null {
  const b = result.baseline;
  if (!b || which === 'gap' || (result.mode === 'glide' && !curves?.baseline)) return null;
  const ghost = curves?.baseline ? { ...curves, fixed: curves.baseline } : null;
  return seriesData(
    {
      ...result,
      // The baseline is sampled at the final level's times (docs/timing.md).
      levels: [
        {
          points: b.points,
          poses: b.poses,
          iterations: [],
          converged: true,
          energy: b.energy,
          time_ms: 0,
          times: result.levels[result.levels.length - 1]?.times ?? [],
        },
      ],
    },
    ghost,
    which,
    axis,
  )[1];
}

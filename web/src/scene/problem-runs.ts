// Where a problem run lies along the final level: its entries (a closed path's run may wrap past
// the end), its middle, and the key entry nearest to it. Bookkeeping of indices
// only (level l's input entry i sits at index i 2^l).
import type { ProblemJson } from './types';

/** The final-level indices of a run, `from` to `to`, wrapping past `n - 1` when `from > to`. */
export function runEntries(p: Pick<ProblemJson, 'from' | 'to'>, n: number): number[] {
  const len = p.from <= p.to ? p.to - p.from + 1 : n - p.from + p.to + 1;
  return Array.from({ length: Math.max(0, Math.min(len, n)) }, (_, k) => (p.from + k) % n);
}

/** The run's middle entry (along the run, so a wrapping run's middle is on its wrapped stretch). */
export function runMiddle(p: Pick<ProblemJson, 'from' | 'to'>, n: number): number {
  const e = runEntries(p, n);
  return e.length === 0 ? 0 : e[Math.floor((e.length - 1) / 2)];
}

/**
 * The key entry nearest to final-level entry `i` of `n`, for `keys` key entries: the final level
 * holds `2^l` entries per key interval, key `k` at index `k 2^l`.
 */
export function nearestKey(i: number, n: number, keys: number, closed: boolean): number {
  if (keys <= 1) return 0;
  const intervals = closed ? keys : keys - 1;
  const perKey = (closed ? n : n - 1) / intervals;
  const k = Math.round(i / perKey);
  return closed ? k % keys : Math.min(keys - 1, Math.max(0, k));
}

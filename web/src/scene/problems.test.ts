import { describe, expect, it } from 'vitest';
import { nearestKey, runEntries, runMiddle } from './problem-runs';
import { PROBLEM_WORDS, problemsSummary, runText } from './problem-words';
import { PROBLEM_KINDS, type ProblemJson } from './types';

const run = (kind: ProblemJson['kind'], from: number, to: number): ProblemJson => ({ kind, from, to, worst: -1, message: '' });

describe('problem words', () => {
  it('summarises the runs for the status line', () => {
    expect(problemsSummary([], 'glide')).toBe('');
    expect(problemsSummary([run('gouging', 12, 19), run('collision', 40, 40)], 'glide')).toBe(
      '2 problems: gouging at poses 12–19, collision at pose 40',
    );
    expect(problemsSummary([run('not_converged', 0, 48)], 'curve')).toBe('1 problem: not converged at points 0–48');
  });

  it('has a name and one line of advice for every kind the solver reports', () => {
    for (const k of PROBLEM_KINDS) {
      expect(PROBLEM_WORDS[k].name.length).toBeGreaterThan(0);
      expect(PROBLEM_WORDS[k].advice).not.toContain('\n');
    }
    expect(PROBLEM_WORDS.gouging.advice).toBe(
      "the cutter's corner radius is larger than the surface's curvature radius here: use a smaller r or move the contact",
    );
    expect(runText({ from: 3, to: 3 }, 'glide')).toBe('pose 3');
  });
});

describe('problem runs', () => {
  it('lists a run, wrapping past the end of a closed path', () => {
    expect(runEntries({ from: 2, to: 4 }, 10)).toEqual([2, 3, 4]);
    expect(runEntries({ from: 8, to: 1 }, 10)).toEqual([8, 9, 0, 1]);
    expect(runMiddle({ from: 8, to: 1 }, 10)).toBe(9);
    expect(runMiddle({ from: 2, to: 6 }, 10)).toBe(4);
  });

  it('finds the nearest key entry', () => {
    // 4 keys, S = 4: 49 entries open (16 per interval), 64 closed.
    expect(nearestKey(0, 49, 4, false)).toBe(0);
    expect(nearestKey(23, 49, 4, false)).toBe(1);
    expect(nearestKey(25, 49, 4, false)).toBe(2);
    expect(nearestKey(48, 49, 4, false)).toBe(3);
    expect(nearestKey(60, 64, 4, true)).toBe(0);
    expect(nearestKey(40, 64, 4, true)).toBe(3);
  });
});

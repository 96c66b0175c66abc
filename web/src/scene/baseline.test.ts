import { describe, expect, it } from 'vitest';
import { energyRatio } from '../panels/compare';
import { setBaseline } from './commands';
import { History } from './history';
import { defaultScene, toScene } from './state';
import type { ResultJson } from './types';

describe('compare with a baseline', () => {
  it('is a named, undoable command carried in the scene document', () => {
    const before = defaultScene();
    const on = setBaseline('spline');
    expect(on.label).toBe('compare with: spline');
    const after = on.apply(before);
    expect(toScene(after).baseline).toBe('spline');
    expect(before.baseline).toBeUndefined();
    const off = setBaseline(null).apply(after);
    expect(setBaseline(null).label).toBe('compare with: none');
    expect('baseline' in off).toBe(false);
    expect(toScene(off)).toEqual(toScene(before));
    const h = new History();
    h.record(on.label, before, after, null, 0);
    expect(h.undo()?.before).toBe(before);
  });

  it('compares the method’s energy with the baseline’s', () => {
    const r = { stats: { time_ms: 1, energy: 0.5 }, baseline: { kind: 'linear', energy: 2 } } as ResultJson;
    expect(energyRatio(r)).toBe(0.25);
    expect(energyRatio({ ...r, baseline: undefined })).toBeNull();
  });
});

import { describe, expect, it } from 'vitest';
import { moveKey, setSteps, turnKey } from './commands';
import { History, RUN_WINDOW_MS } from './history';
import { defaultScene } from './state';

describe('History', () => {
  const s0 = defaultScene();

  it('undo and redo give back the very states before and after a step; a new edit clears redo', () => {
    const h = new History();
    const c = moveKey('glide', 1, [0.25, -0.5]);
    const s1 = c.apply(s0);
    expect(h.record(c.label, s0, s1, null, 0)).toBe(true);
    expect(h.undoLabel).toBe('move key pose 2');
    expect(h.undo()!.before).toBe(s0);
    expect(h.canUndo).toBe(false);
    expect(h.redoLabel).toBe('move key pose 2');
    expect(h.redo()!.after).toBe(s1);
    h.undo();
    const s2 = setSteps(2).apply(s0);
    h.record('steps S = 2', s0, s2, null, 1);
    expect(h.canRedo).toBe(false);
    expect(h.undoLabel).toBe('steps S = 2');
  });

  it('joins edits with one merge key into one step, a run only within its window', () => {
    const h = new History();
    const gesture = { key: 'gesture 1', windowMs: Infinity };
    let s = s0;
    for (let k = 0; k < 5; k++) {
      const next = moveKey('glide', 0, [k * 0.1, 0]).apply(s);
      h.record('move key pose 1', s, next, gesture, k * 10_000);
      s = next;
    }
    expect(h.toJSON().undo).toHaveLength(1);
    expect(h.toJSON().undo[0]).toMatchObject({ before: s0, after: s });
    const run = { key: 'run: turn key pose 1', windowMs: RUN_WINDOW_MS };
    const t1 = turnKey(0, 0.1).apply(s);
    const t2 = turnKey(0, 0.2).apply(t1);
    const t3 = turnKey(0, 0.3).apply(t2);
    h.record('turn key pose 1', s, t1, run, 0);
    h.record('turn key pose 1', t1, t2, run, RUN_WINDOW_MS - 1);
    h.record('turn key pose 1', t2, t3, run, 3 * RUN_WINDOW_MS);
    expect(h.toJSON().undo).toHaveLength(3);
  });

  it('an undo ends a run: the next edit is a step of its own', () => {
    const h = new History();
    const run = { key: 'run: turn key pose 1', windowMs: RUN_WINDOW_MS };
    const t1 = turnKey(0, 0.1).apply(s0);
    h.record('turn key pose 1', s0, t1, run, 0);
    h.undo();
    h.record('turn key pose 1', s0, t1, run, 1);
    expect(h.toJSON().undo).toHaveLength(1);
    expect(h.canRedo).toBe(false);
  });

  it('an edit that changes nothing is no step', () => {
    const h = new History();
    expect(h.record('steps S = 4', s0, setSteps(4).apply(s0), null, 0)).toBe(false);
    expect(h.canUndo).toBe(false);
  });

  it('round-trips through JSON text exactly, and refuses what is not a history', () => {
    const h = new History();
    const s1 = moveKey('glide', 2, [0.1 + 0.2, Math.PI / 7]).apply(s0);
    h.record('move key pose 3', s0, s1, null, 0);
    const back = new History();
    expect(back.restore(JSON.parse(JSON.stringify(h)))).toBe(true);
    expect(back.undo()!.before).toEqual(s0);
    expect(back.redo()!.after).toEqual(s1);
    expect(new History().restore({ undo: [{ label: 1 }], redo: [] })).toBe(false);
    expect(new History().restore(null)).toBe(false);
  });
});

import { describe, expect, it } from 'vitest';
import { loadWasm } from '../testing/load-wasm';
import { makeHandlers } from '../worker/handlers';
import { movedTo, obstacleCenter, obstacleIn, obstacleSize, withAvoid, withAvoidKeys } from './avoid';
import { addObstacle, moveObstacle, removeObstacle, resizeObstacle, setAvoid, setAvoidKeys } from './commands';
import { History } from './history';
import { defaultScene, type SceneState, toScene, withMode } from './state';
import type { DomainJson, ObstacleJson } from './types';

const WAVE: DomainJson = {
  u: { kind: 'bounded', min: -3, max: 3, open: false },
  v: { kind: 'bounded', min: -3, max: 3, open: false },
  seam: 'none',
};
const BALL: ObstacleJson = { sphere: { center: [0.5, -0.25, 1], radius: 0.3 } };
const BOX: ObstacleJson = { box: { min: [-1, -1, 0], max: [1, 0.5, 2] } };

describe('avoid collisions', () => {
  it('setAvoid turns avoid on with its clearance and off again, keeping the rest of the scene', () => {
    const s = defaultScene();
    const on = setAvoid(0.05).apply(s);
    expect(on.avoid).toEqual({ clearance: 0.05 });
    expect(toScene(on).avoid).toEqual({ clearance: 0.05 });
    expect(setAvoid(0.05).label).toBe('avoid collisions: clearance 0.05');
    const off = setAvoid(null).apply(on);
    expect('avoid' in off).toBe(false);
    expect(off).toEqual(s);
    expect(setAvoid(null).label).toBe('avoid collisions: off');
    // The state given is not changed.
    expect(s.avoid).toBeUndefined();
  });

  it('another clearance keeps the key rule the scene had', () => {
    const s: SceneState = { ...defaultScene(), avoid: { clearance: 0.1, keys: 'keep' } };
    expect(withAvoid(s, 0.2).avoid).toEqual({ clearance: 0.2, keys: 'keep' });
  });

  it('setAvoidKeys lets the key poses tilt and keeps them again (the default left out), avoid off stays off', () => {
    const on = setAvoid(0.05).apply(defaultScene());
    const tilt = setAvoidKeys('tilt').apply(on);
    expect(toScene(tilt).avoid).toEqual({ clearance: 0.05, keys: 'tilt' });
    expect(setAvoidKeys('tilt').label).toBe('avoid collisions: key poses may tilt');
    // Another clearance keeps the rule; keeping the keys again takes the field out.
    expect(withAvoid(tilt, 0.1).avoid).toEqual({ clearance: 0.1, keys: 'tilt' });
    expect(setAvoidKeys('keep').apply(tilt).avoid).toEqual({ clearance: 0.05 });
    const off = defaultScene();
    expect(withAvoidKeys(off, 'tilt')).toBe(off);
    // A rule chosen while avoid was off goes in with the tick, as one command.
    expect(setAvoid(0.05, 'tilt').apply(off).avoid).toEqual({ clearance: 0.05, keys: 'tilt' });
    const h = new History();
    expect(h.record(setAvoidKeys('tilt').label, on, tilt, null, 0)).toBe(true);
    expect(h.undo()?.before).toBe(on);
  });

  it('a change of avoid is one history step: undo restores the scene exactly', () => {
    const h = new History();
    const before = defaultScene();
    const c = setAvoid(0.05);
    const after = c.apply(before);
    expect(h.record(c.label, before, after, null, 0)).toBe(true);
    expect(h.undoLabel).toBe('avoid collisions: clearance 0.05');
    expect(h.undo()?.before).toBe(before);
  });

  it('avoid goes into glide documents only; obstacles into glide and motion documents', () => {
    const s: SceneState = { ...defaultScene(), avoid: { clearance: 0.05 }, obstacles: [BALL] };
    expect(toScene(s).obstacles).toEqual([BALL]);
    const motion = toScene(withMode(s, 'motion', WAVE));
    expect(motion.obstacles).toEqual([BALL]);
    expect(motion.avoid).toBeUndefined();
    expect(toScene(withMode(s, 'curve', WAVE)).obstacles).toBeUndefined();
  });
});

describe('obstacles', () => {
  it('are added after the others, named by their place and kind', () => {
    const one = addObstacle(BALL, 0).apply(defaultScene());
    expect(one.obstacles).toEqual([BALL]);
    const c = addObstacle(BOX, 1);
    expect(c.label).toBe('add obstacle 2 (box)');
    expect(c.apply(one).obstacles).toEqual([BALL, BOX]);
  });

  it('move by their centre: a sphere keeps its radius, a box its size', () => {
    const s: SceneState = { ...defaultScene(), obstacles: [BALL, BOX] };
    const moved = moveObstacle(1, 'box', [1, 1, 1]).apply(moveObstacle(0, 'sphere', [2, 2, 2]).apply(s));
    expect(moved.obstacles![0]).toEqual({ sphere: { center: [2, 2, 2], radius: 0.3 } });
    expect(obstacleCenter(moved.obstacles![1])).toEqual([1, 1, 1]);
    expect(moved.obstacles![1]).toEqual({ box: { min: [0, 0.25, 0], max: [2, 1.75, 2] } });
    expect(moveObstacle(0, 'sphere', [0, 0, 0]).label).toBe('move obstacle 1 (sphere)');
    // A box moved to where it is stays bit for bit.
    expect(movedTo(BOX, obstacleCenter(BOX))).toEqual(BOX);
    expect(s.obstacles).toEqual([BALL, BOX]);
  });

  it('the steps of one drag are one history step, undone to where it started', () => {
    const h = new History();
    let s: SceneState = { ...defaultScene(), obstacles: [BALL] };
    const start = s;
    const merge = { key: 'gesture 1: move obstacle 1 (sphere)', windowMs: Infinity };
    for (const x of [0.6, 0.7, 0.8]) {
      const c = moveObstacle(0, 'sphere', [x, 0, 1]);
      const next = c.apply(s);
      h.record(c.label, s, next, merge, x);
      s = next;
    }
    expect(h.toJSON().undo).toHaveLength(1);
    expect(h.undo()?.before).toBe(start);
  });

  it('are deleted; the last one takes the field with it', () => {
    const s: SceneState = { ...defaultScene(), obstacles: [BALL, BOX] };
    const one = removeObstacle(0, 'sphere').apply(s);
    expect(one.obstacles).toEqual([BOX]);
    expect('obstacles' in removeObstacle(0, 'box').apply(one)).toBe(false);
    expect(() => removeObstacle(3, 'box').apply(s)).toThrow('there is no obstacle 4');
  });

  it('a new one goes in the middle of the region, a tenth of its diagonal in size', () => {
    const region = { min: [0, 0, 0] as [number, number, number], max: [3, 4, 0] as [number, number, number] };
    expect(obstacleIn('sphere', region)).toEqual({ sphere: { center: [1.5, 2, 0], radius: 0.5 } });
    expect(obstacleIn('box', region)).toEqual({ box: { min: [1, 1.5, -0.5], max: [2, 2.5, 0.5] } });
  });

  it('are resized, one history step per edit, and the solver refuses a radius <= 0 or min > max naming the field', () => {
    const validate = makeHandlers(loadWasm()).validate;
    const s: SceneState = { ...defaultScene(), obstacles: [BALL, BOX] };
    const c = resizeObstacle(0, 'sphere', { radius: 0.45 }, 'radius');
    expect(c.label).toBe('obstacle 1 (sphere): radius');
    const bigger = c.apply(s);
    expect(bigger.obstacles).toEqual([{ sphere: { center: [0.5, -0.25, 1], radius: 0.45 } }, BOX]);
    expect(validate({ scene: toScene(bigger) }).error).toBeNull();
    const box = resizeObstacle(1, 'box', { min: [-1, -1, 0], max: [1, 0.5, 3] }, 'max z').apply(bigger);
    expect(obstacleSize(box.obstacles![1])).toEqual({ min: [-1, -1, 0], max: [1, 0.5, 3] });
    const h = new History();
    expect(h.record(c.label, s, bigger, null, 0)).toBe(true);
    expect(h.undo()?.before).toBe(s);
    expect(s.obstacles).toEqual([BALL, BOX]);
    // The solver judges the values; the app keeps none of its limits.
    for (const radius of [0, -0.2]) {
      const bad = resizeObstacle(0, 'sphere', { radius }, 'radius').apply(s);
      expect(validate({ scene: toScene(bad) }).error?.path).toBe('obstacles[0].sphere.radius');
    }
    const inverted = resizeObstacle(1, 'box', { min: [2, -1, 0], max: [1, 0.5, 2] }, 'min x').apply(s);
    expect(validate({ scene: toScene(inverted) }).error?.path).toBe('obstacles[1].box.min');
    expect(() => resizeObstacle(0, 'sphere', { min: [0, 0, 0], max: [1, 1, 1] }, 'min x').apply(s)).toThrow(/radius/);
    expect(() => resizeObstacle(2, 'sphere', { radius: 1 }, 'radius').apply(s)).toThrow('there is no obstacle 3');
  });
});

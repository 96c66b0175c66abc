// Collision-free gliding in the scene (docs/avoid.md): the `avoid` field (on with a clearance,
// or off) and the `obstacles` list (spheres and axis-aligned boxes in the fixed frame), and
// where the editor puts a new obstacle, and an obstacle's size (a sphere's radius, a box's
// corners) as the panel edits it. Pure bookkeeping: the solver checks the values (a
// clearance below 0, a radius not above 0 are its to refuse) and measures every distance.
import type { SceneState } from './state';
import type { ObstacleJson, Vec3 } from './types';

/** The kinds of obstacle the editor adds. */
export type ObstacleKind = 'sphere' | 'box';

/** An axis-aligned region (the key poses' bodies, say). */
export interface Region {
  min: Vec3;
  max: Vec3;
}

/** The state with `avoid` on at `clearance` (key poses kept as the scene had them), or off (`null`). */
export function withAvoid(s: SceneState, clearance: number | null): SceneState {
  if (clearance === null) {
    const { avoid: _, ...rest } = s;
    return rest as SceneState;
  }
  return { ...s, avoid: { ...s.avoid, clearance } };
}

/** What key poses may do to keep the clearance (`avoid.keys`). */
export type KeyRule = 'keep' | 'tilt';

/**
 * The state whose avoidance lets its key poses tilt or keeps them (`keys`; the default `keep` is
 * left out of the field). Avoid off stays off: the rule waits for avoid to be ticked.
 */
export function withAvoidKeys(s: SceneState, keys: KeyRule): SceneState {
  if (!s.avoid) return s;
  const { keys: _, ...rest } = s.avoid;
  return { ...s, avoid: keys === 'tilt' ? { ...rest, keys } : rest };
}

/** The obstacle's kind. */
export function obstacleKind(o: ObstacleJson): ObstacleKind {
  return 'sphere' in o ? 'sphere' : 'box';
}

/** Its centre (a box's: the middle of its corners). */
export function obstacleCenter(o: ObstacleJson): Vec3 {
  if ('sphere' in o) return [...o.sphere.center];
  const { min, max } = o.box;
  return [0, 1, 2].map((k) => (min[k] + max[k]) / 2) as Vec3;
}

/** The same obstacle with its centre at `center` (a box keeps its size exactly where it does not move). */
export function movedTo(o: ObstacleJson, center: Vec3): ObstacleJson {
  if ('sphere' in o) return { sphere: { center: [...center], radius: o.sphere.radius } };
  const now = obstacleCenter(o);
  const shift = center.map((x, k) => x - now[k]);
  const by = (p: Vec3) => p.map((x, k) => (shift[k] === 0 ? x : x + shift[k])) as Vec3;
  return { box: { min: by(o.box.min), max: by(o.box.max) } };
}

/**
 * A new obstacle in the middle of `region` (where the key poses are, so that it is in the
 * motion's way), a tenth of its diagonal in radius (a sphere) or in half side (a cube); an
 * editing choice, to be dragged where it belongs.
 */
export function obstacleIn(kind: ObstacleKind, region: Region): ObstacleJson {
  const center = [0, 1, 2].map((k) => (region.min[k] + region.max[k]) / 2) as Vec3;
  const diagonal = Math.hypot(...region.max.map((x, k) => x - region.min[k]));
  const size = Number((0.1 * (diagonal > 0 ? diagonal : 1)).toPrecision(2));
  if (kind === 'sphere') return { sphere: { center, radius: size } };
  return { box: { min: center.map((x) => x - size) as Vec3, max: center.map((x) => x + size) as Vec3 } };
}

/** An obstacle's size: a sphere's radius, or a box's corners. */
export type ObstacleSize = { radius: number } | { min: Vec3; max: Vec3 };

/** Its size (a copy). */
export function obstacleSize(o: ObstacleJson): ObstacleSize {
  return 'sphere' in o ? { radius: o.sphere.radius } : { min: [...o.box.min], max: [...o.box.max] };
}

/** The same obstacle with `size` (a sphere keeps its centre; the size must be of its kind). */
export function resized(o: ObstacleJson, size: ObstacleSize): ObstacleJson {
  if ('sphere' in o) {
    if (!('radius' in size)) throw new Error('a sphere’s size is its radius');
    return { sphere: { center: [...o.sphere.center], radius: size.radius } };
  }
  if (!('min' in size)) throw new Error('a box’s size is its corners min and max');
  return { box: { min: [...size.min], max: [...size.max] } };
}

/** The state with obstacle `k` of size `size`, as given: the solver judges it (a radius <= 0, min > max). */
export function withObstacleSize(s: SceneState, k: number, size: ObstacleSize): SceneState {
  const obstacles = s.obstacles ?? [];
  if (k < 0 || k >= obstacles.length) throw new Error(`there is no obstacle ${k + 1}`);
  return { ...s, obstacles: obstacles.map((o, i) => (i === k ? resized(o, size) : o)) };
}

/** The state with `o` after its obstacles. */
export function withObstacle(s: SceneState, o: ObstacleJson): SceneState {
  return { ...s, obstacles: [...(s.obstacles ?? []), structuredClone(o)] };
}

/** The state with obstacle `k` at `center`. */
export function withObstacleAt(s: SceneState, k: number, center: Vec3): SceneState {
  const obstacles = s.obstacles ?? [];
  if (k < 0 || k >= obstacles.length) throw new Error(`there is no obstacle ${k + 1}`);
  return { ...s, obstacles: obstacles.map((o, i) => (i === k ? movedTo(o, center) : o)) };
}

/** The state without obstacle `k` (the last one gone, without the field). */
export function withoutObstacle(s: SceneState, k: number): SceneState {
  const obstacles = s.obstacles ?? [];
  if (k < 0 || k >= obstacles.length) throw new Error(`there is no obstacle ${k + 1}`);
  const rest = obstacles.filter((_, i) => i !== k);
  if (rest.length > 0) return { ...s, obstacles: rest };
  const { obstacles: _, ...without } = s;
  return without as SceneState;
}

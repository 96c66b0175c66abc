// Every edit of the scene as a named command: a label for the history ("move key pose 2") and
// a pure function from the state before to the state after. The app runs them and keeps them
// in its History; the worker runs a drag step's command on its copy of the scene, so both
// apply the same edit. States are immutable: a command never changes the state it is given.
import {
  type KeyRule,
  type ObstacleKind,
  type ObstacleSize,
  obstacleKind,
  withAvoid,
  withAvoidKeys,
  withObstacle,
  withObstacleAt,
  withObstacleSize,
  withoutObstacle,
} from './avoid';
import { deleteKey, insertKey, type KeyEntryJson, moveOnFixed, setAngle, setMovingUv, setPose } from './edits';
import { nudgeTranslation } from './nudge';
import { surfaceInfoOf } from './presets';
import { type SceneState, sameState, withDefaults, withFixed, withMode, withMoving } from './state';
import { type ToolSettings, withTool } from './tool';
import * as timing from './timing';
import { surfaceKind } from './user-surface';
import { KEY_WORDS, MODE_NAMES } from './words';
import type { BaselineKind, BodyJson, DomainJson, Mode, ObstacleJson, PoseJson, SceneJson, SurfaceJson, Vec2, Vec3 } from './types';

export interface Command {
  /** What the step does, in words (the undo button's tooltip says "Undo: <label>"). */
  readonly label: string;
  apply(s: SceneState): SceneState;
}

/** "key pose 2" or, on a curve, "point 2" (1-based, as the key list shows them). */
export function keyName(mode: Mode, i: number): string {
  return `${KEY_WORDS[mode].one} ${i + 1}`;
}

/** Glide: key `i`'s contact point on the fixed surface to `uv`; curve: point `i` to `uv`. */
export function moveKey(mode: Mode, i: number, uv: Vec2): Command {
  return { label: `move ${keyName(mode, i)}`, apply: (s) => moveOnFixed(s, i, uv) };
}

/** Glide: key `i` touches with the moving surface's point `uv`. */
export function moveContact(i: number, uv: Vec2): Command {
  return { label: `move the moving contact of key pose ${i + 1}`, apply: (s) => setMovingUv(s, i, uv) };
}

/** A drag step: key `i` to `uv` on the fixed surface, or on the moving one. */
export function dragKey(mode: Mode, i: number, uv: Vec2, on: 'fixed' | 'moving'): Command {
  return on === 'moving' ? moveContact(i, uv) : moveKey(mode, i, uv);
}

/** Glide: key `i` turned to `angle` (radians) about the common normal. */
export function turnKey(i: number, angle: number): Command {
  return { label: `turn key pose ${i + 1}`, apply: (s) => setAngle(s, i, angle) };
}

/** Glide or curve: key `i` moved with the arrow keys to the fixed surface's parameters `uv`. */
export function nudgeKey(mode: Mode, i: number, uv: Vec2): Command {
  return { label: nudgeLabel(mode, i), apply: (s) => moveOnFixed(s, i, uv) };
}

/** Motion: key pose `i` moved by arrow-key presses (`steps` along x and y, `scale` from the modifier keys; scene/nudge.ts). */
export function nudgePose(i: number, steps: Vec2, scale: number): Command {
  return {
    label: nudgeLabel('motion', i),
    apply: (s) => {
      const poses = s.poses ?? [];
      const p = poses[i];
      return setPose(s, i, {
        q: p.q,
        t: nudgeTranslation(
          p.t,
          steps,
          scale,
          poses.map((x) => x.t),
        ),
      });
    },
  };
}

/** One label for every press on a key, so that a run of presses is one history step. */
function nudgeLabel(mode: Mode, i: number): string {
  return `move ${keyName(mode, i)} with the arrow keys`;
}

/** Motion: key `i` to `pose`. */
export function setKeyPose(i: number, pose: PoseJson): Command {
  return { label: `move key pose ${i + 1}`, apply: (s) => setPose(s, i, pose) };
}

/** A new key entry at index `at`. */
export function addKey(mode: Mode, at: number, entry: KeyEntryJson): Command {
  return { label: `add ${keyName(mode, at)}`, apply: (s) => timing.timingAfterInsert(s, insertKey(s, at, entry), at) };
}

/** Key entry `i` removed (throws below the format's minimum). */
export function removeKey(mode: Mode, i: number): Command {
  return { label: `delete ${keyName(mode, i)}`, apply: (s) => timing.timingAfterDelete(s, deleteKey(s, i), i) };
}

/** Another mode; its inputs kept from before or made up on the fixed surface (domain `fixed`). */
export function setMode(mode: Mode, fixed: DomainJson): Command {
  return { label: `switch to ${MODE_NAMES[mode]}`, apply: (s) => timing.fitTiming(withMode(s, mode, fixed)) };
}

/** How the history names a surface: its preset's label, or its kind. */
export function surfaceLabel(s: SurfaceJson): string {
  const kind = surfaceKind(s);
  return kind === 'formula' ? 'formula' : kind === 'bspline' ? 'B-spline patch' : surfaceInfoOf(s).label;
}

/**
 * Another fixed surface, or the same with other parameters (`what` names the change, "wave a"),
 * domains before and after: in the same domain the key parameters stay as they are, else they
 * keep their relative place.
 */
export function setFixedSurface(surface: SurfaceJson, from: DomainJson, to: DomainJson, what = surfaceLabel(surface)): Command {
  return {
    label: `fixed surface: ${what}`,
    apply: (s) => (sameState(from, to) ? { ...s, fixed: structuredClone(surface) } : withFixed(s, surface, from, to)),
  };
}

/** Another moving surface (domain `to`), or the same with other parameters; key contacts that lie in `to` stay. */
export function setMovingSurface(surface: SurfaceJson, to: DomainJson, what = surfaceLabel(surface)): Command {
  return { label: `moving surface: ${what}`, apply: (s) => withMoving(s, surface, to) };
}

/**
 * Motion: the body as a triangle mesh (docs/cad.md, "Bodies from meshes"), in place of the
 * feature points: the solver measures the motion on the mesh's six inertia points.
 */
export function setBody(body: BodyJson, what: string): Command {
  return {
    label: `body: ${what}`,
    apply: (s) => {
      const { features: _, ...rest } = s;
      return { ...rest, body: structuredClone(body) };
    },
  };
}

/** Both edits as one history step, labelled as the first. */
export function both(first: Command, then: Command): Command {
  return { label: first.label, apply: (s) => then.apply(first.apply(s)) };
}

export function setSteps(steps: number): Command {
  return { label: `steps S = ${steps}`, apply: (s) => ({ ...s, steps }) };
}

export function setMaxIterations(m: number): Command {
  const max_iterations = Math.max(0, Math.round(m));
  return { label: `max. iterations M = ${max_iterations}`, apply: (s) => ({ ...s, max_iterations }) };
}

export function setTolerance(tolerance: number): Command {
  return { label: `tolerance T = ${tolerance.toExponential(0)}`, apply: (s) => ({ ...s, tolerance }) };
}

export function setClosed(closed: boolean): Command {
  return { label: closed ? 'close the motion' : 'open the motion', apply: (s) => ({ ...timing.timesAfterClosing(s, closed), closed }) };
}

/** The whole scene replaced (`setScene`, an example, an import), with the format's defaults. */
export function replaceScene(scene: SceneJson, label: string): Command {
  const next = withDefaults(scene);
  return { label, apply: () => next };
}

/** Compare with a naive interpolation (the scene's `baseline`), or with none (`null`). */
export function setBaseline(kind: BaselineKind | null): Command {
  return {
    label: `compare with: ${kind ?? 'none'}`,
    apply: (s) =>
      kind === null ? (Object.fromEntries(Object.entries(s).filter(([k]) => k !== 'baseline')) as SceneState) : { ...s, baseline: kind },
  };
}

/** The tool panel's settings: the cutter's R, r, the scene's tool block and units. */
export function setTool(settings: ToolSettings, label: string): Command {
  return { label: `tool: ${label}`, apply: (s) => withTool(s, settings) };
}

/**
 * Glide: avoid collisions keeping `clearance` (docs/avoid.md), or not (`null`); `keys`, where
 * given, the key rule taken with it (a rule chosen while avoid was off).
 */
export function setAvoid(clearance: number | null, keys?: KeyRule): Command {
  return {
    label: clearance === null ? 'avoid collisions: off' : `avoid collisions: clearance ${clearance}`,
    apply: (s) => {
      const on = withAvoid(s, clearance);
      return keys ? withAvoidKeys(on, keys) : on;
    },
  };
}

/** Glide: the key poses of the avoidance tilt (`tilt`) or are kept (`keep`) (docs/avoid.md). */
export function setAvoidKeys(keys: KeyRule): Command {
  return {
    label: keys === 'tilt' ? 'avoid collisions: key poses may tilt' : 'avoid collisions: key poses kept',
    apply: (s) => withAvoidKeys(s, keys),
  };
}

/** "obstacle 2 (sphere)" (1-based, as the obstacle list shows them). */
export function obstacleName(i: number, kind: ObstacleKind): string {
  return `obstacle ${i + 1} (${kind})`;
}

/** A new obstacle after the scene's others. */
export function addObstacle(o: ObstacleJson, at: number): Command {
  return { label: `add ${obstacleName(at, obstacleKind(o))}`, apply: (s) => withObstacle(s, o) };
}

/** Obstacle `i` (of `kind`) moved to `center`. */
export function moveObstacle(i: number, kind: ObstacleKind, center: Vec3): Command {
  return { label: `move ${obstacleName(i, kind)}`, apply: (s) => withObstacleAt(s, i, center) };
}

/** Obstacle `i` (of `kind`) resized: a sphere's radius, a box's corners (`what` names the field, "radius"). */
export function resizeObstacle(i: number, kind: ObstacleKind, size: ObstacleSize, what: string): Command {
  return { label: `${obstacleName(i, kind)}: ${what}`, apply: (s) => withObstacleSize(s, i, size) };
}

/** Obstacle `i` (of `kind`) removed. */
export function removeObstacle(i: number, kind: ObstacleKind): Command {
  return { label: `delete ${obstacleName(i, kind)}`, apply: (s) => withoutObstacle(s, i) };
}

/**
 * Key `i`'s time to `t`, kept between its neighbours in `times` (the key times shown when the
 * gesture started, docs/timing.md): the scene's timing becomes custom times.
 */
export function setKeyTime(mode: Mode, i: number, t: number, times: number[]): Command {
  return { label: `time of ${keyName(mode, i)}`, apply: (s) => timing.withTimes(s, timing.clampedTimes(times, i, t)) };
}

/** Key `i`'s time typed: taken as it is (the solver refuses times out of order, naming them). */
export function typeKeyTime(mode: Mode, i: number, t: number, times: number[]): Command {
  return {
    label: `time of ${keyName(mode, i)}`,
    apply: (s) =>
      timing.withTimes(
        s,
        times.map((x, k) => (k === i ? t : x)),
      ),
  };
}

/** What the history calls the last entry of a closed motion's times, the period's end. */
export const PERIOD_END = 'the period’s end';

/**
 * A closed motion's period end (the last of its `times`, docs/timing.md) to `t`, kept after the
 * last key (a drag, as {@link setKeyTime}): the timing becomes custom times.
 */
export function setPeriodEnd(t: number, times: number[]): Command {
  return {
    label: `time of ${PERIOD_END}`,
    apply: (s) => timing.withTimes(periodic(s, times), timing.clampedTimes(times, times.length - 1, t)),
  };
}

/** A closed motion's period end typed: taken as it is (the solver refuses one not after the last key, naming it). */
export function typePeriodEnd(t: number, times: number[]): Command {
  return { label: `time of ${PERIOD_END}`, apply: (s) => timing.withTimes(periodic(s, times), [...times.slice(0, -1), t]) };
}

/** `s`, which must be closed with `times` one per key and the period's end. */
function periodic(s: SceneState, times: number[]): SceneState {
  if (!s.closed || times.length !== timing.timeCount(s)) throw new Error('only a closed motion’s times end with its period');
  return s;
}

/** A timing rule (`times` of that word), or custom times (`times`: those shown now). */
export function setTiming(choice: timing.Timing, times: number[] | null): Command {
  return {
    label: `timing: ${choice}`,
    apply: (s) => {
      if (choice !== 'custom') return timing.withTimes(s, choice);
      if (!times) throw new Error('custom times start from the times shown: wait for the solve');
      return timing.withTimes(s, times);
    },
  };
}

/** Approximate with `stiffness` (pins kept), or interpolate again (null). */
export function setStiffness(stiffness: number | null): Command {
  return {
    label: stiffness === null ? 'interpolate the keys' : `approximate: stiffness ${stiffness.toPrecision(2)}`,
    apply: (s) => timing.withStiffness(s, stiffness),
  };
}

/** Key `i` pinned (interpolated exactly) or free (pulled with the stiffness). */
export function setPin(mode: Mode, i: number, pinned: boolean): Command {
  return { label: `${pinned ? 'pin' : 'unpin'} ${keyName(mode, i)}`, apply: (s) => timing.withPin(s, i, pinned) };
}

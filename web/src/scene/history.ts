// The edit history: each step keeps the states before and after it, so undo and redo restore a
// scene exactly (the same state objects, numbers bit for bit). A run of edits with the same
// merge key (one drag, or wheel turns of one pose in quick succession) is one step. It is
// saved as JSON (numbers round-trip exactly), so that a reload of the tab can take it back.
import { type SceneState, sameState } from './state';

export interface Step {
  label: string;
  before: SceneState;
  after: SceneState;
}

/** How an edit joins the step before it: with the same key, within `windowMs` of its last edit. */
export interface Merge {
  key: string;
  windowMs: number;
}

/** Steps kept; the oldest go first. */
export const HISTORY_LIMIT = 200;

/** Wheel turns or key presses on one pose this close together are one step. */
export const RUN_WINDOW_MS = 500;

interface Open {
  key: string;
  windowMs: number;
  time: number;
}

export class History {
  private undos: Step[] = [];
  private redos: Step[] = [];
  /** The top step's merge key, while edits may still join it. */
  private open: Open | null = null;

  constructor(private readonly limit = HISTORY_LIMIT) {}

  get canUndo(): boolean {
    return this.undos.length > 0;
  }

  get canRedo(): boolean {
    return this.redos.length > 0;
  }

  /** The label of the step undo would take back, or null. */
  get undoLabel(): string | null {
    return this.undos.at(-1)?.label ?? null;
  }

  get redoLabel(): string | null {
    return this.redos.at(-1)?.label ?? null;
  }

  /**
   * Records an edit from `before` to `after`: joins the top step when `merge` says so, else a
   * new step (which clears redo). An edit that changes nothing is no step. Returns whether the
   * history changed.
   */
  record(label: string, before: SceneState, after: SceneState, merge: Merge | null, now: number): boolean {
    const top = this.undos.at(-1);
    const o = this.open;
    if (top && merge && o && o.key === merge.key && now - o.time <= o.windowMs) {
      top.after = after;
      o.time = now;
      return true;
    }
    if (sameState(before, after)) return false;
    this.undos.push({ label, before, after });
    if (this.undos.length > this.limit) this.undos.shift();
    this.redos = [];
    this.open = merge ? { ...merge, time: now } : null;
    return true;
  }

  /** The step taken back (its `before` is the state to restore), or null. */
  undo(): Step | null {
    const step = this.undos.pop();
    if (!step) return null;
    this.redos.push(step);
    this.open = null;
    return step;
  }

  /** The step done again (its `after` is the state to restore), or null. */
  redo(): Step | null {
    const step = this.redos.pop();
    if (!step) return null;
    this.undos.push(step);
    this.open = null;
    return step;
  }

  /** No edit joins the top step any more (the end of a drag). */
  seal(): void {
    this.open = null;
  }

  clear(): void {
    this.undos = [];
    this.redos = [];
    this.open = null;
  }

  toJSON(): { undo: Step[]; redo: Step[] } {
    return { undo: this.undos, redo: this.redos };
  }

  /** Takes back a history saved with `toJSON` (through JSON text); false if it is not one. */
  restore(saved: unknown): boolean {
    const steps = (x: unknown): x is Step[] =>
      Array.isArray(x) &&
      x.every(
        (s) =>
          typeof s?.label === 'string' &&
          typeof s.before === 'object' &&
          s.before !== null &&
          typeof s.after === 'object' &&
          s.after !== null,
      );
    const h = saved as { undo?: unknown; redo?: unknown } | null;
    if (!h || !steps(h.undo) || !steps(h.redo)) return false;
    this.undos = h.undo.slice(-this.limit);
    this.redos = h.redo.slice(-this.limit);
    this.open = null;
    return true;
  }
}

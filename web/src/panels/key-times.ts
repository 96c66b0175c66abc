// The key-time markers over the timeline's scrubber (docs/timing.md, "In the app"): one per key
// at its time, in proportion to the motion's duration. Dragging a marker moves that key's time
// (one history step per drag, never past a neighbour) and makes the scene's timing custom; the
// arrow keys move a focused marker by a hundredth of the duration. Clicking selects the key.
// A closed motion's times end with the period's end (back at key 1): it has a marker of its own
// at the timeline's right end (`data-testid="period-end"`), dragged the same way, never before
// the last key.
import type { SceneReads, Selection } from '../app/ports';
import type { Store } from '../app/store';
import * as commands from '../scene/commands';
import { keyTimes } from '../scene/timing';
import type { ResultJson } from '../scene/types';
import { KEY_WORDS } from '../scene/words';
import './key-times.css';

/** Where the range input's thumb centre is at either end (half its width), in CSS pixels. */
const THUMB_INSET_PX = 8;
/** One arrow-key press, as a fraction of the duration (Shift: ten times). */
const ARROW_STEP = 0.01;

export type TimeEdits = Pick<Store, 'edit' | 'endGesture'>;

interface Drag {
  /** The key, or the number of keys: the period's end. */
  i: number;
  /** The key times when the drag started: the neighbours and the scale stay those. */
  times: number[];
  pointer: number;
}

export class KeyTimeMarkers {
  readonly el = document.createElement('div');
  /** A closed motion's period end, after the key markers (hidden while open). */
  private readonly end = document.createElement('div');
  private drag: Drag | null = null;

  constructor(
    track: HTMLElement,
    private readonly scene: SceneReads & Selection,
    private readonly results: { readonly lastResult: ResultJson | null },
    private readonly edits: TimeEdits | null,
  ) {
    this.el.className = 'key-times';
    this.el.dataset.testid = 'key-times';
    this.end.className = 'key-time period-end';
    this.end.dataset.testid = 'period-end';
    this.end.textContent = '↻';
    this.end.setAttribute('role', 'slider');
    this.end.setAttribute('aria-label', 'time of the period’s end');
    this.end.tabIndex = 0;
    this.end.title = this.edits
      ? 'The period’s end: the closed motion is back at key 1 then; drag to change it (custom timing, never before the last key)'
      : 'The period’s end: the closed motion is back at key 1 then';
    this.listen(this.end, () => this.keyCount());
    this.el.append(this.end);
    track.append(this.el);
    scene.on('change', () => this.layout());
    scene.on('solved', () => this.layout());
    scene.on('select', () => this.layout());
    this.layout();
  }

  /** The key times shown, or null where the solver has not told them yet. */
  times(): number[] | null {
    return keyTimes(this.scene.state, this.results.lastResult);
  }

  private keyCount(): number {
    const s = this.scene.state;
    return s.mode === 'glide' ? (s.contacts?.length ?? 0) : s.mode === 'curve' ? (s.points?.length ?? 0) : (s.poses?.length ?? 0);
  }

  /** The key markers (the period's end is the last child). */
  private keyMarkers(): HTMLElement[] {
    return [...this.el.children].filter((c): c is HTMLElement => c !== this.end);
  }

  private layout(): void {
    const times = this.times();
    const s = this.scene.state;
    const n = this.keyCount();
    this.el.hidden = times === null;
    if (!times) {
      for (const m of this.keyMarkers()) m.remove();
      return;
    }
    // During a drag the scale is the one it started with, so the marker stays under the pointer.
    const scale = this.drag?.times ?? times;
    const t0 = scale[0];
    const d = scale[scale.length - 1] - t0 || 1;
    const markers = this.keyMarkers();
    for (const m of markers.slice(n)) m.remove();
    for (let i = markers.length; i < n; i++) this.end.before(this.marker(i));
    const word = KEY_WORDS[s.mode].one;
    const place = (m: HTMLElement, t: number, text: string) => {
      const f = (t - t0) / d;
      m.style.left = `calc(${THUMB_INSET_PX}px + ${f} * (100% - ${2 * THUMB_INSET_PX}px))`;
      m.dataset.time = String(t);
      m.setAttribute('aria-valuenow', t.toFixed(3));
      m.setAttribute('aria-valuetext', `${text} at t = ${t.toFixed(2)}`);
    };
    this.keyMarkers().forEach((m, i) => {
      place(m, times[i], `${word} ${i + 1}`);
      m.classList.toggle('selected', this.scene.selected === i);
    });
    // Closed: the times' last entry is the period's end (scene/timing.ts, keyTimes).
    this.end.hidden = times.length !== n + 1;
    if (!this.end.hidden) place(this.end, times[n], 'the period’s end');
  }

  private marker(i: number): HTMLElement {
    const m = document.createElement('div');
    m.className = 'key-time';
    m.dataset.testid = 'key-time';
    m.dataset.index = String(i);
    m.textContent = String(i + 1);
    m.setAttribute('role', 'slider');
    m.setAttribute('aria-label', `time of key ${i + 1}`);
    m.tabIndex = 0;
    m.title = this.edits ? 'Drag to change this key’s time (custom timing); click to select the key' : 'This key’s time';
    this.listen(m, () => i);
    return m;
  }

  /** A marker's drag and arrow keys, for the key `index()` (the number of keys: the period's end). */
  private listen(m: HTMLElement, index: () => number): void {
    m.addEventListener('pointerdown', (e) => this.start(index(), e));
    m.addEventListener('pointermove', (e) => this.move(e));
    m.addEventListener('pointerup', () => this.finish());
    m.addEventListener('pointercancel', () => this.finish());
    m.addEventListener('keydown', (e) => this.key(index(), e));
  }

  /** The command that puts entry `i` of `times` at `t`: a key's time, or the period's end. */
  private timeEdit(i: number, t: number, times: number[]): commands.Command {
    return i === this.keyCount() ? commands.setPeriodEnd(t, times) : commands.setKeyTime(this.scene.state.mode, i, t, times);
  }

  private start(i: number, e: PointerEvent): void {
    if (i < this.keyCount()) this.scene.select(i);
    const times = this.times();
    if (!this.edits || !times || e.button !== 0) return;
    e.preventDefault();
    (e.currentTarget as HTMLElement).setPointerCapture(e.pointerId);
    this.drag = { i, times, pointer: e.pointerId };
  }

  private move(e: PointerEvent): void {
    const g = this.drag;
    if (!g || e.pointerId !== g.pointer || !this.edits) return;
    const r = this.el.getBoundingClientRect();
    const w = Math.max(1, r.width - 2 * THUMB_INSET_PX);
    const f = (e.clientX - r.left - THUMB_INSET_PX) / w;
    const t0 = g.times[0];
    const t = t0 + f * (g.times[g.times.length - 1] - t0);
    this.edits.edit(this.timeEdit(g.i, t, g.times), { group: 'gesture' });
  }

  private finish(): void {
    if (!this.drag) return;
    this.drag = null;
    this.edits?.endGesture();
    this.layout();
  }

  private key(i: number, e: KeyboardEvent): void {
    const dir = e.key === 'ArrowLeft' ? -1 : e.key === 'ArrowRight' ? 1 : 0;
    const times = this.times();
    if (!dir || !this.edits || !times) return;
    e.preventDefault();
    e.stopPropagation();
    const step = ARROW_STEP * (e.shiftKey ? 10 : 1) * (times[times.length - 1] - times[0]);
    this.edits.edit(this.timeEdit(i, times[i] + dir * step, times), { group: 'run' });
  }
}

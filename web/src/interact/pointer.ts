// Direct manipulation on the canvas with pointer events (mouse, pen, touch):
// - click a key pose (its body or contact point) to select it; click empty space to deselect;
// - drag a key's contact point over the fixed surface (glide) or a curve point (curve): the
//   pointer ray meets the drawn surface, the worker projects that point for exact parameters;
// - turn a glide key about the common normal: drag its ring, shift-drag it, or the wheel over it;
// - glide: drag a key's point in the inset over the moving surface (where that key touches);
// - double-click the fixed surface to add a key there;
// - motion mode: the selected key pose gets a gizmo (move / turn), orbiting pauses while it drags.
// Orbiting (OrbitControls) gets every pointer gesture these do not take. In an embedded page
// on a touch device one finger scrolls the page and two fingers orbit (see `touchScrolls`), and
// the wheel scrolls the page unless the view has focus or Ctrl / Cmd is held (`wheelScrolls`).
// A read-only page (`editable` false) takes none of the editing gestures: only orbit and zoom.
import type { KeyEdits, SceneReads, Selection } from '../app/ports';
import type { Viewport } from '../render/viewport';

type Drag =
  | { kind: 'move'; index: number; pointerId: number; dx: number; dy: number; moved: boolean }
  | { kind: 'ring'; index: number; pointerId: number; angle: number; last: { x: number; y: number; z: number } | null }
  | { kind: 'shift'; index: number; pointerId: number; x0: number; angle0: number }
  | { kind: 'inset'; index: number; pointerId: number; dx: number; dy: number };

/** Radians per pixel of a shift-drag, and per wheel notch. */
const SHIFT_TURN = Math.PI / 240;
const WHEEL_TURN = Math.PI / 36;
const CLICK_SLOP = 5;

export interface PointerOptions {
  /** Embedded on a touch device: one finger scrolls the page, two orbit. */
  touchScrolls: boolean;
  /** Embedded: the wheel scrolls the page unless the view has focus or Ctrl / Cmd is held. */
  wheelScrolls: boolean;
  /** Whether pointer gestures may edit the scene (false: a read-only page). */
  editable: boolean;
  /** Called when a wheel turn went to the page instead of zooming (to say how to zoom). */
  onWheelScrolled?: () => void;
}

export class PointerInput {
  private drag: Drag | null = null;
  private down: { x: number; y: number; onKey: boolean } | null = null;
  private hoverQueued = false;
  private lastHover: PointerEvent | null = null;

  constructor(
    private readonly scene: SceneReads & Selection,
    private readonly keys: KeyEdits,
    private readonly view: Viewport,
    root: HTMLElement,
    private readonly opts: PointerOptions,
  ) {
    const canvas = view.canvas;
    const touchScrolls = opts.touchScrolls;
    // Capture on the parent: runs before OrbitControls' listeners on the canvas, so a gesture
    // that starts on a key pose never orbits.
    root.addEventListener('pointerdown', (e) => this.onDown(e), { capture: true });
    // Chromium hands pointermove to the page aligned with animation frames, up to a frame after
    // the move; pointerrawupdate comes as the moves do. Where there are raw updates a drag's steps
    // are sent from them (docs/benchmarks/web.md), and pointermove keeps the hover.
    const raw = 'onpointerrawupdate' in window;
    canvas.addEventListener('pointermove', (e) => this.onMove(e, !raw));
    if (raw) canvas.addEventListener('pointerrawupdate', (e) => this.onMove(e as PointerEvent, true));
    canvas.addEventListener('pointerup', (e) => this.onUp(e));
    canvas.addEventListener('pointercancel', (e) => this.onUp(e));
    canvas.addEventListener('dblclick', (e) => this.onDoubleClick(e));
    root.addEventListener('wheel', (e) => this.onWheel(e), { capture: true, passive: false });
    canvas.addEventListener('touchstart', (e) => this.onTouchStart(e), { passive: false });
    canvas.addEventListener('contextmenu', (e) => e.preventDefault());

    if (touchScrolls) view.rig.twoFingerOrbit();
    canvas.style.touchAction = touchScrolls ? 'pan-x pan-y' : 'none';

    view.handles.onGizmo(
      () => {
        const i = scene.selected;
        if (i === null || scene.state.mode !== 'motion') return;
        keys.setKeyPose(i, view.handles.gizmoPose(), {
          stamp: { time: performance.now(), frame: view.frames },
          persist: false,
          group: 'gesture',
        });
      },
      () => keys.dragEnd(),
    );
  }

  /** Whether a drag of the app's is running (the benchmark and tests read it). */
  get dragging(): boolean {
    return this.drag !== null;
  }

  private onDown(e: PointerEvent): void {
    // A click gives the view focus: from then on the wheel zooms it (an embedded page's wheel
    // otherwise scrolls the page).
    if (e.target === this.view.canvas) this.view.canvas.focus({ preventScroll: true });
    if (!this.opts.editable) return;
    if (e.target !== this.view.canvas || e.button !== 0 || this.drag) return;
    const mode = this.scene.state.mode;
    if (mode === 'motion' && this.view.pick.overGizmo(e.clientX, e.clientY)) return; // the gizmo takes it
    if (mode === 'glide' && this.view.pick.inInset(e.clientX, e.clientY)) {
      this.onInsetDown(e);
      return;
    }
    const hit = this.view.pick.pickKey(e.clientX, e.clientY);
    this.down = { x: e.clientX, y: e.clientY, onKey: hit !== null };
    if (!hit) return;
    e.stopPropagation();
    e.preventDefault();
    this.scene.select(hit.index);
    if (mode === 'motion') return; // selected: the gizmo appears on it
    this.view.canvas.setPointerCapture(e.pointerId);
    const contact = this.scene.state.contacts?.[hit.index];
    if (mode === 'glide' && contact && hit.part === 'ring') {
      const p = this.view.pick.tangentPlaneHit(e.clientX, e.clientY, hit.index);
      this.drag = { kind: 'ring', index: hit.index, pointerId: e.pointerId, angle: contact.angle, last: p && { x: p.x, y: p.y, z: p.z } };
    } else if (mode === 'glide' && contact && (e.shiftKey || e.altKey)) {
      this.drag = { kind: 'shift', index: hit.index, pointerId: e.pointerId, x0: e.clientX, angle0: contact.angle };
    } else {
      const anchor = this.view.pick.keyScreenPoints()[hit.index];
      const r = this.view.canvas.getBoundingClientRect();
      const dx = anchor ? e.clientX - (r.left + anchor.x) : 0;
      const dy = anchor ? e.clientY - (r.top + anchor.y) : 0;
      this.drag = { kind: 'move', index: hit.index, pointerId: e.pointerId, dx, dy, moved: false };
    }
    this.view.canvas.style.cursor = 'grabbing';
    this.view.gesture('drag', true);
  }

  /** A press on a key's point in the inset: that point is dragged over the moving surface. */
  private onInsetDown(e: PointerEvent): void {
    const index = this.view.pick.pickInsetKey(e.clientX, e.clientY);
    this.down = { x: e.clientX, y: e.clientY, onKey: index !== null };
    if (index === null) return;
    e.stopPropagation();
    e.preventDefault();
    this.scene.select(index);
    this.view.canvas.setPointerCapture(e.pointerId);
    // Grabbed off-centre, the point keeps its offset from the pointer.
    const at = this.view.pick.insetKeyPoints().find((k) => k.index === index);
    const r = this.view.canvas.getBoundingClientRect();
    const dx = at ? e.clientX - (r.left + at.x) : 0;
    const dy = at ? e.clientY - (r.top + at.y) : 0;
    this.drag = { kind: 'inset', index, pointerId: e.pointerId, dx, dy };
    this.view.holdInset(true);
    this.view.canvas.style.cursor = 'grabbing';
    this.view.gesture('drag', true);
  }

  private dragInset(d: Extract<Drag, { kind: 'inset' }>, e: PointerEvent): void {
    const hit = this.view.pick.raycastInset(e.clientX - d.dx, e.clientY - d.dy);
    if (!hit) return; // off the moving surface: the point stays at its last place
    this.step(this.keys.dragKeyTo(d.index, hit.point, hit.uv, { stamp: { time: e.timeStamp, frame: this.view.frames } }, 'moving'));
  }

  /**
   * A drag step sent to the worker: in software rendering the next frame waits for its answer
   * (FrameLoop.hold), so that the answer is not left for the frame after a slow one.
   */
  private step(answered: Promise<void>): void {
    if (this.view.software) this.view.loop.hold(answered);
  }

  /** A pointer moved; `steps`: whether this event's kind sends a drag's steps. */
  private onMove(e: PointerEvent, steps: boolean): void {
    const d = this.drag;
    if (!d) {
      if (e.type === 'pointermove' && e.buttons === 0 && this.opts.editable) this.queueHover(e);
      return;
    }
    if (!steps || e.pointerId !== d.pointerId) return;
    const stamp = { time: e.timeStamp, frame: this.view.frames };
    if (d.kind === 'move') {
      const hit = this.view.pick.raycastFixed(e.clientX - d.dx, e.clientY - d.dy);
      if (!hit) return; // off the surface: the key stays at its last place
      d.moved = true;
      this.step(this.keys.dragKeyTo(d.index, hit.point, hit.uv, { stamp }));
    } else if (d.kind === 'inset') {
      this.dragInset(d, e);
    } else if (d.kind === 'ring') {
      const p = this.view.pick.tangentPlaneHit(e.clientX, e.clientY, d.index);
      const k = this.view.pick.key(d.index);
      if (!p || !k?.point || !k.normal) return;
      if (d.last) {
        const c = k.point;
        const a = [d.last.x - c[0], d.last.y - c[1], d.last.z - c[2]];
        const b = [p.x - c[0], p.y - c[1], p.z - c[2]];
        const n = k.normal;
        const cross = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
        const sin = n[0] * cross[0] + n[1] * cross[1] + n[2] * cross[2];
        const cos = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        // The angle turns counter-clockwise about the fixed surface's normal (e2 = n x e1).
        d.angle += Math.atan2(sin, cos);
        this.keys.turnKey(d.index, d.angle, { stamp, persist: false, group: 'gesture' });
      }
      d.last = { x: p.x, y: p.y, z: p.z };
    } else {
      this.keys.turnKey(d.index, d.angle0 + (e.clientX - d.x0) * SHIFT_TURN, { stamp, persist: false, group: 'gesture' });
    }
  }

  private onUp(e: PointerEvent): void {
    const d = this.drag;
    if (d && e.pointerId === d.pointerId) {
      this.drag = null;
      this.view.gesture('drag', false);
      if (d.kind === 'inset') this.view.holdInset(false);
      if (this.view.canvas.hasPointerCapture(e.pointerId)) this.view.canvas.releasePointerCapture(e.pointerId);
      this.view.canvas.style.cursor = '';
      this.keys.dragEnd();
      return;
    }
    const down = this.down;
    this.down = null;
    if (down && !down.onKey && e.type === 'pointerup' && Math.hypot(e.clientX - down.x, e.clientY - down.y) < CLICK_SLOP) {
      // A click on empty space (not an orbit): nothing selected.
      if (!(this.scene.state.mode === 'motion' && this.view.handles.gizmoDragging)) this.scene.select(null);
    }
  }

  private onDoubleClick(e: MouseEvent): void {
    if (!this.opts.editable) return;
    if (this.view.pick.inInset(e.clientX, e.clientY) || this.view.pick.pickKey(e.clientX, e.clientY)) return;
    const mode = this.scene.state.mode;
    if (mode === 'motion') {
      void this.keys.addKeyAfter();
      return;
    }
    const hit = this.view.pick.raycastFixed(e.clientX, e.clientY);
    if (hit) void this.keys.addKeyAt(hit.point, hit.uv);
  }

  private onWheel(e: WheelEvent): void {
    if (e.target !== this.view.canvas) return;
    if (this.opts.wheelScrolls && !e.ctrlKey && !e.metaKey && document.activeElement !== this.view.canvas) {
      // The page scrolls (no preventDefault); OrbitControls must not zoom as well.
      e.stopPropagation();
      this.opts.onWheelScrolled?.();
      return;
    }
    if (!this.opts.editable) return;
    const i = this.scene.selected;
    const contact = i === null ? undefined : this.scene.state.contacts?.[i];
    if (this.scene.state.mode !== 'glide' || !contact) return;
    const hit = this.view.pick.pickKey(e.clientX, e.clientY);
    if (!(hit && hit.index === i) && !e.altKey) return; // elsewhere the wheel zooms
    e.preventDefault();
    e.stopPropagation();
    const notches = Math.sign(e.deltaY) * Math.max(1, Math.min(4, Math.round(Math.abs(e.deltaY) / 100)));
    this.keys.turnKey(i!, contact.angle - notches * WHEEL_TURN, { stamp: { time: e.timeStamp, frame: this.view.frames }, group: 'run' });
  }

  private onTouchStart(e: TouchEvent): void {
    if (!this.opts.touchScrolls) return;
    // Two fingers orbit (not the page's pinch or scroll); one finger on a key pose (or on its
    // point in the inset) drags it; one finger elsewhere scrolls the page.
    if (e.touches.length >= 2) {
      e.preventDefault();
      return;
    }
    const t = e.touches[0];
    if (!t) return;
    const onInsetKey = this.scene.state.mode === 'glide' && this.view.pick.pickInsetKey(t.clientX, t.clientY) !== null;
    if (this.opts.editable && (onInsetKey || this.view.pick.pickKey(t.clientX, t.clientY))) e.preventDefault();
  }

  /** Hover feedback (cursor, ring highlight), at most once a frame. */
  private queueHover(e: PointerEvent): void {
    this.lastHover = e;
    if (this.hoverQueued) return;
    this.hoverQueued = true;
    requestAnimationFrame(() => {
      this.hoverQueued = false;
      const ev = this.lastHover;
      if (!ev || this.drag) return;
      if (this.scene.state.mode === 'glide' && this.view.pick.inInset(ev.clientX, ev.clientY)) {
        this.view.setRingHover(false);
        this.view.canvas.style.cursor = this.view.pick.pickInsetKey(ev.clientX, ev.clientY) !== null ? 'grab' : '';
        return;
      }
      const hit = this.view.pick.pickKey(ev.clientX, ev.clientY);
      this.view.setRingHover(hit?.part === 'ring');
      this.view.canvas.style.cursor = hit
        ? hit.part === 'ring'
          ? 'ew-resize'
          : this.scene.state.mode === 'motion'
            ? 'pointer'
            : 'grab'
        : '';
    });
  }
}

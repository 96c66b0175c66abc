// `window.glide.debug`: probes of what the view draws, for the tests and the benchmark (not a
// stable interface). They read the view through its public methods; nothing here is used by the
// app itself.
import type { App } from './app/app';
import type { Latency } from './app/events';
import type { PointerInput } from './interact/pointer';
import type { AvoidDrawn } from './page/avoid';
import type { Timeline } from './panels/timeline';
import type { DrawnRun } from './render/problems';
import type { InsetKeyPoint } from './render/picker';
import type { Viewport } from './render/viewport';
import type { Vec3 } from './scene/types';

/** A screen rectangle (CSS pixels, relative to the canvas). */
export interface ScreenBox {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

export interface GlideDebug {
  keyScreenBoxes(): ScreenBox[];
  keyScreenPoints(): { x: number; y: number }[];
  ringScreen(): { x: number; y: number; r: number } | null;
  /** Canvas points of the key contact points drawn in the inset (glide), with their key index. */
  insetKeyPoints(): InsetKeyPoint[];
  /** How many key labels a surface hides (drawn faded). */
  occludedLabels(): number;
  /** Whether WebGL runs in software, and the resolution of the last frame relative to the canvas'. */
  software(): boolean;
  resolutionScale(): number;
  /** The fixed surface's mesh parameters under a canvas point, or null. */
  surfaceAt(x: number, y: number): [number, number] | null;
  /** A canvas point on the motion-mode gizmo's handle for an axis ('X', 'Y', 'Z', ...). */
  gizmoHandle(axis: string): { x: number; y: number } | null;
  frames(): number;
  latencies(): Latency[];
  dragging(): boolean;
  /** Makes the solver's WebAssembly panic (the worker is then replaced). */
  crashWorker(message?: string): void;
  restarts(): number;
  /**
   * Resolves once the app is settled: every request answered and drawn, no CSS transition or
   * animation of the page running, and the view still (the camera's damping ended). What a test
   * waits for instead of a fixed time. (While the timeline plays, the view is never still.)
   */
  settled(): Promise<void>;
  /** The problem runs drawn tinted: kind, run, tinted copies and markers. */
  problemRuns(): DrawnRun[];
  /** What the baseline's ghost draws (names; empty without a baseline). */
  baselineDrawn(): string[];
  /** The triangles of the body drawn at each pose (0: none). */
  bodyTriangles(): number;
  /** How many faint copies of the body (the computed poses) the last frame drew. */
  levelCopies(): number;
  /** How many triangles fewer the last frame drew from coarser meshes (a gesture in software rendering; 0: none). */
  coarserTriangles(): number;
  /** Canvas points of the obstacles' centres as drawn (docs/avoid.md). */
  obstacleScreenPoints(): { x: number; y: number }[];
  /** The final poses drawn in the moved poses' shade, that shade (CSS), and canvas points on each copy. */
  movedPoses(): { poses: number[]; color: string; points: { x: number; y: number }[] };
  /** The tooltip the view shows now (a moved pose's clearance under the pointer). */
  viewTooltip(): string;
}

/** Screen rectangles (CSS pixels, relative to the canvas) of the bodies at the key poses. */
function keyScreenBoxes(view: Viewport): ScreenBox[] {
  return view.pick.keyBounds().map((box) => {
    const out: ScreenBox = { x0: Infinity, y0: Infinity, x1: -Infinity, y1: -Infinity };
    for (let c = 0; c < 8; c++) {
      const p = view.pick.toCanvas([c & 1 ? box.max.x : box.min.x, c & 2 ? box.max.y : box.min.y, c & 4 ? box.max.z : box.min.z]);
      out.x0 = Math.min(out.x0, p.x);
      out.y0 = Math.min(out.y0, p.y);
      out.x1 = Math.max(out.x1, p.x);
      out.y1 = Math.max(out.y1, p.y);
    }
    return out;
  });
}

/** The selected key's ring on screen: its centre and its radius along the screen's x. */
function ringScreen(view: Viewport): { x: number; y: number; r: number } | null {
  const ring = view.pick.ring;
  if (!ring) return null;
  const c = view.pick.toCanvas(ring.centre);
  const n = ring.normal;
  // A point on the ring on the side facing the camera's right.
  const right = view.pick.screenRight();
  const d = right[0] * n[0] + right[1] * n[1] + right[2] * n[2];
  const t = right.map((x, k) => x - d * n[k]);
  const len = Math.hypot(...t);
  const e = view.pick.toCanvas(ring.centre.map((x, k) => x + (t[k] / len) * ring.radius) as Vec3);
  return { x: c.x, y: c.y, r: Math.hypot(e.x - c.x, e.y - c.y) };
}

/**
 * A canvas point on the gizmo's handle for `axis` ('X', 'Y', 'Z': move along; 'XY', ...: move
 * in a plane), found by probing circles round the gizmo's centre; null without a gizmo.
 */
function gizmoHandle(view: Viewport, axis: string): { x: number; y: number } | null {
  const centre = view.pick.gizmoCentre();
  if (!centre) return null;
  const r = view.canvas.getBoundingClientRect();
  const c = view.pick.toCanvas(centre);
  for (let radius = 4; radius < 260; radius += 3) {
    for (let k = 0; k < 48; k++) {
      const a = (k / 48) * Math.PI * 2;
      const x = c.x + radius * Math.cos(a);
      const y = c.y + radius * Math.sin(a);
      if (view.pick.gizmoAxisAt(r.left + x, r.top + y) === axis) return { x, y };
    }
  }
  return null;
}

/** The page's CSS transitions and finite animations that are running. */
function runningAnimations(): Animation[] {
  return document.getAnimations().filter((a) => a.playState === 'running' && a.effect?.getComputedTiming().endTime !== Infinity);
}

async function settled(app: App): Promise<void> {
  for (;;) {
    await app.idle();
    await Promise.all(runningAnimations().map((a) => a.finished.catch(() => undefined)));
    await app.view.still();
    // All at once: nothing started while waiting for another.
    if (app.work.isIdle && runningAnimations().length === 0 && app.view.isStill) return;
  }
}

export function debugProbes(app: App, pointer: PointerInput, avoid: AvoidDrawn): GlideDebug {
  const view = app.view;
  return {
    keyScreenBoxes: () => keyScreenBoxes(view),
    keyScreenPoints: () => view.pick.keyScreenPoints(),
    ringScreen: () => ringScreen(view),
    insetKeyPoints: () => view.pick.insetKeyPoints(),
    occludedLabels: () => view.occludedLabels(),
    software: () => view.software,
    resolutionScale: () => view.lastFrame.scale,
    surfaceAt: (x, y) => {
      const r = view.canvas.getBoundingClientRect();
      return view.pick.raycastFixed(r.left + x, r.top + y)?.uv ?? null;
    },
    gizmoHandle: (axis) => gizmoHandle(view, axis),
    frames: () => view.frames,
    latencies: () => app.presenter.latencies.slice(),
    dragging: () => pointer.dragging || avoid.dragging(),
    crashWorker: (message = 'a test of the crash recovery') => void app.service.request('crash', { message }).catch(() => {}),
    restarts: () => app.service.restarts,
    settled: () => settled(app),
    problemRuns: () => view.problems.runs(),
    baselineDrawn: () => view.baseline.drawn(),
    bodyTriangles: () => {
      const g = view.meshes().body;
      if (!g) return 0;
      return (g.index?.count ?? g.getAttribute('position').count) / 3;
    },
    levelCopies: () => view.lastFrame.copies,
    coarserTriangles: () => view.lastFrame.coarser,
    obstacleScreenPoints: () => avoid.obstacles.centres().map((c) => view.pick.toCanvas(c)),
    movedPoses: () => {
      const d = avoid.moved.drawn();
      return { ...d, points: avoid.moved.surfacePoints().map((p) => view.pick.toCanvas(p)) };
    },
    viewTooltip: () => view.canvas.title,
  };
}

/** The dev server's handles on the app's parts, for poking at it from the browser's console (`__glide`). */
export function installDevHandles(handles: { app: App; view: Viewport; timeline: Timeline }): void {
  Object.assign(window, { __glide: handles });
}

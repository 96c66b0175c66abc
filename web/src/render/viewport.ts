// The three.js view: renderer, lights, labels and the inset with the contact curve on the
// moving surface; it puts together what the scene shows (content.ts: surfaces, bodies, levels,
// curves, the gliding copy), the camera and its framing (camera-rig.ts), the handles that turn
// and move key poses (handles.ts), picking (picker.ts) and the gestures' reduced resolution
// (gestures.ts), and draws on demand (frame-loop.ts).
import * as THREE from 'three';
import { CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';
import type { PoseJson, Vec3 } from '../scene/types';
import type { CamTool, MeshData } from '../worker/protocol';
import type { BodyShape } from './body';
import { CameraRig } from './camera-rig';
import { type FinalView, type KeyMode, type KeyView, SceneContent, type ViewOptions } from './content';
import { ToolBody } from './tool-body';
import { createRenderer } from './capabilities';
import { drawCoarser } from './drag-detail';
import { FrameLoop } from './frame-loop';
import { type Gesture, Gestures, SOFTWARE_INTERACTION_SCALE } from './gestures';
import { Handles } from './handles';
import { Inset, type InsetRect } from './inset';
import { KeyLabels } from './key-labels';
import { addLights } from './lights';
import { Picker } from './picker';
import { PALETTE } from './palette';
import { type SnapshotSize, snapshot } from './snapshot';
import { ReducedResolution } from './reduced-resolution';
import { warmUpObjects } from './warm-up';
import { type BaselineDrawing, BaselineLayer } from './baseline';
import { type ProblemDrawing, ProblemLayer } from './problems';
import { GhostLayer } from './ghosts';

export type { BodyShape } from './body';
export type { FinalView, KeyView, ViewOptions } from './content';

export class Viewport {
  readonly renderer: THREE.WebGLRenderer;
  readonly camera: THREE.PerspectiveCamera;
  /** The camera, its orbit controls and framing (camera-rig.ts). */
  readonly rig: CameraRig;
  /** The ring of a selected glide key, and motion mode's gizmo (handles.ts). */
  readonly handles: Handles;
  readonly scene = new THREE.Scene();
  readonly inset = new Inset();
  /** Whether WebGL runs in software (then without multisampling). */
  readonly software: boolean;
  /** Where the inset is drawn (CSS pixels from the canvas' bottom left), or null for none. */
  private insetRect: InsetRect | null = null;
  options: ViewOptions = { faint: true, contactCurve: true, trajectories: true, inset: true };

  private readonly labels: CSS2DRenderer;
  private readonly content: SceneContent;
  private readonly keyLabels: KeyLabels;
  /** The final level's problem runs, tinted (render/problems.ts). */
  readonly problems: ProblemLayer;
  /** The baseline compared with, as a ghost (render/baseline.ts). */
  readonly baseline: BaselineLayer;
  /** The given key poses as ghosts while approximating (render/ghosts.ts). */
  readonly ghosts: GhostLayer;
  private frameWanted = false;
  private keys: KeyView[] = [];
  private keyMode: KeyMode = 'contact';
  private selected: number | null = null;
  private playhead: number | null = null;
  /** Draws on demand; `loop.hold` makes the next frame wait for a step in flight. */
  readonly loop = new FrameLoop(() => this.draw());
  /** What is under a pointer, and where scene points are on screen (picker.ts). */
  readonly pick: Picker;

  /** Gestures running now, and whether frames are drawn at a reduced resolution (gestures.ts). */
  private readonly gestures: Gestures;
  private readonly reducedResolution = new ReducedResolution();
  /** Objects the next frame draws once with the scene (their programs' first use; see warmUp). */
  private firstUse: THREE.Object3D | null = null;

  constructor(
    readonly canvas: HTMLCanvasElement,
    labelLayer: HTMLElement,
  ) {
    ({ renderer: this.renderer, software: this.software } = createRenderer(canvas));
    this.scene.background = new THREE.Color(PALETTE.background);
    this.labels = new CSS2DRenderer({ element: labelLayer });

    this.gestures = new Gestures(this.software);
    addLights(this.scene);
    this.content = new SceneContent(this.scene);
    this.keyLabels = new KeyLabels(this.content);
    this.problems = new ProblemLayer(this.scene);
    this.baseline = new BaselineLayer(this.scene);
    this.ghosts = new GhostLayer(this.scene, this.content.materials.body, () => this.requestRender());

    this.rig = new CameraRig(canvas, { change: () => this.requestRender(), gesture: (on) => this.gesture('orbit', on) });
    this.camera = this.rig.camera;

    // The ring of a selected glide key; motion mode's gizmo that moves and turns a key pose.
    this.handles = new Handles(this.camera, canvas, this.scene, this.rig.controls, this.content.markerGeometry, {
      requestRender: () => this.requestRender(),
      gesture: (on) => this.gesture('gizmo', on),
    });

    this.pick = new Picker(canvas, this.camera, this.scene, this.content, this.handles, this.inset, {
      keys: () => this.keys,
      selected: () => this.selected,
      insetRect: () => this.insetRect,
      insetShown: () => this.insetShown(),
    });

    new ResizeObserver(() => this.resize()).observe(canvas.parentElement ?? canvas);
    this.resize();
  }

  private get size(): { w: number; h: number } {
    const el = this.canvas.parentElement ?? this.canvas;
    return { w: Math.max(1, el.clientWidth), h: Math.max(1, el.clientHeight) };
  }

  /** How much of the canvas' right side (CSS pixels) a panel covers: the view centres the scene in the rest (the principal point moves left; picking and labels follow). */
  setCoveredRight(px: number): void {
    if (this.rig.setCoveredRight(px)) this.resize();
  }

  private resize(): void {
    const { w, h } = this.size;
    this.renderer.setSize(w, h, false);
    if (this.software && this.frames > 0) this.reducedResolution.prepare(this.renderer, SOFTWARE_INTERACTION_SCALE);
    this.labels.setSize(w, h);
    this.rig.fit(w, h);
    for (const m of this.lineMaterials) m.resolution.set(w, h);
    this.requestRender();
  }

  /** A gesture starts or ends: while any runs, software rendering draws at a reduced resolution. */
  gesture(source: Gesture, on: boolean): void {
    if (this.gestures.set(source, on)) this.requestRender();
  }

  /** The last frame drawn: its resolution relative to the canvas', its faint copies, the triangles its coarser meshes saved (drag-detail.ts). */
  get lastFrame(): { scale: number; copies: number; coarser: number } {
    return { scale: this.gestures.scale, copies: this.content.levelCopiesDrawn, coarser: this.coarser };
  }
  private coarser = 0;

  // ---- the scene's content ----

  /** Draws the fixed surface; `frame` also points the camera at it. `pick` is raycast for drags. */
  setFixed(mesh: MeshData, lines: [number, number], frame: boolean, pick?: MeshData): void {
    this.content.setFixed(mesh, lines, pick);
    this.keyLabels.updateOccluders();
    // Framed once the key poses are in place too (see setKeys).
    if (frame) this.frameWanted = true;
    this.requestRender();
  }

  /**
   * No fixed surface (a rigid-body motion): a neutral ground grid instead, laid under the key
   * poses whenever the scene is framed. Nothing to pick on.
   */
  setGround(frame: boolean): void {
    this.content.setGround();
    this.keyLabels.updateOccluders();
    if (frame) this.frameWanted = true;
    this.requestRender();
  }

  /** Points the camera at the fixed surface (or the ground) and the key poses. */
  frameAll(): void {
    this.scene.updateMatrixWorld();
    this.content.placeGround();
    this.scene.updateMatrixWorld();
    const box = this.content.bounds();
    const { w, h } = this.size;
    if (!box.isEmpty()) this.rig.frame(box.getBoundingSphere(new THREE.Sphere()), w, h);
    this.frameWanted = false;
    this.requestRender();
  }

  /** The camera at the `index`-th problem run, from where it looks now, no nearer than a fifth of the scene; false: none drawn. */
  frameRun(index: number): boolean {
    const s = this.problems.sphere(index);
    if (!s) return false;
    s.radius = Math.max(s.radius * 1.2, 0.2 * this.content.sceneRadius);
    this.rig.frame(s, this.size.w, this.size.h, this.rig.lookDirection());
    this.requestRender();
    return true;
  }

  /** The body drawn at every pose (its own frame). */
  setBody(body: BodyShape): void {
    this.problems.clear();
    this.baseline.clear();
    this.content.setBody(body);
    this.inset.setSurface(body.kind === 'mesh' ? this.content.bodyGeometry : null);
    this.requestRender();
  }

  /** The tool's shank and holder drawn on the cutter (null: none), from the next setKeys on. */
  setTool(tool: CamTool | null): void {
    const geometry = this.toolBody.update(tool);
    if (geometry === undefined) return;
    this.content.setToolBody(geometry);
    this.requestRender();
  }
  private readonly toolBody = new ToolBody();

  /** Key entries: the body at each pose, a marker at each key's point, and its number. */
  setKeys(entries: KeyView[], mode: KeyMode): void {
    this.keys = entries;
    this.keyMode = mode;
    this.content.setKeys(entries, mode, this.selected);
    this.keyLabels.set(entries, this.selected);
    this.updateHandles();
    this.updateInsetKeys();
    this.ghosts.update(entries, this.content.final);
    if (this.frameWanted) this.frameAll();
    this.requestRender();
  }

  /** Which key pose is selected (highlighted, with its ring or gizmo), or null. */
  setSelected(i: number | null): void {
    if (i === this.selected) return;
    this.selected = i;
    this.setKeys(this.keys, this.keyMode);
  }

  /** The computed entries of the chosen level: faint bodies at its poses, or the curve's polygon. */
  setLevel(level: { poses?: PoseJson[]; points?: Vec3[] } | null): void {
    this.content.setLevel(level, this.options.faint);
    this.requestRender();
  }

  /** The final level: contact curve, tool path or trajectories, and the glider's path. */
  setFinal(f: FinalView | null): void {
    this.content.setFinal(f, this.options);
    this.ghosts.update(this.keys, f);
    this.updateInsetKeys();
    this.updateGlider();
    this.requestRender();
  }

  /** Every fat line's material (widths in pixels of the drawing). */
  private get lineMaterials() {
    return [...this.content.lineMaterials, ...this.problems.lineMaterials, ...this.baseline.lineMaterials];
  }

  /** The final level's problem runs (null: none). */
  setProblems(d: ProblemDrawing | null): void {
    this.problems.set(d, this.content.bodyFaintGeometry, this.content.sceneRadius);
    this.requestRender();
  }

  /** The baseline's ghost (null: none). */
  setBaseline(d: BaselineDrawing | null): void {
    this.baseline.set(d, this.content.bodyFaintGeometry);
    this.requestRender();
  }

  setOptions(o: Partial<ViewOptions>): void {
    const before = this.options.trajectories;
    this.options = { ...this.options, ...o };
    if (before !== this.options.trajectories) this.setFinal(this.content.final);
    this.content.showCurves(this.options);
    this.requestRender();
  }

  /** The gliding copy at parameter `s` in [0, 1] of the motion; null hides it. */
  setPlayhead(s: number | null): void {
    this.playhead = s;
    this.updateGlider();
    this.requestRender();
  }

  private updateGlider(): void {
    this.inset.setPlayhead(this.content.placeGlider(this.playhead));
  }

  private updateInsetKeys(): void {
    const moving = this.keys.flatMap((k, index) => (k.movingPoint ? [{ index, point: k.movingPoint }] : []));
    const f = this.content.final;
    this.inset.setCurve(f?.curves?.moving ?? null, moving, this.selected, f?.closed ?? false);
  }

  /** The ring of the selected glide key pose (turn about the common normal), or the gizmo. */
  private updateHandles(): void {
    const i = this.selected;
    const radius = Math.max(this.content.bodyRadius * 1.35, 0.04 * this.content.sceneRadius);
    this.handles.update(i === null ? undefined : this.keys[i], this.keyMode, radius);
  }

  setRingHover(on: boolean): void {
    if (this.handles.setRingHover(on)) this.requestRender();
  }

  /** Where the inset is drawn on the canvas (its frame in the page), or null for none. */
  setInsetRect(rect: InsetRect | null): void {
    this.insetRect = rect;
    this.requestRender();
  }

  /** Compiles the shader programs of every material the view may use, then draws each once (warm-up.ts). */
  warmUp(): Promise<void> {
    const w = warmUpObjects({
      renderer: this.renderer,
      scene: this.scene,
      camera: this.camera,
      inset: this.inset,
      content: this.content,
      handles: this.handles,
      at: this.rig.controls.target,
      reduced: this.software ? { path: this.reducedResolution, scale: SOFTWARE_INTERACTION_SCALE } : null,
    });
    return w.compiled
      .then(() => {
        this.firstUse = w.group;
        return this.rendered();
      })
      .finally(w.dispose);
  }

  /** How many key labels are drawn faded, hidden by a surface (as of the last frame). */
  occludedLabels(): number {
    return this.keyLabels.occluded;
  }

  /** Holds the inset's camera still while one of its points is dragged. */
  holdInset(on: boolean): void {
    this.inset.hold(on);
    this.requestRender();
  }

  private insetShown(): boolean {
    return this.options.inset && this.insetRect !== null && !this.inset.empty && this.keyMode === 'contact';
  }

  /** The drawn fixed surface's and moving body's geometries, for export (the view's own: not to be changed). */
  meshes(): { fixed: THREE.BufferGeometry | null; body: THREE.BufferGeometry | null } {
    return { fixed: this.content.fixedGeometry, body: this.content.bodyGeometry };
  }

  /** A PNG of the view at exactly `size` pixels, drawn off screen (the canvas stays as it is). */
  snapshot(size: SnapshotSize): Promise<Blob> {
    this.scene.updateMatrixWorld();
    return snapshot(
      {
        scene: this.scene,
        camera: this.camera,
        renderer: this.renderer,
        lines: this.lineMaterials,
        viewHeight: this.size.h,
      },
      size,
    );
  }

  // ---- frames (drawn on demand by the frame loop) ----

  /** Frames drawn so far. */
  get frames(): number {
    return this.loop.frames;
  }

  requestRender(): void {
    this.loop.request();
  }

  /** Resolves once a frame with everything set so far has been drawn. */
  rendered(): Promise<void> {
    return this.loop.rendered();
  }

  /** The view still: no frame wanted (the camera's damping ended); `still()` resolves once it is. */
  get isStill(): boolean {
    return this.loop.isStill;
  }

  still(): Promise<void> {
    return this.loop.still();
  }

  /** Draws one frame; true while the camera still moves (damping) or the labels wait to be spread, so that another follows. */
  private draw(): boolean {
    const moving = this.rig.controls.update();
    const { w, h } = this.size;
    this.renderer.setViewport(0, 0, w, h);
    const firstUse = this.firstUse;
    this.firstUse = null;
    if (firstUse) this.scene.add(firstUse);
    // The warm-up frame also draws the reduced path once (overdrawn at once), for its programs.
    const reduced = this.gestures.reduceNextFrame();
    this.content.thinLevel(reduced);
    this.coarser = drawCoarser(reduced ? this.content : null, () => {
      if (reduced || (this.software && firstUse)) {
        this.reducedResolution.render(this.renderer, this.scene, this.camera, SOFTWARE_INTERACTION_SCALE);
      }
      if (!reduced) this.renderer.render(this.scene, this.camera);
    });
    if (firstUse) this.scene.remove(firstUse);
    if (this.insetShown()) this.inset.render(this.renderer, this.insetRect!);
    const labelsPending = this.keyLabels.update(this.camera, { w, h });
    this.labels.render(this.scene, this.camera);
    return moving || labelsPending;
  }
}

// The three.js view: renderer, camera, lights, orbit controls, and what the scene shows: the
// fixed surface, the moving body at each key pose (solid; the selected one highlighted, with a
// ring to turn it), the computed poses at a chosen level (faint), the contact curve, the tool
// path or feature-point trajectories, a copy gliding along the motion, and the inset with the
// contact curve on the moving surface. Renders on demand (frame-loop.ts); the handles are in
// handles.ts, the picking geometry in picking.ts.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { Line2 } from 'three/addons/lines/Line2.js';
import { LineGeometry } from 'three/addons/lines/LineGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { CSS2DObject, CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';
import { apply, samplePoint, samplePose } from '../motion/poses';
import type { PoseJson, Vec2, Vec3 } from '../scene/types';
import type { ContactCurves, MeshData } from '../worker/protocol';
import { type BodyGeometries, type BodyShape, bodyGeometries, disposeBody } from './body';
import { isSoftwareRenderer, rendererName } from './capabilities';
import { FrameLoop } from './frame-loop';
import { gridLines, surfaceGeometry } from './geometry';
import { type GizmoMode, Handles, type RingShape } from './handles';
import { Inset, type InsetRect } from './inset';
import { LabelOcclusion } from './occlusion';
import { canvasNdc, insetNdc, keyHit, nearestInsetKey, nearestMarker } from './picking';
import { PALETTE } from './palette';
import { accelerate } from './raycast';
import { type SnapshotSize, snapshot } from './snapshot';
import { ReducedResolution } from './reduced-resolution';

export type { BodyShape } from './body';

export interface ScreenBox {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/** What is drawn at one key entry. */
export interface KeyView {
  pose?: PoseJson;
  /** The point on the fixed surface (contact point, curve point). */
  point?: Vec3;
  /** The fixed surface's normal there. */
  normal?: Vec3;
  /** Glide: the contact point on the moving surface, in its own frame. */
  movingPoint?: Vec3;
}

/** The final level of a solved scene, as drawn. */
export interface FinalView {
  closed: boolean;
  poses?: PoseJson[];
  /** Curve mode: the curve's points. */
  points?: Vec3[];
  curves?: ContactCurves | null;
}

export interface ViewOptions {
  /** The computed poses (or curve points) of the chosen level. */
  faint: boolean;
  /** The contact curve (glide) or the curve (curve mode). */
  contactCurve: boolean;
  /** Feature-point trajectories (motion) or the tool centre's path (glide). */
  trajectories: boolean;
  /** The inset with the contact curve on the moving surface (glide). */
  inset: boolean;
}

export type KeyPart = 'ring' | 'body' | 'marker';

/** A key's contact point drawn in the inset: canvas point (CSS pixels) and key index. */
export interface InsetKeyPoint {
  index: number;
  x: number;
  y: number;
}

/** What can be dragging the view: the camera's orbit, a drag of the app's, the motion gizmo. */
export type Gesture = 'orbit' | 'drag' | 'gizmo';

const Z_UP = new THREE.Vector3(0, 0, 1);
const VIEW_DIRECTION = new THREE.Vector3(0.62, -1.0, 0.78).normalize();
/**
 * The resolution (per axis) frames are drawn at while a drag or an orbit runs, when WebGL runs
 * in software: there every frame costs in proportion to its pixels, and a third of them keeps
 * the view following the pointer; it is drawn sharp again when the gesture ends.
 */
export const SOFTWARE_INTERACTION_SCALE = 0.6;

function applyPose(o: THREE.Object3D, p: PoseJson): void {
  o.quaternion.set(p.q[1], p.q[2], p.q[3], p.q[0]).normalize();
  o.position.set(p.t[0], p.t[1], p.t[2]);
}

/** Frees the GPU buffers of a tree's geometries, except shared ones. */
function disposeTree(o: THREE.Object3D, keep: Set<THREE.BufferGeometry | null>): void {
  o.traverse((c) => {
    const g = (c as THREE.Mesh).geometry as THREE.BufferGeometry | undefined;
    if (g && !keep.has(g)) g.dispose();
  });
}

function clear(group: THREE.Group, keep: Set<THREE.BufferGeometry | null>): void {
  disposeTree(group, keep);
  group.clear();
}

export class Viewport {
  readonly renderer: THREE.WebGLRenderer;
  readonly camera = new THREE.PerspectiveCamera(38, 1, 0.01, 500);
  private readonly controls: OrbitControls;
  private readonly handles: Handles;
  readonly scene = new THREE.Scene();
  readonly inset = new Inset();
  /** Frames drawn so far. */
  /** Whether WebGL runs in software (then without multisampling). */
  readonly software: boolean;
  /** Where the inset is drawn (CSS pixels from the canvas' bottom left), or null for none. */
  private insetRect: InsetRect | null = null;
  options: ViewOptions = { faint: true, contactCurve: true, trajectories: true, inset: true };

  private readonly labels: CSS2DRenderer;
  private labelObjects: CSS2DObject[] = [];
  /** What can hide a key's label: the fixed surface and the bodies at the key poses. */
  private occluders: THREE.Mesh[] = [];
  private readonly occlusion = new LabelOcclusion();
  private readonly fixedGroup = new THREE.Group();
  private readonly keyGroup = new THREE.Group();
  private readonly markerGroup = new THREE.Group();
  private readonly levelGroup = new THREE.Group();
  private readonly finalGroup = new THREE.Group();
  private readonly glider = new THREE.Group();
  private pickMesh: THREE.Mesh | null = null;
  /** The ground grid drawn instead of a fixed surface (motion mode), or null. */
  private ground: THREE.GridHelper | null = null;
  private body: BodyShape = { kind: 'none' };
  private geo: BodyGeometries = { solid: null, faint: null, edges: null, radius: 0, style: 'none' };
  private shared = new Set<THREE.BufferGeometry | null>();
  private sceneRadius = 3;
  private frameWanted = false;
  private keys: KeyView[] = [];
  private keyMode: 'contact' | 'curve' | 'pose' = 'contact';
  private selected: number | null = null;
  private final: FinalView | null = null;
  private playhead: number | null = null;
  private readonly raycaster = new THREE.Raycaster();
  private readonly loop = new FrameLoop(() => this.draw());

  private readonly materials = {
    fixed: new THREE.MeshStandardMaterial({
      color: PALETTE.fixed,
      roughness: 0.55,
      metalness: 0.0,
      side: THREE.DoubleSide,
      polygonOffset: true,
      polygonOffsetFactor: 1,
      polygonOffsetUnits: 1,
    }),
    fixedLines: new THREE.LineBasicMaterial({ color: PALETTE.fixedLines, transparent: true, opacity: 0.2 }),
    // No environment map: prefiltering one (PMREM) takes seconds in software rendering.
    body: new THREE.MeshStandardMaterial({ color: PALETTE.body, roughness: 0.32, metalness: 0.3, side: THREE.DoubleSide }),
    selected: new THREE.MeshStandardMaterial({
      color: PALETTE.selected,
      emissive: PALETTE.selectedEmissive,
      roughness: 0.3,
      metalness: 0.25,
      side: THREE.DoubleSide,
    }),
    glider: new THREE.MeshStandardMaterial({
      color: PALETTE.glider,
      emissive: PALETTE.gliderEmissive,
      roughness: 0.25,
      metalness: 0.35,
      side: THREE.DoubleSide,
    }),
    // Many faint copies overlap: a cheap material keeps software rendering usable.
    bodyFaint: new THREE.MeshLambertMaterial({
      color: PALETTE.bodyFaint,
      transparent: true,
      opacity: 0.16,
      depthWrite: false,
      side: THREE.DoubleSide,
    }),
    contact: new THREE.MeshBasicMaterial({ color: PALETTE.contact }),
    markerSelected: new THREE.MeshBasicMaterial({ color: PALETTE.selected }),
    curvePoint: new THREE.MeshBasicMaterial({ color: PALETTE.curve }),
    levelPoint: new THREE.MeshBasicMaterial({ color: PALETTE.curve, transparent: true, opacity: 0.7 }),
    levelLine: new THREE.LineBasicMaterial({ color: PALETTE.curve, transparent: true, opacity: 0.45 }),
    curve: new LineMaterial({ color: PALETTE.curve, linewidth: 3 }),
    contactCurve: new LineMaterial({ color: PALETTE.contactCurve, linewidth: 2.5 }),
    toolPath: new LineMaterial({
      color: PALETTE.toolPath,
      linewidth: 1.5,
      dashed: true,
      dashSize: 0.06,
      gapSize: 0.05,
      transparent: true,
      opacity: 0.8,
    }),
    trajectory: new THREE.LineBasicMaterial({ color: PALETTE.trajectory, transparent: true, opacity: 0.5 }),
    edges: new THREE.LineBasicMaterial({ color: 0x3a2606 }),
    glyphLines: new THREE.LineBasicMaterial({ color: PALETTE.body }),
  };
  private readonly markerGeometry = new THREE.SphereGeometry(1, 20, 14);

  /** Gestures running now (a drag of the app's, an orbit, a gizmo drag), and frames drawn since one began. */
  private readonly gestures = new Set<Gesture>();
  private gestureFrames = 0;
  private reduced = false;
  private readonly reducedResolution = new ReducedResolution();
  /** CSS pixels of the canvas' right side under the panel. */
  private coveredRight = 0;
  /** Objects the next frame draws once with the scene (their programs' first use; see warmUp). */
  private firstUse: THREE.Object3D | null = null;

  constructor(
    readonly canvas: HTMLCanvasElement,
    labelLayer: HTMLElement,
  ) {
    this.software = isSoftwareRenderer(rendererName());
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: !this.software, powerPreference: 'high-performance' });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.toneMapping = THREE.ACESFilmicToneMapping;
    this.renderer.toneMappingExposure = 1.05;
    this.scene.background = new THREE.Color(PALETTE.background);
    this.labels = new CSS2DRenderer({ element: labelLayer });
    // Picks want the nearest hit only (the hierarchy then stops at it).
    (this.raycaster as THREE.Raycaster & { firstHitOnly?: boolean }).firstHitOnly = true;

    this.scene.add(new THREE.HemisphereLight(PALETTE.hemisphereSky, PALETTE.hemisphereGround, 0.8));
    // A low key light brings out the relief of gentle surfaces such as the wave.
    const key = new THREE.DirectionalLight(0xfff4e8, 2.4);
    key.position.set(-6, -3, 5);
    const rim = new THREE.DirectionalLight(0xbcd4ff, 0.8);
    rim.position.set(6, 5, 3);
    // A soft fill from the viewer's side keeps vertical surfaces (the cylinder) out of black.
    const fill = new THREE.DirectionalLight(0xdfe8ff, 0.7);
    fill.position.set(5, -7, 1.5);
    this.scene.add(key, rim, fill);
    this.glider.visible = false;
    this.glider.name = 'glider';
    this.scene.add(this.fixedGroup, this.levelGroup, this.finalGroup, this.keyGroup, this.markerGroup, this.glider);

    // The solver's z axis is up.
    this.camera.up.copy(Z_UP);
    this.camera.position.copy(VIEW_DIRECTION).multiplyScalar(10);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = true;
    this.controls.dampingFactor = 0.12;
    this.controls.addEventListener('change', () => this.requestRender());
    this.controls.addEventListener('start', () => this.gesture('orbit', true));
    this.controls.addEventListener('end', () => this.gesture('orbit', false));

    // The ring of a selected glide key; motion mode's gizmo that moves and turns a key pose.
    this.handles = new Handles(this.camera, canvas, this.scene, this.controls, this.markerGeometry, {
      requestRender: () => this.requestRender(),
      gesture: (on) => this.gesture('gizmo', on),
    });

    new ResizeObserver(() => this.resize()).observe(canvas.parentElement ?? canvas);
    this.resize();
  }

  private get size(): { w: number; h: number } {
    const el = this.canvas.parentElement ?? this.canvas;
    return { w: Math.max(1, el.clientWidth), h: Math.max(1, el.clientHeight) };
  }

  /**
   * How much of the canvas' right side (CSS pixels) a panel covers: the view then centres the
   * scene in the rest (the camera's principal point moves left; picking and labels follow).
   */
  setCoveredRight(px: number): void {
    const p = Math.max(0, Math.round(px));
    if (p === this.coveredRight) return;
    this.coveredRight = p;
    this.resize();
  }

  /** The covered width that the framing avoids: none when a panel would leave too little free. */
  private covered(w: number): number {
    return this.coveredRight < w * 0.6 ? this.coveredRight : 0;
  }

  private applyViewOffset(w: number, h: number): void {
    const p = this.covered(w);
    if (p > 0) {
      // The canvas shows the right part of a wider image whose centre is the free part's centre.
      this.camera.aspect = (w + p) / h;
      this.camera.setViewOffset(w + p, h, p, 0, w, h);
    } else {
      this.camera.aspect = w / h;
      this.camera.clearViewOffset();
    }
    this.camera.updateProjectionMatrix();
  }

  /** The width over the height of the canvas' part that no panel covers. */
  private get freeAspect(): number {
    const { w, h } = this.size;
    return Math.max(1, w - this.covered(w)) / h;
  }

  private resize(): void {
    const { w, h } = this.size;
    this.renderer.setSize(w, h, false);
    if (this.software && this.frames > 0) this.reducedResolution.prepare(this.renderer, SOFTWARE_INTERACTION_SCALE);
    this.labels.setSize(w, h);
    this.applyViewOffset(w, h);
    for (const m of [this.materials.curve, this.materials.contactCurve, this.materials.toolPath]) m.resolution.set(w, h);
    this.requestRender();
  }

  /**
   * A gesture starts or ends: while any runs, software rendering draws at
   * SOFTWARE_INTERACTION_SCALE of the resolution.
   */
  gesture(source: Gesture, on: boolean): void {
    if (on) this.gestures.add(source);
    else this.gestures.delete(source);
    if (this.gestures.size > 0) return;
    this.gestureFrames = 0;
    if (this.reduced) this.requestRender();
  }

  /**
   * Whether this frame is drawn at a reduced resolution: in software rendering, while a gesture
   * runs, after its first frames (a click draws one at most).
   */
  private reduceThisFrame(): boolean {
    this.reduced = this.software && this.gestures.size > 0 && ++this.gestureFrames > 2;
    return this.reduced;
  }

  /** The resolution of the last frame drawn, relative to the canvas' (lower during a gesture in software rendering). */
  get resolutionScale(): number {
    return this.reduced ? SOFTWARE_INTERACTION_SCALE : 1;
  }

  // ---- the scene's content ----

  /** Draws the fixed surface; `frame` also points the camera at it. `pick` is raycast for drags. */
  setFixed(mesh: MeshData, lines: [number, number], frame: boolean, pick?: MeshData): void {
    clear(this.fixedGroup, new Set());
    this.ground = null;
    const g = surfaceGeometry(mesh);
    const surface = new THREE.Mesh(g, this.materials.fixed);
    surface.name = 'fixed';
    const grid = new THREE.LineSegments(
      gridLines(mesh, g.getAttribute('position') as THREE.BufferAttribute, lines),
      this.materials.fixedLines,
    );
    this.fixedGroup.add(surface, grid);
    this.pickMesh = accelerate(pick ? new THREE.Mesh(surfaceGeometry(pick), this.materials.fixed) : surface);
    if (pick) {
      this.pickMesh.visible = false;
      this.fixedGroup.add(this.pickMesh);
    }
    this.updateOccluders();
    this.sceneRadius = g.boundingSphere!.radius;
    // Framed once the key poses are in place too (see setKeys).
    if (frame) this.frameWanted = true;
    this.requestRender();
  }

  /**
   * No fixed surface (a rigid-body motion): a neutral ground grid instead, laid under the key
   * poses whenever the scene is framed. Nothing to pick on.
   */
  setGround(frame: boolean): void {
    clear(this.fixedGroup, new Set());
    this.pickMesh = null;
    this.ground = new THREE.GridHelper(1, 1, PALETTE.ground, PALETTE.ground);
    this.ground.name = 'ground';
    this.ground.rotation.x = Math.PI / 2;
    const m = this.ground.material as THREE.LineBasicMaterial;
    m.transparent = true;
    m.opacity = 0.5;
    this.fixedGroup.add(this.ground);
    this.updateOccluders();
    if (frame) this.frameWanted = true;
    this.requestRender();
  }

  /** The ground grid under the key poses' bounding box: whole units, a margin round them. */
  private placeGround(): void {
    const g = this.ground;
    if (!g) return;
    const box = new THREE.Box3().setFromObject(this.keyGroup);
    if (box.isEmpty()) return;
    const size = Math.max(2, Math.ceil(Math.max(box.max.x - box.min.x, box.max.y - box.min.y) + 2));
    g.geometry.dispose();
    g.geometry = new THREE.GridHelper(size, size, PALETTE.ground, PALETTE.ground).geometry;
    g.position.set(Math.round((box.min.x + box.max.x) / 2), Math.round((box.min.y + box.max.y) / 2), box.min.z - 0.05);
    this.sceneRadius = size / 2;
  }

  /** Points the camera at the fixed surface (or the ground) and the key poses. */
  frameAll(): void {
    this.scene.updateMatrixWorld();
    this.placeGround();
    this.scene.updateMatrixWorld();
    const box = new THREE.Box3().setFromObject(this.fixedGroup).union(new THREE.Box3().setFromObject(this.keyGroup));
    if (!box.isEmpty()) this.frameSphere(box.getBoundingSphere(new THREE.Sphere()));
    this.frameWanted = false;
    this.requestRender();
  }

  private frameSphere(s: THREE.Sphere): void {
    const fov = THREE.MathUtils.degToRad(this.camera.fov);
    const fit = Math.min(fov, 2 * Math.atan(Math.tan(fov / 2) * this.freeAspect));
    const distance = (s.radius / Math.sin(fit / 2)) * 0.86;
    this.controls.target.copy(s.center);
    this.camera.position.copy(s.center).addScaledVector(VIEW_DIRECTION, distance);
    this.camera.near = distance / 100;
    this.camera.far = distance * 20;
    this.camera.updateProjectionMatrix();
    this.controls.update();
  }

  /** The body drawn at every pose (its own frame). */
  setBody(body: BodyShape): void {
    for (const g of [this.keyGroup, this.levelGroup, this.finalGroup]) clear(g, this.shared);
    this.glider.clear();
    disposeBody(this.geo);
    this.body = body;
    this.geo = bodyGeometries(body);
    // The faint copies of a closed body: one pass over the outer side (software rendering is
    // vertex-bound, and a transparent double-sided mesh takes two passes).
    const closed = body.kind === 'features' || (body.kind === 'mesh' && body.closed === true);
    this.materials.bodyFaint.side = closed ? THREE.FrontSide : THREE.DoubleSide;
    this.materials.bodyFaint.needsUpdate = true;
    this.shared = new Set([this.geo.solid, this.geo.faint, this.geo.edges, this.markerGeometry]);
    if (this.geo.solid) this.glider.add(this.makeBody(this.materials.glider));
    this.inset.setSurface(body.kind === 'mesh' ? this.geo.solid : null);
    this.final = null;
    this.requestRender();
  }

  private makeBody(material: THREE.Material): THREE.Object3D {
    const o = new THREE.Group();
    if (this.geo.solid) o.add(new THREE.Mesh(this.geo.solid, material));
    if (this.geo.edges) {
      // Boxes get dark edges; a star glyph of feature points is drawn in the body's colour.
      const star = this.geo.style === 'balls';
      o.add(new THREE.LineSegments(this.geo.edges, star ? this.materials.glyphLines : this.materials.edges));
    }
    return o;
  }

  /** Key entries: the body at each pose and a marker at each point on the fixed surface. */
  setKeys(entries: KeyView[], mode: 'contact' | 'curve' | 'pose'): void {
    this.keys = entries;
    this.keyMode = mode;
    for (const g of [this.keyGroup, this.markerGroup]) clear(g, this.shared);
    this.labelObjects = [];
    for (const [i, e] of entries.entries()) {
      const selected = i === this.selected;
      if (e.pose && this.geo.solid) {
        const b = this.makeBody(selected ? this.materials.selected : this.materials.body);
        b.name = `key-${i}`;
        b.userData.key = i;
        applyPose(b, e.pose);
        this.keyGroup.add(b);
      }
      // The key's handle: its contact point or curve point, or (motion) its frame's origin.
      const at = e.point ?? (mode === 'pose' ? e.pose?.t : undefined);
      if (at) {
        const m = new THREE.Mesh(
          this.markerGeometry,
          selected ? this.materials.markerSelected : mode === 'curve' ? this.materials.curvePoint : this.materials.contact,
        );
        m.scale.setScalar((mode === 'curve' ? 0.02 : 0.011) * this.sceneRadius * (selected ? 1.45 : 1));
        m.position.set(...at);
        m.userData.key = i;
        this.markerGroup.add(m);
      }
      const anchor = this.labelAnchor(e);
      if (anchor) {
        const el = document.createElement('div');
        el.className = `key-label${selected ? ' selected' : ''}`;
        el.textContent = String(i + 1);
        const label = new CSS2DObject(el);
        label.position.copy(anchor);
        this.markerGroup.add(label);
        this.labelObjects.push(label);
      }
    }
    this.updateOccluders();
    this.updateHandles();
    this.updateInsetKeys();
    if (this.frameWanted) this.frameAll();
    this.requestRender();
  }

  private updateOccluders(): void {
    const bodies: THREE.Mesh[] = [];
    this.keyGroup.traverse((o) => {
      if (o instanceof THREE.Mesh) bodies.push(accelerate(o));
    });
    this.occluders = this.pickMesh ? [this.pickMesh, ...bodies] : bodies;
    this.occlusion.invalidate();
  }

  private labelAnchor(e: KeyView): THREE.Vector3 | null {
    const lift = (this.geo.radius || 0.03 * this.sceneRadius) * 1.5;
    if (e.point) {
      const n = e.normal ? new THREE.Vector3(...e.normal) : Z_UP;
      return new THREE.Vector3(...e.point).addScaledVector(n, e.pose ? lift * 1.6 : 0.06 * this.sceneRadius);
    }
    if (e.pose) return new THREE.Vector3(...e.pose.t).addScaledVector(Z_UP, lift);
    return null;
  }

  /** Which key pose is selected (highlighted, with its ring or gizmo), or null. */
  setSelected(i: number | null): void {
    if (i === this.selected) return;
    this.selected = i;
    this.setKeys(this.keys, this.keyMode);
  }

  /** The computed entries of the chosen level: faint bodies at its poses, or the curve's polygon. */
  setLevel(level: { poses?: PoseJson[]; points?: Vec3[] } | null): void {
    clear(this.levelGroup, this.shared);
    if (level?.poses && level.poses.length > 0 && this.geo.faint) {
      const inst = new THREE.InstancedMesh(this.geo.faint, this.materials.bodyFaint, level.poses.length);
      const o = new THREE.Object3D();
      level.poses.forEach((p, i) => {
        applyPose(o, p);
        o.updateMatrix();
        inst.setMatrixAt(i, o.matrix);
      });
      inst.computeBoundingSphere();
      this.levelGroup.add(inst);
    }
    if (level?.points && level.points.length > 0) {
      const pts = level.points.map((p) => new THREE.Vector3(...p));
      this.levelGroup.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), this.materials.levelLine));
      const r = 0.008 * this.sceneRadius;
      for (const p of pts) {
        const m = new THREE.Mesh(this.markerGeometry, this.materials.levelPoint);
        m.scale.setScalar(r);
        m.position.copy(p);
        this.levelGroup.add(m);
      }
    }
    this.levelGroup.visible = this.options.faint;
    this.requestRender();
  }

  /** The final level: contact curve, tool path or trajectories, and the glider's path. */
  setFinal(f: FinalView | null): void {
    clear(this.finalGroup, this.shared);
    this.final = f;
    const fat = (pts: Vec3[], material: LineMaterial, closed: boolean, name: string) => {
      if (pts.length < 2) return;
      const flat = pts.flat();
      if (closed) flat.push(...pts[0]);
      const g = new LineGeometry();
      g.setPositions(flat);
      const line = new Line2(g, material);
      line.computeLineDistances();
      line.name = name;
      this.finalGroup.add(line);
    };
    if (f?.curves) fat(f.curves.fixed, this.materials.contactCurve, f.closed, 'contact-curve');
    if (f?.points) fat(f.points, this.materials.curve, f.closed, 'curve');
    if (f?.poses && this.options.trajectories) {
      if (f.curves) {
        // Glide: the path of the tool's centre (the moving frame's origin).
        fat(
          f.poses.map((p) => p.t),
          this.materials.toolPath,
          f.closed,
          'tool-path',
        );
      } else if (this.body.kind === 'features') {
        const seg: number[] = [];
        const n = f.poses.length;
        for (const x of this.body.points) {
          const path = f.poses.map((p) => apply(p, x));
          const end = f.closed ? n : n - 1;
          for (let j = 0; j < end; j++) seg.push(...path[j], ...path[(j + 1) % n]);
        }
        const g = new THREE.BufferGeometry();
        g.setAttribute('position', new THREE.Float32BufferAttribute(seg, 3));
        const lines = new THREE.LineSegments(g, this.materials.trajectory);
        lines.name = 'trajectories';
        this.finalGroup.add(lines);
      }
    }
    for (const c of this.finalGroup.children) {
      if (c.name === 'contact-curve' || c.name === 'curve') c.visible = this.options.contactCurve;
    }
    this.updateInsetKeys();
    this.updateGlider();
    this.requestRender();
  }

  setOptions(o: Partial<ViewOptions>): void {
    const before = this.options.trajectories;
    this.options = { ...this.options, ...o };
    this.levelGroup.visible = this.options.faint;
    if (before !== this.options.trajectories) this.setFinal(this.final);
    for (const c of this.finalGroup.children) {
      if (c.name === 'contact-curve' || c.name === 'curve') c.visible = this.options.contactCurve;
    }
    this.requestRender();
  }

  /** The gliding copy at parameter `s` in [0, 1] of the motion; null hides it. */
  setPlayhead(s: number | null): void {
    this.playhead = s;
    this.updateGlider();
    this.requestRender();
  }

  private updateGlider(): void {
    const f = this.final;
    const s = this.playhead;
    let shown = false;
    if (f && s !== null) {
      if (f.poses && f.poses.length > 0 && this.geo.solid) {
        const p = samplePose(f.poses, s, f.closed)!;
        applyPose(this.glider, p);
        this.glider.scale.setScalar(1);
        shown = true;
      } else if (f.points && f.points.length > 0) {
        const p = samplePoint(f.points, s, f.closed)!;
        this.glider.position.set(...p);
        this.glider.quaternion.identity();
        if (this.glider.children.length === 0) {
          const ball = new THREE.Mesh(this.markerGeometry, this.materials.glider);
          this.glider.add(ball);
        }
        this.glider.scale.setScalar(0.03 * this.sceneRadius);
        shown = true;
      }
    }
    this.glider.visible = shown;
    this.inset.setPlayhead(shown && f?.curves ? samplePoint(f.curves.moving, s!, f.closed) : null);
  }

  private updateInsetKeys(): void {
    const moving = this.keys.flatMap((k, index) => (k.movingPoint ? [{ index, point: k.movingPoint }] : []));
    this.inset.setCurve(this.final?.curves?.moving ?? null, moving, this.selected, this.final?.closed ?? false);
  }

  /** The ring of the selected glide key pose (turn about the common normal), or the gizmo. */
  private updateHandles(): void {
    const i = this.selected;
    const radius = Math.max(this.geo.radius * 1.35, 0.04 * this.sceneRadius);
    this.handles.update(i === null ? undefined : this.keys[i], this.keyMode, radius);
  }

  /** The pose the gizmo is at (motion mode, while it drags). */
  gizmoPose(): PoseJson {
    return this.handles.gizmoPose();
  }

  /** Listens to the motion-mode gizmo: `change` while it moves the key pose, `end` when it lets go. */
  onGizmo(change: () => void, end: () => void): void {
    this.handles.onGizmo(change, end);
  }

  /** Whether the motion-mode gizmo is dragging. */
  get gizmoDragging(): boolean {
    return this.handles.gizmoDragging;
  }

  /** The gizmo moves (`translate`) or turns (`rotate`) the key pose. */
  setGizmoMode(mode: GizmoMode): void {
    this.handles.setGizmoMode(mode);
  }

  setRingHover(on: boolean): void {
    if (this.handles.setRingHover(on)) this.requestRender();
  }

  /** Embedded on a touch device: one finger scrolls the page, so only two fingers orbit and zoom. */
  setTwoFingerOrbit(): void {
    this.controls.touches = { ONE: null as never, TWO: THREE.TOUCH.DOLLY_ROTATE };
  }

  /** Where the inset is drawn on the canvas (its frame in the page), or null for none. */
  setInsetRect(rect: InsetRect | null): void {
    this.insetRect = rect;
    this.requestRender();
  }

  /**
   * Compiles the shader programs of every material the view may use (selected key, ring, the
   * gliding copy, the faint copies, curves, the inset; in software rendering also those of the
   * reduced-resolution frames), so that the first drag or selection
   * does not stall a frame for it (tens of milliseconds in software rendering).
   */
  warmUp(): Promise<void> {
    const box = new THREE.BoxGeometry(1e-3, 1e-3, 1e-3);
    const group = new THREE.Group();
    const meshes = [
      this.materials.fixed,
      this.materials.body,
      this.materials.selected,
      this.materials.glider,
      this.materials.contact,
      this.materials.markerSelected,
      this.materials.curvePoint,
      this.materials.levelPoint,
      this.handles.materials.ring,
      this.handles.materials.ringHover,
    ];
    for (const m of meshes) group.add(new THREE.Mesh(box, m));
    group.add(new THREE.InstancedMesh(box, this.materials.bodyFaint, 1));
    for (const m of [
      this.materials.fixedLines,
      this.materials.levelLine,
      this.materials.trajectory,
      this.materials.edges,
      this.materials.glyphLines,
    ]) {
      group.add(new THREE.LineSegments(box, m));
    }
    const lineGeometry = new LineGeometry();
    lineGeometry.setPositions([0, 0, 0, 1e-3, 0, 0]);
    for (const m of [this.materials.curve, this.materials.contactCurve, this.materials.toolPath]) group.add(new Line2(lineGeometry, m));
    group.position.copy(this.controls.target);
    this.scene.add(group);
    // compileAsync lets the driver link the programs in parallel (KHR_parallel_shader_compile)
    // instead of blocking the page; the materials are taken from the scene at once.
    const done = Promise.all([
      this.renderer.compileAsync(this.scene, this.camera),
      this.renderer.compileAsync(this.inset.scene, this.inset.camera),
      ...(this.software ? [this.reducedResolution.compile(this.renderer, this.scene, this.camera, SOFTWARE_INTERACTION_SCALE)] : []),
    ]).then(() => {});
    this.scene.remove(group);
    // Then one frame draws them (too small to see): a program's first use asks the GPU process
    // for its link status and uniforms and waits for the answer, which costs little now and up
    // to 100 ms in the middle of a drag, when the GPU process is busy with frames.
    return done
      .then(() => {
        this.firstUse = group;
        return this.rendered();
      })
      .finally(() => {
        box.dispose();
        lineGeometry.dispose();
      });
  }

  // ---- picking ----

  private ndc(clientX: number, clientY: number): THREE.Vector2 {
    return canvasNdc(this.canvas, clientX, clientY);
  }

  private ray(clientX: number, clientY: number): THREE.Raycaster {
    this.raycaster.setFromCamera(this.ndc(clientX, clientY), this.camera);
    return this.raycaster;
  }

  /** Whether the client point lies in the inset (which is not part of the 3D scene). */
  inInset(clientX: number, clientY: number): boolean {
    return this.insetNdc(clientX, clientY) !== null;
  }

  /** The inset's normalised coordinates of a client point, or null outside the shown inset. */
  private insetNdc(clientX: number, clientY: number): THREE.Vector2 | null {
    const rect = this.insetRect;
    return rect && this.insetShown() ? insetNdc(this.canvas, rect, clientX, clientY) : null;
  }

  /** Inset: where the pointer meets the moving surface (its own frame), with the mesh's parameters there. */
  raycastInset(clientX: number, clientY: number): { point: Vec3; uv: Vec2 } | null {
    const ndc = this.insetNdc(clientX, clientY);
    return ndc && this.inset.raycast(ndc);
  }

  /** Inset: the key whose contact point on the moving surface is within a few pixels of the pointer. */
  pickInsetKey(clientX: number, clientY: number): number | null {
    const ndc = this.insetNdc(clientX, clientY);
    const rect = this.insetRect;
    return ndc && rect ? nearestInsetKey(this.inset.keyPoints(), ndc, rect, this.selected) : null;
  }

  /** Canvas points (CSS pixels) of the key points drawn in the inset, with their key index; none while it is hidden. */
  insetKeyPoints(): InsetKeyPoint[] {
    const rect = this.insetRect;
    if (!rect || !this.insetShown()) return [];
    const h = this.canvas.getBoundingClientRect().height;
    return this.inset.keyPoints().map(({ index, ndc }) => ({
      index,
      x: rect.left + ((ndc.x + 1) / 2) * rect.width,
      y: h - rect.bottom - ((ndc.y + 1) / 2) * rect.height,
    }));
  }

  /** How many key labels are drawn faded, hidden by a surface (as of the last frame). */
  occludedLabels(): number {
    return this.labelObjects.filter((l) => l.element.classList.contains('occluded')).length;
  }

  /** Holds the inset's camera still while one of its points is dragged. */
  holdInset(on: boolean): void {
    this.inset.hold(on);
    this.requestRender();
  }

  /** Where the pointer meets the fixed surface (the drawn or pick mesh), with the mesh's parameters there. */
  raycastFixed(clientX: number, clientY: number): { point: Vec3; uv: Vec2 } | null {
    if (!this.pickMesh) return null;
    const hit = this.ray(clientX, clientY).intersectObject(this.pickMesh, false)[0];
    if (!hit?.uv) return null;
    return { point: [hit.point.x, hit.point.y, hit.point.z], uv: [hit.uv.x, hit.uv.y] };
  }

  /** The key pose under the pointer: its ring, its contact marker (within a few pixels) or its body. */
  pickKey(clientX: number, clientY: number): { index: number; part: KeyPart } | null {
    if (this.inInset(clientX, clientY)) return null;
    const ray = this.ray(clientX, clientY);
    if (this.handles.hitsRing(ray)) return { index: this.selected!, part: 'ring' };
    const marker = nearestMarker(this.markerGroup.children, this.camera, this.canvas, clientX, clientY);
    if (marker !== null) return { index: marker, part: 'marker' };
    const body = keyHit(ray, this.keyGroup.children);
    return body === null ? null : { index: body, part: 'body' };
  }

  /** Whether the pointer is over the motion-mode gizmo (so that it, not the app, takes the drag). */
  overGizmo(clientX: number, clientY: number): boolean {
    return this.gizmoAxisAt(clientX, clientY) !== null;
  }

  /** The gizmo's axis under a client point ('X', 'XY', ...: see TransformControls), or null. */
  gizmoAxisAt(clientX: number, clientY: number): string | null {
    const axis = this.handles.gizmoAxisAt(this.ndc(clientX, clientY));
    this.handles.clearGizmoHover();
    return axis;
  }

  /** Where the gizmo is (its key pose's origin), or null without one; brings the scene's matrices up to date for probing it. */
  gizmoCentre(): Vec3 | null {
    this.scene.updateMatrixWorld();
    return this.handles.gizmoCentre;
  }

  /** The selected key's ring as drawn, or null. */
  get ring(): RingShape | null {
    return this.selected === null ? null : this.handles.ringGeometry;
  }

  /** Where the pointer ray meets the tangent plane of key `i`'s contact point. */
  tangentPlaneHit(clientX: number, clientY: number, i: number): THREE.Vector3 | null {
    const k = this.keys[i];
    if (!k?.point || !k.normal) return null;
    const plane = new THREE.Plane().setFromNormalAndCoplanarPoint(new THREE.Vector3(...k.normal), new THREE.Vector3(...k.point));
    return this.ray(clientX, clientY).ray.intersectPlane(plane, new THREE.Vector3());
  }

  /** Key `i`'s contact point, normal and pose as drawn. */
  key(i: number): KeyView | undefined {
    return this.keys[i];
  }

  /** Screen position (client pixels) of a point in the scene. */
  toClient(p: Vec3): { x: number; y: number } {
    const r = this.canvas.getBoundingClientRect();
    const s = new THREE.Vector3(...p).project(this.camera);
    return { x: r.left + ((s.x + 1) / 2) * r.width, y: r.top + ((1 - s.y) / 2) * r.height };
  }

  /** Bounding boxes (scene coordinates) of the bodies drawn at the key poses. */
  keyBounds(): THREE.Box3[] {
    this.scene.updateMatrixWorld();
    return this.keyGroup.children.map((o) => new THREE.Box3().setFromObject(o));
  }

  /** Screen point (CSS pixels, relative to the canvas) of a point in the scene. */
  toCanvas(p: Vec3): { x: number; y: number } {
    const r = this.canvas.getBoundingClientRect();
    const c = this.toClient(p);
    return { x: c.x - r.left, y: c.y - r.top };
  }

  /** The camera's right direction (unit, scene coordinates). */
  screenRight(): Vec3 {
    return new THREE.Vector3(1, 0, 0).applyQuaternion(this.camera.quaternion).toArray() as Vec3;
  }

  /** Screen points (CSS pixels, relative to the canvas) of each key's handle: its contact point, or its pose's origin. */
  keyScreenPoints(): { x: number; y: number }[] {
    const r = this.canvas.getBoundingClientRect();
    return this.keys.map((k) => {
      const p = k.point ?? k.pose?.t ?? [0, 0, 0];
      const c = this.toClient(p);
      return { x: c.x - r.left, y: c.y - r.top };
    });
  }

  private insetShown(): boolean {
    return this.options.inset && this.insetRect !== null && !this.inset.empty && this.keyMode === 'contact';
  }

  /** The drawn fixed surface's and moving body's geometries, for export (the view's own: not to be changed). */
  meshes(): { fixed: THREE.BufferGeometry | null; body: THREE.BufferGeometry | null } {
    const fixed = this.fixedGroup.getObjectByName('fixed');
    return { fixed: fixed instanceof THREE.Mesh ? (fixed.geometry as THREE.BufferGeometry) : null, body: this.geo.solid };
  }

  /** A PNG of the view at exactly `size` pixels, drawn off screen (the canvas stays as it is). */
  snapshot(size: SnapshotSize): Promise<Blob> {
    this.scene.updateMatrixWorld();
    return snapshot(
      {
        scene: this.scene,
        camera: this.camera,
        renderer: this.renderer,
        lines: [this.materials.curve, this.materials.contactCurve, this.materials.toolPath],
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

  /** Called after each drawn frame with its number and time. */
  onFrame(fn: (frame: number, time: number) => void): () => void {
    return this.loop.onFrame(fn);
  }

  /** Draws one frame; true while the camera still moves (damping), so that another follows. */
  private draw(): boolean {
    const moving = this.controls.update();
    const { w, h } = this.size;
    this.renderer.setViewport(0, 0, w, h);
    const firstUse = this.firstUse;
    this.firstUse = null;
    if (firstUse) this.scene.add(firstUse);
    // The warm-up frame also draws the reduced path once (overdrawn at once), for its programs.
    if (this.reduceThisFrame() || (this.software && firstUse)) {
      this.reducedResolution.render(this.renderer, this.scene, this.camera, SOFTWARE_INTERACTION_SCALE);
    }
    if (!this.reduced) this.renderer.render(this.scene, this.camera);
    if (firstUse) this.scene.remove(firstUse);
    if (this.insetShown()) this.inset.render(this.renderer, this.insetRect!);
    this.occlusion.update(this.camera, this.labelObjects, this.occluders, 0.01 * this.sceneRadius);
    this.labels.render(this.scene, this.camera);
    return moving;
  }
}

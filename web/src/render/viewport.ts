// The three.js view: renderer, camera, lights, orbit controls, and what the scene shows (the
// fixed surface, the moving body at each key pose, contact points, the solved motion).
// Renders on demand: nothing is drawn while nothing changes.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { PoseJson, Vec3 } from '../scene/types';
import type { MeshData } from '../worker/protocol';
import { isSoftwareRenderer, rendererName } from './capabilities';
import { gridLines, surfaceGeometry } from './geometry';
import { PALETTE } from './palette';

export interface ScreenBox {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/** The body drawn at each pose: a surface mesh (glide) or a feature-point glyph (motion). */
export type BodyShape =
  | { kind: 'mesh'; mesh: MeshData; /** a coarser tessellation for the faint copies */ coarse?: MeshData }
  | { kind: 'features'; points: Vec3[] } | { kind: 'none' };

const Z_UP = new THREE.Vector3(0, 0, 1);
const VIEW_DIRECTION = new THREE.Vector3(0.62, -1.0, 0.78).normalize();

function applyPose(o: THREE.Object3D, p: PoseJson): void {
  o.quaternion.set(p.q[1], p.q[2], p.q[3], p.q[0]).normalize();
  o.position.set(p.t[0], p.t[1], p.t[2]);
}

/** Frees the GPU buffers of a tree's geometries, except those in `keep` (shared ones). */
function disposeTree(o: THREE.Object3D, keep?: THREE.BufferGeometry | null): void {
  o.traverse((c) => {
    const g = (c as THREE.Mesh).geometry as THREE.BufferGeometry | undefined;
    if (g && g !== keep) g.dispose();
  });
}

export class Viewport {
  readonly renderer: THREE.WebGLRenderer;
  readonly camera = new THREE.PerspectiveCamera(38, 1, 0.01, 500);
  readonly controls: OrbitControls;
  readonly scene = new THREE.Scene();
  /** Frames drawn so far. */
  frames = 0;
  /** Whether WebGL runs in software (then without multisampling). */
  readonly software: boolean;

  private readonly fixedGroup = new THREE.Group();
  private readonly keyGroup = new THREE.Group();
  private readonly markerGroup = new THREE.Group();
  private readonly resultGroup = new THREE.Group();
  private body: BodyShape = { kind: 'none' };
  private bodyGeometry: THREE.BufferGeometry | null = null;
  private faintGeometry: THREE.BufferGeometry | null = null;
  private sceneRadius = 3;
  private frameWanted = false;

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
    body: new THREE.MeshStandardMaterial({
      color: PALETTE.body,
      roughness: 0.32,
      metalness: 0.3,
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
    curve: new THREE.LineBasicMaterial({ color: PALETTE.curve }),
    glyphLines: new THREE.LineBasicMaterial({ color: PALETTE.body }),
    glyphLinesFaint: new THREE.LineBasicMaterial({ color: PALETTE.bodyFaint, transparent: true, opacity: 0.3 }),
  };

  private frameRequested = false;
  private readonly waiters: (() => void)[] = [];

  constructor(readonly canvas: HTMLCanvasElement) {
    this.software = isSoftwareRenderer(rendererName());
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: !this.software, powerPreference: 'high-performance' });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.toneMapping = THREE.ACESFilmicToneMapping;
    this.renderer.toneMappingExposure = 1.05;
    this.scene.background = new THREE.Color(PALETTE.background);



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
    this.scene.add(this.fixedGroup, this.keyGroup, this.markerGroup, this.resultGroup);

    // The solver's z axis is up.
    this.camera.up.copy(Z_UP);
    this.camera.position.copy(VIEW_DIRECTION).multiplyScalar(10);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = true;
    this.controls.dampingFactor = 0.12;
    this.controls.addEventListener('change', () => this.requestRender());

    new ResizeObserver(() => this.resize()).observe(canvas.parentElement ?? canvas);
    this.resize();
  }

  private resize(): void {
    const el = this.canvas.parentElement ?? this.canvas;
    const w = Math.max(1, el.clientWidth);
    const h = Math.max(1, el.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  /** Draws the fixed surface; `frame` also points the camera at it. */
  setFixed(mesh: MeshData, lines: [number, number], frame: boolean): void {
    disposeTree(this.fixedGroup);
    this.fixedGroup.clear();
    const g = surfaceGeometry(mesh);
    const surface = new THREE.Mesh(g, this.materials.fixed);
    surface.name = 'fixed';
    const grid = new THREE.LineSegments(gridLines(mesh, g.getAttribute('position') as THREE.BufferAttribute, lines), this.materials.fixedLines);
    this.fixedGroup.add(surface, grid);
    this.sceneRadius = g.boundingSphere!.radius;
    // Framed once the key poses are in place too (see setKeys).
    if (frame) this.frameWanted = true;
    this.requestRender();
  }

  /** Points the camera at the fixed surface and the key poses. */
  frameAll(): void {
    this.scene.updateMatrixWorld();
    const box = new THREE.Box3().setFromObject(this.fixedGroup).union(new THREE.Box3().setFromObject(this.keyGroup));
    if (!box.isEmpty()) this.frameSphere(box.getBoundingSphere(new THREE.Sphere()));
    this.frameWanted = false;
  }

  private frameSphere(s: THREE.Sphere): void {
    const fov = THREE.MathUtils.degToRad(this.camera.fov);
    const fit = Math.min(fov, 2 * Math.atan(Math.tan(fov / 2) * this.camera.aspect));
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
    disposeTree(this.keyGroup);
    this.keyGroup.clear();
    this.bodyGeometry?.dispose();
    this.faintGeometry?.dispose();
    this.bodyGeometry = body.kind === 'mesh' ? surfaceGeometry(body.mesh) : null;
    this.faintGeometry = body.kind === 'mesh' && body.coarse ? surfaceGeometry(body.coarse) : null;
    this.body = body;
  }

  private makeBody(faint: boolean): THREE.Object3D {
    if (this.body.kind === 'mesh' && this.bodyGeometry) {
      return new THREE.Mesh(this.bodyGeometry, faint ? this.materials.bodyFaint : this.materials.body);
    }
    const o = new THREE.Group();
    if (this.body.kind === 'features') {
      const r = 0.012 * this.sceneRadius;
      const ball = new THREE.SphereGeometry(faint ? r * 0.6 : r, 16, 12);
      const pts = this.body.points;
      for (const p of pts) {
        const m = new THREE.Mesh(ball, faint ? this.materials.bodyFaint : this.materials.body);
        m.position.set(...p);
        o.add(m);
      }
      const lines = pts.slice(1).flatMap((p) => [new THREE.Vector3(...pts[0]), new THREE.Vector3(...p)]);
      o.add(new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(lines), faint ? this.materials.glyphLinesFaint : this.materials.glyphLines));
    }
    return o;
  }

  /** Key entries: the body at each pose and a marker at each point on the fixed surface. */
  setKeys(entries: { pose?: PoseJson; point?: Vec3 }[], markPoints: 'contact' | 'curve'): void {
    for (const g of [this.keyGroup, this.markerGroup]) {
      disposeTree(g, this.bodyGeometry);
      g.clear();
    }
    const r = (markPoints === 'curve' ? 0.02 : 0.011) * this.sceneRadius;
    const marker = new THREE.SphereGeometry(r, 20, 14);
    for (const [i, e] of entries.entries()) {
      if (e.pose) {
        const b = this.makeBody(false);
        b.name = `key-${i}`;
        applyPose(b, e.pose);
        this.keyGroup.add(b);
      }
      if (e.point) {
        const m = new THREE.Mesh(marker, markPoints === 'curve' ? this.materials.curve : this.materials.contact);
        m.position.set(...e.point);
        this.markerGroup.add(m);
      }
    }
    if (this.frameWanted) this.frameAll();
    this.requestRender();
  }

  /** The solved motion (faint bodies at its poses) or curve (a polyline); null clears it. */
  setResult(r: { poses?: PoseJson[]; points?: Vec3[] } | null): void {
    disposeTree(this.resultGroup);
    this.resultGroup.clear();
    if (r?.poses && r.poses.length > 0) {
      if (this.body.kind === 'mesh' && this.bodyGeometry) {
        const g = (this.faintGeometry ?? this.bodyGeometry).clone();
        const inst = new THREE.InstancedMesh(g, this.materials.bodyFaint, r.poses.length);
        const o = new THREE.Object3D();
        r.poses.forEach((p, i) => {
          applyPose(o, p);
          o.updateMatrix();
          inst.setMatrixAt(i, o.matrix);
        });
        this.resultGroup.add(inst);
      } else {
        for (const p of r.poses) {
          const b = this.makeBody(true);
          applyPose(b, p);
          this.resultGroup.add(b);
        }
      }
    }
    if (r?.points && r.points.length > 1) {
      const g = new THREE.BufferGeometry().setFromPoints(r.points.map((p) => new THREE.Vector3(...p)));
      this.resultGroup.add(new THREE.Line(g, this.materials.curve));
    }
    this.requestRender();
  }

  /** Screen rectangles (CSS pixels, relative to the canvas) of the bodies at the key poses. */
  keyScreenBoxes(): ScreenBox[] {
    this.scene.updateMatrixWorld();
    return this.keyGroup.children.map((o) => {
      const box = new THREE.Box3().setFromObject(o);
      const out: ScreenBox = { x0: Infinity, y0: Infinity, x1: -Infinity, y1: -Infinity };
      const w = this.canvas.clientWidth;
      const h = this.canvas.clientHeight;
      for (let c = 0; c < 8; c++) {
        const v = new THREE.Vector3(c & 1 ? box.max.x : box.min.x, c & 2 ? box.max.y : box.min.y, c & 4 ? box.max.z : box.min.z);
        v.project(this.camera);
        const x = ((v.x + 1) / 2) * w;
        const y = ((1 - v.y) / 2) * h;
        out.x0 = Math.min(out.x0, x);
        out.y0 = Math.min(out.y0, y);
        out.x1 = Math.max(out.x1, x);
        out.y1 = Math.max(out.y1, y);
      }
      return out;
    });
  }

  requestRender(): void {
    if (this.frameRequested) return;
    this.frameRequested = true;
    requestAnimationFrame(() => this.frame());
  }

  /** Resolves once a frame with everything set so far has been drawn. */
  rendered(): Promise<void> {
    return new Promise((resolve) => {
      this.waiters.push(resolve);
      this.requestRender();
    });
  }

  private frame(): void {
    this.frameRequested = false;
    const moving = this.controls.update();
    this.renderer.render(this.scene, this.camera);
    this.frames++;
    if (moving) this.requestRender();
    for (const w of this.waiters.splice(0)) w();
  }
}

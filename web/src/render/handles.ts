// The handles on the selected key pose: the ring that turns a glide key about the common normal
// (with a knob where the body's x axis points), and the motion-mode gizmo (TransformControls on
// a proxy object at the key pose) that moves and turns a free pose.
import * as THREE from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import type { PoseJson, Vec3 } from '../scene/types';
import { PALETTE } from './palette';

const Z_UP = new THREE.Vector3(0, 0, 1);

/** What a handle is put on: the selected key's pose, contact point and normal. */
export interface HandleKey {
  pose?: PoseJson;
  point?: Vec3;
  normal?: Vec3;
}

/** The ring as drawn: centre, unit normal (its axis) and radius. */
export interface RingShape {
  centre: Vec3;
  normal: Vec3;
  radius: number;
}

export type GizmoMode = 'translate' | 'rotate';

export class Handles {
  /** Holds the ring (in the view's scene). */
  readonly group = new THREE.Group();
  readonly materials = {
    ring: new THREE.MeshBasicMaterial({ color: PALETTE.ring, transparent: true, opacity: 0.75, depthTest: false }),
    ringHover: new THREE.MeshBasicMaterial({ color: PALETTE.ringHover, transparent: true, opacity: 0.95, depthTest: false }),
  };
  private readonly gizmo: TransformControls;
  /** The object the gizmo moves: at the selected key pose. */
  private readonly proxy = new THREE.Object3D();
  private ring: THREE.Mesh | null = null;
  private ringShape: RingShape | null = null;
  private hover = false;

  constructor(
    camera: THREE.Camera,
    canvas: HTMLCanvasElement,
    scene: THREE.Scene,
    controls: OrbitControls,
    /** The unit sphere the knob is made of (shared with the view's markers). */
    private readonly marker: THREE.BufferGeometry,
    view: { requestRender(): void; gesture(on: boolean): void },
  ) {
    scene.add(this.group, this.proxy);
    this.gizmo = new TransformControls(camera, canvas);
    this.gizmo.setSize(0.9);
    // Orbiting pauses while the gizmo drags.
    this.gizmo.addEventListener('dragging-changed', (e) => {
      const dragging = (e as unknown as { value: boolean }).value;
      controls.enabled = !dragging;
      view.gesture(dragging);
    });
    this.gizmo.addEventListener('change', () => view.requestRender());
    scene.add(this.gizmo.getHelper());
    canvas.style.touchAction = ''; // TransformControls sets 'none'; the stylesheet decides
  }

  /**
   * Puts the handles on the selected key `k` (or none): the ring for a contact pose, the gizmo
   * for a free pose. `radius` is the ring's.
   */
  update(k: HandleKey | undefined, kind: 'contact' | 'curve' | 'pose', radius: number): void {
    this.removeRing();
    if (k?.pose && k.point && k.normal && kind === 'contact') this.addRing(k.pose, k.point, k.normal, radius);
    const gizmoOn = kind === 'pose' && k?.pose !== undefined;
    // Off while nothing is attached (it would capture every pointer otherwise).
    this.gizmo.enabled = gizmoOn;
    if (gizmoOn) {
      if (!this.gizmo.dragging) {
        const p = k.pose!;
        this.proxy.position.set(p.t[0], p.t[1], p.t[2]);
        this.proxy.quaternion.set(p.q[1], p.q[2], p.q[3], p.q[0]).normalize();
      }
      if (this.gizmo.object !== this.proxy) this.gizmo.attach(this.proxy);
    } else if (this.gizmo.object) {
      this.gizmo.detach();
    }
  }

  private addRing(pose: PoseJson, point: Vec3, normal: Vec3, radius: number): void {
    const ring = new THREE.Mesh(
      new THREE.TorusGeometry(radius, radius * 0.045, 8, 72),
      this.hover ? this.materials.ringHover : this.materials.ring,
    );
    ring.position.set(...point);
    ring.quaternion.setFromUnitVectors(Z_UP, new THREE.Vector3(...normal));
    ring.renderOrder = 10;
    ring.name = 'ring';
    // A knob where the body's own x axis points (turns with the key pose).
    const n = new THREE.Vector3(...normal);
    const x = new THREE.Vector3(1, 0, 0).applyQuaternion(new THREE.Quaternion(pose.q[1], pose.q[2], pose.q[3], pose.q[0]));
    x.addScaledVector(n, -x.dot(n));
    if (x.lengthSq() > 1e-12) {
      const knob = new THREE.Mesh(this.marker, ring.material);
      knob.scale.setScalar(radius * 0.12);
      knob.position.copy(x.normalize().multiplyScalar(radius)).applyQuaternion(ring.quaternion.clone().invert());
      knob.renderOrder = 10;
      ring.add(knob);
    }
    this.group.add(ring);
    this.ring = ring;
    this.ringShape = { centre: [...point], normal: [...normal], radius };
  }

  private removeRing(): void {
    if (!this.ring) return;
    this.group.remove(this.ring);
    this.ring.geometry.dispose();
    this.ring = null;
    this.ringShape = null;
  }

  /** The ring as drawn, or null. */
  get ringGeometry(): RingShape | null {
    return this.ringShape;
  }

  /** Whether a ray meets the ring. */
  hitsRing(ray: THREE.Raycaster): boolean {
    return this.ring !== null && ray.intersectObject(this.ring, true).length > 0;
  }

  setRingHover(on: boolean): boolean {
    if (on === this.hover) return false;
    this.hover = on;
    if (!this.ring) return false;
    const m = on ? this.materials.ringHover : this.materials.ring;
    this.ring.material = m;
    for (const c of this.ring.children) (c as THREE.Mesh).material = m;
    return true;
  }

  /** The pose the gizmo is at (motion mode, while it drags). */
  gizmoPose(): PoseJson {
    const q = this.proxy.quaternion;
    const p = this.proxy.position;
    return { q: [q.w, q.x, q.y, q.z], t: [p.x, p.y, p.z] };
  }

  /** The gizmo's axis under a point in normalised device coordinates ('X', 'XY', ...), or null. */
  gizmoAxisAt(ndc: THREE.Vector2): string | null {
    if (!this.gizmo.object) return null;
    this.gizmo.pointerHover({ x: ndc.x, y: ndc.y, button: 0 } as never);
    const axis = this.gizmo.axis;
    return axis;
  }

  /** Forgets the hovered axis (after probing with {@link gizmoAxisAt}). */
  clearGizmoHover(): void {
    this.gizmo.axis = null;
  }

  /** Where the gizmo is (its key pose's origin), or null without one. */
  get gizmoCentre(): Vec3 | null {
    return this.gizmo.object ? (this.proxy.position.toArray() as Vec3) : null;
  }

  get gizmoDragging(): boolean {
    return this.gizmo.dragging;
  }

  setGizmoMode(mode: GizmoMode): void {
    this.gizmo.setMode(mode);
  }

  /** Listens to the gizmo: `change` while it moves the pose, `end` when it lets go. */
  onGizmo(change: () => void, end: () => void): void {
    this.gizmo.addEventListener('objectChange', change);
    this.gizmo.addEventListener('mouseUp', end);
  }
}

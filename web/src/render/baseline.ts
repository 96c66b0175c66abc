// The baseline drawn as a ghost in its own colour (BASELINE_COLOR): a curve's baseline as its
// curve; a motion's and a glide's as the path of the body's origin (the tool centre) and thin
// ghost copies of the body at a few poses; a glide's also as its contact curve on the fixed
// surface.
import * as THREE from 'three';
import { Line2 } from 'three/addons/lines/Line2.js';
import { LineGeometry } from 'three/addons/lines/LineGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import type { BaselineJson, Vec3 } from '../scene/types';
import { applyPose } from './content';
import { BASELINE_COLOR } from './palette';

/** Ghost copies of the body drawn along a baseline motion. */
export const GHOST_COPIES = 6;

/** What the layer draws. */
export interface BaselineDrawing {
  baseline: BaselineJson;
  closed: boolean;
  /** Glide: the baseline's contact points on the fixed surface. */
  contactCurve?: Vec3[];
}

export class BaselineLayer {
  readonly group = new THREE.Group();
  readonly lineMaterials = [
    new LineMaterial({ color: BASELINE_COLOR, linewidth: 2.5 }),
    new LineMaterial({ color: BASELINE_COLOR, linewidth: 1.5, transparent: true, opacity: 0.85 }),
  ];
  private readonly ghost = new THREE.MeshLambertMaterial({
    color: BASELINE_COLOR,
    emissive: BASELINE_COLOR,
    emissiveIntensity: 0.25,
    transparent: true,
    opacity: 0.28,
    depthWrite: false,
  });

  constructor(scene: THREE.Scene) {
    this.group.name = 'baseline';
    scene.add(this.group);
  }

  /** Draws `d` (null: nothing); `body` is the moving body's (faint) mesh. */
  set(d: BaselineDrawing | null, body: THREE.BufferGeometry | null): void {
    this.clear();
    if (!d) return;
    const [main, thin] = this.lineMaterials;
    const line = (pts: Vec3[], material: LineMaterial, name: string) => {
      if (pts.length < 2) return;
      const flat = pts.flat();
      if (d.closed) flat.push(...pts[0]);
      const g = new LineGeometry();
      g.setPositions(flat);
      const l = new Line2(g, material);
      l.name = name;
      this.group.add(l);
    };
    const b = d.baseline;
    if (b.points) line(b.points, main, 'baseline-curve');
    if (d.contactCurve) line(d.contactCurve, main, 'baseline-contact-curve');
    if (b.poses && b.poses.length > 0) {
      line(
        b.poses.map((p) => p.t),
        thin,
        'baseline-path',
      );
      if (body) {
        const n = b.poses.length;
        const count = Math.min(GHOST_COPIES, n);
        const copies = new THREE.InstancedMesh(body, this.ghost, count);
        const o = new THREE.Object3D();
        const segments = d.closed ? n : n - 1;
        for (let k = 0; k < count; k++) {
          // Evenly along the motion, between the key poses (where the baseline passes through them it hides inside their bodies).
          const i = Math.min(n - 1, Math.floor(((k + 0.5) * segments) / count));
          applyPose(o, b.poses[i]);
          o.updateMatrix();
          copies.setMatrixAt(k, o.matrix);
        }
        copies.computeBoundingSphere();
        copies.name = 'baseline-ghosts';
        this.group.add(copies);
      }
    }
  }

  clear(): void {
    for (const c of this.group.children) {
      if (c instanceof Line2) c.geometry.dispose();
      if (c instanceof THREE.InstancedMesh) c.dispose();
    }
    this.group.clear();
  }

  /** The names of what is drawn now (the debug probe's answer). */
  drawn(): string[] {
    return this.group.children.map((c) => c.name);
  }
}

// Key labels behind a surface: the labels are HTML (crisp text, above the canvas), so the depth
// buffer cannot hide them; a ray from the eye to each label's anchor decides instead, and a
// label that a surface hides is drawn faded (class `occluded`) rather than over the surface.
import * as THREE from 'three';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';

export class LabelOcclusion {
  private readonly raycaster = new THREE.Raycaster();
  private readonly eye = new THREE.Vector3();
  private readonly at = new THREE.Vector3();
  private readonly lastCamera = new THREE.Matrix4();
  private dirty = true;

  constructor() {
    // Only whether something is in front matters, not what or where exactly.
    (this.raycaster as THREE.Raycaster & { firstHitOnly?: boolean }).firstHitOnly = true;
  }

  /** The labels or what may hide them changed: test again at the next update. */
  invalidate(): void {
    this.dirty = true;
  }

  /**
   * Marks each label whose anchor `occluders` hide from `camera`. Cheap when nothing moved: the
   * test runs again only after the camera or the scene changed. `tolerance` is the distance in
   * front of an anchor within which a hit does not count (the surface the label stands on).
   */
  update(camera: THREE.Camera, labels: CSS2DObject[], occluders: THREE.Object3D[], tolerance: number): void {
    if (!this.dirty && this.lastCamera.equals(camera.matrixWorld)) return;
    this.dirty = false;
    this.lastCamera.copy(camera.matrixWorld);
    this.eye.setFromMatrixPosition(camera.matrixWorld);
    for (const label of labels) {
      label.getWorldPosition(this.at);
      const distance = this.at.distanceTo(this.eye);
      this.raycaster.set(this.eye, this.at.sub(this.eye).normalize());
      this.raycaster.far = Math.max(0, distance - tolerance);
      const hidden = this.raycaster.far > 0 && this.raycaster.intersectObjects(occluders, true).length > 0;
      label.element.classList.toggle('occluded', hidden);
    }
  }
}

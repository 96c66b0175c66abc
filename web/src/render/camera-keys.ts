// The camera moved by keys: orbiting about the target (azimuth about the z axis, elevation
// kept off the poles) and zooming towards it, as the mouse does with OrbitControls.
import * as THREE from 'three';
import { Z_UP } from './content';

/** Keeps the view this far (radians) from looking straight down or up. */
const POLE_GAP = 0.05;

/** Turns the camera about `target`: `azimuth` about the z axis, `elevation` up (radians). */
export function orbitCamera(camera: THREE.Camera, target: THREE.Vector3, azimuth: number, elevation: number): void {
  const offset = camera.position.clone().sub(target);
  const s = new THREE.Spherical().setFromVector3(offset.clone().applyQuaternion(toYUp));
  s.theta += azimuth;
  s.phi = THREE.MathUtils.clamp(s.phi - elevation, POLE_GAP, Math.PI - POLE_GAP);
  offset.setFromSpherical(s).applyQuaternion(fromYUp);
  camera.position.copy(target).add(offset);
  camera.lookAt(target);
}

/** Moves the camera towards `target` (factor > 1) or away from it (factor < 1). */
export function zoomCamera(camera: THREE.Camera, target: THREE.Vector3, factor: number): void {
  const offset = camera.position.clone().sub(target).divideScalar(factor);
  camera.position.copy(target).add(offset);
}

// THREE.Spherical measures from the y axis; the scene's up is z.
const toYUp = new THREE.Quaternion().setFromUnitVectors(Z_UP, new THREE.Vector3(0, 1, 0));
const fromYUp = toYUp.clone().invert();

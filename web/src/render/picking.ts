// Picking: which drawn thing is under a pointer. The view holds what is drawn; these functions
// turn a client point into normalised device coordinates (of the canvas or of the inset) and
// find the nearest key marker or inset point within a few pixels, or the key body a ray meets.
import * as THREE from 'three';
import type { InsetRect } from './inset';

/** How near (CSS pixels) the pointer must come to a point to take it. */
export const PICK_PIXELS = 16;

/** Normalised device coordinates of a client point on the canvas. */
export function canvasNdc(canvas: HTMLCanvasElement, clientX: number, clientY: number): THREE.Vector2 {
  const r = canvas.getBoundingClientRect();
  return new THREE.Vector2(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
}

/** The inset's normalised coordinates of a client point, or null outside the inset's `rect`. */
export function insetNdc(canvas: HTMLCanvasElement, rect: InsetRect, clientX: number, clientY: number): THREE.Vector2 | null {
  const r = canvas.getBoundingClientRect();
  const x = (clientX - r.left - rect.left) / rect.width;
  const y = (r.bottom - clientY - rect.bottom) / rect.height;
  return x >= 0 && x <= 1 && y >= 0 && y <= 1 ? new THREE.Vector2(2 * x - 1, 2 * y - 1) : null;
}

/**
 * The key whose point in the inset (normalised coordinates) is nearest `at`, within
 * {@link PICK_PIXELS}; keys often touch at the same point of the tool: `selected` wins a tie.
 */
export function nearestInsetKey(
  points: { index: number; ndc: THREE.Vector2 }[],
  at: THREE.Vector2,
  rect: InsetRect,
  selected: number | null,
): number | null {
  let best: { index: number; d: number } | null = null;
  for (const k of points) {
    const d = Math.hypot(((k.ndc.x - at.x) / 2) * rect.width, ((k.ndc.y - at.y) / 2) * rect.height) - (k.index === selected ? 0.5 : 0);
    if (d < PICK_PIXELS && (!best || d < best.d)) best = { index: k.index, d };
  }
  return best?.index ?? null;
}

/** The key (`userData.key`) of the marker drawn nearest the client point, within {@link PICK_PIXELS}. */
export function nearestMarker(
  markers: THREE.Object3D[],
  camera: THREE.Camera,
  canvas: HTMLCanvasElement,
  clientX: number,
  clientY: number,
): number | null {
  const r = canvas.getBoundingClientRect();
  let best: { index: number; d: number } | null = null;
  for (const m of markers) {
    if (!(m instanceof THREE.Mesh)) continue;
    const s = m.position.clone().project(camera);
    const d = Math.hypot(((s.x + 1) / 2) * r.width - (clientX - r.left), ((1 - s.y) / 2) * r.height - (clientY - r.top));
    if (d < PICK_PIXELS && (!best || d < best.d)) best = { index: m.userData.key as number, d };
  }
  return best?.index ?? null;
}

/** The key (`userData.key` of the hit object or a parent) of the first body a ray meets. */
export function keyHit(ray: THREE.Raycaster, bodies: THREE.Object3D[]): number | null {
  const hit = ray.intersectObjects(bodies, true)[0];
  let o: THREE.Object3D | null = hit?.object ?? null;
  while (o && o.userData.key === undefined) o = o.parent;
  return o ? (o.userData.key as number) : null;
}

// Poses as the app animates and exports them: rotating a vector, and sampling a solved motion
// between its (dense) poses for the gliding copy. Visual interpolation only: every pose the
// solver returns is used exactly as it is.
import type { PoseJson, Quat, Vec3 } from '../scene/types';

/** `R(q) v` for a unit quaternion `q = [w, x, y, z]`. */
export function rotate(q: Quat, v: Vec3): Vec3 {
  const [w, x, y, z] = q;
  const [a, b, c] = v;
  // v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
  const t = [2 * (y * c - z * b), 2 * (z * a - x * c), 2 * (x * b - y * a)];
  return [a + w * t[0] + (y * t[2] - z * t[1]), b + w * t[1] + (z * t[0] - x * t[2]), c + w * t[2] + (x * t[1] - y * t[0])];
}

/** `R(q) x + t`. */
export function apply(p: PoseJson, x: Vec3): Vec3 {
  const r = rotate(p.q, x);
  return [r[0] + p.t[0], r[1] + p.t[1], r[2] + p.t[2]];
}

/** Spherical interpolation of unit quaternions (shorter arc). */
export function slerp(a: Quat, b: Quat, t: number): Quat {
  let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const bb = dot < 0 ? (b.map((x) => -x) as Quat) : b;
  dot = Math.abs(dot);
  if (dot > 0.9995) {
    const q = a.map((x, k) => x + (bb[k] - x) * t) as Quat;
    const n = Math.hypot(...q);
    return q.map((x) => x / n) as Quat;
  }
  const th = Math.acos(Math.min(1, dot));
  const s = Math.sin(th);
  const wa = Math.sin((1 - t) * th) / s;
  const wb = Math.sin(t * th) / s;
  return a.map((x, k) => wa * x + wb * bb[k]) as Quat;
}

/** Where parameter `s` in [0, 1] falls among `n` entries: the pair `(i, j)` and the weight of `j`. */
export function locate(n: number, s: number, closed: boolean): { i: number; j: number; f: number } {
  if (n <= 1) return { i: 0, j: 0, f: 0 };
  const segments = closed ? n : n - 1;
  const x = Math.min(1, Math.max(0, s)) * segments;
  const i = Math.min(segments - 1, Math.floor(x));
  return { i, j: (i + 1) % n, f: x - i };
}

/** The pose at parameter `s` along a motion. */
export function samplePose(poses: PoseJson[], s: number, closed: boolean): PoseJson | null {
  if (poses.length === 0) return null;
  const { i, j, f } = locate(poses.length, s, closed);
  const a = poses[i];
  const b = poses[j];
  return { q: slerp(a.q, b.q, f), t: a.t.map((x, k) => x + (b.t[k] - x) * f) as Vec3 };
}

/** The point at parameter `s` along a polyline. */
export function samplePoint(points: Vec3[], s: number, closed: boolean): Vec3 | null {
  if (points.length === 0) return null;
  const { i, j, f } = locate(points.length, s, closed);
  return points[i].map((x, k) => x + (points[j][k] - x) * f) as Vec3;
}

/** The parameter in [0, 1] of entry `i` of `n` (closed motions do not repeat the first entry). */
export function entryParameter(i: number, n: number, closed: boolean): number {
  const segments = closed ? n : n - 1;
  return segments > 0 ? i / segments : 0;
}

/** The angle of the rotation taking `a` to `b`, in radians (stable for small angles too). */
export function rotationAngle(a: Quat, b: Quat): number {
  // The relative rotation conj(a) b = (w, v): w = a.b, v = a_w b_v - b_w a_v - a_v x b_v.
  const w = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const v = [
    a[0] * b[1] - b[0] * a[1] - (a[2] * b[3] - a[3] * b[2]),
    a[0] * b[2] - b[0] * a[2] - (a[3] * b[1] - a[1] * b[3]),
    a[0] * b[3] - b[0] * a[3] - (a[1] * b[2] - a[2] * b[1]),
  ];
  return 2 * Math.atan2(Math.hypot(v[0], v[1], v[2]), Math.abs(w));
}

export function distance(a: Vec3, b: Vec3): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

//! The tool as convex solids of revolution for its distance from obstacles (docs/avoid.md): the
//! cutting end (the flat disc of radius `R` grown by the corner radius `r`: the solid the
//! corner torus and the flat bottom bound), the shank and the holder (solid cylinders), each with
//! its signed distance, gradient and Hessian in the moving frame. An obstacle keeps its distance
//! from a solid at the obstacle's point where the solid's distance is smallest: a sphere's
//! centre (the solid's distance there minus the radius), for a box the minimum over the box of
//! the solid's distance, a convex function over a box (projected Newton), so the witness is
//! unique and moves smoothly with the pose wherever the obstacle is outside the solid.

use super::tool::Tool;
use crate::kinematics::Pose;
use crate::motion::FieldPoint;
use crate::scene::Obstacle;
use nalgebra::{Matrix2, Matrix3, Point3, Vector2, Vector3};

/// One convex solid of revolution about the moving frame's `z` axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Solid {
    /// `{y : dist(y, disc) <= r}`, the disc `rho <= R` in the plane `z = 0`.
    CuttingEnd { big_r: f64, r: f64 },
    /// `rho <= radius`, `z0 <= z <= z1`.
    Cylinder {
        name: &'static str,
        radius: f64,
        z0: f64,
        z1: f64,
    },
}

/// Newton steps of a box witness at most.
const MAX_BOX_STEPS: usize = 60;

impl Solid {
    /// The solids of `tool`.
    pub(super) fn of(tool: &Tool) -> Vec<Solid> {
        let top = tool.spec.stickout - tool.r;
        let mut out = vec![
            Solid::CuttingEnd {
                big_r: tool.big_r,
                r: tool.r,
            },
            Solid::Cylinder {
                name: "shank",
                radius: tool.spec.shank_diameter / 2.0,
                z0: 0.0,
                z1: top,
            },
        ];
        if let Some((dh, lh)) = tool.spec.holder {
            out.push(Solid::Cylinder {
                name: "holder",
                radius: dh / 2.0,
                z0: top,
                z1: top + lh,
            });
        }
        out
    }

    /// The part's name in reports.
    pub(super) fn name(&self) -> &'static str {
        match self {
            Solid::CuttingEnd { .. } => "cutting end",
            Solid::Cylinder { name, .. } => name,
        }
    }

    /// A ball (centre on the axis, radius) that holds the solid.
    pub(super) fn ball(&self) -> (Vector3<f64>, f64) {
        match *self {
            Solid::CuttingEnd { big_r, r } => (Vector3::zeros(), big_r + r),
            Solid::Cylinder { radius, z0, z1, .. } => (
                Vector3::new(0.0, 0.0, (z0 + z1) / 2.0),
                ((z1 - z0) / 2.0).hypot(radius),
            ),
        }
    }

    /// The signed distance at `y` (moving frame) in the meridian half-plane `(rho, z)`: its
    /// value, gradient and Hessian there.
    fn meridian(&self, rho: f64, z: f64) -> (f64, Vector2<f64>, Matrix2<f64>) {
        let point = |d: Vector2<f64>| {
            let len = d.norm();
            let g = if len > 0.0 {
                d / len
            } else {
                Vector2::new(1.0, 0.0)
            };
            let h = if len > 0.0 {
                (Matrix2::identity() - g * g.transpose()) / len
            } else {
                Matrix2::zeros()
            };
            (len, g, h)
        };
        match *self {
            Solid::CuttingEnd { big_r, r } => {
                let (d, g, h) = if rho <= big_r {
                    (
                        z.abs(),
                        Vector2::new(0.0, if z < 0.0 { -1.0 } else { 1.0 }),
                        Matrix2::zeros(),
                    )
                } else {
                    point(Vector2::new(rho - big_r, z))
                };
                (d - r, g, h)
            }
            Solid::Cylinder { radius, z0, z1, .. } => {
                let d_rho = rho - radius;
                let (d_z, sign) = if z0 - z > z - z1 {
                    (z0 - z, -1.0)
                } else {
                    (z - z1, 1.0)
                };
                match (d_rho > 0.0, d_z > 0.0) {
                    (true, true) => {
                        let (d, g, h) = point(Vector2::new(d_rho, d_z));
                        let flip = Matrix2::new(1.0, 0.0, 0.0, sign);
                        (d, flip * g, flip * h * flip)
                    }
                    (true, false) => (d_rho, Vector2::new(1.0, 0.0), Matrix2::zeros()),
                    (false, true) => (d_z, Vector2::new(0.0, sign), Matrix2::zeros()),
                    (false, false) => inside(&[
                        (radius - rho, Vector2::new(-1.0, 0.0)),
                        (z - z0, Vector2::new(0.0, 1.0)),
                        (z1 - z, Vector2::new(0.0, -1.0)),
                    ]),
                }
            }
        }
    }

    /// The signed distance field of the solid at `y` (moving frame).
    pub(super) fn distance(&self, y: &Vector3<f64>) -> FieldPoint {
        let rho = y.x.hypot(y.y);
        let (d, g, h) = self.meridian(rho, y.z);
        let radial = if rho > 0.0 {
            Vector3::new(y.x / rho, y.y / rho, 0.0)
        } else {
            Vector3::x()
        };
        let axis = Vector3::z();
        let basis = nalgebra::SMatrix::<f64, 3, 2>::from_columns(&[radial, axis]);
        let mut hessian = basis * h * basis.transpose();
        // The circles of latitude: the distance grows along the radius, which turns round the axis.
        if rho > 1e-12 {
            let round =
                Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 0.0)) - radial * radial.transpose();
            hessian += (g.x / rho) * round;
        }
        FieldPoint {
            value: d,
            normal: g.x * radial + g.y * axis,
            hessian,
        }
    }

    /// The solid's distance at `x` (fixed frame), the solid at `pose`: the field turned into the
    /// fixed frame.
    pub(super) fn distance_at(&self, pose: &Pose, x: &Vector3<f64>) -> FieldPoint {
        let y = pose.inverse() * Point3::from(*x);
        let f = self.distance(&y.coords);
        let r = pose.rotation.to_rotation_matrix().into_inner();
        FieldPoint {
            value: f.value,
            normal: r * f.normal,
            hessian: r * f.hessian * r.transpose(),
        }
    }
}

/// Exponent of the power mean that measures the depth inside a cylinder.
const INSIDE_MEAN: f64 = -8.0;

/// Inside a cylinder: minus the power mean `M = (sum t_i^p)^(1/p)`, `p` = [`INSIDE_MEAN`], of
/// the depths `t_i > 0` below its side and its two ends (affine in `(rho, z)`, with gradients
/// `dt_i`): at most the least depth, equal to it where one face is much nearer than the others,
/// 0 on the surface with the outside distance's gradient there, smooth and convex inside (the
/// least depth is not smooth where two faces are equally near, and a box's deepest point is
/// often there).
fn inside(t: &[(f64, Vector2<f64>)]) -> (f64, Vector2<f64>, Matrix2<f64>) {
    let p = INSIDE_MEAN;
    let least = t.iter().map(|x| x.0).fold(f64::INFINITY, f64::min);
    // Scaled by the least depth, so that no power overflows.
    let r: Vec<f64> = t.iter().map(|x| x.0 / least).collect();
    let sum: f64 = r.iter().map(|x| x.powf(p)).sum();
    let m = least * sum.powf(1.0 / p);
    // dM/dt_i = (t_i / M)^(p - 1), d2M/dt_i dt_j = (1 - p) / M (t_i/M)^(p-1) (t_j/M)^(p-1) +
    // delta_ij (p - 1) / M (t_i/M)^(p-2).
    let q: Vec<f64> = t.iter().map(|x| x.0 / m).collect();
    let mut g = Vector2::zeros();
    let mut h = Matrix2::zeros();
    for (i, (_, di)) in t.iter().enumerate() {
        let wi = q[i].powf(p - 1.0);
        g += wi * di;
        h += ((p - 1.0) / m * q[i].powf(p - 2.0)) * di * di.transpose();
        for (j, (_, dj)) in t.iter().enumerate() {
            h += ((1.0 - p) / m * wi * q[j].powf(p - 1.0)) * di * dj.transpose();
        }
    }
    (-m, -g, -h)
}

/// The point of `obstacle` where `solid` (at `pose`) is nearest (or deepest), from `start`, and
/// the solid's field there, with which coordinates of the point are free (off the box's
/// bounds, or held at one by the gradient).
pub(super) fn obstacle_witness(
    obstacle: &Obstacle,
    solid: &Solid,
    pose: &Pose,
    start: Vector3<f64>,
) -> (Vector3<f64>, FieldPoint, [bool; 3]) {
    match *obstacle {
        Obstacle::Sphere { center, radius } => {
            let mut f = solid.distance_at(pose, &center.coords);
            f.value -= radius;
            (center.coords, f, [false; 3])
        }
        Obstacle::Box { min, max } => {
            let clamp = |y: Vector3<f64>| Vector3::from_fn(|i, _| y[i].clamp(min[i], max[i]));
            let mut y = clamp(start);
            let mut f = solid.distance_at(pose, &y);
            let free = |y: &Vector3<f64>, g: &Vector3<f64>| {
                [0, 1, 2]
                    .map(|i| !((y[i] <= min[i] && g[i] > 0.0) || (y[i] >= max[i] && g[i] < 0.0)))
            };
            for _ in 0..MAX_BOX_STEPS {
                let fr = free(&y, &f.normal);
                let mask = Vector3::from_fn(|i, _| f64::from(u8::from(fr[i])));
                let g = f.normal.component_mul(&mask);
                if g.norm() == 0.0 {
                    break;
                }
                let mut h = f.hessian;
                for i in 0..3 {
                    if !fr[i] {
                        for j in 0..3 {
                            h[(i, j)] = f64::from(u8::from(i == j));
                            h[(j, i)] = f64::from(u8::from(i == j));
                        }
                    }
                }
                // Levenberg-Marquardt: where the field is flat along a free direction (a
                // cylinder's side is flat along its axis and across it), the step there is the
                // gradient's, at most the box's size long.
                let span = (max.coords - min.coords).norm().max(f64::MIN_POSITIVE);
                let damping = g.norm() / span;
                let step = match (h + Matrix3::identity() * damping).cholesky() {
                    Some(c) => -c.solve(&g),
                    None => -g * span,
                }
                .component_mul(&mask);
                // Converged where it is (the witness of a pose that moved little): no trial.
                if step.norm() <= 1e-13 * (1.0 + y.norm()) {
                    break;
                }
                let mut scale = 1.0;
                let mut moved = None;
                for _ in 0..40 {
                    let next = clamp(y + scale * step);
                    let fn_ = solid.distance_at(pose, &next);
                    if fn_.value <= f.value + 1e-4 * f.normal.dot(&(next - y)) {
                        moved = Some((next, fn_));
                        break;
                    }
                    scale /= 2.0;
                }
                let Some((next, fn_)) = moved else { break };
                let len = (next - y).norm();
                (y, f) = (next, fn_);
                if len <= 1e-13 * (1.0 + y.norm()) {
                    break;
                }
            }
            let fr = free(&y, &f.normal);
            (y, f, fr)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Translation3, UnitQuaternion};

    fn numeric(s: &Solid, y: &Vector3<f64>) -> (Vector3<f64>, Matrix3<f64>) {
        let h = 1e-6;
        let e = |i: usize| Vector3::from_fn(|k, _| if k == i { h } else { 0.0 });
        let g = Vector3::from_fn(|i, _| {
            (s.distance(&(y + e(i))).value - s.distance(&(y - e(i))).value) / (2.0 * h)
        });
        let mut m = Matrix3::zeros();
        for i in 0..3 {
            m.set_column(
                i,
                &((s.distance(&(y + e(i))).normal - s.distance(&(y - e(i))).normal) / (2.0 * h)),
            );
        }
        (g, m)
    }

    #[test]
    fn solid_fields_match_finite_differences_and_known_values() {
        let end = Solid::CuttingEnd { big_r: 0.3, r: 0.1 };
        let shank = Solid::Cylinder {
            name: "shank",
            radius: 0.25,
            z0: 0.0,
            z1: 2.0,
        };
        for (s, y) in [
            (end, Vector3::new(0.5, 0.2, 0.3)),
            (end, Vector3::new(0.1, -0.1, -0.4)),
            (end, Vector3::new(0.32, 0.05, 0.02)),
            (shank, Vector3::new(0.4, 0.3, 1.0)),
            (shank, Vector3::new(0.4, 0.3, 2.5)),
            (shank, Vector3::new(0.05, 0.1, -0.3)),
            (shank, Vector3::new(0.1, 0.05, 1.9)),
        ] {
            let f = s.distance(&y);
            let (g, h) = numeric(&s, &y);
            assert!(
                (f.normal - g).norm() < 1e-6,
                "{s:?} {y}: {} vs {g}",
                f.normal
            );
            assert!(
                (f.hessian - h).norm() < 1e-4,
                "{s:?} {y}: {} vs {h}",
                f.hessian
            );
        }
        assert!((end.distance(&Vector3::new(0.0, 0.0, -0.3)).value - 0.2).abs() < 1e-15);
        assert!((end.distance(&Vector3::new(0.6, 0.0, 0.0)).value - 0.2).abs() < 1e-15);
        assert!((shank.distance(&Vector3::new(0.0, 0.5, 1.0)).value - 0.25).abs() < 1e-15);
        // Inside, near the side only: about minus the depth below it.
        assert!((shank.distance(&Vector3::new(0.0, 0.2, 1.0)).value + 0.05).abs() < 1e-9);
    }

    /// A box beside a tilted shank: the witness is the box's point nearest to the cylinder,
    /// found against a dense sampling of the box.
    #[test]
    fn a_box_witness_is_the_nearest_point_of_the_box() {
        let shank = Solid::Cylinder {
            name: "shank",
            radius: 0.25,
            z0: 0.0,
            z1: 2.0,
        };
        let pose = Pose::from_parts(
            Translation3::new(0.1, -0.2, 0.3),
            UnitQuaternion::from_euler_angles(0.4, -0.3, 0.2),
        );
        let b = Obstacle::Box {
            min: Point3::new(0.5, -0.5, 0.4),
            max: Point3::new(1.1, 0.3, 1.5),
        };
        let (y, f, _) = obstacle_witness(&b, &shank, &pose, Vector3::new(1.1, 0.3, 1.5));
        let mut best = f64::INFINITY;
        let n = 40;
        for i in 0..=n {
            for j in 0..=n {
                for k in 0..=n {
                    let t = |a: usize| a as f64 / n as f64;
                    let x = Vector3::new(0.5 + 0.6 * t(i), -0.5 + 0.8 * t(j), 0.4 + 1.1 * t(k));
                    best = best.min(shank.distance_at(&pose, &x).value);
                }
            }
        }
        assert!(
            f.value <= best + 1e-12 && f.value > best - 0.02,
            "{} vs {best}",
            f.value
        );
        assert!((shank.distance_at(&pose, &y).value - f.value).abs() < 1e-15);
    }
}

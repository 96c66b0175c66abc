//! Position optimisation (paper Sect. 4.3): velocity fields `(c_i, cbar_i)` of the inserted
//! poses minimise F_2 of eq. (18) over all feature points at once (a block-banded solve,
//! eqs. 19-24), then each pose moves by the helical motion of its field (eqs. 10, 25-27).
//! The twists may be restricted to a subspace per pose (`basis`): the whole space for
//! Alg. 2, rotations about the contact normal (eq. 36) or the gliding constraint (eq. 44)
//! for Alg. 3.

use super::Homologous;
use crate::kinematics::{helical_displacement, Pose, Twist};
use crate::linalg::NotPositiveDefinite;
use crate::variational::Sequences;
use nalgebra::{Matrix3, SMatrix, Translation3, Vector3, Vector6};

/// Relative Levenberg-Marquardt damping of every step's system. It does not move the fixed
/// point (the gradient vanishes there) and keeps flat directions from drifting.
pub const DAMPING: f64 = 1e-12;

/// `(c, cbar)` stacked as a 6-vector.
pub type TwistVector = Vector6<f64>;

/// The 3 x 6 Jacobian of `v(q) = cbar + c x q` with respect to `(c, cbar)`.
fn velocity_jacobian(q: &Vector3<f64>) -> SMatrix<f64, 3, 6> {
    let mut j = SMatrix::<f64, 3, 6>::zeros();
    j.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(-q.cross_matrix()));
    j.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&Matrix3::identity());
    j
}

/// How each optimisation step computes its twists.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Step {
    /// The paper's step: minimise the linearised F_2 of eq. (18) (Gauss-Newton). Converges
    /// linearly, slowly when the poses are far apart.
    GaussNewton,
    /// The same system plus the curvature of the helical motions (second-order terms, block
    /// diagonal): Newton's method on the same F_2, converging quadratically to the same
    /// stationary point. Falls back to the Gauss-Newton step where that system is not positive
    /// definite.
    #[default]
    Newton,
}

/// The Hessian in `xi = (c, cbar)` of `g . exp(xi) q` at `xi = 0`, i.e. of `g . (xi^2 q) / 2`
/// with `xi^2 q = c x (c x q) + c x cbar` (the helical displacement agrees with `exp` to
/// second order).
fn curvature(q: &Vector3<f64>, g: &Vector3<f64>) -> SMatrix<f64, 6, 6> {
    let mut h = SMatrix::<f64, 6, 6>::zeros();
    let cc = g * q.transpose() + q * g.transpose() - 2.0 * g.dot(q) * Matrix3::identity();
    let gx = g.cross_matrix();
    h.fixed_view_mut::<3, 3>(0, 0).copy_from(&(0.5 * cc));
    h.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-0.5 * gx));
    h.fixed_view_mut::<3, 3>(3, 0).copy_from(&(0.5 * gx));
    h
}

/// A further curvature term of a retraction: for inserted pose `i` and the pull `g` of a
/// feature point (see `Sequences::newton_equations`), the Hessian in `(c, cbar)` of `g . d(xi)`
/// for the part `d` of the displacement beyond the helical motion (glide: the translation that
/// restores contact).
pub type ExtraCurvature<'a> = &'a dyn Fn(usize, &Vector3<f64>) -> Option<SMatrix<f64, 6, 6>>;

/// The twists `basis(i) x_i` of the inserted poses `new` (between the fixed `old` poses) that
/// minimise F_2 to second order (`Step::Newton`) or its linearisation (`Step::GaussNewton`).
pub fn solve_twists<const D: usize>(
    body: &Homologous,
    old: &[Pose],
    new: &[Pose],
    closed: bool,
    step: Step,
    basis: impl Fn(usize) -> SMatrix<f64, 6, D>,
    extra: Option<ExtraCurvature>,
) -> Result<Vec<TwistVector>, NotPositiveDefinite> {
    let k = body.k();
    let old_pts = body.points(old);
    let new_pts = body.points(new);
    let bases: Vec<_> = (0..new.len()).map(basis).collect();
    let seq = Sequences {
        k,
        weights: &body.features.weights,
        old: &old_pts,
        new: &new_pts,
        closed,
    };
    let jac = |i: usize, j: usize| velocity_jacobian(&new_pts[i * k + j]) * bases[i];
    let newton = match step {
        Step::Newton => {
            let mut sys = seq.newton_equations::<D>(jac, |i, j, g| {
                let mut h = curvature(&new_pts[i * k + j], g);
                if let Some(more) = extra.and_then(|e| e(i, g)) {
                    h += more;
                }
                Some(bases[i].transpose() * h * bases[i])
            });
            sys.damp(DAMPING);
            sys.solve().ok()
        }
        Step::GaussNewton => None,
    };
    let x = match newton {
        Some(x) => x,
        None => {
            let mut sys = seq.normal_equations::<D>(jac);
            sys.damp(DAMPING);
            sys.solve()?
        }
    };
    Ok(bases.iter().zip(&x).map(|(b, x)| b * x).collect())
}

/// Moves each pose by the helical motion of `scale` times its twist (eqs. 25-27), the twists
/// given in the working frame of `body`.
pub fn apply_twists(body: &Homologous, poses: &mut [Pose], twists: &[TwistVector], scale: f64) {
    let to_world = Translation3::from(body.origin);
    for (pose, t) in poses.iter_mut().zip(twists) {
        let t = t * scale;
        let local = Twist {
            c: t.fixed_rows::<3>(0).into(),
            cbar: t.fixed_rows::<3>(3).into(),
        };
        *pose = to_world * helical_displacement(&local) * to_world.inverse() * *pose;
    }
}

/// F_2 of the refined sequence (old poses and inserted ones) on the feature points.
pub fn refined_energy(body: &Homologous, old: &[Pose], new: &[Pose], closed: bool) -> f64 {
    let (o, n) = (body.points(old), body.points(new));
    Sequences {
        k: body.k(),
        weights: &body.features.weights,
        old: &o,
        new: &n,
        closed,
    }
    .energy()
}

/// Halvings of the step tried before giving up on decreasing F_2.
pub const MAX_STEP_HALVINGS: usize = 12;

/// Backtracking: the largest of `1, 1/2, 1/4, ...` at which `trial(scale)` (the energy after the
/// scaled step, `None` if the step cannot be taken) does not exceed `e0`. `None` when no scale
/// decreases the energy: the poses are at a minimum to working precision.
pub fn backtrack(e0: f64, mut trial: impl FnMut(f64) -> Option<f64>) -> Option<f64> {
    let allowed = e0 + 1e-13 * e0.abs();
    let mut scale = 1.0;
    for _ in 0..=MAX_STEP_HALVINGS {
        if trial(scale).is_some_and(|e| e <= allowed) {
            return Some(scale);
        }
        scale /= 2.0;
    }
    None
}

/// One optimisation step of Alg. 2: twists of the inserted poses `new` minimising F_2, taken
/// in full where that lowers F_2 (always near the minimum), else shortened until it does.
/// Returns whether a step was taken.
pub fn optimisation_step<const D: usize>(
    body: &Homologous,
    old: &[Pose],
    new: &mut [Pose],
    closed: bool,
    step: Step,
    basis: impl Fn(usize) -> SMatrix<f64, 6, D>,
) -> Result<bool, NotPositiveDefinite> {
    let twists = solve_twists(body, old, new, closed, step, basis, None)?;
    let base = new.to_vec();
    let e0 = refined_energy(body, old, &base, closed);
    let accepted = backtrack(e0, |scale| {
        new.copy_from_slice(&base);
        apply_twists(body, new, &twists, scale);
        Some(refined_energy(body, old, new, closed))
    });
    match accepted {
        Some(scale) => {
            new.copy_from_slice(&base);
            apply_twists(body, new, &twists, scale);
            Ok(true)
        }
        None => {
            new.copy_from_slice(&base);
            Ok(false)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::FeatureSet;
    use nalgebra::{Isometry3, Point3, UnitQuaternion};

    /// The Jacobian reproduces the velocity field.
    /// The curvature term is the second derivative of the helical displacement.
    #[test]
    fn curvature_matches_finite_differences_of_the_displacement() {
        let q = Vector3::new(0.4, -0.8, 1.3);
        let g = Vector3::new(0.7, 0.2, -0.5);
        let phi = |x: &TwistVector| {
            let tw = Twist {
                c: x.fixed_rows::<3>(0).into(),
                cbar: x.fixed_rows::<3>(3).into(),
            };
            // exp(xi) q through the screw flow: alpha = |c| (not arctan), so scale the twist.
            let w = tw.c.norm();
            let s = if w > 0.0 { w / w.atan() } else { 1.0 };
            let scaled = Twist {
                c: tw.c * s,
                cbar: tw.cbar * s,
            };
            g.dot(&(helical_displacement(&scaled) * nalgebra::Point3::from(q)).coords)
        };
        let h = 1e-4;
        let hess = curvature(&q, &g);
        for a in 0..6 {
            for b in 0..6 {
                let e =
                    |i: usize, s: f64| TwistVector::from_fn(|r, _| if r == i { s } else { 0.0 });
                let x = e(a, h) + e(b, h);
                let y = e(a, h) - e(b, h);
                let fd = (phi(&x) - phi(&y) - phi(&(-y)) + phi(&(-x))) / (4.0 * h * h);
                assert!(
                    (fd - hess[(a, b)]).abs() < 1e-5,
                    "({a}, {b}): {fd} vs {}",
                    hess[(a, b)]
                );
            }
        }
    }

    #[test]
    fn jacobian_is_the_velocity_field() {
        let q = Vector3::new(0.3, -1.0, 2.0);
        let t = TwistVector::new(0.1, 0.2, -0.3, 1.0, 0.5, -0.2);
        let tw = Twist {
            c: t.fixed_rows::<3>(0).into(),
            cbar: t.fixed_rows::<3>(3).into(),
        };
        assert!((velocity_jacobian(&q) * t - tw.velocity(&q)).norm() < 1e-15);
    }

    /// For pure translations the optimum is reached in one step (up to the damping): the
    /// inserted barycentres are the subdivided ones and no rotation appears.
    #[test]
    fn translations_are_optimal_after_one_step() {
        let f = FeatureSet::uniform(&[
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
            Point3::new(0.0, 0.0, 1.0),
            Point3::new(0.5, 0.5, 0.5),
        ]);
        let at = |t: f64| {
            Isometry3::from_parts(
                Translation3::new(t, t * t, (2.0 * t).sin()),
                UnitQuaternion::identity(),
            )
        };
        let old: Vec<_> = (0..5).map(|i| at(i as f64)).collect();
        let mut new: Vec<_> = (0..4).map(|i| at(i as f64 + 0.3)).collect();
        let body = Homologous::centred(&f, &old);
        optimisation_step::<6>(&body, &old, &mut new, false, Step::GaussNewton, |_| {
            SMatrix::<f64, 6, 6>::identity()
        })
        .unwrap();
        let s = f.barycentre();
        let centres: Vec<_> = old.iter().map(|p| (p * s).coords).collect();
        let expected = crate::motion::subdivide_points(&centres, false).unwrap();
        for (p, e) in new.iter().zip(&expected) {
            assert!(p.rotation.angle() < 1e-8, "angle {}", p.rotation.angle());
            assert!(
                ((p * s).coords - e).norm() < 1e-8,
                "{} vs {}",
                (p * s).coords,
                e
            );
        }
    }
}

//! Position optimisation (paper Sect. 4.3): velocity fields `(c_i, cbar_i)` of the inserted
//! poses minimise F_2 of eq. (18) over all feature points at once (a block-banded solve,
//! eqs. 19-24), then each pose moves by the helical motion of its field (eqs. 10, 25-27).
//! The twists may be restricted to a subspace per pose (`basis`): the whole space for
//! Alg. 2, rotations about the contact normal (eq. 36) or the gliding constraint (eq. 44)
//! for Alg. 3.

use super::Homologous;
use crate::kinematics::{helical_displacement, Pose, Twist};
use crate::linalg::{BlockTridiagonal, NotPositiveDefinite};
use nalgebra::{Matrix3, SMatrix, Translation3, Vector3, Vector6};

/// Relative Levenberg-Marquardt damping of every step's system. It does not move the fixed
/// point (the gradient vanishes there) and keeps flat directions from drifting.
pub const DAMPING: f64 = 1e-12;

/// `(c, cbar)` stacked as a 6-vector.
pub type TwistVector = Vector6<f64>;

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

/// A further curvature term of a retraction: for inserted pose `i` and the pull `g` of a
/// feature point (see `Sequences::newton_equations`), the Hessian in `(c, cbar)` of `g . d(xi)`
/// for the part `d` of the displacement beyond the helical motion (glide: the translation that
/// restores contact).
pub type ExtraCurvature<'a> = &'a dyn Fn(usize, &Vector3<f64>) -> Option<SMatrix<f64, 6, 6>>;

/// Weighted sums over the feature points of one inserted pose, or of two neighbouring ones
/// (`a_j`, `b_j`): `sum w b_j a_j^T`, `sum w a_j`, `sum w b_j` and `sum w`.
///
/// The Gauss-Newton blocks `sum_j w J(a_j)^T J(b_j)` of the rigid velocity fields depend on
/// the points only through these sums (the paper's Prop. 8 in another guise), so each block is
/// assembled once per pose from them instead of as a 6 x 6 product per feature point.
#[derive(Clone, Copy)]
struct PairSums {
    ba: Matrix3<f64>,
    a: Vector3<f64>,
    b: Vector3<f64>,
    w: f64,
}

impl PairSums {
    const ZERO: PairSums = PairSums {
        ba: Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        a: Vector3::new(0.0, 0.0, 0.0),
        b: Vector3::new(0.0, 0.0, 0.0),
        w: 0.0,
    };

    #[inline]
    fn add(&mut self, w: f64, a: &Vector3<f64>, b: &Vector3<f64>) {
        self.ba += (w * b) * a.transpose();
        self.a += w * a;
        self.b += w * b;
        self.w += w;
    }

    /// `sum_j w J(a_j)^T J(b_j)` with `J(q) = [-[q]x, I]`: with `-[a]x [b]x = (a . b) I - b a^T`
    /// it is `[[tr(BA) I - BA, [sum w a]x], [-[sum w b]x, (sum w) I]]`.
    fn block(&self) -> SMatrix<f64, 6, 6> {
        let mut m = SMatrix::<f64, 6, 6>::zeros();
        m.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::from_diagonal_element(self.ba.trace()) - self.ba));
        m.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&self.a.cross_matrix());
        m.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&(-self.b.cross_matrix()));
        m.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&Matrix3::from_diagonal_element(self.w));
        m
    }
}

/// `J(q)^T r` for `J(q) = [-[q]x, I]`: `(q x r, r)`.
#[inline]
fn velocity_gradient(q: &Vector3<f64>, r: &Vector3<f64>) -> TwistVector {
    let c = q.cross(r);
    TwistVector::new(c.x, c.y, c.z, r.x, r.y, r.z)
}

/// The sum over feature points `j` of the Hessians in `xi = (c, cbar)` of `g_j . exp(xi) q_j`
/// at `xi = 0`, i.e. of `g_j . (xi^2 q_j) / 2` with `xi^2 q = c x (c x q) + c x cbar` (the
/// helical displacement agrees with `exp` to second order), from `G = sum g_j q_j^T` and
/// `sum g_j`.
fn summed_curvature(gq: &Matrix3<f64>, g: &Vector3<f64>) -> SMatrix<f64, 6, 6> {
    let mut h = SMatrix::<f64, 6, 6>::zeros();
    let gx = g.cross_matrix();
    h.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(0.5 * (gq + gq.transpose()) - Matrix3::from_diagonal_element(gq.trace())));
    h.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-0.5 * gx));
    h.fixed_view_mut::<3, 3>(3, 0).copy_from(&(0.5 * gx));
    h
}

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
    let old_pts = body.points(old);
    let new_pts = body.points(new);
    twists_at(body, &old_pts, &new_pts, closed, step, basis, extra)
}

/// [`solve_twists`] on the homologous points `old_pts`, `new_pts` of the poses.
///
/// The system is that of `Sequences::newton_equations` with the Jacobian `J(q) basis(i)` per
/// feature point, assembled pose by pose: the residuals a pose is in are summed over its feature
/// points in the full twist space first (the sums of [`PairSums`], the curvature from
/// `sum g q^T`) and only then reduced to the basis, one 6 x 6 block per pose and per neighbouring
/// pair instead of one per feature point and residual, with no per-point arrays.
fn twists_at<const D: usize>(
    body: &Homologous,
    old_pts: &[Vector3<f64>],
    new_pts: &[Vector3<f64>],
    closed: bool,
    step: Step,
    basis: impl Fn(usize) -> SMatrix<f64, 6, D>,
    extra: Option<ExtraCurvature>,
) -> Result<Vec<TwistVector>, NotPositiveDefinite> {
    let k = body.k();
    let n = new_pts.len() / k;
    let n_old = old_pts.len() / k;
    if n == 0 {
        return Ok(Vec::new());
    }
    // The whole twist space (Alg. 2) needs no reduction and no stored bases.
    let whole = D == 6 && (0..n).all(|i| basis(i) == SMatrix::<f64, 6, D>::identity());
    let bases: Vec<_> = if whole {
        Vec::new()
    } else {
        (0..n).map(&basis).collect()
    };
    let reduce = |a: usize, m: &SMatrix<f64, 6, 6>, b: usize| -> SMatrix<f64, D, D> {
        if whole {
            m.fixed_view::<D, D>(0, 0).into_owned()
        } else {
            bases[a].transpose() * m * bases[b]
        }
    };
    // Built by pushing, pose by pose (no zero-filled blocks first): pose i's coupling with
    // i - 1 is upper[i - 1]; pose 0's, when closed, the wrap upper[n - 1], pushed last.
    let system = |newton: bool| {
        let mut diag = Vec::with_capacity(n);
        let mut rhs = Vec::with_capacity(n);
        let mut upper = Vec::with_capacity(n);
        let mut wrap = None;
        assemble(body, old_pts, new_pts, closed, n_old, |i, blocks| {
            let mut h = blocks.gauss_newton;
            if newton {
                h += blocks.curvature;
                if let Some(e) = extra {
                    for g in &blocks.pull {
                        if let Some(more) = e(i, g) {
                            h += more;
                        }
                    }
                }
            }
            diag.push(reduce(i, &h, i));
            rhs.push(if whole {
                blocks.gradient.fixed_rows::<D>(0).into_owned()
            } else {
                bases[i].transpose() * blocks.gradient
            });
            if let Some((a, c)) = blocks.coupling {
                let block = reduce(a, &c, i);
                if i == 0 {
                    wrap = Some(block);
                } else {
                    upper.push(block);
                }
            }
        });
        upper.extend(wrap);
        let mut sys = BlockTridiagonal {
            diag,
            upper,
            rhs,
            cyclic: closed,
        };
        sys.damp(DAMPING);
        sys
    };
    let newton = match step {
        Step::Newton => system(true).into_solution().ok(),
        Step::GaussNewton => None,
    };
    let x = match newton {
        Some(x) => x,
        None => system(false).into_solution()?,
    };
    Ok(if whole {
        x.iter()
            .map(|x| TwistVector::from_fn(|r, _| if r < D { x[r] } else { 0.0 }))
            .collect()
    } else {
        bases.iter().zip(&x).map(|(b, x)| b * x).collect()
    })
}

/// The parts of the step's system that one inserted pose contributes, in the full twist space.
struct PoseBlocks {
    /// Its Gauss-Newton diagonal block.
    gauss_newton: SMatrix<f64, 6, 6>,
    /// The curvature of the helical motions at its feature points.
    curvature: SMatrix<f64, 6, 6>,
    /// Its right-hand side.
    gradient: TwistVector,
    /// The pull of each feature point: the weighted sum of the residuals it is in, with their
    /// stencil coefficients (see `Sequences::newton_equations`).
    pull: Vec<Vector3<f64>>,
    /// The coupling block `(a, i)` with the previous inserted pose `a`, where there is one.
    coupling: Option<(usize, SMatrix<f64, 6, 6>)>,
}

/// Calls `f(i, blocks)` for every inserted pose `i`: the sums over the second differences it
/// is in (`r = f_i + f_{i+1} - 2 q_i` centred at it, `r = q_a - 2 f_m + q_b` at its old
/// neighbours) and over the feature points.
fn assemble(
    body: &Homologous,
    old_pts: &[Vector3<f64>],
    new_pts: &[Vector3<f64>],
    closed: bool,
    n_old: usize,
    mut f: impl FnMut(usize, &PoseBlocks),
) {
    let k = body.k();
    let weights = &body.features.weights;
    let n = new_pts.len() / k;
    let old_at = |i: usize| &old_pts[i * k..i * k + k];
    let new_at = |i: usize| &new_pts[i * k..i * k + k];
    // The second difference centred at old entry m, between inserted a and b, exists for every
    // m when closed and for 1 <= m <= n_old - 2 when open.
    let centred_at_old = |m: usize| closed || (m >= 1 && m + 1 < n_old);
    let mut blocks = PoseBlocks {
        gauss_newton: SMatrix::zeros(),
        curvature: SMatrix::zeros(),
        gradient: TwistVector::zeros(),
        pull: vec![Vector3::zeros(); k],
        coupling: None,
    };
    for i in 0..n {
        let q = new_at(i);
        let next = if i + 1 == n_old { 0 } else { i + 1 };
        let (f0, f1) = (old_at(i), old_at(next));
        let left = centred_at_old(i).then(|| (old_at(i), new_at((i + n - 1) % n)));
        let right = centred_at_old(next).then(|| (old_at(next), new_at(next)));
        let coefficient =
            4.0 + f64::from(u8::from(left.is_some())) + f64::from(u8::from(right.is_some()));
        let mut diag = PairSums::ZERO;
        let mut pair = PairSums::ZERO;
        let mut gradient = TwistVector::zeros();
        let mut gq = Matrix3::zeros();
        let mut gs = Vector3::zeros();
        for j in 0..k {
            let w = weights[j];
            // e = w (2 r_centre - r_left - r_right); the pull is -e, the gradient J^T e.
            let mut e = 2.0 * (f0[j] + f1[j] - 2.0 * q[j]);
            if let Some((fm, qa)) = left {
                e -= qa[j] - 2.0 * fm[j] + q[j];
                pair.add(w, &qa[j], &q[j]);
            }
            if let Some((fm, qb)) = right {
                e -= q[j] - 2.0 * fm[j] + qb[j];
            }
            e *= w;
            diag.add(coefficient * w, &q[j], &q[j]);
            gradient += velocity_gradient(&q[j], &e);
            let g = -e;
            gq += g * q[j].transpose();
            gs += g;
            blocks.pull[j] = g;
        }
        blocks.gauss_newton = diag.block();
        blocks.curvature = summed_curvature(&gq, &gs);
        blocks.gradient = gradient;
        blocks.coupling = left.map(|_| ((i + n - 1) % n, pair.block()));
        f(i, &blocks);
    }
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

/// A pose as rotation matrix and translation, the form the energies' closed form reads.
pub type Frame = (Matrix3<f64>, Vector3<f64>);

/// The [`Frame`] of a pose.
#[inline]
pub fn frame(p: &Pose) -> Frame {
    (
        p.rotation.to_rotation_matrix().into_inner(),
        p.translation.vector,
    )
}

/// The affine map `x -> (R_0 - 2 R_1 + R_2) x + (t_0 - 2 t_1 + t_2)` taking a body point to the
/// second difference of its positions in three poses.
#[inline]
pub fn second_difference(p0: &Frame, p1: &Frame, p2: &Frame) -> Frame {
    (p0.0 - 2.0 * p1.0 + p2.0, p0.1 - 2.0 * p1.1 + p2.1)
}

/// F_2 of the refined sequence (old poses and inserted ones) on the feature points, in closed
/// form in the poses (see [`crate::motion::Moments`]).
pub fn refined_energy(body: &Homologous, old: &[Pose], new: &[Pose], closed: bool) -> f64 {
    let old: Vec<_> = old.iter().map(frame).collect();
    energy_with_old_frames(body, &old, new, closed)
}

/// [`refined_energy`] with the old poses' frames given (they stay as they are over a whole
/// optimisation step). The inserted poses' frames are formed one at a time, each once: the
/// residual centred at inserted pose `i` and the one centred at old pose `i` (between inserted
/// `i - 1` and `i`) are summed together.
fn energy_with_old_frames(body: &Homologous, old: &[Frame], new: &[Pose], closed: bool) -> f64 {
    let (n, n_old) = (new.len(), old.len());
    if n == 0 {
        return 0.0;
    }
    let m = &body.moments;
    let mut e = 0.0;
    let mut prev = frame(&new[n - 1]);
    for (i, p) in new.iter().enumerate() {
        let cur = frame(p);
        let (a, b) = second_difference(&old[i], &cur, &old[(i + 1) % n_old]);
        e += m.squared_sum(&a, &b);
        // Open, the first old pose has no second difference centred at it.
        if closed || i >= 1 {
            let (a, b) = second_difference(&prev, &old[i], &cur);
            e += m.squared_sum(&a, &b);
        }
        prev = cur;
    }
    e
}

/// Halvings of the step tried before giving up on decreasing F_2.
pub const MAX_STEP_HALVINGS: usize = 12;

/// Backtracking: the largest of `1, 1/2, 1/4, ...` at which `trial(scale)` (the energy after the
/// scaled step, `None` if the step cannot be taken) does not exceed `e0`. `None` when no scale
/// decreases the energy: the poses are at a minimum to working precision. The last call of
/// `trial` is at the returned scale, so whatever it left behind is the accepted step.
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
    let old: Vec<_> = old.iter().map(frame).collect();
    let e0 = energy_with_old_frames(body, &old, &base, closed);
    let accepted = backtrack(e0, |scale| {
        new.copy_from_slice(&base);
        apply_twists(body, new, &twists, scale);
        Some(energy_with_old_frames(body, &old, new, closed))
    });
    if accepted.is_none() {
        new.copy_from_slice(&base);
    }
    Ok(accepted.is_some())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::FeatureSet;
    use nalgebra::{Isometry3, Point3, UnitQuaternion};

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

    /// The 3 x 6 Jacobian of `v(q) = cbar + c x q` with respect to `(c, cbar)`.
    fn velocity_jacobian(q: &Vector3<f64>) -> SMatrix<f64, 3, 6> {
        let mut j = SMatrix::<f64, 3, 6>::zeros();
        j.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(-q.cross_matrix()));
        j.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&Matrix3::identity());
        j
    }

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

    /// The summed blocks are the sums of the per-point products they replace.
    #[test]
    fn closed_form_sums_match_the_pointwise_products() {
        let pts = |s: f64| -> Vec<Vector3<f64>> {
            (0..6)
                .map(|j| {
                    let t = j as f64 + s;
                    Vector3::new(t.sin() * 2.0, (0.7 * t).cos(), 0.3 * t - 1.0)
                })
                .collect()
        };
        let (a, b) = (pts(0.0), pts(0.4));
        let w = [0.5, 1.0, 1.5, 2.0, 0.25, 1.0];
        let g: Vec<_> = b
            .iter()
            .map(|q| Vector3::new(q.y, -q.z, 0.5 * q.x))
            .collect();
        let mut pair = PairSums::ZERO;
        let mut products = SMatrix::<f64, 6, 6>::zeros();
        let mut curv = SMatrix::<f64, 6, 6>::zeros();
        let (mut gq, mut gs) = (Matrix3::zeros(), Vector3::zeros());
        for j in 0..6 {
            pair.add(w[j], &a[j], &b[j]);
            products += w[j] * velocity_jacobian(&a[j]).transpose() * velocity_jacobian(&b[j]);
            curv += curvature(&b[j], &g[j]);
            gq += g[j] * b[j].transpose();
            gs += g[j];
            let r = g[j];
            assert!(
                (velocity_gradient(&a[j], &r) - velocity_jacobian(&a[j]).transpose() * r).norm()
                    < 1e-14
            );
        }
        assert!((pair.block() - products).norm() < 1e-12);
        assert!((summed_curvature(&gq, &gs) - curv).norm() < 1e-12);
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

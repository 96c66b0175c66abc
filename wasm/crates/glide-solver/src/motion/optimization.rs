//! Position optimisation (paper Sect. 4.3): velocity fields `(c_i, cbar_i)` of the inserted
//! poses minimise F_2 of eq. (18) over all feature points at once (a block-banded solve,
//! eqs. 19-24), then each pose moves by the helical motion of its field (eqs. 10, 25-27).
//! The twists may be restricted to a subspace per pose (`basis`, a [`TwistSubspace`]): the
//! whole space for Alg. 2, rotations about the contact normal (eq. 36) or the gliding
//! constraint (eq. 44) for Alg. 3. What is minimised, and over which poses, is a
//! [`PoseObjective`]: here the interpolating step's ([`Refinement`], the inserted poses, with
//! the non-uniform energy of docs/timing.md), in `smoothing.rs` the approximating one's.

use super::{Homologous, Moments, TwistSubspace};
use crate::kinematics::{helical_displacement, Pose, Twist};
use crate::linalg::{BlockTridiagonal, NotPositiveDefinite};
use crate::variational::{Spacing, Stencil, Stencils};
use nalgebra::{Matrix3, SMatrix, SVector, Translation3, Vector3, Vector6};

/// Relative Levenberg-Marquardt damping of every step's system: each pose's diagonal block gets
/// this times its Gauss-Newton block, the metric of its feature points' moves (eq. 28), so the
/// damping is the same whatever the working frame and wherever the poses are (a multiple of the
/// identity in the twists would weigh a pose's rotation about its own barycentre by its squared
/// distance from the frame's origin, and slow Newton's method to a crawl on a large loop). It
/// does not move the fixed point (the gradient vanishes there) and keeps flat directions from
/// drifting.
pub(super) const DAMPING: f64 = 1e-12;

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

/// A further curvature term of a retraction: for inserted pose `i` and the summed pull `g` of
/// its feature points (see `Sequences::newton_equations`), the Hessian in `(c, cbar)` of
/// `g . d(xi)` for the part `d` of the displacement beyond the helical motion that is the same
/// at every feature point (glide: the translation that restores contact). Such a term is linear
/// in the pull, so the sum over the points is the term of the summed pull.
pub type ExtraCurvature<'a> = &'a dyn Fn(usize, &Vector3<f64>) -> Option<SMatrix<f64, 6, 6>>;

/// A pose as the feature points see it: its rotation `r` and where it puts the barycentre, `q`,
/// relative to the working frame's origin. Feature point `j` is at `q + r d_j`, `d_j` its offset
/// from the barycentre; the weighted offsets sum to zero and their second moment is the
/// central moment, which is all that sums over the points need (Prop. 8).
#[derive(Clone, Copy)]
pub(super) struct Placed {
    pub(super) r: Matrix3<f64>,
    pub(super) q: Vector3<f64>,
}

impl Placed {
    #[inline]
    pub(super) fn of(body: &Homologous, p: &Pose) -> Placed {
        let (r, t) = frame(p);
        Placed {
            r,
            q: r * body.moments.barycentre + t - body.origin,
        }
    }
}

/// `sum w b_j a_j^T`, `sum w a_j`, `sum w b_j` and `sum w` over the feature points of one
/// inserted pose, or of two neighbouring ones (`a_j`, `b_j`).
///
/// The Gauss-Newton blocks `sum_j w J(a_j)^T J(b_j)` of the rigid velocity fields depend on
/// the points only through these sums, and the sums only on the poses and the features' mass,
/// barycentre and central moment (Prop. 8), so each block is assembled once per pose from the
/// pose matrices, with no feature point formed.
#[derive(Clone, Copy)]
pub(super) struct PairSums {
    ba: Matrix3<f64>,
    a: Vector3<f64>,
    b: Vector3<f64>,
    w: f64,
}

impl PairSums {
    /// The sums for the points of poses `a` and `b` with the masses scaled by `scale`:
    /// `sum w b_j a_j^T = m q_b q_a^T + R_b C R_a^T`, the cross terms vanishing about the
    /// barycentre.
    #[inline]
    pub(super) fn of(m: &Moments, scale: f64, a: &Placed, b: &Placed) -> PairSums {
        let w = scale * m.mass;
        PairSums {
            ba: (w * b.q) * a.q.transpose() + scale * (b.r * m.central * a.r.transpose()),
            a: w * a.q,
            b: w * b.q,
            w,
        }
    }

    /// `sum_j w J(a_j)^T J(b_j)` with `J(q) = [-[q]x, I]`: with `-[a]x [b]x = (a . b) I - b a^T`
    /// it is `[[tr(BA) I - BA, [sum w a]x], [-[sum w b]x, (sum w) I]]`.
    pub(super) fn block(&self) -> SMatrix<f64, 6, 6> {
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

/// `sum_j x_j x y_j` from `N = sum_j x_j y_j^T`.
#[inline]
pub(super) fn summed_cross(n: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(
        n[(1, 2)] - n[(2, 1)],
        n[(2, 0)] - n[(0, 2)],
        n[(0, 1)] - n[(1, 0)],
    )
}

/// The sum over feature points `j` of the Hessians in `xi = (c, cbar)` of `g_j . exp(xi) q_j`
/// at `xi = 0`, i.e. of `g_j . (xi^2 q_j) / 2` with `xi^2 q = c x (c x q) + c x cbar` (the
/// helical displacement agrees with `exp` to second order), from `G = sum g_j q_j^T` and
/// `sum g_j`.
pub fn summed_curvature(gq: &Matrix3<f64>, g: &Vector3<f64>) -> SMatrix<f64, 6, 6> {
    let mut h = SMatrix::<f64, 6, 6>::zeros();
    let gx = g.cross_matrix();
    h.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(0.5 * (gq + gq.transpose()) - Matrix3::from_diagonal_element(gq.trace())));
    h.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-0.5 * gx));
    h.fixed_view_mut::<3, 3>(3, 0).copy_from(&(0.5 * gx));
    h
}

/// Terms of an inserted pose's equations beyond F_2 (the constraints of docs/avoid.md, see
/// [`crate::motion::Penalty::terms`]): for pose `i` and whether the step is Newton's, the block
/// added to its diagonal block and the vector added to its right-hand side, in the full twist
/// space.
pub type PoseTerms<'a> = &'a dyn Fn(usize, bool) -> Option<(SMatrix<f64, 6, 6>, TwistVector)>;

/// What an optimisation step minimises, and over which poses (the variable ones): the
/// interpolating step's energy in the inserted poses ([`Refinement`]), or the approximating
/// step's in every pose of a level (`Smoothing`).
pub trait PoseObjective {
    /// The working frame and the features' moments.
    fn body(&self) -> &Homologous<'_>;

    /// The objective with the variable poses at `var`.
    fn energy(&self, var: &[Pose]) -> f64;

    /// Whether variable pose `i` is held where it is (its twist is always zero).
    fn pinned(&self, _i: usize) -> bool {
        false
    }

    /// The step's system at `var` restricted to the subspaces `bases` and solved: the subspace
    /// coordinates per variable pose. `newton`: with the curvature of the helical motions (and
    /// `extra`), else the Gauss-Newton system. Damped by [`DAMPING`]. `terms`: each variable
    /// pose's constraint terms, added to its diagonal block and right-hand side.
    fn solve_system<const D: usize, B: TwistSubspace<D>>(
        &self,
        var: &[Pose],
        bases: &[B],
        newton: bool,
        extra: Option<ExtraCurvature>,
        terms: Option<PoseTerms>,
    ) -> Result<Vec<SVector<f64, D>>, NotPositiveDefinite>;
}

/// The twists `basis(i) x_i` of the variable poses `var` that minimise the objective to second
/// order (`Step::Newton`; where that system is not positive definite, or for
/// `Step::GaussNewton`, its linearisation).
pub fn solve_twists<O: PoseObjective, const D: usize, B: TwistSubspace<D>>(
    objective: &O,
    var: &[Pose],
    step: Step,
    basis: impl Fn(usize) -> B,
    extra: Option<ExtraCurvature>,
) -> Result<Vec<TwistVector>, NotPositiveDefinite> {
    solve_twists_with(objective, var, step, basis, extra, None)
}

/// [`solve_twists`] for the objective plus the per-pose `terms` (each pose's own, so they add
/// to its diagonal block and right-hand side only).
pub fn solve_twists_with<O: PoseObjective, const D: usize, B: TwistSubspace<D>>(
    objective: &O,
    var: &[Pose],
    step: Step,
    basis: impl Fn(usize) -> B,
    extra: Option<ExtraCurvature>,
    terms: Option<PoseTerms>,
) -> Result<Vec<TwistVector>, NotPositiveDefinite> {
    if var.is_empty() {
        return Ok(Vec::new());
    }
    let bases: Vec<_> = (0..var.len()).map(&basis).collect();
    let newton = match step {
        Step::Newton => objective.solve_system(var, &bases, true, extra, terms).ok(),
        Step::GaussNewton => None,
    };
    let x = match newton {
        Some(x) => x,
        None => objective.solve_system(var, &bases, false, extra, terms)?,
    };
    Ok(bases.iter().zip(&x).map(|(b, x)| b.extend(x)).collect())
}

/// The interpolating step's objective (Sect. 4.3): the energy `E_l` of the refined sequence,
/// old poses fixed, in the inserted poses (N - 1 open, N closed; inserted pose `i` between old
/// `i` and `i + 1`).
pub struct Refinement<'a> {
    pub(super) body: Homologous<'a>,
    pub(super) old: Vec<Placed>,
    old_frames: Vec<Frame>,
    pub(super) spacing: &'a Spacing,
}

impl<'a> Refinement<'a> {
    /// The objective of inserting poses between `old`, `spacing` the refined level's.
    pub fn new(body: Homologous<'a>, old: &[Pose], spacing: &'a Spacing) -> Self {
        Refinement {
            old: old.iter().map(|p| Placed::of(&body, p)).collect(),
            old_frames: old.iter().map(frame).collect(),
            body,
            spacing,
        }
    }
}

impl PoseObjective for Refinement<'_> {
    fn body(&self) -> &Homologous<'_> {
        &self.body
    }

    fn energy(&self, new: &[Pose]) -> f64 {
        energy_with_old_frames(&self.body, &self.old_frames, new, self.spacing)
    }

    fn solve_system<const D: usize, B: TwistSubspace<D>>(
        &self,
        new: &[Pose],
        bases: &[B],
        newton: bool,
        extra: Option<ExtraCurvature>,
        terms: Option<PoseTerms>,
    ) -> Result<Vec<SVector<f64, D>>, NotPositiveDefinite> {
        let n = new.len();
        let closed = self.spacing.closed();
        // Built by pushing, pose by pose (no zero-filled blocks first): pose i's coupling with
        // i - 1 is upper[i - 1]; pose 0's, when closed, the wrap upper[n - 1], pushed last.
        let mut diag = Vec::with_capacity(n);
        let mut rhs = Vec::with_capacity(n);
        let mut upper = Vec::with_capacity(n);
        let mut wrap = None;
        assemble(&self.body, &self.old, new, self.spacing, |i, blocks| {
            let mut h = blocks.gauss_newton * (1.0 + DAMPING);
            if newton {
                h += blocks.curvature;
                if let Some(more) = extra.and_then(|e| e(i, &blocks.pull)) {
                    h += more;
                }
            }
            let mut gradient = blocks.gradient;
            if let Some((more, g)) = terms.and_then(|t| t(i, newton)) {
                h += more;
                gradient += g;
            }
            diag.push(bases[i].reduce(&h, &bases[i]));
            rhs.push(bases[i].restrict(&gradient));
            if let Some((a, c)) = blocks.coupling {
                let block = bases[a].reduce(&c, &bases[i]);
                if i == 0 {
                    wrap = Some(block);
                } else {
                    upper.push(block);
                }
            }
        });
        upper.extend(wrap);
        BlockTridiagonal {
            diag,
            upper,
            rhs,
            cyclic: closed,
        }
        .into_solution()
    }
}

/// The parts of the step's system that one variable pose contributes, in the full twist space.
pub(super) struct PoseBlocks {
    /// Its Gauss-Newton diagonal block.
    pub(super) gauss_newton: SMatrix<f64, 6, 6>,
    /// The curvature of the helical motions at its feature points.
    pub(super) curvature: SMatrix<f64, 6, 6>,
    /// Its right-hand side.
    pub(super) gradient: TwistVector,
    /// The summed pull of its feature points: the weighted sums of the residuals they are in,
    /// with their stencil coefficients (see `Sequences::newton_equations`).
    pub(super) pull: Vector3<f64>,
    /// The coupling block `(a, i)` with the previous inserted pose `a`, where there is one.
    pub(super) coupling: Option<(usize, SMatrix<f64, 6, 6>)>,
}

impl PoseBlocks {
    /// The blocks of the pose placed at `cur` whose residuals, weighted by their stencils'
    /// coefficients of it, sum to `-(e + E d_j)` at feature offset `d_j` (barycentre part `e`,
    /// rotation part `E`), with Gauss-Newton coefficient `coefficient` (the sum of the squared
    /// weighted coefficients) and its `coupling` with the previous variable pose.
    ///
    /// At the pose, `w_j e_j = w_j (e + E d_j)` and `q_j = q + R d_j`, so with the mass `m` and
    /// the central moment `C`: `sum w_j e_j = m e`, `sum w_j q_j x e_j = m q x e + sum (R d_j) x
    /// (E d_j)` (from `R C E^T`) and `sum w_j e_j q_j^T = m e q^T + E C R^T`.
    #[inline(always)]
    pub(super) fn of(
        m: &Moments,
        cur: &Placed,
        coefficient: f64,
        e: &Vector3<f64>,
        big_e: &Matrix3<f64>,
        coupling: Option<(usize, SMatrix<f64, 6, 6>)>,
    ) -> PoseBlocks {
        let ec = big_e * m.central;
        let gradient_c = m.mass * cur.q.cross(e) + summed_cross(&(cur.r * ec.transpose()));
        let gradient_v = m.mass * e;
        let gq = -((m.mass * e) * cur.q.transpose() + ec * cur.r.transpose());
        let pull = -gradient_v;
        PoseBlocks {
            gauss_newton: PairSums::of(m, coefficient, cur, cur).block(),
            curvature: summed_curvature(&gq, &pull),
            gradient: TwistVector::new(
                gradient_c.x,
                gradient_c.y,
                gradient_c.z,
                gradient_v.x,
                gradient_v.y,
                gradient_v.z,
            ),
            pull,
            coupling,
        }
    }
}

/// The weighted second difference of three placed poses: its barycentre part and its rotation
/// part, `st.apply` of each.
#[inline]
pub(super) fn placed_residual(
    st: &Stencil,
    a: &Placed,
    b: &Placed,
    c: &Placed,
) -> (Vector3<f64>, Matrix3<f64>) {
    (st.apply(a.q, b.q, c.q), st.apply(a.r, b.r, c.r))
}

/// What variable pose `j` contributes to a step's system before its blocks are formed: the
/// sums over the second differences it is in (and, approximating, its data term). Its
/// residuals, weighted by their stencils' coefficients of it, sum to `-(e + E d_k)` at feature
/// offset `d_k` (see [`PoseBlocks::of`]). `C` says which other variable poses it is coupled
/// with, and the scale of each coupling.
pub(super) struct PoseSums<C> {
    /// The sum of the squared weighted coefficients of the pose (its Gauss-Newton scale).
    pub(super) coefficient: f64,
    /// `e`, the barycentres' part.
    pub(super) e: Vector3<f64>,
    /// `E`, the rotations' part.
    pub(super) big_e: Matrix3<f64>,
    /// Its couplings with other variable poses and their scales: the previous inserted pose
    /// where there is one (interpolating), the next two poses (approximating).
    pub(super) couplings: C,
}

/// Calls `f(i, blocks)` for every inserted pose `i`: the sums over the second differences it
/// is in (centred at it, between old `i` and `i + 1`, and at those old neighbours) and over the
/// feature points, in closed form in the poses (see [`PairSums`], [`PoseBlocks::of`]).
fn assemble(
    body: &Homologous,
    old: &[Placed],
    new: &[Pose],
    spacing: &Spacing,
    mut f: impl FnMut(usize, PoseBlocks),
) {
    let m = &body.moments;
    inserted_sums(body, old, new, spacing, |i, s, prev, cur| {
        let coupling = s
            .couplings
            .map(|(a, c)| (a, PairSums::of(m, c, prev, cur).block()));
        f(
            i,
            PoseBlocks::of(m, cur, s.coefficient, &s.e, &s.big_e, coupling),
        );
    });
}

/// Calls `f(i, sums, previous, current)` for every inserted pose `i`, with the placed previous
/// and current inserted poses.
pub(super) fn inserted_sums(
    body: &Homologous,
    old: &[Placed],
    new: &[Pose],
    spacing: &Spacing,
    f: impl FnMut(usize, PoseSums<Option<(usize, f64)>>, &Placed, &Placed),
) {
    let closed = spacing.closed();
    crate::variational::with_stencils!(spacing, s => sums_with(body, old, new, closed, s, f))
}

/// [`inserted_sums`] with the level's stencils.
#[inline(always)]
fn sums_with(
    body: &Homologous,
    old: &[Placed],
    new: &[Pose],
    closed: bool,
    stencils: impl Stencils,
    mut f: impl FnMut(usize, PoseSums<Option<(usize, f64)>>, &Placed, &Placed),
) {
    let (n, n_old) = (new.len(), old.len());
    // The second difference centred at old entry m, between inserted a and b, exists for every
    // m when closed and for 1 <= m <= n_old - 2 when open.
    let centred_at_old = |m: usize| closed || (m >= 1 && m + 1 < n_old);
    // Each inserted pose is placed once: the previous, the current and the next are kept.
    let first = Placed::of(body, &new[0]);
    let mut prev = Placed::of(body, &new[n - 1]);
    let mut cur = first;
    for i in 0..n {
        let next = if i + 1 == n_old { 0 } else { i + 1 };
        let following = if next == 0 {
            first
        } else if next < n {
            Placed::of(body, &new[next])
        } else {
            // Open, past the last inserted pose: no second difference reads it.
            cur
        };
        let (f0, f1) = (&old[i], &old[next]);
        let left = centred_at_old(i);
        let right = centred_at_old(next);
        // -(sum of weighted coefficient times residual), as the barycentre's part and the
        // rotations' part; uniform, e = 2 r_centre - r_left - r_right. The centred residual
        // sums its outer entries first, as (f0 + f1) - 2 q when uniform.
        let st = stencils.at(2 * i + 1);
        let c = st.weight * st.centre;
        let mut coefficient = c * st.centre;
        let mut e = -c * (f0.q * st.minus + f1.q * st.plus + cur.q * st.centre);
        let mut big_e = -c * (f0.r * st.minus + f1.r * st.plus + cur.r * st.centre);
        let mut coupling = None;
        if left {
            let st = stencils.at(2 * i);
            let c = st.weight * st.plus;
            coefficient += c * st.plus;
            let (rq, rr) = placed_residual(&st, &prev, f0, &cur);
            e -= c * rq;
            big_e -= c * rr;
            coupling = Some(((i + n - 1) % n, c * st.minus));
        }
        if right {
            let st = stencils.at(2 * next);
            let c = st.weight * st.minus;
            coefficient += c * st.minus;
            let (rq, rr) = placed_residual(&st, &cur, f1, &following);
            e -= c * rq;
            big_e -= c * rr;
        }
        f(
            i,
            PoseSums {
                coefficient,
                e,
                big_e,
                couplings: coupling,
            },
            &prev,
            &cur,
        );
        prev = cur;
        cur = following;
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

/// The affine map `x -> A x + b` taking a body point to the weighted second difference `st` of
/// its positions in three poses (uniform: `A = R_0 - 2 R_1 + R_2`, `b = t_0 - 2 t_1 + t_2`).
#[inline]
pub fn second_difference(st: &Stencil, p0: &Frame, p1: &Frame, p2: &Frame) -> Frame {
    (st.apply(p0.0, p1.0, p2.0), st.apply(p0.1, p1.1, p2.1))
}

/// `E_l` of the refined sequence (old poses and inserted ones, `spacing` its stencils) on the
/// feature points, in closed form in the poses (see [`crate::motion::Moments`]).
pub fn refined_energy(body: &Homologous, old: &[Pose], new: &[Pose], spacing: &Spacing) -> f64 {
    let old: Vec<_> = old.iter().map(frame).collect();
    energy_with_old_frames(body, &old, new, spacing)
}

/// [`refined_energy`] with the old poses' frames given (they stay as they are over a whole
/// subdivision step). The inserted poses' frames are formed one at a time, each once: the
/// residual centred at inserted pose `i` and the one centred at old pose `i` (between inserted
/// `i - 1` and `i`) are summed together.
fn energy_with_old_frames(
    body: &Homologous,
    old: &[Frame],
    new: &[Pose],
    spacing: &Spacing,
) -> f64 {
    let (n, n_old) = (new.len(), old.len());
    if n == 0 {
        return 0.0;
    }
    let m = &body.moments;
    let closed = spacing.closed();
    crate::variational::with_stencils!(spacing, stencils => {
        let mut e = 0.0;
        let mut prev = frame(&new[n - 1]);
        for (i, p) in new.iter().enumerate() {
            let cur = frame(p);
            let st = stencils.at(2 * i + 1);
            let (a, b) = second_difference(&st, &old[i], &cur, &old[(i + 1) % n_old]);
            e += st.weight * m.squared_sum(&a, &b);
            // Open, the first old pose has no second difference centred at it.
            if closed || i >= 1 {
                let st = stencils.at(2 * i);
                let (a, b) = second_difference(&st, &prev, &old[i], &cur);
                e += st.weight * m.squared_sum(&a, &b);
            }
            prev = cur;
        }
        e
    })
}

/// Halvings of the step tried before giving up on decreasing the objective.
pub(super) const MAX_STEP_HALVINGS: usize = 12;

/// The largest objective [`backtrack`] accepts after a step from `e0`: `e0` to rounding.
pub fn allowed(e0: f64) -> f64 {
    e0 + 1e-13 * e0.abs()
}

/// Backtracking: the largest of `1, 1/2, 1/4, ...` at which `trial(scale)` (the energy after the
/// scaled step, `None` if the step cannot be taken) does not exceed `e0`. `None` when no scale
/// decreases the energy: the poses are at a minimum to working precision. The last call of
/// `trial` is at the returned scale, so whatever it left behind is the accepted step.
pub fn backtrack(e0: f64, mut trial: impl FnMut(f64) -> Option<f64>) -> Option<f64> {
    let allowed = allowed(e0);
    let mut scale = 1.0;
    for _ in 0..=MAX_STEP_HALVINGS {
        if trial(scale).is_some_and(|e| e <= allowed) {
            return Some(scale);
        }
        scale /= 2.0;
    }
    None
}

/// One optimisation step of Alg. 2: twists of the variable poses `var` minimising the
/// objective, taken in full where that lowers it (always near the minimum), else shortened
/// until it does. Returns the objective after the step and how far it moved the poses.
/// `energy` is the objective before the step where the caller knows it (the previous step
/// returned it), else it is computed.
pub fn optimisation_step<O: PoseObjective, const D: usize, B: TwistSubspace<D>>(
    objective: &O,
    var: &mut [Pose],
    step: Step,
    basis: impl Fn(usize) -> B,
    energy: Option<f64>,
) -> Result<Stepped, NotPositiveDefinite> {
    let twists = solve_twists(objective, var, step, basis, None)?;
    let body = objective.body();
    Ok(take_step(objective, var, energy, |var, scale| {
        apply_twists(body, var, &twists, scale)
    }))
}

/// The rest of a step once its direction is known: `apply(var, scale)` moves the poses by
/// `scale` times it, taken in full where that lowers the objective, else shortened until it
/// does ([`backtrack`]); where nothing lowers it the poses stay. `energy` as for
/// [`optimisation_step`].
pub(super) fn take_step<O: PoseObjective>(
    objective: &O,
    var: &mut [Pose],
    energy: Option<f64>,
    mut apply: impl FnMut(&mut [Pose], f64),
) -> Stepped {
    let base = var.to_vec();
    let body = objective.body();
    // Computed as the trials' energies are, so that the comparison is not between two
    // roundings of nearly equal sums (near the minimum they differ by more than the step).
    let e0 = energy.unwrap_or_else(|| objective.energy(&base));
    let mut last = e0;
    let accepted = backtrack(e0, |scale| {
        var.copy_from_slice(&base);
        apply(var, scale);
        last = objective.energy(var);
        Some(last)
    });
    if accepted.is_some() {
        Stepped {
            energy: last,
            moved: body.squared_moves(&base, var),
        }
    } else {
        var.copy_from_slice(&base);
        Stepped {
            energy: e0,
            moved: 0.0,
        }
    }
}

/// What one optimisation step did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stepped {
    /// The objective after the step (as before it when no step lowers it).
    pub energy: f64,
    /// How far it moved the feature points (eq. 28, [`Homologous::squared_moves`]).
    pub moved: f64,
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

    /// The blocks of every inserted pose, summed point by point from the homologous points
    /// (the weighted residuals `r = minus p_{j-1} + centre p_j + plus p_{j+1}` centred at it and
    /// at its old neighbours, each point's Jacobian `J(q) = [-[q]x, I]`), the definition that
    /// the closed form of [`assemble`] replaces.
    #[allow(clippy::type_complexity)]
    fn pointwise_blocks(
        body: &Homologous,
        old: &[Pose],
        new: &[Pose],
        spacing: &Spacing,
    ) -> Vec<(
        SMatrix<f64, 6, 6>,
        SMatrix<f64, 6, 6>,
        TwistVector,
        Vector3<f64>,
        Option<SMatrix<f64, 6, 6>>,
    )> {
        let f = body.features;
        let closed = spacing.closed();
        let at = |p: &Pose, j: usize| (p * f.points[j]).coords - body.origin;
        let (n, n_old) = (new.len(), old.len());
        let centred_at_old = |m: usize| closed || (m >= 1 && m + 1 < n_old);
        (0..n)
            .map(|i| {
                let next = if i + 1 == n_old { 0 } else { i + 1 };
                let left = centred_at_old(i);
                let right = centred_at_old(next);
                let (mut gn, mut curv, mut grad) = (
                    SMatrix::<f64, 6, 6>::zeros(),
                    SMatrix::<f64, 6, 6>::zeros(),
                    TwistVector::zeros(),
                );
                let mut pull = Vector3::zeros();
                let mut coupling = left.then(SMatrix::<f64, 6, 6>::zeros);
                for j in 0..f.len() {
                    let w = f.weights[j];
                    let q = at(&new[i], j);
                    let jq = velocity_jacobian(&q);
                    // Each residual the point is in, with its weight and its coefficient for q.
                    let st = spacing.stencil(2 * i + 1);
                    let mut residuals = vec![(
                        st.minus * at(&old[i], j) + st.plus * at(&old[next], j) + st.centre * q,
                        st.weight,
                        st.centre,
                    )];
                    if left {
                        let st = spacing.stencil(2 * i);
                        let qa = at(&new[(i + n - 1) % n], j);
                        residuals.push((
                            st.minus * qa + st.centre * at(&old[i], j) + st.plus * q,
                            st.weight,
                            st.plus,
                        ));
                        *coupling.as_mut().unwrap() += w
                            * st.weight
                            * st.minus
                            * st.plus
                            * velocity_jacobian(&qa).transpose()
                            * jq;
                    }
                    if right {
                        let st = spacing.stencil(2 * next);
                        residuals.push((
                            st.minus * q
                                + st.centre * at(&old[next], j)
                                + st.plus * at(&new[next], j),
                            st.weight,
                            st.minus,
                        ));
                    }
                    let mut g = Vector3::zeros();
                    for (r, sw, c) in &residuals {
                        gn += w * sw * c * c * jq.transpose() * jq;
                        grad -= w * sw * c * jq.transpose() * r;
                        g += w * sw * c * r;
                    }
                    curv += curvature(&q, &g);
                    pull += g;
                }
                (gn, curv, grad, pull, coupling)
            })
            .collect()
    }

    /// The closed form in the poses and the features' moments is the sum over the feature
    /// points it replaces, open and closed, with unequal masses, uniform and non-uniform times.
    #[test]
    fn assembly_from_the_moments_matches_the_pointwise_sums() {
        let f = FeatureSet {
            points: vec![
                Point3::new(0.5, 0.3, -0.2),
                Point3::new(-0.4, 0.1, 0.6),
                Point3::new(0.2, -0.7, 0.1),
                Point3::new(1.1, 0.4, 0.3),
                Point3::new(-0.3, -0.2, -0.5),
            ],
            weights: vec![0.5, 1.0, 1.5, 2.0, 0.25],
        };
        let pose = |t: f64| {
            Isometry3::from_parts(
                Translation3::new(3.0 * t.cos(), 2.0 * t.sin(), 0.4 * (3.0 * t).sin() + 5.0),
                UnitQuaternion::from_scaled_axis(Vector3::new(0.3 * t, -0.2, t.sin())),
            )
        };
        for closed in [false, true] {
            let n_old = 7;
            let ratios = [0.5, 1.7, 0.9, 1.2, 0.6, 1.4, 0.7];
            let keys = ratios[..if closed { n_old } else { n_old - 1 }].to_vec();
            for spacing in [Spacing::uniform(closed), Spacing::new(keys, closed, 1)] {
                let old: Vec<_> = (0..n_old).map(|i| pose(i as f64 * 0.8)).collect();
                let n = if closed { n_old } else { n_old - 1 };
                // Inserted poses off the optimum, so that every residual is non-zero.
                let new: Vec<_> = (0..n).map(|i| pose(i as f64 * 0.8 + 0.37)).collect();
                let body = Homologous::centred(&f, &old);
                let placed: Vec<_> = old.iter().map(|p| Placed::of(&body, p)).collect();
                let expected = pointwise_blocks(&body, &old, &new, &spacing);
                let mut seen = 0;
                assemble(&body, &placed, &new, &spacing, |i, b| {
                    let (gn, curv, grad, pull, coupling) = &expected[i];
                    let scale = 1.0 + gn.norm();
                    assert!(
                        (b.gauss_newton - gn).norm() < 1e-12 * scale,
                        "{closed} {i} gn"
                    );
                    assert!(
                        (b.curvature - curv).norm() < 1e-11 * scale,
                        "{closed} {i} curvature"
                    );
                    assert!(
                        (b.gradient - grad).norm() < 1e-11 * scale,
                        "{closed} {i} gradient"
                    );
                    assert!((b.pull - pull).norm() < 1e-11 * scale, "{closed} {i} pull");
                    match (&b.coupling, coupling) {
                        (Some((a, c)), Some(e)) => {
                            assert_eq!(*a, (i + n - 1) % n);
                            assert!((c - e).norm() < 1e-12 * scale, "{closed} {i} coupling");
                        }
                        (None, None) => {}
                        _ => panic!("{closed} {i}: coupling present in one only"),
                    }
                    seen += 1;
                });
                assert_eq!(seen, n);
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
        let spacing = Spacing::uniform(false);
        let objective = Refinement::new(Homologous::centred(&f, &old), &old, &spacing);
        optimisation_step(
            &objective,
            &mut new,
            Step::GaussNewton,
            |_| crate::motion::WholeSpace,
            None,
        )
        .unwrap();
        let s = f.barycentre();
        let centres: Vec<_> = old.iter().map(|p| (p * s).coords).collect();
        let expected = crate::curve::polygon::insert(&centres, &spacing).unwrap();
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

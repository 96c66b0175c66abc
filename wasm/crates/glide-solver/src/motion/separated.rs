//! The separated Newton step (docs/timing.md, "The separated step"; Prop. 8): about the
//! features' barycentre the energy of a level, and the data term of approximation, split
//! exactly into the barycentres' part, a quadratic in them, and the rotations' part. So each
//! Newton step moves every variable barycentre by one scalar banded solve (three right-hand
//! sides) and turns every variable pose about its barycentre by one banded solve with `3 x 3`
//! blocks, where the step in the whole twist space (Sect. 4.3, eqs. 18-27) solves one system
//! with `6 x 6` blocks: a fifth of the factorisation's work or less. Both are Newton's method on
//! the same objective and stop at the same stationary point, since the turns about the
//! barycentres and the translations together span every twist. Approximating motions
//! ([`Smoothing`]) and interpolating ones with non-uniform times ([`Refinement`]) take it.

use super::optimization::{summed_cross, take_step, Placed, PoseSums, Stepped, DAMPING};
use super::{Homologous, Moments, PoseObjective, Refinement, Smoothing};
use crate::kinematics::{helical_displacement, Pose, Twist};
use crate::linalg::{BlockPentadiagonal, BlockTridiagonal, NotPositiveDefinite};
use nalgebra::{Isometry3, Matrix3, SMatrix, Translation3, Vector3};

/// A pose's move in the separated step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Separated {
    /// The rotation vector of its turn about its barycentre: through `arctan |c|` about `c`, the
    /// helical displacement of eq. (10) with its axis through the barycentre.
    pub(super) c: Vector3<f64>,
    /// The translation of its barycentre.
    pub(super) v: Vector3<f64>,
}

/// An objective whose Newton step can be taken separated.
pub(super) trait Separable: PoseObjective {
    /// The separated step's moves of the variable poses `var`: the turns with their curvature
    /// (`newton`), else their Gauss-Newton system, damped by [`DAMPING`] as the whole step's
    /// system is; the translations the exact minimiser of the barycentres' part. Pinned poses
    /// do not move.
    fn separated_solution(
        &self,
        var: &[Pose],
        newton: bool,
    ) -> Result<Vec<Separated>, NotPositiveDefinite>;
}

/// `tr(S) I - S`: the Gauss-Newton block `sum_k w_k [a_k]x^T [b_k]x` of turns about the
/// barycentres from `S = sum_k w_k b_k a_k^T` (the rotation part of `PairSums::block`).
#[inline]
fn turn_block(s: &Matrix3<f64>) -> Matrix3<f64> {
    Matrix3::from_diagonal_element(s.trace()) - s
}

/// A variable pose's own blocks: its turn's diagonal block and right-hand side, its
/// translation's (a multiple of the identity, so a scalar) and right-hand side. About the
/// barycentre, feature `k` of the pose at rotation `r` is at `R d_k`, so every sum over the
/// points is one in the central moment (Prop. 8).
#[inline(always)]
fn own<C>(
    m: &Moments,
    r: &Matrix3<f64>,
    s: &PoseSums<C>,
    newton: bool,
) -> (
    Matrix3<f64>,
    Vector3<f64>,
    SMatrix<f64, 1, 1>,
    SMatrix<f64, 1, 3>,
) {
    let rc = r * m.central;
    let mut h = turn_block(&(s.coefficient * rc * r.transpose())) * (1.0 + DAMPING);
    let ec = s.big_e * m.central;
    if newton {
        // The Hessian of sum_k g_k . (c x (c x R d_k)) / 2 from G = sum_k g_k (R d_k)^T.
        let g = -(ec * r.transpose());
        h += 0.5 * (g + g.transpose()) - Matrix3::from_diagonal_element(g.trace());
    }
    (
        h,
        summed_cross(&(r * ec.transpose())),
        SMatrix::from_element(m.mass * s.coefficient * (1.0 + DAMPING)),
        (m.mass * s.e).transpose(),
    )
}

/// The coupling blocks `(a, b)` of two variable poses at rotations `ra`, `rb` with scale `c`:
/// the turns' and the translations'.
#[inline(always)]
fn coupling(
    m: &Moments,
    c: f64,
    ra: &Matrix3<f64>,
    rb: &Matrix3<f64>,
) -> (Matrix3<f64>, SMatrix<f64, 1, 1>) {
    (
        turn_block(&(c * rb * m.central * ra.transpose())),
        SMatrix::from_element(m.mass * c),
    )
}

/// The moves from the turns' and the translations' solutions.
fn moves(turns: Vec<Vector3<f64>>, shifts: Vec<SMatrix<f64, 1, 3>>) -> Vec<Separated> {
    turns
        .iter()
        .zip(&shifts)
        .map(|(c, v)| Separated {
            c: *c,
            v: v.transpose(),
        })
        .collect()
}

impl Separable for Smoothing<'_> {
    fn separated_solution(
        &self,
        poses: &[Pose],
        newton: bool,
    ) -> Result<Vec<Separated>, NotPositiveDefinite> {
        let n = poses.len();
        let m = &self.body.moments;
        let placed: Vec<_> = poses.iter().map(|p| Placed::of(&self.body, p)).collect();
        let mut turns = BlockPentadiagonal::<3, 1>::with_capacity(n, self.spacing.closed());
        let mut shifts = BlockPentadiagonal::<1, 3>::with_capacity(n, self.spacing.closed());
        crate::variational::with_stencils!(self.spacing, st => self.sums(&placed, st, |j, s| {
            let r = &placed[j].r;
            let (h, g, hs, gs) = own(m, r, &s, newton);
            turns.diag.push(h);
            turns.rhs.push(g);
            shifts.diag.push(hs);
            shifts.rhs.push(gs);
            for (k, c) in s.couplings.iter().enumerate() {
                if let Some(c) = c {
                    let (t, v) = coupling(m, *c, r, &placed[(j + k + 1) % n].r);
                    let (turns, shifts) = if k == 0 {
                        (&mut turns.first, &mut shifts.first)
                    } else {
                        (&mut turns.second, &mut shifts.second)
                    };
                    turns.push(t);
                    shifts.push(v);
                }
            }
        }));
        for (_, j, pull) in self.pulls.iter() {
            if pull.is_none() {
                turns.pin(j);
                shifts.pin(j);
            }
        }
        let v = shifts.into_solution()?;
        Ok(moves(turns.into_solution()?, v))
    }
}

impl Separable for Refinement<'_> {
    fn separated_solution(
        &self,
        new: &[Pose],
        newton: bool,
    ) -> Result<Vec<Separated>, NotPositiveDefinite> {
        let n = new.len();
        let m = &self.body.moments;
        let cyclic = self.spacing.closed();
        let mut turns = BlockTridiagonal::<3, 1>::with_capacity(n, cyclic);
        let mut shifts = BlockTridiagonal::<1, 3>::with_capacity(n, cyclic);
        // Pose i's coupling with i - 1 is upper[i - 1]; pose 0's, when closed, the wrap
        // upper[n - 1], pushed last.
        let mut wrap = None;
        super::optimization::inserted_sums(
            &self.body,
            &self.old,
            new,
            self.spacing,
            |i, s, prev, cur| {
                let (h, g, hs, gs) = own(m, &cur.r, &s, newton);
                turns.diag.push(h);
                turns.rhs.push(g);
                shifts.diag.push(hs);
                shifts.rhs.push(gs);
                if let Some((_, c)) = s.couplings {
                    let blocks = coupling(m, c, &prev.r, &cur.r);
                    if i == 0 {
                        wrap = Some(blocks);
                    } else {
                        turns.upper.push(blocks.0);
                        shifts.upper.push(blocks.1);
                    }
                }
            },
        );
        if let Some((t, v)) = wrap {
            turns.upper.push(t);
            shifts.upper.push(v);
        }
        let v = shifts.into_solution()?;
        Ok(moves(turns.into_solution()?, v))
    }
}

/// Turns each pose about its barycentre and translates it, by `scale` times its move.
pub(super) fn apply_separated(
    body: &Homologous,
    poses: &mut [Pose],
    moves: &[Separated],
    scale: f64,
) {
    let s = body.moments.barycentre;
    for (pose, mv) in poses.iter_mut().zip(moves) {
        let turn = helical_displacement(&Twist {
            c: scale * mv.c,
            cbar: Vector3::zeros(),
        })
        .rotation;
        let rotation = turn * pose.rotation;
        // The barycentre R s + t moves by v: t' = t + v + (R s - R' s), which leaves a pose that
        // does not move (a pinned one) as it is, bit for bit.
        let t = pose.translation.vector + scale * mv.v + (pose.rotation * s - rotation * s);
        *pose = Isometry3::from_parts(Translation3::from(t), rotation);
    }
}

/// One separated Newton step on the variable poses `var` of `objective`: the moves of
/// [`Separable::separated_solution`] (Gauss-Newton's where the Newton system is not positive
/// definite), taken as [`take_step`] takes a step. `energy` is the objective before the step
/// where the caller knows it.
pub(super) fn separated_step<O: Separable>(
    objective: &O,
    var: &mut [Pose],
    energy: Option<f64>,
) -> Result<Stepped, NotPositiveDefinite> {
    let moves = objective
        .separated_solution(var, true)
        .or_else(|_| objective.separated_solution(var, false))?;
    let body = *objective.body();
    Ok(take_step(objective, var, energy, |var, scale| {
        apply_separated(&body, var, &moves, scale)
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::smoothing::tests::{features, pose};
    use crate::motion::{optimisation_step, FeatureSet, Step, WholeSpace};
    use crate::timing::{Approximation, Pulls};
    use crate::variational::Spacing;
    use nalgebra::{DMatrix, DVector};

    /// A level of four inputs at non-uniform times, open or closed: its stencils, its pulls
    /// (one input pinned), its poses and the given poses.
    fn level(closed: bool) -> (Spacing, Pulls, Vec<Pose>, Vec<Pose>) {
        let n0 = 4;
        let keys = [0.7, 1.6, 0.9, 1.3][..if closed { n0 } else { n0 - 1 }].to_vec();
        let stiffness = vec![Some(0.8), None, Some(2.5), Some(0.3)];
        let n = if closed { 2 * n0 } else { 2 * n0 - 1 };
        (
            Spacing::new(keys, closed, 1),
            Approximation::new(stiffness, closed).unwrap().pulls(1),
            (0..n).map(|j| pose(0.45 * j as f64)).collect(),
            (0..n0).map(|i| pose(0.9 * i as f64 + 0.2)).collect(),
        )
    }

    /// The approximating objective of the level, and the interpolating one of inserting the
    /// level's odd poses between its even ones, with the variable poses of each.
    fn objectives<'a>(
        f: &'a FeatureSet,
        (spacing, pulls, poses, given): &'a (Spacing, Pulls, Vec<Pose>, Vec<Pose>),
    ) -> (Smoothing<'a>, Vec<Pose>, Refinement<'a>, Vec<Pose>) {
        let old: Vec<_> = poses.iter().step_by(2).copied().collect();
        let new: Vec<_> = poses.iter().skip(1).step_by(2).copied().collect();
        (
            Smoothing::new(Homologous::centred(f, poses), spacing, pulls, given),
            poses.clone(),
            Refinement::new(Homologous::centred(f, &old), &old, spacing),
            new,
        )
    }

    /// `objective`'s separated moves at `var` are Newton's step in the turns of the free poses
    /// about their barycentres and the translations of those: `H x = -g` with the gradient and
    /// the Hessian of the objective after `apply_separated` by central differences. Pinned poses
    /// do not move.
    fn assert_newton_step<O: Separable>(objective: &O, var: &[Pose], what: &str) {
        let n = var.len();
        let free: Vec<usize> = (0..n).filter(|&j| !objective.pinned(j)).collect();
        let at = |j: usize| free.iter().position(|&k| k == j);
        let energy = |x: &DVector<f64>| {
            let moves: Vec<_> = (0..n)
                .map(|j| {
                    let a = at(j).map_or(Vector3::zeros(), |a| x.fixed_rows::<3>(6 * a).into());
                    let b = at(j).map_or(Vector3::zeros(), |a| x.fixed_rows::<3>(6 * a + 3).into());
                    Separated { c: a, v: b }
                })
                .collect();
            let mut moved = var.to_vec();
            apply_separated(objective.body(), &mut moved, &moves, 1.0);
            objective.energy(&moved)
        };
        let dim = 6 * free.len();
        let e = 1e-4;
        let unit = |a: usize, s: f64| DVector::from_fn(dim, |r, _| if r == a { s } else { 0.0 });
        let g = DVector::from_fn(dim, |a, _| {
            (energy(&unit(a, e)) - energy(&unit(a, -e))) / (2.0 * e)
        });
        let h = DMatrix::from_fn(dim, dim, |a, b| {
            let at = |sa: f64, sb: f64| energy(&(unit(a, sa) + unit(b, sb)));
            (at(e, e) - at(e, -e) - at(-e, e) + at(-e, -e)) / (4.0 * e * e)
        });
        let moves = objective.separated_solution(var, true).unwrap();
        let mut x = DVector::zeros(dim);
        for (j, mv) in moves.iter().enumerate() {
            match at(j) {
                Some(a) => {
                    x.fixed_rows_mut::<3>(6 * a).copy_from(&mv.c);
                    x.fixed_rows_mut::<3>(6 * a + 3).copy_from(&mv.v);
                }
                None => assert_eq!((mv.c, mv.v), (Vector3::zeros(), Vector3::zeros())),
            }
        }
        // Compared as a residual, which the system's condition does not magnify.
        let residual = (&h * &x + &g).amax();
        let size = h.amax() * x.amax();
        assert!(residual < 1e-7 * size, "{what}: {residual} of {size}");
    }

    /// The separated moves are Newton's step, approximating (every pose free but a pinned
    /// input) and interpolating (the inserted poses), open and closed, with non-uniform times.
    #[test]
    fn the_separated_moves_are_the_newton_step_in_turns_and_translations() {
        let f = features();
        for closed in [false, true] {
            let level = level(closed);
            let (smoothing, all, refinement, new) = objectives(&f, &level);
            assert_eq!((0..all.len()).filter(|&j| smoothing.pinned(j)).count(), 1);
            assert_newton_step(&smoothing, &all, &format!("approximating, closed {closed}"));
            assert_newton_step(
                &refinement,
                &new,
                &format!("interpolating, closed {closed}"),
            );
        }
    }

    /// A pose that does not move stays as it is, bit for bit, also where its translation is
    /// small beside its barycentre's offset (there `(t + R s) - R s` rounds away from `t`); one
    /// that does turns about its barycentre and moves it by exactly its translation.
    #[test]
    fn regression_a_pose_that_does_not_move_stays_bit_for_bit() {
        let f = features();
        let n = 40;
        let poses: Vec<_> = (0..n)
            .map(|j| {
                let a = 0.7 * j as f64;
                let t = Translation3::new(0.01 * a.sin(), 0.02 * a.cos(), -0.015 * (2.0 * a).sin());
                Isometry3::from_parts(t, pose(a).rotation)
            })
            .collect();
        let body = Homologous::centred(&f, &poses);
        let still = Separated {
            c: Vector3::zeros(),
            v: Vector3::zeros(),
        };
        let mut moved = poses.clone();
        apply_separated(&body, &mut moved, &vec![still; n], 0.5);
        assert_eq!(moved, poses);
        let turn = Separated {
            c: Vector3::new(0.3, -0.1, 0.2),
            v: Vector3::new(0.5, 0.25, -1.0),
        };
        apply_separated(&body, &mut moved, &vec![turn; n], 0.5);
        let s = nalgebra::Point3::from(body.moments.barycentre);
        for (a, b) in poses.iter().zip(&moved) {
            let shift = (b * s) - (a * s);
            assert!((shift - 0.5 * turn.v).norm() < 1e-11);
            let angle = (b.rotation * a.rotation.inverse()).angle();
            assert!((angle - (0.5 * turn.c.norm()).atan()).abs() < 1e-14);
        }
    }

    /// The poses `step` converges to from `start`.
    fn converged(mut step: impl FnMut(&mut [Pose]) -> Stepped, start: &[Pose]) -> Vec<Pose> {
        let mut poses = start.to_vec();
        for _ in 0..30 {
            if step(&mut poses).moved < 1e-28 {
                return poses;
            }
        }
        panic!("no convergence in 30 steps");
    }

    /// Separated steps and steps in the whole twist space (the helical motions of eq. 10 about
    /// the working frame) are both Newton's method on the same objective: from the same start
    /// they stop at the same poses, approximating and interpolating.
    #[test]
    fn separated_and_whole_space_steps_reach_the_same_minimiser() {
        fn both<O: Separable>(objective: &O, start: &[Pose], what: &str) {
            let a = converged(|p| separated_step(objective, p, None).unwrap(), start);
            let whole = |p: &mut [Pose]| {
                optimisation_step(objective, p, Step::Newton, |_| WholeSpace, None).unwrap()
            };
            let b = converged(whole, start);
            let apart = objective.body().squared_moves(&a, &b).sqrt();
            assert!(apart < 1e-11, "{what}: {apart}");
        }
        let f = features();
        for closed in [false, true] {
            let level = level(closed);
            let (smoothing, all, refinement, new) = objectives(&f, &level);
            both(&smoothing, &all, &format!("approximating, closed {closed}"));
            both(
                &refinement,
                &new,
                &format!("interpolating, closed {closed}"),
            );
        }
    }
}

//! The approximating step's objective (docs/timing.md, "Approximation"; the paper's Remark 11):
//! every pose of a level is free but the pinned input poses, and the level minimises its
//! energy `E_l` plus the pull of each input pose towards its given pose, measured on the
//! feature points. Each second difference couples a pose with two on either side, so the
//! step's system is block-pentadiagonal ([`BlockPentadiagonal`]), assembled pose by pose in
//! closed form as the interpolating one is.

use super::optimization::{
    frame, placed_residual, second_difference, Frame, PairSums, Placed, PoseBlocks, PoseSums,
    DAMPING,
};
use super::{ExtraCurvature, Homologous, PoseObjective, PoseTerms, TwistSubspace};
use crate::kinematics::Pose;
use crate::linalg::{BlockPentadiagonal, NotPositiveDefinite};
use crate::timing::Pulls;
use crate::variational::{Spacing, Stencil, Stencils};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// One level of an approximating motion: its variable poses are all the level's poses.
pub struct Smoothing<'a> {
    pub(super) body: Homologous<'a>,
    pub(super) spacing: &'a Spacing,
    pub(super) pulls: &'a Pulls,
    /// The given pose of each input entry.
    targets: Vec<(Placed, Frame)>,
}

impl<'a> Smoothing<'a> {
    /// The level whose stencils `spacing` gives, the input poses `given` pulled by `pulls`.
    pub fn new(
        body: Homologous<'a>,
        spacing: &'a Spacing,
        pulls: &'a Pulls,
        given: &[Pose],
    ) -> Self {
        Smoothing {
            targets: given
                .iter()
                .map(|p| (Placed::of(&body, p), frame(p)))
                .collect(),
            body,
            spacing,
            pulls,
        }
    }

    /// The fairness part `E_l` of the level `poses`.
    pub fn fairness(&self, poses: &[Pose]) -> f64 {
        let frames: Vec<_> = poses.iter().map(frame).collect();
        self.fairness_of(&frames)
    }

    fn fairness_of(&self, frames: &[Frame]) -> f64 {
        let n = frames.len();
        let m = &self.body.moments;
        residual_range(n, self.spacing.closed())
            .map(|j| {
                let st = self.spacing.stencil(j);
                let (a, b) = second_difference(
                    &st,
                    &frames[(j + n - 1) % n],
                    &frames[j],
                    &frames[(j + 1) % n],
                );
                st.weight * m.squared_sum(&a, &b)
            })
            .sum()
    }
}

/// The entries a second difference is centred at: all when closed, all but the ends when open.
fn residual_range(n: usize, closed: bool) -> std::ops::Range<usize> {
    match (closed, n) {
        (true, _) => 0..n,
        (false, 0..=2) => 0..0,
        (false, _) => 1..n - 1,
    }
}

impl PoseObjective for Smoothing<'_> {
    fn body(&self) -> &Homologous<'_> {
        &self.body
    }

    fn energy(&self, poses: &[Pose]) -> f64 {
        let frames: Vec<_> = poses.iter().map(frame).collect();
        let m = &self.body.moments;
        let data: f64 = self
            .pulls
            .iter()
            .filter_map(|(i, j, pull)| {
                let (f, g) = (&frames[j], &self.targets[i].1);
                pull.map(|mu| mu * m.squared_sum(&(f.0 - g.0), &(f.1 - g.1)))
            })
            .sum();
        self.fairness_of(&frames) + data
    }

    fn pinned(&self, j: usize) -> bool {
        self.pulls.pinned(j)
    }

    fn solve_system<const D: usize, B: TwistSubspace<D>>(
        &self,
        poses: &[Pose],
        bases: &[B],
        newton: bool,
        extra: Option<ExtraCurvature>,
        terms: Option<PoseTerms>,
    ) -> Result<Vec<SVector<f64, D>>, NotPositiveDefinite> {
        let n = poses.len();
        let closed = self.spacing.closed();
        let placed: Vec<_> = poses.iter().map(|p| Placed::of(&self.body, p)).collect();
        // Built by pushing, pose by pose, in the order of the blocks (no zero-filled ones first).
        let mut diag = Vec::with_capacity(n);
        let mut rhs = Vec::with_capacity(n);
        let mut first = Vec::with_capacity(n);
        let mut second = Vec::with_capacity(n);
        crate::variational::with_stencils!(self.spacing, s => self.assemble(&placed, s, |j, blocks, couplings| {
            let mut h = blocks.gauss_newton * (1.0 + DAMPING);
            if newton {
                h += blocks.curvature;
                if let Some(more) = extra.and_then(|e| e(j, &blocks.pull)) {
                    h += more;
                }
            }
            let mut gradient = blocks.gradient;
            if let Some((more, g)) = terms.and_then(|t| t(j, newton)) {
                h += more;
                gradient += g;
            }
            diag.push(bases[j].reduce(&h, &bases[j]));
            rhs.push(bases[j].restrict(&gradient));
            let [to_next, to_far] = couplings;
            if let Some(c) = to_next {
                first.push(bases[j].reduce(&c, &bases[(j + 1) % n]));
            }
            if let Some(c) = to_far {
                second.push(bases[j].reduce(&c, &bases[(j + 2) % n]));
            }
        }));
        let mut sys = BlockPentadiagonal {
            diag,
            first,
            second,
            rhs,
            cyclic: closed,
        };
        for (_, j, pull) in self.pulls.iter() {
            if pull.is_none() {
                sys.pin(j);
            }
        }
        sys.into_solution()
    }
}

impl Smoothing<'_> {
    /// Calls `f(j, blocks, [coupling with j + 1, coupling with j + 2])` for every pose `j` of
    /// the level: its [`PoseSums`] in closed form in the poses (see `PoseBlocks::of`).
    fn assemble(
        &self,
        placed: &[Placed],
        stencils: impl Stencils,
        mut f: impl FnMut(usize, PoseBlocks, [Option<SMatrix<f64, 6, 6>>; 2]),
    ) {
        let m = &self.body.moments;
        let n = placed.len();
        self.sums(placed, stencils, |j, s| {
            let cur = &placed[j];
            let [first, second] = s.couplings;
            f(
                j,
                PoseBlocks::of(m, cur, s.coefficient, &s.e, &s.big_e, None),
                [
                    first.map(|c| PairSums::of(m, c, cur, &placed[(j + 1) % n]).block()),
                    second.map(|c| PairSums::of(m, c, cur, &placed[(j + 2) % n]).block()),
                ],
            );
        });
    }

    /// Calls `f(j, sums)` for every pose `j` of the level, its couplings' scales those with
    /// `j + 1` (through the residuals at `j` and `j + 1`) and with `j + 2` (through the residual
    /// at `j + 1`) where there are such entries. Each residual is formed once.
    pub(super) fn sums(
        &self,
        placed: &[Placed],
        stencils: impl Stencils,
        mut f: impl FnMut(usize, PoseSums<[Option<f64>; 2]>),
    ) {
        let n = placed.len();
        let closed = self.spacing.closed();
        let range = residual_range(n, closed);
        let exists = |j: usize| range.contains(&j);
        // The residual centred at each entry, with its stencil (zero where there is none).
        let residuals: Vec<(Stencil, Vector3<f64>, Matrix3<f64>)> = (0..n)
            .map(|j| {
                if !exists(j) {
                    return (Stencil::UNIFORM, Vector3::zeros(), Matrix3::zeros());
                }
                let st = stencils.at(j);
                let (rq, rr) = placed_residual(
                    &st,
                    &placed[(j + n - 1) % n],
                    &placed[j],
                    &placed[(j + 1) % n],
                );
                (st, rq, rr)
            })
            .collect();
        let pulls: Vec<(usize, Option<f64>)> = self.pulls.iter().map(|(i, _, p)| (i, p)).collect();
        let step = 1usize << self.spacing.level();
        for j in 0..n {
            let cur = &placed[j];
            let mut coefficient = 0.0;
            let mut e = Vector3::zeros();
            let mut big_e = Matrix3::zeros();
            // The residuals at j - 1 (j its plus entry), j (centre) and j + 1 (minus).
            let before = (j + n - 1) % n;
            let after = (j + 1) % n;
            for (k, present) in [
                (j, exists(j)),
                (before, (closed || j > 0) && exists(before)),
                (after, (closed || j + 1 < n) && exists(after)),
            ] {
                if !present {
                    continue;
                }
                let (st, rq, rr) = &residuals[k];
                let own = if k == j {
                    st.centre
                } else if k == before {
                    st.plus
                } else {
                    st.minus
                };
                let c = st.weight * own;
                coefficient += c * own;
                e -= c * rq;
                big_e -= c * rr;
            }
            if j.is_multiple_of(step) {
                let (i, pull) = pulls[j / step];
                if let Some(mu) = pull {
                    let target = &self.targets[i].0;
                    coefficient += mu;
                    e -= mu * (cur.q - target.q);
                    big_e -= mu * (cur.r - target.r);
                }
            }
            let next = (j + 1) % n;
            let first = (closed || j + 1 < n).then(|| {
                let mut c = 0.0;
                if exists(j) {
                    let st = &residuals[j].0;
                    c += st.weight * st.centre * st.plus;
                }
                if exists(next) {
                    let st = &residuals[next].0;
                    c += st.weight * st.minus * st.centre;
                }
                c
            });
            let second = (closed || j + 2 < n).then(|| {
                let st = &residuals[next].0;
                if exists(next) {
                    st.weight * st.minus * st.plus
                } else {
                    0.0
                }
            });
            f(
                j,
                PoseSums {
                    coefficient,
                    e,
                    big_e,
                    couplings: [first, second],
                },
            );
        }
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use crate::kinematics::{helical_displacement, Twist};
    use crate::motion::{FeatureSet, TwistVector};
    use crate::timing::Approximation;
    use nalgebra::{DMatrix, Isometry3, Point3, Translation3, UnitQuaternion};

    pub(in crate::motion) fn features() -> FeatureSet {
        FeatureSet {
            points: vec![
                Point3::new(0.5, 0.3, -0.2),
                Point3::new(-0.4, 0.1, 0.6),
                Point3::new(0.2, -0.7, 0.1),
                Point3::new(1.1, 0.4, 0.3),
            ],
            weights: vec![0.5, 1.0, 1.5, 2.0],
        }
    }

    pub(in crate::motion) fn pose(t: f64) -> Pose {
        Isometry3::from_parts(
            Translation3::new(3.0 * t.cos(), 2.0 * t.sin(), 0.4 * (3.0 * t).sin() + 1.0),
            UnitQuaternion::from_scaled_axis(Vector3::new(0.3 * t, -0.2, t.sin())),
        )
    }

    /// The step's system is the Newton system of the objective: its matrix half the Hessian
    /// and its right-hand side minus half the gradient of the energy in the twists of the poses
    /// (each moved by the helical motion of its twist), by central differences, open and
    /// closed, with non-uniform times, a pinned entry and pulled ones.
    #[test]
    fn the_system_is_the_energys_newton_system() {
        let f = features();
        for closed in [false, true] {
            let n0 = 4;
            let keys = vec![0.7, 1.6, 0.9, 1.3][..if closed { n0 } else { n0 - 1 }].to_vec();
            let spacing = Spacing::new(keys, closed, 1);
            let stiffness = vec![Some(0.8), None, Some(2.5), Some(0.0)];
            let pulls = Approximation::new(stiffness, closed).unwrap().pulls(1);
            let n = if closed { 2 * n0 } else { 2 * n0 - 1 };
            let poses: Vec<_> = (0..n).map(|j| pose(0.45 * j as f64)).collect();
            let given: Vec<_> = (0..n0).map(|i| pose(0.9 * i as f64 + 0.2)).collect();
            let body = Homologous::centred(&f, &poses);
            let objective = Smoothing::new(body, &spacing, &pulls, &given);
            let placed: Vec<_> = poses
                .iter()
                .map(|p| Placed::of(&objective.body, p))
                .collect();
            let mut h = DMatrix::<f64>::zeros(6 * n, 6 * n);
            let mut g = DMatrix::<f64>::zeros(6 * n, 1);
            objective.assemble(&placed, &spacing, |j, b, couplings| {
                let d = b.gauss_newton + b.curvature;
                h.view_mut((6 * j, 6 * j), (6, 6)).copy_from(&d);
                g.view_mut((6 * j, 0), (6, 1)).copy_from(&b.gradient);
                for (k, c) in couplings.iter().enumerate() {
                    if let Some(c) = c {
                        let m = (j + k + 1) % n;
                        let mut v = h.view_mut((6 * j, 6 * m), (6, 6));
                        v += c;
                        let mut v = h.view_mut((6 * m, 6 * j), (6, 6));
                        v += c.transpose();
                    }
                }
            });
            // Each pose moved by the helical motion of its own twist (one twist per pose, the
            // components summed, so that the second differences are those of exp).
            let energy = |x: &[(usize, usize, f64)]| {
                let mut twists = vec![TwistVector::zeros(); n];
                for &(j, k, s) in x {
                    twists[j][k] += s;
                }
                let origin = Translation3::from(objective.body.origin);
                let moved: Vec<_> = poses
                    .iter()
                    .zip(&twists)
                    .map(|(p, t)| {
                        let tw = Twist {
                            c: t.fixed_rows::<3>(0).into(),
                            cbar: t.fixed_rows::<3>(3).into(),
                        };
                        origin * helical_displacement(&tw) * origin.inverse() * p
                    })
                    .collect();
                objective.energy(&moved)
            };
            let e = 1e-4;
            let scale = h.amax();
            for a in 0..6 * n {
                let (ja, ka) = (a / 6, a % 6);
                let grad = (energy(&[(ja, ka, e)]) - energy(&[(ja, ka, -e)])) / (2.0 * e);
                assert!(
                    (g[a] + grad / 2.0).abs() < 1e-6 * scale,
                    "{closed} gradient {a}"
                );
                for b in 0..6 * n {
                    let (jb, kb) = (b / 6, b % 6);
                    let fd = (energy(&[(ja, ka, e), (jb, kb, e)])
                        - energy(&[(ja, ka, e), (jb, kb, -e)])
                        - energy(&[(ja, ka, -e), (jb, kb, e)])
                        + energy(&[(ja, ka, -e), (jb, kb, -e)]))
                        / (4.0 * e * e);
                    assert!(
                        (h[(a, b)] - fd / 2.0).abs() < 1e-5 * scale,
                        "{closed} ({a}, {b}): {} vs {}",
                        h[(a, b)],
                        fd / 2.0
                    );
                }
            }
        }
    }
}

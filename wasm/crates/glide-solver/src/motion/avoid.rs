//! Obstacles in motion mode (docs/avoid.md): every feature point of the inserted poses keeps
//! outside every obstacle. The optimisation of a subdivision step (Alg. 2) minimises F_2 with the
//! points' distances as constraints through the augmented Lagrangian of [`Penalty`], the outer
//! loop updating the multipliers; the key poses are kept, and the final poses are checked.

use super::{
    apply_twists, backtrack, obstacle_distance, solve_twists_with, summed_curvature, Homologous,
    Linearised, Outer, Penalty, PoseObjective, Refinement, Step, TwistVector, WholeSpace,
    MAX_OUTER_STEPS,
};
use crate::kinematics::Pose;
use crate::linalg::NotPositiveDefinite;
use crate::scene::{problem_list, Obstacle, Problem, ProblemKind};
use crate::variational::Spacing;
use crate::Budget;
use nalgebra::{Matrix3, Point3, SMatrix, Vector3};

/// How far inside an obstacle a feature point may be: the clearance tolerance of 0.
pub const OBSTACLE_TOLERANCE: f64 = 1e-9;

/// The constraint of point `p` (body frame) at `pose` against `obstacle`, linearised in the
/// pose's twist about `origin`: the distance, its gradient `(q x n, n)` and its second
/// derivative (the point's velocity through the distance's Hessian, and the helical curvature).
fn constraint(
    pose: &Pose,
    p: &Point3<f64>,
    obstacle: &Obstacle,
    origin: &Vector3<f64>,
) -> Linearised {
    let x = (pose * p).coords;
    let f = obstacle_distance(obstacle, &x);
    let (n, q) = (f.normal, x - origin);
    let mut gradient = TwistVector::zeros();
    gradient.fixed_rows_mut::<3>(0).copy_from(&q.cross(&n));
    gradient.fixed_rows_mut::<3>(3).copy_from(&n);
    let mut v = SMatrix::<f64, 3, 6>::zeros();
    v.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(-q.cross_matrix()));
    v.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&Matrix3::identity());
    Linearised {
        value: f.value,
        gradient,
        hessian: v.transpose() * f.hessian * v + summed_curvature(&(n * q.transpose()), &n),
    }
}

/// Every variable pose's constraints: each of `points` against each obstacle (none at a pose
/// `pinned` holds where it is: it is kept, and checked with the final poses).
fn constraints(
    poses: &[Pose],
    points: &[Point3<f64>],
    obstacles: &[Obstacle],
    origin: &Vector3<f64>,
    pinned: impl Fn(usize) -> bool,
) -> Vec<Vec<Linearised>> {
    poses
        .iter()
        .enumerate()
        .map(|(i, pose)| {
            if pinned(i) {
                return Vec::new();
            }
            points
                .iter()
                .flat_map(|p| {
                    obstacles
                        .iter()
                        .map(move |o| constraint(pose, p, o, origin))
                })
                .collect()
        })
        .collect()
}

/// What the avoiding optimisation of one step did.
pub struct Avoided {
    /// Inner (Newton) steps spent over every outer step.
    pub iterations: usize,
    /// Whether the constraints hold and the last inner loop reached its tolerance.
    pub converged: bool,
    /// F_2 of the poses made.
    pub energy: f64,
}

/// The optimisation of the variable poses `new` of `objective` (Alg. 2's, Newton steps with
/// backtracking: the inserted poses of an interpolating step, or every free pose of an
/// approximating one, whose objective adds the data term) with `points` (body frame) kept
/// outside `obstacles` at every pose the objective does not pin: inner loops until a step moves
/// the feature points by less than `tolerance`, at most `max_iterations` each, and outer steps
/// on the multipliers until the constraints hold to [`OBSTACLE_TOLERANCE`].
#[allow(clippy::too_many_arguments)]
pub fn optimise_avoiding<O: PoseObjective>(
    objective: &O,
    new: &mut [Pose],
    points: &[Point3<f64>],
    obstacles: &[Obstacle],
    max_iterations: usize,
    tolerance: f64,
    budget: Option<&Budget>,
) -> Result<Avoided, NotPositiveDefinite> {
    let body = objective.body();
    let mut penalty = Penalty::new(new.len(), body.moments.mass);
    let origin = body.origin;
    let pinned = |i: usize| objective.pinned(i);
    let mut iterations = 0;
    let mut energy = objective.energy(new);
    for _ in 0..MAX_OUTER_STEPS {
        let mut stationary = false;
        for _ in 0..max_iterations {
            if budget.is_some_and(Budget::exceeded) {
                return Ok(Avoided {
                    iterations,
                    converged: false,
                    energy,
                });
            }
            iterations += 1;
            let cs = constraints(new, points, obstacles, &origin, pinned);
            let merit = |cs: &[Vec<Linearised>], p: &Penalty| -> f64 {
                cs.iter().enumerate().map(|(i, c)| p.merit(i, c)).sum()
            };
            let e0 = energy + merit(&cs, &penalty);
            let terms = |i: usize, newton: bool| penalty.terms(i, &cs[i], newton);
            let twists = solve_twists_with(
                objective,
                new,
                Step::Newton,
                |_| WholeSpace,
                None,
                Some(&terms),
            )?;
            let base = new.to_vec();
            let mut last = energy;
            let accepted = backtrack(e0, |scale| {
                new.copy_from_slice(&base);
                apply_twists(body, new, &twists, scale);
                last = objective.energy(new);
                Some(
                    last + merit(
                        &constraints(new, points, obstacles, &origin, pinned),
                        &penalty,
                    ),
                )
            });
            if accepted.is_none() {
                new.copy_from_slice(&base);
                stationary = true;
                break;
            }
            energy = last;
            if body.squared_moves(&base, new) < tolerance {
                stationary = true;
                break;
            }
        }
        if !stationary {
            break;
        }
        let cs = constraints(new, points, obstacles, &origin, pinned);
        match penalty.update(&cs, 0.5 * OBSTACLE_TOLERANCE) {
            Outer::Done => {
                return Ok(Avoided {
                    iterations,
                    converged: true,
                    energy,
                })
            }
            Outer::Again => {}
            // The problem has no feasible point near: the best motion, reported by the check.
            Outer::Stuck { .. } => break,
        }
    }
    Ok(Avoided {
        iterations,
        converged: false,
        energy,
    })
}

/// The `collision` runs of a motion's final poses: where one of `points` (each called `what` in
/// the message: a feature point, a vertex) lies inside an obstacle by more than
/// [`OBSTACLE_TOLERANCE`] (`worst`: the deepest).
pub fn obstacle_problems(
    poses: &[Pose],
    points: &[Point3<f64>],
    what: &str,
    obstacles: &[Obstacle],
    closed: bool,
) -> Vec<Problem> {
    let deepest: Vec<Option<(f64, usize, usize)>> = poses
        .iter()
        .map(|pose| {
            let mut worst: Option<(f64, usize, usize)> = None;
            for (j, p) in points.iter().enumerate() {
                for (k, o) in obstacles.iter().enumerate() {
                    let d = -obstacle_distance(o, &(pose * p).coords).value;
                    if d > OBSTACLE_TOLERANCE && worst.is_none_or(|w| d > w.0) {
                        worst = Some((d, j, k));
                    }
                }
            }
            worst
        })
        .collect();
    let depth: Vec<_> = deepest.iter().map(|d| d.map(|d| d.0)).collect();
    problem_list(ProblemKind::Collision, &depth, closed, false, |at, d| {
        let (_, j, k) = deepest[at].expect("a run's worst pose has a depth");
        format!("collision: {what} {j} lies {d:.6} inside obstacle {k} at pose {at}")
    })
}

/// One step of Alg. 2 with `points` (body frame) kept outside `obstacles` (see
/// [`optimise_avoiding`]).
#[allow(clippy::too_many_arguments)]
pub fn subdivide_motion_avoiding(
    poses: &[Pose],
    features: &super::FeatureSet,
    spacing: &Spacing,
    max_iterations: usize,
    tolerance: f64,
    step: usize,
    budget: Option<&Budget>,
    points: &[Point3<f64>],
    obstacles: &[Obstacle],
) -> Result<super::MotionStep, crate::error::NumericError> {
    let singular = |what: &str| crate::error::NumericError::NotPositiveDefinite {
        step,
        what: what.to_string(),
    };
    let mut new = super::insert_poses(poses, features, spacing)
        .map_err(|_| singular("barycentre subdivision"))?;
    let body = Homologous::centred(features, poses);
    let out = optimise_avoiding(
        &Refinement::new(body, poses, spacing),
        &mut new,
        points,
        obstacles,
        max_iterations,
        tolerance,
        budget,
    )
    .map_err(|_| singular("velocity fields of the inserted poses"))?;
    Ok(super::MotionStep {
        poses: crate::variational::interleave(poses, &new),
        iterations: out.iterations,
        converged: out.converged || max_iterations == 0,
        energy: Some(out.energy),
    })
}

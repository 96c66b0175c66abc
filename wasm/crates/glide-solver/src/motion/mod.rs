//! Unconstrained rigid-body motion design by variational subdivision (paper Sect. 4, Alg. 2):
//! each step inserts a pose between neighbours (Sect. 4.2) and optimises all inserted poses
//! at once on the feature points' trajectories (Sect. 4.3) until eq. (28) falls below T.

mod features;
mod homologous;
mod insertion;
mod optimization;

pub use features::{FeatureSet, Moments};
pub use homologous::Homologous;
pub use insertion::{half_rotation, insert_poses, subdivide_points};
pub use optimization::{
    apply_twists, backtrack, frame, optimisation_step, refined_energy, second_difference,
    solve_twists, ExtraCurvature, Frame, Step, TwistVector,
};

use crate::error::{NumericError, SolveError};
use crate::kinematics::Pose;
use crate::scene::{FeatureChoice, Level, Scene, SolveResult, Stats};
use crate::variational::interleave;
use crate::Budget;
use nalgebra::SMatrix;

/// Outcome of one subdivision step of a motion.
pub struct MotionStep {
    /// The refined poses (old and inserted, interleaved).
    pub poses: Vec<Pose>,
    pub iterations: usize,
    pub converged: bool,
}

/// Fairness energy of a motion: the weighted sum over feature points of the squared second
/// differences of their trajectories, in closed form in the poses (see [`Moments`]).
pub fn motion_energy(features: &FeatureSet, poses: &[Pose], closed: bool) -> f64 {
    let n = poses.len();
    if n < 3 {
        return 0.0;
    }
    let moments = features.moments();
    let frames: Vec<_> = poses.iter().map(frame).collect();
    let range = if closed { 0..n } else { 1..n - 1 };
    range
        .map(|i| {
            let (a, b) =
                second_difference(&frames[(i + n - 1) % n], &frames[i], &frames[(i + 1) % n]);
            moments.squared_sum(&a, &b)
        })
        .sum()
}

/// The feature points a scene's motion is computed with. The motion depends only on the
/// features' mass, barycentre and inertia (Prop. 8), so more than six are replaced by their six
/// inertia points: the same motion, at less cost per pose.
pub fn scene_features(given: &FeatureSet, choice: FeatureChoice) -> FeatureSet {
    match choice {
        FeatureChoice::Given if given.len() <= 6 => given.clone(),
        FeatureChoice::Given | FeatureChoice::Inertia => given.inertia_points(),
    }
}

/// One step of Alg. 2.
pub fn subdivide_motion(
    poses: &[Pose],
    features: &FeatureSet,
    closed: bool,
    max_iterations: usize,
    tolerance: f64,
    step: usize,
) -> Result<MotionStep, NumericError> {
    subdivide_motion_within(
        poses,
        features,
        closed,
        max_iterations,
        tolerance,
        step,
        None,
    )
}

/// [`subdivide_motion`], whose optimisation also stops (not converged, with the poses so far)
/// once `budget` is spent.
pub fn subdivide_motion_within(
    poses: &[Pose],
    features: &FeatureSet,
    closed: bool,
    max_iterations: usize,
    tolerance: f64,
    step: usize,
    budget: Option<&Budget>,
) -> Result<MotionStep, NumericError> {
    let singular = |what: &str| NumericError::NotPositiveDefinite {
        step,
        what: what.to_string(),
    };
    let mut new =
        insert_poses(poses, features, closed).map_err(|_| singular("barycentre subdivision"))?;
    let body = Homologous::centred(features, poses);
    let mut iterations = 0;
    let mut converged = false;
    while iterations < max_iterations && !budget.is_some_and(Budget::exceeded) {
        let before = new.clone();
        optimisation_step::<6>(&body, poses, &mut new, closed, Step::Newton, |_| {
            SMatrix::<f64, 6, 6>::identity()
        })
        .map_err(|_| singular("velocity fields of the inserted poses"))?;
        iterations += 1;
        let val = body.squared_moves(&before, &new);
        if !val.is_finite() {
            return Err(NumericError::Pose {
                step,
                index: 0,
                reason: "the optimisation produced non-finite poses".into(),
            });
        }
        if val < tolerance {
            converged = true;
            break;
        }
    }
    if max_iterations == 0 {
        converged = true;
    }
    Ok(MotionStep {
        poses: interleave(poses, &new),
        iterations,
        converged,
    })
}

/// Mode `motion`.
pub fn solve(scene: &Scene, budget: &Budget) -> Result<SolveResult, SolveError> {
    let given = FeatureSet::uniform(scene.features.as_deref().unwrap_or_default());
    let features = scene_features(&given, scene.options.feature_points);
    let closed = scene.closed;
    let level = |poses: Vec<Pose>, iterations: Vec<usize>, converged: bool| Level {
        energy: motion_energy(&features, &poses, closed),
        poses,
        iterations,
        converged,
        ..Level::default()
    };
    let mut levels = vec![level(scene.poses.clone(), Vec::new(), true)];
    let mut stats = Stats {
        converged: true,
        ..Stats::default()
    };
    for step in 1..=scene.steps {
        if budget.spent_before(step, scene.steps, &mut stats) {
            break;
        }
        let prev = &levels.last().expect("level 0 exists").poses;
        let out = subdivide_motion_within(
            prev,
            &features,
            closed,
            scene.max_iterations,
            scene.tolerance,
            step,
            Some(budget),
        )?;
        // The optimisation stops short of M unconverged only when the budget ran out.
        let cut = !out.converged && out.iterations < scene.max_iterations;
        if cut {
            stats.converged = false;
            budget.spent_during(step, scene.steps, out.iterations, &mut stats);
        } else if !out.converged {
            stats.converged = false;
            stats.notes.push(format!(
                "subdivision step {step}: the optimisation did not reach the tolerance in {} steps",
                scene.max_iterations
            ));
        }
        levels.push(Level {
            time_ms: budget.elapsed_ms(),
            ..level(out.poses, vec![out.iterations], out.converged)
        });
        if cut {
            break;
        }
    }
    stats.energy = levels.last().map_or(0.0, |l| l.energy);
    Ok(SolveResult {
        mode: scene.mode,
        closed,
        levels,
        stats,
    })
}

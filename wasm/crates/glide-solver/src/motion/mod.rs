//! Unconstrained rigid-body motion design by variational subdivision (paper Sect. 4, Alg. 2):
//! each step inserts a pose between neighbours (Sect. 4.2) and optimises all inserted poses
//! at once on the feature points' trajectories (Sect. 4.3) until eq. (28) falls below T.

mod avoid;
mod features;
mod homologous;
mod insertion;
pub mod mesh_body;
mod obstacles;
mod optimization;
mod penalty;
mod separated;
mod smoothing;
mod subspace;

pub use avoid::{
    obstacle_problems, optimise_avoiding, subdivide_motion_avoiding, Avoided, OBSTACLE_TOLERANCE,
};
pub use features::{FeatureSet, Moments};
pub use homologous::Homologous;
pub use insertion::{half_rotation, insert_poses};
pub use obstacles::{obstacle_distance, FieldPoint};
pub use optimization::{
    allowed, apply_twists, backtrack, frame, optimisation_step, refined_energy, second_difference,
    solve_twists, solve_twists_with, summed_curvature, ExtraCurvature, Frame, PoseObjective,
    PoseTerms, Refinement, Step, Stepped, TwistVector,
};
pub use penalty::{
    Linearised, Outer, Penalty, MAX_OUTER_STEPS, PENALTY_GROWTH, PENALTY_MAX, PENALTY_START,
};

use separated::separated_step;
pub use smoothing::Smoothing;
pub use subspace::{TwistSubspace, WholeSpace};

use crate::budget::Budget;
use crate::error::{InputError, NumericError, SolveError};
use crate::kinematics::Pose;
use crate::levels::{subdivide_levels, Refined, Subdivision};
use crate::linalg::NotPositiveDefinite;
use crate::scene::{BodyMesh, Common, FeatureChoice, Level, Mode, MotionInput, Note, SolveResult};
use crate::timing::{Pulls, Timing};
use crate::variational::{interleave, Spacing, Stencils};
use mesh_body::{NoArea, SurfaceReason, NO_AREA};

/// Outcome of one subdivision step of a motion.
pub struct MotionStep {
    /// The refined poses (old and inserted, interleaved).
    pub poses: Vec<Pose>,
    /// Optimisation steps spent.
    pub iterations: usize,
    /// Whether the optimisation reached the tolerance.
    pub converged: bool,
    /// F_2 of `poses`, where an optimisation step computed it.
    pub energy: Option<f64>,
}

/// Fairness energy `E_l` of a motion, the level whose stencils `spacing` gives: the weighted
/// sum over feature points of the squared (divided) second differences of their trajectories,
/// in closed form in the poses (see [`Moments`]).
pub fn motion_energy(features: &FeatureSet, poses: &[Pose], spacing: &Spacing) -> f64 {
    let n = poses.len();
    if n < 3 {
        return 0.0;
    }
    let moments = features.moments();
    let frames: Vec<_> = poses.iter().map(frame).collect();
    let range = if spacing.closed() { 0..n } else { 1..n - 1 };
    crate::variational::with_stencils!(spacing, stencils => range
        .map(|i| {
            let st = stencils.at(i);
            let (a, b) = second_difference(
                &st,
                &frames[(i + n - 1) % n],
                &frames[i],
                &frames[(i + 1) % n],
            );
            st.weight * moments.squared_sum(&a, &b)
        })
        .sum())
}

/// The RMS distance of the feature points between each input pose `given` and its entry of
/// `level` (the final level's poses, `levels` steps): `stats.key_deviation` of an approximating
/// motion or glide.
pub fn key_deviations(
    features: &FeatureSet,
    given: &[Pose],
    level: &[Pose],
    levels: usize,
) -> Vec<f64> {
    let moments = features.moments();
    given
        .iter()
        .enumerate()
        .map(|(i, g)| {
            let (a, b) = (frame(g), frame(&level[i << levels]));
            (moments.squared_sum(&(b.0 - a.0), &(b.1 - a.1)) / moments.mass).sqrt()
        })
        .collect()
}

/// The distances that chord-like key times are made of (docs/timing.md): the RMS distance of
/// the feature points between neighbouring poses (closed: the last back to the first too).
pub fn key_distances(features: &FeatureSet, poses: &[Pose], closed: bool) -> Vec<f64> {
    let moments = features.moments();
    let frames: Vec<_> = poses.iter().map(frame).collect();
    let n = frames.len();
    let m = if closed { n } else { n - 1 };
    (0..m)
        .map(|i| {
            let (a, b) = (&frames[i], &frames[(i + 1) % n]);
            (moments.squared_sum(&(b.0 - a.0), &(b.1 - a.1)) / moments.mass).sqrt()
        })
        .collect()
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

/// One step of Alg. 2, `spacing` the refined level's; with a `budget`, the optimisation also
/// stops (not converged, with the poses so far) once it is spent.
pub fn subdivide_motion(
    poses: &[Pose],
    features: &FeatureSet,
    spacing: &Spacing,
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
        insert_poses(poses, features, spacing).map_err(|_| singular("barycentre subdivision"))?;
    let objective = Refinement::new(Homologous::centred(features, poses), poses, spacing);
    // Uniform times take the paper's step (Sect. 4.3), non-uniform ones the separated step
    // (docs/timing.md): the same Newton's method, with a fifth of the factorisation's work.
    let (iterations, converged, energy) = optimise_poses(
        |var, energy| {
            if spacing.is_uniform() {
                optimisation_step(&objective, var, Step::Newton, |_| WholeSpace, energy)
            } else {
                separated_step(&objective, var, energy)
            }
        },
        &mut new,
        max_iterations,
        tolerance,
        step,
        budget,
        "velocity fields of the inserted poses",
    )?;
    Ok(MotionStep {
        poses: interleave(poses, &new),
        iterations,
        converged,
        energy,
    })
}

/// One level of an approximating motion (docs/timing.md, "Approximation"), `spacing` its
/// stencils: step `step` of `poses` (from step 1 on with poses inserted between them as Alg. 2
/// inserts them), every pose but the pinned ones optimised by Newton steps on `A_l`, the input
/// poses `given` pulled by `pulls`, until the feature points move by less than `tolerance`.
/// With `obstacles` (docs/avoid.md), `points` (body frame) keep outside them at every free pose:
/// the data term is then part of the objective the augmented Lagrangian adds the constraints to.
#[allow(clippy::too_many_arguments)]
pub fn smooth_motion(
    poses: &[Pose],
    features: &FeatureSet,
    spacing: &Spacing,
    pulls: &Pulls,
    given: &[Pose],
    max_iterations: usize,
    tolerance: f64,
    step: usize,
    budget: Option<&Budget>,
    points: &[nalgebra::Point3<f64>],
    obstacles: &[crate::scene::Obstacle],
) -> Result<MotionStep, NumericError> {
    let mut all = if step == 0 {
        poses.to_vec()
    } else {
        let new = insert_poses(poses, features, spacing).map_err(|_| {
            NumericError::NotPositiveDefinite {
                step,
                what: "barycentre subdivision".into(),
            }
        })?;
        interleave(poses, &new)
    };
    let objective = Smoothing::new(Homologous::centred(features, poses), spacing, pulls, given);
    if !obstacles.is_empty() {
        let out = optimise_avoiding(
            &objective,
            &mut all,
            points,
            obstacles,
            max_iterations,
            tolerance,
            budget,
        )
        .map_err(|_| NumericError::NotPositiveDefinite {
            step,
            what: "velocity fields of the poses".into(),
        })?;
        return Ok(MotionStep {
            poses: all,
            iterations: out.iterations,
            converged: out.converged || max_iterations == 0,
            energy: None,
        });
    }
    let (iterations, converged, _) = optimise_poses(
        |var, energy| separated_step(&objective, var, energy),
        &mut all,
        max_iterations,
        tolerance,
        step,
        budget,
        "velocity fields of the poses",
    )?;
    Ok(MotionStep {
        poses: all,
        iterations,
        converged,
        energy: None,
    })
}

/// Newton steps of Alg. 2 (`step(var, energy)`, `energy` the objective before it where known)
/// on the variable poses `var` until the feature points move by less than `tolerance` (eq. 28),
/// at most `max_iterations` of them (or until `budget` is spent): the steps spent, whether they
/// converged and the objective after the last one. `what` names the system in the error where
/// it is singular.
fn optimise_poses(
    mut take: impl FnMut(&mut [Pose], Option<f64>) -> Result<Stepped, NotPositiveDefinite>,
    var: &mut [Pose],
    max_iterations: usize,
    tolerance: f64,
    step: usize,
    budget: Option<&Budget>,
    what: &str,
) -> Result<(usize, bool, Option<f64>), NumericError> {
    let mut iterations = 0;
    let mut energy = None;
    while iterations < max_iterations && !budget.is_some_and(Budget::exceeded) {
        let stepped = take(var, energy).map_err(|_| NumericError::NotPositiveDefinite {
            step,
            what: what.into(),
        })?;
        energy = Some(stepped.energy);
        iterations += 1;
        if !stepped.moved.is_finite() {
            return Err(NumericError::Pose {
                step,
                index: 0,
                reason: "the optimisation produced non-finite poses".into(),
            });
        }
        if stepped.moved < tolerance {
            return Ok((iterations, true, energy));
        }
    }
    Ok((iterations, max_iterations == 0, energy))
}

/// Alg. 2 as the level loop runs it.
struct MotionLevels<'a> {
    features: FeatureSet,
    timing: &'a Timing,
    max_iterations: usize,
    tolerance: f64,
    /// The input poses, which an approximating scene pulls its input entries towards.
    given: &'a [Pose],
    /// The body's feature points as given, and the obstacles they keep outside.
    points: &'a [nalgebra::Point3<f64>],
    obstacles: &'a [crate::scene::Obstacle],
}

impl Subdivision for MotionLevels<'_> {
    const MODE: Mode = Mode::Motion;

    type Entries = Vec<Pose>;

    fn step(
        &self,
        poses: &Self::Entries,
        step: usize,
        budget: &Budget,
    ) -> Result<Refined<Self::Entries>, NumericError> {
        let spacing = self.timing.timeline.spacing(step);
        let out = match &self.timing.approximation {
            Some(a) => smooth_motion(
                poses,
                &self.features,
                &spacing,
                &a.pulls(step),
                self.given,
                self.max_iterations,
                self.tolerance,
                step,
                Some(budget),
                self.points,
                self.obstacles,
            )?,
            None if self.obstacles.is_empty() => subdivide_motion(
                poses,
                &self.features,
                &spacing,
                self.max_iterations,
                self.tolerance,
                step,
                Some(budget),
            )?,
            None => subdivide_motion_avoiding(
                poses,
                &self.features,
                &spacing,
                self.max_iterations,
                self.tolerance,
                step,
                Some(budget),
                self.points,
                self.obstacles,
            )?,
        };
        Ok(Refined::optimised(
            out.poses,
            out.iterations,
            out.converged,
            self.max_iterations,
        )
        .with_energy(out.energy))
    }

    fn level(&self, poses: &Self::Entries, level: usize, energy: Option<f64>) -> Level {
        let spacing = self.timing.timeline.spacing(level);
        Level {
            energy: energy.unwrap_or_else(|| motion_energy(&self.features, poses, &spacing)),
            poses: poses.clone(),
            ..Level::default()
        }
    }

    fn not_converged(&self, step: usize, _iterations: &[usize]) -> Note {
        Note::NotConverged {
            step,
            max_iterations: self.max_iterations,
        }
    }
}

/// Mode `motion`.
pub fn solve(
    common: &Common,
    input: &MotionInput,
    timing: &Timing,
    budget: &Budget,
) -> Result<SolveResult, SolveError> {
    let (features, note) = motion_features(common, input)?;
    let (points, what) = obstacle_points(input);
    let mode = MotionLevels {
        features,
        timing,
        max_iterations: common.max_iterations,
        tolerance: common.tolerance,
        given: &input.poses,
        points,
        obstacles: &input.obstacles,
    };
    let solved = subdivide_levels(&mode, input.poses.clone(), common, timing, budget)?;
    let mut result = solved.result;
    if !input.obstacles.is_empty() {
        let found = obstacle_problems(&solved.last, points, what, &input.obstacles, common.closed);
        result.stats.problems.extend(found);
    }
    result.stats.notes.extend(note);
    result.stats.features = Some(
        mode.features
            .points
            .iter()
            .map(|p| [p.x, p.y, p.z])
            .collect(),
    );
    Ok(result)
}

/// The points of the body that the obstacles keep outside, and what the collision messages call
/// one (docs/avoid.md, `obstacles`): the given feature points, else the body mesh's vertices
/// (not its six inertia points, which lie inside the body).
fn obstacle_points(input: &MotionInput) -> (&[nalgebra::Point3<f64>], &'static str) {
    match &input.body {
        Some(mesh) if input.features.is_empty() => (&mesh.vertices, "vertex"),
        _ => (&input.features, "feature point"),
    }
}

/// The six inertia points of a body mesh (docs/cad.md, "Bodies from meshes"), with a note where
/// its surface stands for it.
/// The feature points a motion scene's fairness is measured on (the given ones, or six
/// inertia points of the features or of the body mesh), with the body mesh's note.
pub fn motion_features(
    common: &Common,
    input: &MotionInput,
) -> Result<(FeatureSet, Option<Note>), InputError> {
    let (given, note) = match (&input.body, input.features.is_empty()) {
        (Some(mesh), true) => body_features(mesh)?,
        _ => (FeatureSet::uniform(&input.features), None),
    };
    Ok((scene_features(&given, common.options.feature_points), note))
}

fn body_features(mesh: &BodyMesh) -> Result<(FeatureSet, Option<Note>), InputError> {
    let (properties, surface) = mesh_body::mass_properties(&mesh.vertices, &mesh.triangles)
        .map_err(|NoArea| InputError::new("body.mesh.triangles", NO_AREA))?;
    let note = surface.map(|reason| Note::BodySurface {
        open_edge: match reason {
            SurfaceReason::Open { edge } => Some(edge),
            SurfaceReason::ZeroVolume => None,
        },
    });
    Ok((properties.inertia_points(), note))
}

//! Gliding motion design (paper Sect. 5, Alg. 3): a fair motion of a moving surface Phi in
//! point contact with a fixed surface Psi through key contact poses. Each subdivision step
//! inserts contact poses (Sect. 5.2), optimises their rotations about the common normals
//! (eqs. 36-42), then optimises them under the gliding constraint (eqs. 44-50) and restores
//! contact along the common normal (eq. 51).

mod avoid;
mod common_normal;
mod constraint;
mod contact;
mod contact_problems;
mod features;
mod gouging;
mod insertion;
mod key_tilt;
mod phases;
mod relative_curvature;
mod sample;

pub use crate::scene::ContactLost;
pub use avoid::{
    displacement, within_range, Clearance, LevelAvoidance, NoClearance, PoseAt, PoseReport, Poses,
    Source, StepAvoidance, DISCOVERY_MARGIN,
};
pub use common_normal::{
    restore_contact, Contact, COMMON_NORMAL_TOLERANCE, MAX_COMMON_NORMAL_ITERATIONS,
};
pub use constraint::{gliding_basis, rotation_basis, GlidingBasis};
pub use contact::{
    contact_error, contact_error_at, contact_pose, contact_pose_at, ContactError, ContactJets,
};
pub use contact_problems::{contact_problems, CONTACT_GAP_TOLERANCE, DOMAIN_EDGE_TOLERANCE};
pub use features::{surface_features, SURFACE_SAMPLES};
pub use gouging::{
    gouges, gouging_notes, relative_curvature_min, relative_curvatures, GOUGING_TOLERANCE,
    MAX_GOUGING_NOTES,
};
pub use insertion::{insert_contact_poses, Inserted};
pub use key_tilt::{tilt_key, TiltedKey};
pub use phases::{optimise_contacts, GlideOptions, Phases};
pub use relative_curvature::{gap_model, GapModel};
pub use sample::sample_glide;

use crate::budget::Budget;
use crate::curve::CurveOptions;
use crate::error::{NumericError, SolveError};
use crate::kinematics::Pose;
use crate::levels::{subdivide_levels, Refined, Subdivided, Subdivision};
use crate::motion::{motion_energy, scene_features, FeatureSet, Homologous, Refinement, Smoothing};
use crate::scene::{
    Common, ContactParams, CurveMethod, GlideInput, Level, Mode, Note, Options,
    PAPER_CONSTRAINED_FROM_STEP,
};
use crate::surface::Surface;
use crate::timing::{Pulls, Timing};
use crate::variational::{interleave, Spacing};
use std::cell::RefCell;

/// A gliding motion: poses, their contact parameters and the surfaces' jets there (what the
/// next step and the final level's checks read, kept from where they were found).
#[derive(Clone, Debug, PartialEq)]
pub struct Gliding {
    /// The poses of the moving surface.
    pub poses: Vec<Pose>,
    /// The contact parameters of each pose.
    pub contacts: Vec<ContactParams>,
    /// Both surfaces' jets at each contact.
    pub jets: Vec<ContactJets>,
}

impl Gliding {
    /// The motion of `poses` with these contacts, the jets evaluated there.
    pub fn new<F: Surface + ?Sized, M: Surface + ?Sized>(
        fixed: &F,
        moving: &M,
        poses: Vec<Pose>,
        contacts: Vec<ContactParams>,
    ) -> Gliding {
        let jets = contacts
            .iter()
            .map(|c| ContactJets::at(fixed, moving, c))
            .collect();
        Gliding {
            poses,
            contacts,
            jets,
        }
    }
}

/// What one subdivision step of Alg. 3 did.
pub struct GlideStep {
    /// The refined motion (old and inserted poses, interleaved).
    pub motion: Gliding,
    /// Optimisation steps of the rotation phase (37) and the constrained phase (46).
    pub iterations: [usize; 2],
    /// Whether both phases reached the tolerance, with contact restored everywhere.
    pub converged: bool,
    /// Poses where contact could not be restored, with the reason.
    pub failures: Vec<Note>,
    /// Inserted poses whose contact point had to be put on a surface's domain edge.
    pub notes: Vec<Note>,
    /// Whether the time budget ran out during the step (its poses are then not fully optimised).
    pub budget_exceeded: bool,
    /// The energy of the refined poses, where an optimisation step computed it.
    pub energy: Option<f64>,
    /// With a clearance to keep: how its constraints ended at the inserted poses.
    pub avoid: Option<StepAvoidance>,
}

/// One step of Alg. 3, `spacing` the refined level's; with a `budget`, its optimisations also
/// stop once it is spent: the poses so far (each in exact contact) are returned, not converged,
/// with `budget_exceeded` set.
#[allow(clippy::too_many_arguments)]
pub fn subdivide_glide<F: Surface + ?Sized, M: Surface + ?Sized>(
    fixed: &F,
    moving: &M,
    motion: &Gliding,
    features: &FeatureSet,
    spacing: &Spacing,
    opts: &GlideOptions,
    step: usize,
    budget: Option<&Budget>,
) -> Result<GlideStep, NumericError> {
    subdivide_glide_with(
        fixed,
        moving,
        motion,
        features,
        spacing,
        opts,
        step,
        budget,
        None::<&NoClearance>,
    )
}

/// [`subdivide_glide`] keeping the clearance `avoid` at the inserted poses, where given
/// (docs/avoid.md): its constraints enter the constrained phase, which then runs an outer loop
/// over their multipliers.
#[allow(clippy::too_many_arguments)]
pub fn subdivide_glide_with<F: Surface + ?Sized, M: Surface + ?Sized, C: Clearance>(
    fixed: &F,
    moving: &M,
    motion: &Gliding,
    features: &FeatureSet,
    spacing: &Spacing,
    opts: &GlideOptions,
    step: usize,
    budget: Option<&Budget>,
    avoid: Option<&C>,
) -> Result<GlideStep, NumericError> {
    let (mut new, notes) =
        inserted_contact_poses(fixed, moving, motion, spacing, opts, step, budget)?;
    let objective = Refinement::new(
        Homologous::centred(features, &motion.poses),
        &motion.poses,
        spacing,
    );
    let out = optimise_contacts(
        fixed, moving, &objective, &mut new, opts, true, step, budget, avoid,
    )?;
    Ok(GlideStep {
        motion: Gliding {
            poses: interleave(&motion.poses, &new.poses),
            contacts: interleave(&motion.contacts, &new.contacts),
            jets: interleave(&motion.jets, &new.jets),
        },
        iterations: out.iterations,
        converged: out.converged,
        failures: out.failures,
        notes,
        budget_exceeded: out.budget_exceeded,
        energy: out.energy,
        avoid: out.avoid,
    })
}

/// One level of an approximating gliding motion (docs/timing.md, "Approximation"), `spacing`
/// its stencils: step `step` of `motion` (from step 1 on, refined by the interpolating step of
/// Alg. 3 first), every pose but the pinned ones optimised as Alg. 3 optimises inserted ones
/// (turning about its common normal, then gliding with its contact sliding on both surfaces) on
/// `A_l`, the input poses `given` pulled by `pulls`. With a clearance `avoid` (docs/avoid.md) its
/// constraints enter that constrained phase at every pose but the pinned ones: the free input
/// poses are then avoiding poses like the inserted ones, the data term part of their objective.
#[allow(clippy::too_many_arguments)]
pub fn smooth_glide<F: Surface + ?Sized, M: Surface + ?Sized, C: Clearance>(
    fixed: &F,
    moving: &M,
    motion: &Gliding,
    features: &FeatureSet,
    spacing: &Spacing,
    pulls: &Pulls,
    given: &[Pose],
    opts: &GlideOptions,
    step: usize,
    budget: Option<&Budget>,
    avoid: Option<&C>,
) -> Result<GlideStep, NumericError> {
    let (mut all, notes, mut iterations) = if step == 0 {
        (motion.clone(), Vec::new(), [0, 0])
    } else {
        // The interpolating step first: it places the inserted poses where the level starts.
        let refined =
            subdivide_glide(fixed, moving, motion, features, spacing, opts, step, budget)?;
        (refined.motion, refined.notes, refined.iterations)
    };
    let body = Homologous::centred(features, &motion.poses);
    let objective = Smoothing::new(body, spacing, pulls, given);
    // After the interpolating step every pose is close to where the level puts it: the
    // constrained phase alone finishes it (the rotation phase is its cheap start).
    let rotations = step == 0;
    let out = optimise_contacts(
        fixed, moving, &objective, &mut all, opts, rotations, step, budget, avoid,
    )?;
    iterations[0] += out.iterations[0];
    iterations[1] += out.iterations[1];
    Ok(GlideStep {
        motion: all,
        iterations,
        converged: out.converged,
        failures: out.failures,
        notes,
        budget_exceeded: out.budget_exceeded,
        energy: None,
        avoid: out.avoid,
    })
}

/// The most minimisations of Alg. 1 that place one step's new contact points on a surface. Those
/// points only start the pose optimisation, which moves them to its own optimum; a curve step
/// still descending after this many is crawling along a flat valley of its energy (uneven key
/// times on a curved surface: 50 minimisations without converging), where more buy the poses
/// nothing (docs/benchmarks/timing.md). With uniform times the examples' steps need at most 9.
pub const INSERTION_CURVE_ITERATIONS: usize = 12;

/// The contact poses one step inserts between the entries of `motion` (Sect. 5.2, the curve
/// scheme with the level's `spacing` on both surfaces), with the notes on where it had to fall
/// back.
fn inserted_contact_poses<F: Surface + ?Sized, M: Surface + ?Sized>(
    fixed: &F,
    moving: &M,
    motion: &Gliding,
    spacing: &Spacing,
    opts: &GlideOptions,
    step: usize,
    budget: Option<&Budget>,
) -> Result<(Gliding, Vec<Note>), NumericError> {
    let curve = CurveOptions {
        max_iterations: opts.max_iterations.min(INSERTION_CURVE_ITERATIONS),
        tolerance: opts.tolerance,
        method: CurveMethod::Tangential,
    };
    let Inserted {
        poses,
        contacts,
        jets,
        notes,
    } = insert_contact_poses(
        fixed,
        moving,
        &motion.poses,
        &motion.contacts,
        spacing,
        &curve,
        step,
        budget,
    )?;
    Ok((
        Gliding {
            poses,
            contacts,
            jets,
        },
        notes,
    ))
}

/// The contact gap and normal angle ([`contact_error`]) at every pose of a motion: what its
/// stats and its `contact_lost` check read, evaluated once.
pub fn contact_errors(m: &Gliding) -> Vec<(f64, f64)> {
    m.poses
        .iter()
        .zip(&m.jets)
        .map(|(p, j)| contact_error_at(j, p))
        .collect()
}

/// The key poses of a scene.
pub fn key_motion(input: &GlideInput) -> Result<Gliding, SolveError> {
    let mut m = Gliding {
        poses: Vec::new(),
        contacts: Vec::new(),
        jets: Vec::new(),
    };
    for (i, c) in input.contacts.iter().enumerate() {
        let contact = ContactParams {
            fixed_uv: c.fixed_uv,
            moving_uv: c.moving_uv,
        };
        let jets = ContactJets::at(&input.fixed.surface, &input.moving.surface, &contact);
        let pose = contact_pose_at(&jets, c.angle)
            .map_err(|e| crate::error::InputError::new(format!("contacts[{i}]"), e.to_string()))?;
        m.poses.push(pose);
        m.contacts.push(contact);
        m.jets.push(jets);
    }
    Ok(m)
}

/// The feature points a gliding scene measures fairness on.
pub fn glide_features(input: &GlideInput, options: &Options) -> FeatureSet {
    match &input.features {
        Some(f) => scene_features(&FeatureSet::uniform(f), options.feature_points),
        None => surface_features(&input.moving.surface),
    }
}

/// Alg. 3 as the level loop runs it.
struct GlideLevels<'a, F: ?Sized, M: ?Sized, C> {
    fixed: &'a F,
    moving: &'a M,
    features: FeatureSet,
    common: &'a Common,
    timing: &'a Timing,
    /// The key poses, which an approximating scene pulls its input entries towards.
    given: Vec<Pose>,
    /// The clearance the inserted poses keep, and how each step's avoidance ended.
    avoid: Option<&'a C>,
    avoided: RefCell<Vec<StepAvoidance>>,
}

impl<F: Surface + ?Sized, M: Surface + ?Sized, C: Clearance> Subdivision
    for GlideLevels<'_, F, M, C>
{
    const MODE: Mode = Mode::Glide;

    type Entries = Gliding;

    fn step(
        &self,
        current: &Gliding,
        step: usize,
        budget: &Budget,
    ) -> Result<Refined<Gliding>, NumericError> {
        let (fixed, moving, features) = (self.fixed, self.moving, &self.features);
        let opts = GlideOptions {
            max_iterations: self.common.max_iterations,
            tolerance: self.common.tolerance,
            // Avoidance needs the gliding freedom at every step; level 0 of an approximating
            // motion is optimised as step 1 is.
            constrained: self.avoid.is_some()
                || step.max(1) >= self.common.options.constrained_from_step,
        };
        let spacing = self.timing.timeline.spacing(step);
        let pulls = self.timing.approximation.as_ref().map(|a| a.pulls(step));
        let run = |opts: &GlideOptions| match &pulls {
            Some(pulls) => smooth_glide(
                fixed,
                moving,
                current,
                features,
                &spacing,
                pulls,
                &self.given,
                opts,
                step,
                Some(budget),
                self.avoid,
            ),
            None => subdivide_glide_with(
                fixed,
                moving,
                current,
                features,
                &spacing,
                opts,
                step,
                Some(budget),
                self.avoid,
            ),
        };
        let mut notes = Vec::new();
        let mut out = run(&opts)?;
        if let Some(a) = out.avoid.take() {
            self.avoided.borrow_mut().push(a);
        }
        // Without the avoidance a fallback would give up what it kept clear.
        if opts.constrained
            && self.avoid.is_none()
            && !out.converged
            && !out.budget_exceeded
            && step < PAPER_CONSTRAINED_FROM_STEP
        {
            // Before the paper's schedule would constrain, fall back to its rotation phase alone.
            let cause = out.failures.first().cloned().map(Box::new);
            let rotation_only = GlideOptions {
                constrained: false,
                ..opts
            };
            out = run(&rotation_only)?;
            notes.push(Note::ConstrainedDropped { step, cause });
        }
        notes.extend(out.notes);
        Ok(Refined {
            entries: out.motion,
            iterations: out.iterations.to_vec(),
            converged: out.converged,
            budget_exceeded: out.budget_exceeded,
            notes,
            failures: out.failures,
            energy: out.energy,
        })
    }

    fn level(&self, m: &Gliding, level: usize, energy: Option<f64>) -> Level {
        let spacing = self.timing.timeline.spacing(level);
        Level {
            energy: energy.unwrap_or_else(|| motion_energy(&self.features, &m.poses, &spacing)),
            poses: m.poses.clone(),
            contacts: m.contacts.clone(),
            ..Level::default()
        }
    }

    fn not_converged(&self, step: usize, _iterations: &[usize]) -> Note {
        Note::NotConverged {
            step,
            max_iterations: self.common.max_iterations,
        }
    }
}

/// Alg. 3 on a scene's glide input at the key times and approximation of `timing`: the level
/// loop's mode, and the key poses it starts from.
pub fn subdivision<'a>(
    common: &'a Common,
    input: &'a GlideInput,
    timing: &'a Timing,
) -> Result<(impl Subdivision<Entries = Gliding> + 'a, Gliding), SolveError> {
    let keys = key_motion(input)?;
    Ok((
        levels(common, input, timing, &keys, None::<&NoClearance>),
        keys,
    ))
}

/// Alg. 3's level loop mode for `input` from the key poses `keys`, keeping the clearance
/// `avoid` where given.
fn levels<'a, C: Clearance>(
    common: &'a Common,
    input: &'a GlideInput,
    timing: &'a Timing,
    keys: &Gliding,
    avoid: Option<&'a C>,
) -> GlideLevels<'a, crate::surface::AnySurface, crate::surface::AnySurface, C> {
    GlideLevels {
        fixed: &input.fixed.surface,
        moving: &input.moving.surface,
        features: glide_features(input, &common.options),
        common,
        timing,
        given: keys.poses.clone(),
        avoid,
        avoided: RefCell::new(Vec::new()),
    }
}

/// Mode `glide`: every level, and the final motion (its poses, contacts and jets).
pub fn solve(
    common: &Common,
    input: &GlideInput,
    timing: &Timing,
    budget: &Budget,
) -> Result<Subdivided<Gliding>, SolveError> {
    Ok(solve_with(common, input, timing, budget, None::<&NoClearance>)?.0)
}

/// Mode `glide` keeping the clearance `avoid` at every inserted pose, where given
/// (docs/avoid.md); also returns how each step's avoidance ended.
pub fn solve_with<C: Clearance>(
    common: &Common,
    input: &GlideInput,
    timing: &Timing,
    budget: &Budget,
    avoid: Option<&C>,
) -> Result<(Subdivided<Gliding>, Vec<StepAvoidance>), SolveError> {
    let keys = key_motion(input)?;
    let mode = levels(common, input, timing, &keys, avoid);
    let solved = subdivide_levels(&mode, keys, common, timing, budget)?;
    Ok((solved, mode.avoided.into_inner()))
}

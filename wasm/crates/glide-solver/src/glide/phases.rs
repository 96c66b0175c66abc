//! The optimisation of one subdivision step of Alg. 3 (paper Sect. 5.3): rotations of the
//! variable poses about their common normals (eqs. 36-42), then twists under the gliding
//! constraint (eqs. 44-50) with contact restored along the common normals (eq. 51), for any
//! [`PoseObjective`]: the inserted poses of an interpolating step, or every free pose of an
//! approximating one (docs/timing.md).

use super::{
    gap_model, gliding_basis, restore_contact, rotation_basis, Clearance, ContactJets, Gliding,
    LevelAvoidance, Poses, StepAvoidance,
};
use crate::budget::Budget;
use crate::error::NumericError;
use crate::kinematics::{Line, Pose};
use crate::motion::{
    apply_twists, backtrack, optimisation_step, solve_twists_with, Outer, PoseObjective, Step,
    MAX_OUTER_STEPS,
};
use crate::scene::{ContactParams, Note};
use crate::surface::{Domain, Jet, Surface};
use nalgebra::Vector2;

/// Settings of one subdivision step.
#[derive(Clone, Copy, Debug)]
pub struct GlideOptions {
    /// M: most optimisation steps per phase.
    pub max_iterations: usize,
    /// T: the optimisation stops once the squared feature-point moves are below it.
    pub tolerance: f64,
    /// Whether this step runs the constrained optimisation after the rotation phase.
    pub constrained: bool,
}

/// What the optimisation of one step did.
pub struct Phases {
    /// Optimisation steps of the rotation phase (37) and the constrained phase (46).
    pub iterations: [usize; 2],
    /// Whether both phases reached the tolerance, with contact restored everywhere.
    pub converged: bool,
    /// Poses where contact could not be restored, with the reason.
    pub failures: Vec<Note>,
    /// Whether the time budget ran out (the poses are then not fully optimised).
    pub budget_exceeded: bool,
    /// The objective at the poses, where an optimisation step computed it.
    pub energy: Option<f64>,
    /// With a clearance to keep: how its constraints ended at the variable poses.
    pub avoid: Option<StepAvoidance>,
}

/// The common normal line at a contact (the fixed surface's jet there), in the working frame
/// whose origin is `origin`.
fn normal_line(jet: &Jet, origin: &nalgebra::Vector3<f64>) -> Option<Line> {
    jet.normal().map(|n| Line::through(&(jet.p - origin), &n))
}

/// Where Newton's method for the common normal starts after a step: the contact parameters
/// moved by their first-order change `d` (`GapModel::drift` times the step), each side where
/// that stays in its domain (else as they were).
fn drifted(
    fd: &Domain,
    md: &Domain,
    c: &ContactParams,
    d: &nalgebra::Vector4<f64>,
) -> (Vector2<f64>, Vector2<f64>) {
    let moved = |domain: &Domain, uv: Vector2<f64>, by: Vector2<f64>| {
        let to = domain.canonicalize(uv + by);
        if domain.contains(to) {
            to
        } else {
            uv
        }
    };
    (
        moved(fd, c.fixed_uv, Vector2::new(d[0], d[1])),
        moved(md, c.moving_uv, Vector2::new(d[2], d[3])),
    )
}

/// Optimises the variable poses `var` of `objective` (each in exact contact, and kept so):
/// the rotation phase (where `rotations`, or where the step is not constrained), then, when
/// `opts.constrained`, the constrained phase. With a `budget`, the optimisations also stop once
/// it is spent: the poses so far are kept, not converged, with `budget_exceeded` set. Poses the
/// objective pins are not moved. With a clearance `avoid` (docs/avoid.md), its constraints enter
/// the constrained phase, which then runs an outer loop over their multipliers.
#[allow(clippy::too_many_arguments)]
pub fn optimise_contacts<
    F: Surface + ?Sized,
    M: Surface + ?Sized,
    O: PoseObjective,
    C: Clearance,
>(
    fixed: &F,
    moving: &M,
    objective: &O,
    var: &mut Gliding,
    opts: &GlideOptions,
    rotations: bool,
    step: usize,
    budget: Option<&Budget>,
    avoid: Option<&C>,
) -> Result<Phases, NumericError> {
    let spent = || budget.is_some_and(Budget::exceeded);
    let mut cut = false;
    let (fd, md) = (fixed.domain(), moving.domain());
    let body = objective.body();
    let singular = |what: &str| NumericError::NotPositiveDefinite {
        step,
        what: what.to_string(),
    };
    let lines = |jets: &[ContactJets]| -> Result<Vec<Line>, NumericError> {
        jets.iter()
            .enumerate()
            .map(|(i, j)| {
                normal_line(&j.fixed, &body.origin).ok_or_else(|| NumericError::Pose {
                    step,
                    index: i,
                    reason: "the fixed surface has no normal at the contact point".into(),
                })
            })
            .collect()
    };
    let Gliding {
        poses: new,
        contacts: new_contacts,
        jets: new_jets,
    } = var;

    // Phase 1: rotations about the common normals; contact stays exact.
    let axes = lines(new_jets)?;
    let mut j1 = 0;
    let rotations = rotations || !opts.constrained;
    let mut converged1 = opts.max_iterations == 0 || !rotations;
    let mut energy = None;
    while rotations && j1 < opts.max_iterations {
        if spent() {
            cut = true;
            break;
        }
        let stepped = optimisation_step(
            objective,
            new,
            Step::Newton,
            |i| rotation_basis(&axes[i]),
            energy,
        )
        .map_err(|_| singular("rotations about the common normals"))?;
        energy = Some(stepped.energy);
        j1 += 1;
        if stepped.moved < opts.tolerance {
            converged1 = true;
            break;
        }
    }

    // Phase 2: the gliding constraint, then contact restored along the common normals.
    let mut j2 = 0;
    let mut converged2 = true;
    let mut failures = Vec::new();
    let mut avoiding = match (avoid, opts.constrained) {
        (Some(c), true) => {
            let poses = Poses {
                poses: new,
                contacts: new_contacts,
                jets: new_jets,
            };
            Some(LevelAvoidance::start(
                c,
                poses,
                body.origin,
                body.moments.mass,
                |i| objective.pinned(i),
            ))
        }
        _ => None,
    };
    let mut stuck = None;
    // With a clearance, the inner loop runs again after each update of its multipliers.
    let mut outer = 0;
    let mut again = opts.constrained;
    while std::mem::take(&mut again) {
        let mut inner = 0;
        converged2 = opts.max_iterations == 0;
        while inner < opts.max_iterations && failures.is_empty() && !cut {
            if spent() {
                cut = true;
                break;
            }
            inner += 1;
            let axes = lines(new_jets)?;
            // The contact-restoring translation -gap n is of second order in the step: its
            // curvature completes the Newton step (None where the contact is not isolated).
            let gaps: Vec<_> = (0..new.len())
                .map(|i| gap_model(&new_jets[i], &new[i], &body.origin))
                .collect();
            let restore_term = |i: usize, g: &nalgebra::Vector3<f64>| {
                gaps[i].as_ref().map(|m| -g.dot(&axes[i].dir) * m.hessian)
            };
            if let Some(a) = avoiding.as_mut() {
                let normals: Vec<_> = axes.iter().map(|l| l.dir).collect();
                a.linearise(&gaps, &normals);
            }
            let terms = |i: usize, newton: bool| avoiding.as_ref().and_then(|a| a.terms(i, newton));
            let twists = solve_twists_with(
                objective,
                new,
                Step::Newton,
                |i| gliding_basis(&axes[i]),
                Some(&restore_term),
                avoiding.is_some().then_some(&terms as _),
            )
            .map_err(|_| singular("twists under the gliding constraint"))?;
            let (base, base_contacts, base_jets) =
                (new.clone(), new_contacts.clone(), new_jets.clone());
            let saved = avoiding.as_ref().map(LevelAvoidance::save);
            // The objective at the poses as they are: what the last step returned, if one ran.
            let e0 = energy.unwrap_or_else(|| objective.energy(&base));
            // The merit adds the constraints' terms at the poses as they are: the current ones
            // (the start, the accepted trial and the outer step each evaluated them there).
            let merit0 = e0 + avoiding.as_ref().map_or(0.0, LevelAvoidance::merit);
            let mut last = e0;
            let mut lost = None;
            // A trial: the scaled helical motions, then contact restored along the common normals.
            // It sets every pose's jets where it succeeds; a rejected step puts back the base's.
            let trial = |scale: f64,
                         poses: &mut Vec<Pose>,
                         contacts: &mut Vec<ContactParams>,
                         jets: &mut Vec<ContactJets>| {
                poses.copy_from_slice(&base);
                contacts.copy_from_slice(&base_contacts);
                apply_twists(body, poses, &twists, scale);
                for i in 0..poses.len() {
                    if objective.pinned(i) {
                        continue;
                    }
                    let c = contacts[i];
                    let (a, b) = match &gaps[i] {
                        Some(m) => drifted(&fd, &md, &c, &(m.drift * (twists[i] * scale))),
                        None => (c.fixed_uv, c.moving_uv),
                    };
                    match restore_contact(fixed, moving, &poses[i], a, b) {
                        Ok(r) => {
                            poses[i] = r.pose;
                            contacts[i] = ContactParams {
                                fixed_uv: r.fixed_uv,
                                moving_uv: r.moving_uv,
                            };
                            jets[i] = r.jets;
                        }
                        Err(e) => return Err((i, e)),
                    }
                }
                Ok(())
            };
            let mut out_of_time = false;
            let accepted = backtrack(merit0, |scale| {
                // A trial restores contact at every pose: stop between trials once out of time.
                if spent() {
                    out_of_time = true;
                    return None;
                }
                match trial(scale, new, new_contacts, new_jets) {
                    Ok(()) => {
                        // Contact held at this (shorter) step: a longer one that lost it does
                        // not make the point a failure.
                        lost = None;
                        last = objective.energy(new);
                        Some(match avoiding.as_mut() {
                            Some(a) => {
                                last + a.evaluate(Poses {
                                    poses: new,
                                    contacts: new_contacts,
                                    jets: new_jets,
                                })
                            }
                            None => last,
                        })
                    }
                    Err(e) => {
                        lost = Some(e);
                        None
                    }
                }
            });
            j2 += 1;
            match accepted {
                // The last trial was the accepted one: `new` holds its poses already.
                Some(_) => {
                    energy = Some(last);
                    if body.squared_moves(&base, new) < opts.tolerance {
                        converged2 = true;
                        break;
                    }
                }
                None => {
                    new.copy_from_slice(&base);
                    new_contacts.copy_from_slice(&base_contacts);
                    new_jets.copy_from_slice(&base_jets);
                    if let (Some(a), Some(saved)) = (avoiding.as_mut(), saved) {
                        a.restore(saved);
                    }
                    energy = Some(e0);
                    if out_of_time {
                        cut = true;
                        break;
                    }
                    match lost {
                        // The shortest trial lost contact: say where, keep the poses in contact.
                        Some((i, e)) => failures.push(Note::ContactNotRestored {
                            step,
                            pose: i,
                            reason: e,
                        }),
                        // No shorter step lowers the objective: a minimum to working precision.
                        None => converged2 = true,
                    }
                    break;
                }
            }
        }
        let Some(a) = avoiding.as_mut() else { break };
        if !converged2 || !failures.is_empty() || cut {
            break;
        }
        outer += 1;
        let poses = Poses {
            poses: new,
            contacts: new_contacts,
            jets: new_jets,
        };
        match a.outer(poses) {
            Outer::Done => break,
            Outer::Again if outer < MAX_OUTER_STEPS => again = true,
            Outer::Again => {
                converged2 = false;
                break;
            }
            Outer::Stuck { violation } => {
                stuck = Some(violation);
                break;
            }
        }
    }
    let avoid = avoiding.map(|a| StepAvoidance {
        poses: a.summary(),
        outer_steps: outer,
        stuck,
    });
    Ok(Phases {
        iterations: [j1, j2],
        converged: converged1 && converged2 && failures.is_empty() && !cut,
        failures,
        budget_exceeded: cut,
        energy,
        avoid,
    })
}

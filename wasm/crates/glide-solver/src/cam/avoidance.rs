//! Collision-free gliding as a solve (docs/avoid.md): the gliding levels keep the body's
//! clearance ([`BodyClearance`]) at every inserted pose, and the final poses are checked
//! afresh: `stats.avoid`, the `collision` runs of the poses that still fall short, and a note
//! saying why (a kept key pose that collides, no tilt inside the cutting region that clears).

use super::clearance::{clearance_tolerance, BodyClearance};
use super::tool::Tool;
use crate::budget::Budget;
use crate::error::SolveError;
use crate::glide::{Clearance as _, Gliding, PoseAt, PoseReport, Source, StepAvoidance};
use crate::scene::{
    cutter_radii, problem_list, Avoid, AvoidStats, Common, ContactParams, GlideInput, KeyRule,
    MovedPose, Note, ProblemKind, SolveResult,
};
use crate::surface::AnySurface;
use crate::timing::Timing;

/// The body's clearance in a glide scene: the tool where the scene has one, else the moving
/// surface itself.
pub fn scene_clearance<'a>(
    input: &'a GlideInput,
    clearance: f64,
) -> BodyClearance<'a, AnySurface, AnySurface> {
    let tool = input.tool.and_then(|spec| {
        cutter_radii(&input.moving).map(|(big_r, r)| Tool::new(big_r, r, Some(spec)))
    });
    BodyClearance::new(
        &input.fixed.surface,
        &input.moving.surface,
        tool,
        &input.obstacles,
        clearance,
    )
}

/// Mode `glide` with `avoid` at the key times and approximation of `timing`; `check` runs the
/// final level's checks on the avoiding motion (before its `collision` runs are replaced by the
/// clearance's). With `"keys": "tilt"`, each kept key pose that collides is tilted first
/// ([`crate::glide::tilt_key`]) where that clears it; the levels then keep the tilted keys.
pub fn solve(
    common: &Common,
    input: &GlideInput,
    avoid: Avoid,
    timing: &Timing,
    budget: &Budget,
    check: impl FnOnce(&Gliding, &mut SolveResult),
) -> Result<SolveResult, SolveError> {
    let clearance = scene_clearance(input, avoid.clearance);
    let keys = crate::glide::key_motion(input)?;
    let tolerance = clearance_tolerance(avoid.clearance);
    let approximation = timing.approximation.as_ref();
    // The key poses the levels keep: every one when interpolating, the pinned ones when
    // approximating (the others are free poses of every level, and avoid like inserted ones).
    let kept = |k: usize| approximation.is_none_or(|a| a.pinned(k));
    let mut key_reports = reports(&clearance, &keys);
    let tilt = avoid.keys == KeyRule::Tilt;
    let mut tilted = Vec::new();
    let mut contacts = input.contacts.clone();
    if tilt {
        let features = crate::glide::glide_features(input, &common.options);
        for (k, key) in input.contacts.iter().enumerate() {
            if !kept(k) || key_reports[k].lowest >= -tolerance {
                continue;
            }
            let Some(t) = crate::glide::tilt_key(
                &input.fixed.surface,
                &input.moving.surface,
                &clearance,
                &features,
                key,
                common.tolerance,
                common.max_iterations,
            ) else {
                continue;
            };
            // The tilted key is searched afresh: it replaces the key only where that clears it.
            let one = Gliding::new(
                &input.fixed.surface,
                &input.moving.surface,
                vec![t.pose],
                vec![ContactParams {
                    fixed_uv: t.contact.fixed_uv,
                    moving_uv: t.contact.moving_uv,
                }],
            );
            let report = clearance.report(&at(&one, 0));
            if report.lowest >= -tolerance {
                contacts[k] = t.contact;
                key_reports[k] = report;
                tilted.push(k);
            }
        }
    }
    let tilted_input = (!tilted.is_empty()).then(|| GlideInput {
        contacts,
        ..input.clone()
    });
    let solved_input = tilted_input.as_ref().unwrap_or(input);
    let mut notes = Vec::new();
    for (k, r) in key_reports.iter().enumerate() {
        if kept(k) && r.lowest < -tolerance {
            notes.push(Note::KeyCollides {
                key: k,
                part: r.part,
                what: what(r.source),
                short: -r.lowest,
                required: level_of(&clearance, r, avoid.clearance),
                tilt,
            });
        }
    }
    let free = crate::glide::solve(common, input, timing, budget)?
        .result
        .stats
        .energy;
    let (solved, steps) =
        crate::glide::solve_with(common, solved_input, timing, budget, Some(&clearance))?;
    let (mut result, motion) = (solved.result, solved.last);
    check(&motion, &mut result);
    let done = result.levels.len() - 1;
    let n = motion.poses.len();
    let kept_final = |i: usize| is_key(i, done) && kept(i >> done);
    // Each final pose's clearance as it was last checked: a kept key pose's at the start, an
    // inserted pose's at the end of its level (which searched the whole body there), neither
    // moved since. Approximating, every free pose moves at every level: the final level's
    // check is the one.
    // A level whose optimisation stopped short (not converged, or the budget spent) may have
    // moved its poses after their last check: those are measured afresh below.
    let settled = |l: usize| {
        result
            .levels
            .get(l + 1)
            .is_some_and(|level| level.converged)
            && !result.stats.budget_exceeded
    };
    let mut finals = vec![None; n];
    for (k, r) in key_reports.iter().enumerate() {
        if kept(k) {
            finals[k << done] = Some(*r);
        }
    }
    if approximation.is_some() {
        if let Some(s) = steps
            .last()
            .filter(|s| s.poses.len() == n && done > 0 && settled(done - 1))
        {
            for (i, (r, _)) in s.poses.iter().enumerate() {
                if !kept_final(i) {
                    finals[i] = Some(*r);
                }
            }
        }
    } else {
        for (l, s) in steps
            .iter()
            .enumerate()
            .take(done)
            .filter(|&(l, _)| settled(l))
        {
            for (j, (r, _)) in s.poses.iter().enumerate() {
                finals[(2 * j + 1) << (done - l - 1)] = Some(*r);
            }
        }
    }
    // A level that ran without the avoidance (none, as it forces the constrained phase) or
    // stopped short would leave its poses unchecked: they are checked here.
    let finals: Vec<PoseReport> = finals
        .into_iter()
        .enumerate()
        .map(|(i, r)| r.unwrap_or_else(|| clearance.report(&at(&motion, i))))
        .collect();
    let short = collision_runs(
        &clearance,
        &finals,
        avoid.clearance,
        common.closed,
        &mut result,
    );
    let stats = &mut result.stats;
    let inserted_short: Vec<usize> = (0..n)
        .filter(|&i| short[i].is_some() && !kept_final(i))
        .collect();
    if let Some(&worst) = inserted_short
        .iter()
        .max_by(|&&a, &&b| short[a].partial_cmp(&short[b]).expect("finite"))
    {
        let r = &finals[worst];
        let v = motion.contacts[worst].moving_uv.y;
        let cutting = clearance.contact_range().is_some_and(|(lo, hi)| {
            let v = crate::glide::within_range(v, lo, hi);
            (v - lo).abs() < 1e-6 || (v - hi).abs() < 1e-6
        });
        notes.push(Note::ClearanceNotReached {
            poses: inserted_short.len(),
            worst,
            part: r.part,
            what: what(r.source),
            short: -r.lowest,
            required: level_of(&clearance, r, avoid.clearance),
            cutting,
        });
    }
    let min_clearance = finals
        .iter()
        .map(|r| r.clearance)
        .fold(f64::INFINITY, f64::min);
    let mut moved = if approximation.is_some() {
        moved_free_poses(&steps, n)
    } else {
        moved_poses(&steps, done)
    };
    moved.extend(tilted.iter().map(|k| k << done));
    moved.sort_unstable();
    let moved: Vec<MovedPose> = moved
        .into_iter()
        .map(|pose| {
            let c = finals[pose].clearance;
            MovedPose {
                pose,
                clearance: c.is_finite().then_some(c),
            }
        })
        .collect();
    stats.avoid = Some(AvoidStats {
        clearance: avoid.clearance,
        min_clearance: min_clearance.is_finite().then_some(min_clearance),
        active_poses: moved.len(),
        energy_ratio: if free > 0.0 { stats.energy / free } else { 1.0 },
        moved,
    });
    stats.notes.extend(notes);
    Ok(result)
}

/// A glide scene with obstacles but without `avoid`: the final poses checked against the
/// obstacles and the fixed surface (each part at its level, the clearance 0), their `collision`
/// runs in place of the whole-tool check's.
pub fn check_obstacles(
    common: &Common,
    input: &GlideInput,
    motion: &Gliding,
    result: &mut SolveResult,
) {
    let clearance = scene_clearance(input, 0.0);
    let finals = reports(&clearance, motion);
    collision_runs(&clearance, &finals, 0.0, common.closed, result);
}

/// The `collision` runs of the final poses whose clearance (`finals`) falls short of the one
/// required, `c`, by more than its tolerance, in place of the whole-tool check's (they are its
/// penetrations and the clearance's shortfalls, measured afresh); returns each pose's shortfall.
fn collision_runs(
    clearance: &BodyClearance<AnySurface, AnySurface>,
    finals: &[PoseReport],
    c: f64,
    closed: bool,
    result: &mut SolveResult,
) -> Vec<Option<f64>> {
    let tolerance = clearance_tolerance(c);
    let short: Vec<_> = finals
        .iter()
        .map(|r| (r.lowest < -tolerance).then_some(-r.lowest))
        .collect();
    let problems = &mut result.stats.problems;
    problems.retain(|p| p.kind != ProblemKind::Collision);
    problems.extend(problem_list(
        ProblemKind::Collision,
        &short,
        closed,
        false,
        |at, d| {
            let r = &finals[at];
            format!(
                "collision: the {}'s {} lies {d:.6} within the required clearance {} of {} at pose {at}",
                body_name(clearance),
                r.part,
                level_of(clearance, r, c),
                what(r.source)
            )
        },
    ));
    short
}

/// Pose `i` of `m`.
fn at(m: &Gliding, i: usize) -> PoseAt<'_> {
    PoseAt {
        pose: &m.poses[i],
        contact: &m.contacts[i],
        jets: &m.jets[i],
    }
}

/// The clearance at every pose of `m`, searched afresh.
fn reports(c: &BodyClearance<AnySurface, AnySurface>, m: &Gliding) -> Vec<PoseReport> {
    (0..m.poses.len()).map(|i| c.report(&at(m, i))).collect()
}

/// The clearance a report's constraint asks for: 0 for the cutting end against the fixed
/// surface, `c` else.
fn level_of(c: &BodyClearance<AnySurface, AnySurface>, r: &PoseReport, required: f64) -> f64 {
    match r.source {
        Source::Fixed if c.is_cutting_end(r.part) => 0.0,
        _ => required,
    }
}

fn what(source: Source) -> String {
    match source {
        Source::Fixed => "the fixed surface".into(),
        Source::Obstacle(k) => format!("obstacle {k}"),
    }
}

fn body_name(c: &BodyClearance<AnySurface, AnySurface>) -> &'static str {
    if c.contact_range().is_some() {
        "tool"
    } else {
        "body"
    }
}

/// The final poses of an approximating motion whose final level's avoidance had an active
/// constraint (its poses are the final ones; `n` of them).
fn moved_free_poses(steps: &[StepAvoidance], n: usize) -> Vec<usize> {
    steps
        .last()
        .filter(|s| s.poses.len() == n)
        .map(|s| {
            s.poses
                .iter()
                .enumerate()
                .filter(|(_, p)| p.1)
                .map(|(j, _)| j)
                .collect()
        })
        .unwrap_or_default()
}

/// Whether final pose `i` of `steps` subdivision steps is a key pose.
fn is_key(i: usize, steps: usize) -> bool {
    i.is_multiple_of(1 << steps)
}

/// The final poses whose level's avoidance had an active constraint, in the final level's
/// order (inserted pose `j` of step `l` is final pose `(2 j + 1) 2^(done - l - 1)`).
fn moved_poses(steps: &[StepAvoidance], done: usize) -> Vec<usize> {
    let mut moved: Vec<usize> = steps
        .iter()
        .enumerate()
        .take(done)
        .flat_map(|(l, s)| {
            s.poses
                .iter()
                .enumerate()
                .filter(|(_, p)| p.1)
                .map(move |(j, _)| (2 * j + 1) << (done - l - 1))
        })
        .collect();
    moved.sort_unstable();
    moved
}

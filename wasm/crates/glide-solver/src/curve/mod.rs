//! Variational subdivision for curves and for curves on surfaces (paper Sect. 2, Alg. 1): each
//! step keeps the points and inserts a fair point between each neighbouring pair, computed by the
//! tangential method (Alg. 1) or by the parameter domain method (Remark 1); mode `curve`.

mod lift;
mod parameter_domain;
pub mod polygon;
mod tangential;

pub use parameter_domain::insert as parameter_domain_insert;

use crate::error::{NumericError, SolveError};
use crate::scene::{CurveMethod, Level, Mode, Scene, SolveResult, Stats};
use crate::surface::Surface;
use crate::variational::{interleave, polygon_energy};
use crate::Budget;
use nalgebra::Vector2;

/// Options of one surface-curve subdivision step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveOptions {
    /// Alg. 1's M: most minimisations of F_2 per step.
    pub max_iterations: usize,
    /// Alg. 1's T: a step has converged once a minimisation lowers F_2 by at most this.
    pub tolerance: f64,
    pub method: CurveMethod,
}

/// The points one subdivision step inserts.
#[derive(Clone, Debug, PartialEq)]
pub struct StepOutcome {
    /// Canonical parameters of the inserted points; entry `i` lies between input `i` and `i + 1`
    /// (N - 1 of them for an open polygon, N for a closed one).
    pub inserted: Vec<Vector2<f64>>,
    /// Optimisation steps spent (minimisations of F_2; the parameter domain method's one solve).
    pub iterations: usize,
    /// Whether the tolerance was reached within the allowed steps.
    pub converged: bool,
}

/// One subdivision step on the surface points with canonical parameters `uv`.
///
/// Fails when a linear system is singular, a projection fails, or an inserted point leaves the
/// surface's domain (a curve running off a bounded patch).
pub fn subdivide_step<S: Surface + ?Sized>(
    surface: &S,
    uv: &[Vector2<f64>],
    closed: bool,
    opts: &CurveOptions,
    step: usize,
) -> Result<StepOutcome, NumericError> {
    subdivide_step_within(surface, uv, closed, opts, step, None)
}

/// [`subdivide_step`], whose optimisation also stops (not converged, with the points so far)
/// once `budget` is spent.
pub fn subdivide_step_within<S: Surface + ?Sized>(
    surface: &S,
    uv: &[Vector2<f64>],
    closed: bool,
    opts: &CurveOptions,
    step: usize,
    budget: Option<&Budget>,
) -> Result<StepOutcome, NumericError> {
    let outcome = match opts.method {
        CurveMethod::Tangential => tangential::subdivide(
            surface,
            uv,
            closed,
            opts.max_iterations,
            opts.tolerance,
            step,
            budget,
        )?,
        CurveMethod::ParameterDomain => {
            let inserted =
                parameter_domain::insert(&surface.domain(), uv, closed).map_err(|_| {
                    NumericError::NotPositiveDefinite {
                        step,
                        what: "parameter domain subdivision".into(),
                    }
                })?;
            StepOutcome {
                inserted,
                iterations: 1,
                converged: true,
            }
        }
    };
    let domain = surface.domain();
    if let Some((index, p)) = outcome
        .inserted
        .iter()
        .enumerate()
        .find(|(_, p)| !domain.contains(**p))
    {
        return Err(NumericError::Projection {
            step,
            index,
            reason: format!(
                "the inserted point ({}, {}) lies outside the surface's domain",
                p.x, p.y
            ),
        });
    }
    Ok(outcome)
}

/// Mode `curve`: level 0 is the input, level `l` the result of `l` subdivision steps. Stops
/// early, with a note, once the time budget is spent.
pub fn solve(scene: &Scene, budget: &Budget) -> Result<SolveResult, SolveError> {
    let surface = &scene
        .fixed
        .as_ref()
        .expect("validated curve scenes have a surface")
        .surface;
    let closed = scene.closed;
    let opts = CurveOptions {
        max_iterations: scene.max_iterations,
        tolerance: scene.tolerance,
        method: scene.options.curve_method,
    };
    let level = |uv: Vec<Vector2<f64>>, iterations: Vec<usize>, converged: bool| {
        let points: Vec<_> = uv.iter().map(|&p| surface.point(p)).collect();
        let energy = polygon_energy(&points, closed);
        Level {
            points,
            uv,
            iterations,
            converged,
            energy,
            ..Level::default()
        }
    };
    let mut stats = Stats::default();
    let mut levels = vec![level(scene.points.clone(), Vec::new(), true)];
    for step in 1..=scene.steps {
        if budget.spent_before(step, scene.steps, &mut stats) {
            break;
        }
        let uv = &levels[step - 1].uv;
        let out = subdivide_step_within(surface, uv, closed, &opts, step, Some(budget))?;
        // The optimisation stops short of M unconverged only when the budget ran out.
        let cut = !out.converged && out.iterations < opts.max_iterations;
        if cut {
            budget.spent_during(step, scene.steps, out.iterations, &mut stats);
        } else if !out.converged {
            stats.notes.push(format!(
                "level {step}: F_2 still changed by more than the tolerance {} after {} optimisation steps",
                opts.tolerance, out.iterations
            ));
        }
        let refined = interleave(uv, &out.inserted);
        levels.push(Level {
            time_ms: budget.elapsed_ms(),
            ..level(refined, vec![out.iterations], out.converged)
        });
        if cut {
            break;
        }
    }
    stats.converged = levels.iter().all(|l| l.converged);
    stats.energy = levels.last().map_or(0.0, |l| l.energy);
    Ok(SolveResult {
        mode: Mode::Curve,
        closed,
        levels,
        stats,
    })
}

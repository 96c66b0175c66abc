//! Variational subdivision for curves and for curves on surfaces (paper Sect. 2, Alg. 1).
//! INTERIM: interface only; the curve issue fills it in.

use crate::error::{NumericError, SolveError};
use crate::scene::{CurveMethod, Scene, SolveResult};
use crate::surface::Surface;
use crate::Budget;
use nalgebra::Vector2;

/// Options of one surface-curve subdivision step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveOptions {
    pub max_iterations: usize,
    pub tolerance: f64,
    pub method: CurveMethod,
}

/// The points one subdivision step inserts.
#[derive(Clone, Debug, PartialEq)]
pub struct StepOutcome {
    /// Canonical parameters of the inserted points; entry `i` lies between input `i` and `i + 1`
    /// (N - 1 of them for an open polygon, N for a closed one).
    pub inserted: Vec<Vector2<f64>>,
    /// Optimisation steps spent.
    pub iterations: usize,
    /// Whether the tolerance was reached within the allowed steps.
    pub converged: bool,
}

/// One step of Alg. 1 on the surface points with parameters `uv`.
pub fn subdivide_step<S: Surface + ?Sized>(
    _surface: &S,
    _uv: &[Vector2<f64>],
    _closed: bool,
    _opts: &CurveOptions,
    step: usize,
) -> Result<StepOutcome, NumericError> {
    Err(NumericError::Projection { step, index: 0, reason: "curve subdivision is not built yet".into() })
}

/// Mode `curve`.
pub fn solve(_scene: &Scene, _budget: &Budget) -> Result<SolveResult, SolveError> {
    Err(crate::InputError::new("mode", "mode `curve` has no solver yet").into())
}

//! Error types: bad input (with the path of the offending field) and numeric failures.

/// Bad input: the field path in the scene (`contacts[2].fixed_uv[0]`) and why it was refused.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{path}: {reason}")]
pub struct InputError {
    pub path: String,
    pub reason: String,
}

impl InputError {
    pub fn new(path: impl Into<String>, reason: impl Into<String>) -> Self {
        InputError {
            path: path.into(),
            reason: reason.into(),
        }
    }
}

/// A numeric failure the solver could not recover from; each names where it happened.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum NumericError {
    #[error("subdivision step {step}: the optimisation's linear system is not positive definite ({what})")]
    NotPositiveDefinite { step: usize, what: String },
    #[error(
        "subdivision step {step}, point {index}: projection onto the surface failed: {reason}"
    )]
    Projection {
        step: usize,
        index: usize,
        reason: String,
    },
    #[error("subdivision step {step}, inserted pose {index}: {reason}")]
    Pose {
        step: usize,
        index: usize,
        reason: String,
    },
}

/// Anything `solve` can refuse or fail with.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SolveError {
    #[error(transparent)]
    Input(#[from] InputError),
    #[error(transparent)]
    Numeric(#[from] NumericError),
}

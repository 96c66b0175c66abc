//! Unconstrained rigid-body motion design by variational subdivision (paper Sect. 4, Alg. 2).

mod features;

pub use features::FeatureSet;

use crate::error::SolveError;
use crate::scene::{Scene, SolveResult};
use crate::Budget;

/// Mode `motion`. INTERIM.
pub fn solve(_scene: &Scene, _budget: &Budget) -> Result<SolveResult, SolveError> {
    Err(crate::InputError::new("mode", "mode `motion` has no solver yet").into())
}

//! Gliding motion design (paper Sect. 5, Alg. 3).
//! INTERIM: interface only.

mod contact;

pub use contact::{contact_error, contact_pose, ContactError};

use crate::error::SolveError;
use crate::scene::{Scene, SolveResult};
use crate::Budget;

/// Mode `glide`.
pub fn solve(_scene: &Scene, _budget: &Budget) -> Result<SolveResult, SolveError> {
    Err(crate::InputError::new("mode", "mode `glide` has no solver yet").into())
}

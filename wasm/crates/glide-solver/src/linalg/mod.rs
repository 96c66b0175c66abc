//! Linear algebra for the optimisation steps: symmetric positive definite block-tridiagonal
//! systems (cyclic for closed sequences), solved in time linear in the number of blocks.

mod block_tridiagonal;

pub use block_tridiagonal::{BlockTridiagonal, NotPositiveDefinite};

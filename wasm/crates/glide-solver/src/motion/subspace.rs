//! The twist subspace an inserted pose may move in (paper Sect. 4.3; for gliding, eqs. 36 and
//! 44): the optimisation step's system restricted to `x = B y`, written once for any basis
//! `B` and, where the basis has structure, without forming it.

use super::TwistVector;
use nalgebra::{SMatrix, SVector};

/// A `D`-dimensional subspace of the twists `(c, cbar)` with an orthonormal basis `B` (6 x D).
pub trait TwistSubspace<const D: usize> {
    /// `B^T m B_right`: a block of the restricted system, between this pose's subspace and
    /// `right`'s.
    fn reduce(&self, m: &SMatrix<f64, 6, 6>, right: &Self) -> SMatrix<f64, D, D>;
    /// `B^T g`: a right-hand side restricted to the subspace.
    fn restrict(&self, g: &TwistVector) -> SVector<f64, D>;
    /// `B y`: the twist of subspace coordinates `y`.
    fn extend(&self, y: &SVector<f64, D>) -> TwistVector;
}

/// Every twist (Alg. 2): `B = I`, so restricting copies.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct WholeSpace;

impl TwistSubspace<6> for WholeSpace {
    #[inline]
    fn reduce(&self, m: &SMatrix<f64, 6, 6>, _: &Self) -> SMatrix<f64, 6, 6> {
        *m
    }
    #[inline]
    fn restrict(&self, g: &TwistVector) -> TwistVector {
        *g
    }
    #[inline]
    fn extend(&self, y: &TwistVector) -> TwistVector {
        *y
    }
}

/// A basis given by its columns.
impl<const D: usize> TwistSubspace<D> for SMatrix<f64, 6, D> {
    #[inline]
    fn reduce(&self, m: &SMatrix<f64, 6, 6>, right: &Self) -> SMatrix<f64, D, D> {
        self.transpose() * m * right
    }
    #[inline]
    fn restrict(&self, g: &TwistVector) -> SVector<f64, D> {
        self.transpose() * g
    }
    #[inline]
    fn extend(&self, y: &SVector<f64, D>) -> TwistVector {
        self * y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_whole_space_is_the_identity_basis() {
        let m = SMatrix::<f64, 6, 6>::from_fn(|r, c| (r * 6 + c) as f64 - 0.5 * c as f64);
        let g = TwistVector::new(1.0, -2.0, 0.5, 3.0, 0.25, -1.5);
        let id = SMatrix::<f64, 6, 6>::identity();
        assert_eq!(WholeSpace.reduce(&m, &WholeSpace), id.reduce(&m, &id));
        assert_eq!(WholeSpace.restrict(&g), id.restrict(&g));
        assert_eq!(WholeSpace.extend(&g), id.extend(&g));
    }
}

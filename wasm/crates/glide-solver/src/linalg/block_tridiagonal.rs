//! Symmetric block-tridiagonal systems `H x = g` with `D x D` blocks, optionally cyclic (a
//! block coupling the last and first unknowns), factored by sparse Cholesky (nalgebra-sparse).
//! The fill of a cyclic band in natural order is one block row, so cost stays linear.

use nalgebra::{DMatrix, SMatrix, SVector};
use nalgebra_sparse::factorization::CscCholesky;
use nalgebra_sparse::{CooMatrix, CscMatrix};

/// `H` is not positive definite (the problem has no unique minimiser).
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("the matrix is not positive definite")]
pub struct NotPositiveDefinite;

/// A symmetric block-tridiagonal matrix and right-hand side.
#[derive(Clone, Debug)]
pub struct BlockTridiagonal<const D: usize> {
    /// Diagonal blocks `H_ii`.
    pub diag: Vec<SMatrix<f64, D, D>>,
    /// `upper[i] = H_{i,i+1}`; when cyclic, `upper[n-1] = H_{n-1,0}`.
    pub upper: Vec<SMatrix<f64, D, D>>,
    pub rhs: Vec<SVector<f64, D>>,
    pub cyclic: bool,
}

impl<const D: usize> BlockTridiagonal<D> {
    /// A zero system of `n` blocks.
    pub fn zeros(n: usize, cyclic: bool) -> Self {
        let n_upper = if cyclic { n } else { n.saturating_sub(1) };
        BlockTridiagonal {
            diag: vec![SMatrix::zeros(); n],
            upper: vec![SMatrix::zeros(); n_upper],
            rhs: vec![SVector::zeros(); n],
            cyclic,
        }
    }

    pub fn len(&self) -> usize {
        self.diag.len()
    }

    pub fn is_empty(&self) -> bool {
        self.diag.is_empty()
    }

    /// Adds `block` at `(i, j)` for `j = i + 1` (or the cyclic wrap), keeping symmetry.
    pub fn add_coupling(&mut self, i: usize, j: usize, block: &SMatrix<f64, D, D>) {
        let n = self.len();
        if j == (i + 1) % n && (self.cyclic || j == i + 1) {
            self.upper[i] += block;
        } else if i == (j + 1) % n {
            self.upper[j] += block.transpose();
        } else {
            unreachable!("blocks ({i}, {j}) are not neighbours in a tridiagonal system of {n}");
        }
    }

    fn to_csc(&self) -> CscMatrix<f64> {
        let n = self.len();
        let dim = n * D;
        let mut coo = CooMatrix::new(dim, dim);
        let mut put = |bi: usize, bj: usize, b: &SMatrix<f64, D, D>| {
            for r in 0..D {
                for c in 0..D {
                    coo.push(bi * D + r, bj * D + c, b[(r, c)]);
                }
            }
        };
        for i in 0..n {
            put(i, i, &self.diag[i]);
        }
        for (i, b) in self.upper.iter().enumerate() {
            let j = (i + 1) % n;
            put(i, j, b);
            put(j, i, &b.transpose());
        }
        CscMatrix::from(&coo)
    }

    /// Solves `H x = rhs`.
    pub fn solve(&self) -> Result<Vec<SVector<f64, D>>, NotPositiveDefinite> {
        let n = self.len();
        if n == 0 {
            return Ok(Vec::new());
        }
        let chol = CscCholesky::factor(&self.to_csc()).map_err(|_| NotPositiveDefinite)?;
        let mut b = DMatrix::zeros(n * D, 1);
        for (i, r) in self.rhs.iter().enumerate() {
            b.view_mut((i * D, 0), (D, 1)).copy_from(r);
        }
        let x = chol.solve(&b);
        if x.iter().any(|v| !v.is_finite()) {
            return Err(NotPositiveDefinite);
        }
        Ok((0..n).map(|i| SVector::from_fn(|r, _| x[(i * D + r, 0)])).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix2;

    fn dense<const D: usize>(s: &BlockTridiagonal<D>) -> DMatrix<f64> {
        DMatrix::from(&s.to_csc())
    }

    fn spd_system(n: usize, cyclic: bool) -> BlockTridiagonal<2> {
        let mut s = BlockTridiagonal::<2>::zeros(n, cyclic);
        for i in 0..n {
            s.diag[i] = Matrix2::new(6.0, 0.5, 0.5, 5.0 + i as f64 * 0.1);
            s.rhs[i] = SVector::from([i as f64, 1.0 - i as f64]);
        }
        for i in 0..s.upper.len() {
            s.upper[i] = Matrix2::new(1.0, 0.2, -0.3, 1.0);
        }
        s
    }

    #[test]
    fn matches_a_dense_solve_open_and_cyclic() {
        for cyclic in [false, true] {
            let s = spd_system(7, cyclic);
            let x = s.solve().unwrap();
            let h = dense(&s);
            let xs = DMatrix::from_fn(14, 1, |r, _| x[r / 2][r % 2]);
            let g = DMatrix::from_fn(14, 1, |r, _| s.rhs[r / 2][r % 2]);
            assert!((h * xs - g).norm() < 1e-12, "cyclic = {cyclic}");
        }
    }

    #[test]
    fn cyclic_wrap_block_is_placed_at_the_corner() {
        let s = spd_system(4, true);
        let h = dense(&s);
        assert_eq!(h[(6, 0)], 1.0);
        assert_eq!(h[(0, 6)], 1.0);
        assert_eq!(h[(6, 1)], 0.2);
        assert_eq!(h[(7, 0)], -0.3);
        assert_eq!(h[(0, 7)], -0.3);
    }

    #[test]
    fn indefinite_is_reported() {
        let mut s = spd_system(3, false);
        s.diag[1] = -s.diag[1];
        assert_eq!(s.solve(), Err(NotPositiveDefinite));
    }
}

//! Symmetric block-tridiagonal systems `H x = g` with `D x D` blocks, optionally cyclic (a
//! block coupling the last and first unknowns), solved by block Cholesky in `O(n D^3)`.
//! A dedicated factorisation: a general sparse Cholesky (nalgebra-sparse, no reordering) cost
//! 30x more per unknown at 10^4 poses than at 10^3, this one stays linear.

use nalgebra::{SMatrix, SVector};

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

    /// Adds `eps` times the largest diagonal entry to every diagonal entry (Levenberg-Marquardt
    /// damping): steps along directions the objective does not see (e.g. spinning a surface of
    /// revolution about its axis) stay zero instead of being set by rounding noise.
    pub fn damp(&mut self, eps: f64) {
        let scale = self
            .diag
            .iter()
            .flat_map(|b| (0..D).map(move |i| b[(i, i)].abs()))
            .fold(0.0, f64::max);
        let mu = eps * scale;
        for b in &mut self.diag {
            for i in 0..D {
                b[(i, i)] += mu;
            }
        }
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

    /// Solves `H x = rhs` by block Cholesky. Open: `L` is block lower bidiagonal. Cyclic: the
    /// last block row of `L` fills in (an arrow), still `O(n D^3)`.
    pub fn solve(&self) -> Result<Vec<SVector<f64, D>>, NotPositiveDefinite> {
        let n = self.len();
        if n == 0 {
            return Ok(Vec::new());
        }
        let cyclic = self.cyclic && n >= 3;
        // diag[i] = L_ii, sub[i] = L_{i+1,i}, last[i] = L_{n-1,i} (cyclic, i < n - 2).
        let mut diag: Vec<SMatrix<f64, D, D>> = Vec::with_capacity(n);
        let mut sub: Vec<SMatrix<f64, D, D>> = Vec::with_capacity(n.saturating_sub(1));
        let mut last: Vec<SMatrix<f64, D, D>> = Vec::new();
        // X L^{-T} for lower-triangular L.
        let right_solve = |l: &SMatrix<f64, D, D>,
                           x: &SMatrix<f64, D, D>|
         -> Result<SMatrix<f64, D, D>, NotPositiveDefinite> {
            l.solve_lower_triangular(&x.transpose())
                .map(|y| y.transpose())
                .ok_or(NotPositiveDefinite)
        };
        let mut last_sq = SMatrix::<f64, D, D>::zeros();
        for i in 0..n {
            let mut s = self.diag[i];
            if i > 0 {
                s -= sub[i - 1] * sub[i - 1].transpose();
            }
            if cyclic && i == n - 1 {
                s -= last_sq;
            }
            let l = s.cholesky().ok_or(NotPositiveDefinite)?.l();
            if i + 1 < n {
                // H_{i+1,i} = upper[i]^T, and in the cyclic case the corner joins the last row.
                let mut h = self.upper[i].transpose();
                if cyclic && i + 1 == n - 1 && i >= 1 {
                    h -= last[i - 1] * sub[i - 1].transpose();
                }
                sub.push(right_solve(&l, &h)?);
                if cyclic && i + 2 < n {
                    let mut h = if i == 0 {
                        self.upper[n - 1]
                    } else {
                        SMatrix::zeros()
                    };
                    if i >= 1 {
                        h -= last[i - 1] * sub[i - 1].transpose();
                    }
                    let li = right_solve(&l, &h)?;
                    last_sq += li * li.transpose();
                    last.push(li);
                }
            }
            diag.push(l);
        }
        // Forward: L y = b.
        let mut y: Vec<SVector<f64, D>> = Vec::with_capacity(n);
        for i in 0..n {
            let mut b = self.rhs[i];
            if i > 0 {
                b -= sub[i - 1] * y[i - 1];
            }
            if cyclic && i == n - 1 {
                for (j, lj) in last.iter().enumerate() {
                    b -= lj * y[j];
                }
            }
            y.push(
                diag[i]
                    .solve_lower_triangular(&b)
                    .ok_or(NotPositiveDefinite)?,
            );
        }
        // Backward: L^T x = y.
        let mut x = vec![SVector::<f64, D>::zeros(); n];
        for i in (0..n).rev() {
            let mut b = y[i];
            if i + 1 < n {
                b -= sub[i].transpose() * x[i + 1];
            }
            if cyclic && i + 2 < n {
                b -= last[i].transpose() * x[n - 1];
            }
            x[i] = diag[i]
                .transpose()
                .solve_upper_triangular(&b)
                .ok_or(NotPositiveDefinite)?;
        }
        if x.iter().any(|v| v.iter().any(|c| !c.is_finite())) {
            return Err(NotPositiveDefinite);
        }
        Ok(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, Matrix2};

    fn dense<const D: usize>(s: &BlockTridiagonal<D>) -> DMatrix<f64> {
        let n = s.len();
        let mut h = DMatrix::zeros(n * D, n * D);
        for i in 0..n {
            h.view_mut((i * D, i * D), (D, D)).copy_from(&s.diag[i]);
        }
        for (i, b) in s.upper.iter().enumerate() {
            let j = (i + 1) % n;
            h.view_mut((i * D, j * D), (D, D)).copy_from(b);
            h.view_mut((j * D, i * D), (D, D)).copy_from(&b.transpose());
        }
        h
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
        for (n, cyclic) in [
            (1, false),
            (2, false),
            (3, false),
            (7, false),
            (3, true),
            (4, true),
            (9, true),
        ] {
            let s = spd_system(n, cyclic);
            let x = s.solve().unwrap();
            let h = dense(&s);
            let xs = DMatrix::from_fn(2 * n, 1, |r, _| x[r / 2][r % 2]);
            let g = DMatrix::from_fn(2 * n, 1, |r, _| s.rhs[r / 2][r % 2]);
            assert!((h * xs - g).norm() < 1e-12, "n = {n}, cyclic = {cyclic}");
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

//! Symmetric block-tridiagonal systems `H x = g` with `D x D` blocks, optionally cyclic (a
//! block coupling the last and first unknowns), solved by block Cholesky in `O(n D^3)`, for
//! `K` right-hand sides at once.
//! A dedicated factorisation: a general sparse Cholesky (nalgebra-sparse, no reordering) cost
//! 30x more per unknown at 10^4 poses than at 10^3, this one stays linear.

use super::kernels::{add_product_t, backward, cholesky_in_place, forward, right_solve};
use nalgebra::SMatrix;

/// `H` is not positive definite (the problem has no unique minimiser).
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("the matrix is not positive definite")]
pub struct NotPositiveDefinite;

/// A symmetric block-tridiagonal matrix and `K` right-hand sides (one by default). With `D = 1`
/// and `K = 3` it is a scalar system for points in space: one factorisation for the three
/// coordinates.
#[derive(Clone, Debug)]
pub struct BlockTridiagonal<const D: usize, const K: usize = 1> {
    /// Diagonal blocks `H_ii`.
    pub diag: Vec<SMatrix<f64, D, D>>,
    /// `upper[i] = H_{i,i+1}`; when cyclic, `upper[n-1] = H_{n-1,0}`.
    pub upper: Vec<SMatrix<f64, D, D>>,
    /// The right-hand sides, `K` columns per block.
    pub rhs: Vec<SMatrix<f64, D, K>>,
    /// Whether the system is cyclic (a closed polygon: blocks 0 and n-1 coupled).
    pub cyclic: bool,
}

impl<const D: usize, const K: usize> BlockTridiagonal<D, K> {
    /// A zero system of `n` blocks.
    pub fn zeros(n: usize, cyclic: bool) -> Self {
        let n_upper = if cyclic { n } else { n.saturating_sub(1) };
        BlockTridiagonal {
            diag: vec![SMatrix::zeros(); n],
            upper: vec![SMatrix::zeros(); n_upper],
            rhs: vec![SMatrix::zeros(); n],
            cyclic,
        }
    }

    /// An empty system to be filled by pushing `n` block rows in order (no zero-filled blocks
    /// first).
    pub fn with_capacity(n: usize, cyclic: bool) -> Self {
        BlockTridiagonal {
            diag: Vec::with_capacity(n),
            upper: Vec::with_capacity(n),
            rhs: Vec::with_capacity(n),
            cyclic,
        }
    }

    /// The number of block rows.
    pub fn len(&self) -> usize {
        self.diag.len()
    }

    /// Whether the system has no blocks.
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

    /// Solves `H x = rhs` by block Cholesky. Open: `L` is block lower bidiagonal. Cyclic: the
    /// last block row of `L` fills in (an arrow), still `O(n D^3)`.
    pub fn solve(&self) -> Result<Vec<SMatrix<f64, D, K>>, NotPositiveDefinite> {
        self.clone().into_solution()
    }

    /// [`BlockTridiagonal::solve`], factorising in place: `L`'s diagonal blocks overwrite
    /// `diag`, its subdiagonal ones `upper` and the solution `rhs`. The cyclic case's fill-in
    /// (the last block row of `L`) is formed one block at a time and not stored: what the
    /// backward substitution needs of it, `L_{n-1,i}^T x_{n-1}`, follows from its defining
    /// recurrence as a sweep of vectors. No memory beyond the system itself.
    ///
    /// The fill-in decays geometrically along the row (`L_{n-1,i} = -L_{n-1,i-1} L_{i,i-1}^T
    /// L_ii^{-T}`, a contraction for these diagonally dominant systems: by about 0.2 a block for
    /// the subdivision systems); once a block of it falls below [`NEGLIGIBLE_FILL`] times the
    /// scale of its row (`|L_{n-1,i}|^2 <= H_{n-1,n-1}`), the rest of the row is taken as zero.
    /// What that drops lies some 150 orders of magnitude below the rounding of the sums it would
    /// enter, so the solution is the same, and a long cyclic system costs about what an open
    /// one does.
    pub fn into_solution(mut self) -> Result<Vec<SMatrix<f64, D, K>>, NotPositiveDefinite> {
        let n = self.len();
        if n == 0 {
            return Ok(Vec::new());
        }
        let cyclic = self.cyclic && n >= 3;
        // Factorisation and forward substitution `L y = b` together. After step i: diag[i] =
        // L_ii, upper[i] = L_{i+1,i}, rhs[i] = y_i; cyclic, for i < n - 2: `last` = L_{n-1,i},
        // with `last_sq` and `last_y` summing L_{n-1,j} L_{n-1,j}^T and L_{n-1,j} y_j so far.
        let mut last = SMatrix::<f64, D, D>::zeros();
        let mut last_sq = SMatrix::<f64, D, D>::zeros();
        let mut last_y = SMatrix::<f64, D, K>::zeros();
        // The fill-in blocks formed so far: L_{n-1,i} for i < fill (zero beyond once negligible).
        let mut fill = 0;
        let mut filling = cyclic;
        let negligible = NEGLIGIBLE_FILL
            * (0..D)
                .map(|r| self.diag[n - 1][(r, r)].abs())
                .fold(0.0, f64::max)
                .sqrt();
        for i in 0..n {
            let l = &mut self.diag[i];
            if i > 0 {
                add_product_t(l, -1.0, &self.upper[i - 1], &self.upper[i - 1]);
            }
            if cyclic && i == n - 1 {
                *l -= last_sq;
            }
            if !cholesky_in_place(l) {
                return Err(NotPositiveDefinite);
            }
            let l = &self.diag[i];
            let mut y = self.rhs[i];
            if i > 0 {
                y -= self.upper[i - 1] * self.rhs[i - 1];
            }
            if cyclic && i == n - 1 {
                y -= last_y;
            }
            forward(l, &mut y);
            self.rhs[i] = y;
            if i + 1 < n {
                // H_{i+1,i} = upper[i]^T, and in the cyclic case the corner joins the last row.
                let mut h = self.upper[i].transpose();
                if cyclic && i + 1 == n - 1 && i >= 1 {
                    add_product_t(&mut h, -1.0, &last, &self.upper[i - 1]);
                }
                if filling && i + 2 < n {
                    let mut c = if i == 0 {
                        self.upper[n - 1]
                    } else {
                        SMatrix::zeros()
                    };
                    if i >= 1 {
                        add_product_t(&mut c, -1.0, &last, &self.upper[i - 1]);
                    }
                    last = right_solve(l, c);
                    add_product_t(&mut last_sq, 1.0, &last, &last);
                    last_y += last * y;
                    fill = i + 1;
                    if last.amax() <= negligible {
                        filling = false;
                        last = SMatrix::zeros();
                    }
                }
                self.upper[i] = right_solve(l, h);
            }
        }
        let (l, sub, x) = (&self.diag, &self.upper, &mut self.rhs);
        // Backward: L^T x = y, the last unknown first.
        backward(&l[n - 1], &mut x[n - 1]);
        if cyclic {
            // u_i = L_{n-1,i}^T x_{n-1} for i < fill, from L_{n-1,0} = H_{n-1,0} L_00^{-T} and
            // L_{n-1,i} = -L_{n-1,i-1} L_{i,i-1}^T L_ii^{-T}: y_i -= u_i.
            let mut u = sub[n - 1].transpose() * x[n - 1];
            forward(&l[0], &mut u);
            x[0] -= u;
            for i in 1..fill {
                u = -(sub[i - 1] * u);
                forward(&l[i], &mut u);
                x[i] -= u;
            }
        }
        for i in (0..n - 1).rev() {
            let mut b = x[i];
            b -= sub[i].transpose() * x[i + 1];
            backward(&l[i], &mut b);
            x[i] = b;
        }
        if x.iter().any(|v| v.iter().any(|c| !c.is_finite())) {
            return Err(NotPositiveDefinite);
        }
        Ok(self.rhs)
    }
}

/// Size of a block of the cyclic fill-in, relative to the scale of its row, below which the rest
/// of the row is dropped (see [`BlockTridiagonal::into_solution`]).
pub(super) const NEGLIGIBLE_FILL: f64 = 1e-150;

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, Matrix1, Matrix1x3, Matrix2, SVector};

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

    /// Long enough for the fill-in to fall below [`NEGLIGIBLE_FILL`] (about 0.2 a block here)
    /// and be dropped: the solution still satisfies every block row, the wrap included.
    #[test]
    fn long_cyclic_systems_are_solved_to_rounding() {
        let n = 3000;
        let s = spd_system(n, true);
        let x = s.solve().unwrap();
        for i in 0..n {
            let (p, q) = ((i + n - 1) % n, (i + 1) % n);
            let r = s.diag[i] * x[i] + s.upper[i] * x[q] + s.upper[p].transpose() * x[p] - s.rhs[i];
            assert!(r.norm() < 1e-12 * s.rhs[i].norm().max(1.0), "row {i}: {r}");
        }
    }

    /// Several right-hand sides: each column is the solution of its own system.
    #[test]
    fn columns_are_solved_each_as_its_own_system() {
        for cyclic in [false, true] {
            let n = 8;
            let mut s = BlockTridiagonal::<1, 3>::zeros(n, cyclic);
            for i in 0..n {
                s.diag[i] = Matrix1::new(5.0 + 0.3 * i as f64);
                s.rhs[i] = Matrix1x3::new(i as f64, 1.0, -0.5 * i as f64);
            }
            s.upper.fill(Matrix1::new(1.0));
            let x = s.solve().unwrap();
            for c in 0..3 {
                let mut one = BlockTridiagonal::<1>::zeros(n, cyclic);
                one.diag.clone_from(&s.diag);
                one.upper.clone_from(&s.upper);
                for (r, all) in one.rhs.iter_mut().zip(&s.rhs) {
                    r[0] = all[c];
                }
                let y = one.solve().unwrap();
                for (i, (x, y)) in x.iter().zip(&y).enumerate() {
                    assert_eq!(x[c], y[0], "cyclic = {cyclic}, column {c}, row {i}");
                }
            }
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

//! Symmetric block-pentadiagonal systems `H x = g` with `D x D` blocks (each block row coupled
//! with the next two), optionally cyclic, solved by block Cholesky in `O(n D^3)` for `K`
//! right-hand sides. The system of approximating subdivision, where every entry is free and each
//! second difference couples an entry with its neighbours' neighbours (docs/timing.md, "Linear
//! algebra").
//!
//! Banded rather than grouped: pairing the entries into `2D x 2D` blocks would make the system
//! block-tridiagonal, but its factorisation costs `8 x 5/3 D^3` per pair where the band costs
//! `2 x 25/6 D^3`, since the pairs' blocks are partly zero and stay so.

use super::kernels::{
    add_product_t, backward, cholesky_in_place, forward, right_solve, sub_gram_lower,
};
use super::NotPositiveDefinite;
use nalgebra::{DMatrix, SMatrix};

/// Fewest blocks of a cyclic system solved by the banded factorisation; below it the five
/// couplings of a row are not all distinct, and the system is solved densely.
const MIN_BANDED_CYCLIC: usize = 5;

/// Size of a block of the cyclic border's fill-in, relative to the scale of its rows, below
/// which the rest of it is dropped (see [`BlockPentadiagonal::into_solution`]). The fill decays
/// geometrically, by about 0.9 an entry in the smoothing systems (slower the smaller the
/// stiffness), so what is dropped changes no unknown by more than about `1e-29` of the row
/// scale, thirteen orders of magnitude below rounding.
pub(super) const NEGLIGIBLE_BORDER: f64 = 1e-30;

/// A symmetric block-pentadiagonal matrix and `K` right-hand sides (one by default).
///
/// Cyclic, the couplings wrap: `first[n - 1] = H_{n-1,0}`, `second[n - 2] = H_{n-2,0}` and
/// `second[n - 1] = H_{n-1,1}`. Each block adds to the matrix where its indices (taken modulo
/// `n`) say, so a short cyclic system whose couplings meet simply sums them.
#[derive(Clone, Debug)]
pub struct BlockPentadiagonal<const D: usize, const K: usize = 1> {
    /// Diagonal blocks `H_ii`.
    pub diag: Vec<SMatrix<f64, D, D>>,
    /// `first[i] = H_{i,i+1}` (`n - 1` blocks, cyclic `n`).
    pub first: Vec<SMatrix<f64, D, D>>,
    /// `second[i] = H_{i,i+2}` (`n - 2` blocks, cyclic `n`).
    pub second: Vec<SMatrix<f64, D, D>>,
    /// The right-hand sides, block row by block row.
    pub rhs: Vec<SMatrix<f64, D, K>>,
    /// Whether the couplings wrap round (a closed sequence).
    pub cyclic: bool,
}

impl<const D: usize, const K: usize> BlockPentadiagonal<D, K> {
    /// A zero system of `n` blocks.
    pub fn zeros(n: usize, cyclic: bool) -> Self {
        let (n1, n2) = if cyclic {
            (n, n)
        } else {
            (n.saturating_sub(1), n.saturating_sub(2))
        };
        BlockPentadiagonal {
            diag: vec![SMatrix::zeros(); n],
            first: vec![SMatrix::zeros(); n1],
            second: vec![SMatrix::zeros(); n2],
            rhs: vec![SMatrix::zeros(); n],
            cyclic,
        }
    }

    /// An empty system to be filled by pushing `n` block rows in order (no zero-filled blocks
    /// first).
    pub fn with_capacity(n: usize, cyclic: bool) -> Self {
        BlockPentadiagonal {
            diag: Vec::with_capacity(n),
            first: Vec::with_capacity(n),
            second: Vec::with_capacity(n),
            rhs: Vec::with_capacity(n),
            cyclic,
        }
    }

    /// The number of block rows.
    pub fn len(&self) -> usize {
        self.diag.len()
    }

    /// Whether the system has no block rows.
    pub fn is_empty(&self) -> bool {
        self.diag.is_empty()
    }

    /// Holds unknown `i` at zero: its row and column become those of the identity, its
    /// right-hand side zero (a pinned entry, a zero-dimensional subspace). The other unknowns
    /// then solve the system without it.
    pub fn pin(&mut self, i: usize) {
        let n = self.len();
        let before = |k: usize| {
            if self.cyclic {
                Some((i + n - k % n) % n)
            } else {
                i.checked_sub(k)
            }
        };
        let (b1, b2) = (before(1), before(2));
        for k in [Some(i), b1].into_iter().flatten() {
            if let Some(b) = self.first.get_mut(k) {
                *b = SMatrix::zeros();
            }
        }
        for k in [Some(i), b2].into_iter().flatten() {
            if let Some(b) = self.second.get_mut(k) {
                *b = SMatrix::zeros();
            }
        }
        self.diag[i] = SMatrix::identity();
        self.rhs[i] = SMatrix::zeros();
    }

    /// Solves `H x = rhs` by block Cholesky, factorising in place (only the lower triangles of
    /// the diagonal blocks are read). Open: `L` has two block subdiagonals, which overwrite
    /// `first` and `second`. Cyclic: the last two block rows are a border that fills in; it is
    /// formed one block at a time along with the band and, as in
    /// `BlockTridiagonal::into_solution`, taken as zero once it falls below
    /// [`NEGLIGIBLE_BORDER`] times the scale of its rows (it decays geometrically away from the
    /// wrap); only its non-zero blocks are kept for the backward substitution.
    pub fn into_solution(self) -> Result<Vec<SMatrix<f64, D, K>>, NotPositiveDefinite> {
        let n = self.len();
        let x = if n == 0 {
            Vec::new()
        } else if !self.cyclic {
            self.open_solution()?
        } else if n < MIN_BANDED_CYCLIC {
            self.dense_solution()?
        } else {
            self.cyclic_solution()?
        };
        if x.iter().any(|v| v.iter().any(|c| !c.is_finite())) {
            return Err(NotPositiveDefinite);
        }
        Ok(x)
    }

    /// Factorisation `j` of the band: `L_jj` into `diag[j]`, `y_j` into `rhs[j]`, and
    /// `L_{j+1,j}`, `L_{j+2,j}` (those below `end`) into `first[j]`, `second[j]`, their updates
    /// of the rows below applied. Returns which of the two it formed.
    fn band_step(&mut self, j: usize, end: usize) -> Result<(bool, bool), NotPositiveDefinite> {
        let (done, rest) = self.diag.split_at_mut(j + 1);
        let l = &mut done[j];
        if !cholesky_in_place(l) {
            return Err(NotPositiveDefinite);
        }
        let (rhs_done, rhs_rest) = self.rhs.split_at_mut(j + 1);
        forward(l, &mut rhs_done[j]);
        let y = &rhs_done[j];
        let (has1, has2) = (j + 1 < end, j + 2 < end);
        if has1 {
            let l1 = right_solve(l, self.first[j].transpose());
            sub_gram_lower(&mut rest[0], &l1);
            rhs_rest[0] -= l1 * y;
            self.first[j] = l1;
        }
        if has2 {
            let l2 = right_solve(l, self.second[j].transpose());
            // H_{j+2,j+1} -= L_{j+2,j} L_{j+1,j}^T, kept as its transpose H_{j+1,j+2}.
            let (first_done, first_rest) = self.first.split_at_mut(j + 1);
            add_product_t(&mut first_rest[0], -1.0, &first_done[j], &l2);
            sub_gram_lower(&mut rest[1], &l2);
            rhs_rest[1] -= l2 * y;
            self.second[j] = l2;
        }
        Ok((has1, has2))
    }

    /// `x_j = L_jj^{-T} (y_j - L_{j+1,j}^T x_{j+1} - L_{j+2,j}^T x_{j+2})` for `j < end`, the
    /// last first, with `extra(j)` subtracted too (the border's share, where there is one).
    fn band_backward(
        &mut self,
        end: usize,
        mut extra: impl FnMut(usize) -> Option<SMatrix<f64, D, K>>,
    ) {
        for j in (0..end).rev() {
            let mut b = self.rhs[j];
            if let Some(e) = extra(j) {
                b -= e;
            }
            if j + 1 < end {
                b -= self.first[j].transpose() * self.rhs[j + 1];
            }
            if j + 2 < end {
                b -= self.second[j].transpose() * self.rhs[j + 2];
            }
            backward(&self.diag[j], &mut b);
            self.rhs[j] = b;
        }
    }

    fn open_solution(mut self) -> Result<Vec<SMatrix<f64, D, K>>, NotPositiveDefinite> {
        let n = self.len();
        for j in 0..n {
            self.band_step(j, n)?;
        }
        self.band_backward(n, |_| None);
        Ok(self.rhs)
    }

    /// The band of the first `m = n - 2` rows, then the border of the last two.
    fn cyclic_solution(mut self) -> Result<Vec<SMatrix<f64, D, K>>, NotPositiveDefinite> {
        let n = self.len();
        let m = n - 2;
        // H_{m+r, j} for band columns j before any update: the last rows' own couplings with
        // the band's end and the wrap's couplings with its start.
        let initial = |s: &Self, r: usize, j: usize| -> SMatrix<f64, D, D> {
            let mut h = SMatrix::zeros();
            match r {
                0 => {
                    if j == m - 2 {
                        h += s.second[m - 2].transpose();
                    }
                    if j == m - 1 {
                        h += s.first[m - 1].transpose();
                    }
                    if j == 0 {
                        h += s.second[m];
                    }
                }
                _ => {
                    if j == m - 1 {
                        h += s.second[m - 1].transpose();
                    }
                    if j == 0 {
                        h += s.first[m + 1];
                    }
                    if j == 1 {
                        h += s.second[m + 1];
                    }
                }
            }
            h
        };
        let negligible = NEGLIGIBLE_BORDER
            * [m, m + 1]
                .iter()
                .flat_map(|&r| (0..D).map(move |i| (r, i)))
                .map(|(r, i)| self.diag[r][(i, i)].abs())
                .fold(0.0, f64::max)
                .sqrt();
        // The corner: H_{m,m}, H_{m,m+1}, H_{m+1,m+1}, and the border rows' right-hand sides.
        let (mut c00, mut c01, mut c11) = (self.diag[m], self.first[m], self.diag[m + 1]);
        let (mut r0, mut r1) = (self.rhs[m], self.rhs[m + 1]);
        // pending[r][k]: H_{m+r, j+k} as updated so far; border: (j, [L_{m,j}, L_{m+1,j}]) where
        // either is non-zero.
        let mut pending = [[SMatrix::<f64, D, D>::zeros(); 3]; 2];
        for (r, row) in pending.iter_mut().enumerate() {
            for (k, b) in row.iter_mut().enumerate() {
                *b = initial(&self, r, k);
            }
        }
        let zero = SMatrix::<f64, D, D>::zeros();
        let mut border = Vec::new();
        for j in 0..m {
            let (has1, has2) = self.band_step(j, m)?;
            // Moves the pending blocks on to column j + 1.
            let shift = |pending: &mut [[SMatrix<f64, D, D>; 3]; 2], s: &Self| {
                for (r, row) in pending.iter_mut().enumerate() {
                    row[0] = row[1];
                    row[1] = row[2];
                    row[2] = if j + 3 < m {
                        initial(s, r, j + 3)
                    } else {
                        zero
                    };
                }
            };
            if pending[0][0] == zero && pending[1][0] == zero {
                shift(&mut pending, &self);
                continue;
            }
            let (l, y) = (&self.diag[j], self.rhs[j]);
            let mut lb = [zero; 2];
            for r in 0..2 {
                if pending[r][0] == zero {
                    continue;
                }
                let mut b = right_solve(l, pending[r][0]);
                if b.amax() <= negligible {
                    b = zero;
                }
                if has1 {
                    add_product_t(&mut pending[r][1], -1.0, &b, &self.first[j]);
                }
                if has2 {
                    add_product_t(&mut pending[r][2], -1.0, &b, &self.second[j]);
                }
                lb[r] = b;
            }
            sub_gram_lower(&mut c00, &lb[0]);
            add_product_t(&mut c01, -1.0, &lb[0], &lb[1]);
            sub_gram_lower(&mut c11, &lb[1]);
            r0 -= lb[0] * y;
            r1 -= lb[1] * y;
            if lb[0] != zero || lb[1] != zero {
                border.push((j, lb));
            }
            shift(&mut pending, &self);
        }
        // The corner's 2 x 2 block factor and its two unknowns.
        if !cholesky_in_place(&mut c00) {
            return Err(NotPositiveDefinite);
        }
        let l10 = right_solve(&c00, c01.transpose());
        sub_gram_lower(&mut c11, &l10);
        if !cholesky_in_place(&mut c11) {
            return Err(NotPositiveDefinite);
        }
        forward(&c00, &mut r0);
        r1 -= l10 * r0;
        forward(&c11, &mut r1);
        backward(&c11, &mut r1);
        r0 -= l10.transpose() * r1;
        backward(&c00, &mut r0);
        self.band_backward(m, |j| match border.last() {
            Some(&(k, [b0, b1])) if k == j => {
                border.pop();
                Some(b0.transpose() * r0 + b1.transpose() * r1)
            }
            _ => None,
        });
        self.rhs[m] = r0;
        self.rhs[m + 1] = r1;
        Ok(self.rhs)
    }

    /// The whole matrix formed and factorised (short cyclic systems).
    fn dense_solution(&self) -> Result<Vec<SMatrix<f64, D, K>>, NotPositiveDefinite> {
        let n = self.len();
        let mut h = DMatrix::<f64>::zeros(n * D, n * D);
        let mut add = |i: usize, j: usize, b: &SMatrix<f64, D, D>| {
            let mut v = h.view_mut((i * D, j * D), (D, D));
            v += b;
        };
        for (i, b) in self.diag.iter().enumerate() {
            add(i, i, b);
        }
        for (k, list) in [(1, &self.first), (2, &self.second)] {
            for (i, b) in list.iter().enumerate() {
                let j = (i + k) % n;
                add(i, j, b);
                add(j, i, &b.transpose());
            }
        }
        let g = DMatrix::from_fn(n * D, K, |r, c| self.rhs[r / D][(r % D, c)]);
        let x = h.cholesky().ok_or(NotPositiveDefinite)?.solve(&g);
        Ok((0..n)
            .map(|i| SMatrix::from_fn(|r, c| x[(i * D + r, c)]))
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, Matrix2x3, SVector};

    fn dense<const D: usize, const K: usize>(s: &BlockPentadiagonal<D, K>) -> DMatrix<f64> {
        let n = s.len();
        let mut h = DMatrix::zeros(n * D, n * D);
        for i in 0..n {
            let mut v = h.view_mut((i * D, i * D), (D, D));
            v += s.diag[i];
        }
        for (k, list) in [(1, &s.first), (2, &s.second)] {
            for (i, b) in list.iter().enumerate() {
                let j = (i + k) % n;
                let mut v = h.view_mut((i * D, j * D), (D, D));
                v += b;
                let mut v = h.view_mut((j * D, i * D), (D, D));
                v += b.transpose();
            }
        }
        h
    }

    /// A positive definite system with unsymmetric off-diagonal blocks, the kind the fairness
    /// energy makes (the stencil `1, -4, 6, -4, 1` plus a little on the diagonal).
    fn spd_system(n: usize, cyclic: bool) -> BlockPentadiagonal<2, 3> {
        let mut s = BlockPentadiagonal::<2, 3>::zeros(n, cyclic);
        for i in 0..n {
            s.diag[i] = Matrix2::new(6.5, 0.5, 0.5, 6.2 + (i % 3) as f64 * 0.1);
            s.rhs[i] = Matrix2x3::new(i as f64, 1.0, -0.5, 1.0 - i as f64, 0.25, 2.0);
        }
        for b in &mut s.first {
            *b = Matrix2::new(-3.9, 0.2, -0.3, -3.8);
        }
        for b in &mut s.second {
            *b = Matrix2::new(0.9, -0.1, 0.15, 1.0);
        }
        s
    }

    fn residual<const D: usize, const K: usize>(
        s: &BlockPentadiagonal<D, K>,
        x: &[SMatrix<f64, D, K>],
    ) -> f64 {
        let n = s.len();
        let xs = DMatrix::from_fn(n * D, K, |r, c| x[r / D][(r % D, c)]);
        let g = DMatrix::from_fn(n * D, K, |r, c| s.rhs[r / D][(r % D, c)]);
        (dense(s) * xs - g).norm()
    }

    #[test]
    fn matches_a_dense_solve_open_and_cyclic() {
        for cyclic in [false, true] {
            for n in 1..=13 {
                if cyclic && n < 3 {
                    continue;
                }
                let s = spd_system(n, cyclic);
                let x = s.clone().into_solution().unwrap();
                let r = residual(&s, &x);
                assert!(r < 1e-11, "n = {n}, cyclic = {cyclic}: residual {r}");
            }
        }
    }

    /// Long enough for the border's fill-in to be dropped: every block row still holds.
    #[test]
    fn long_cyclic_systems_are_solved_to_rounding() {
        let s = spd_system(3000, true);
        let x = s.clone().into_solution().unwrap();
        let g: f64 = s.rhs.iter().map(|b| b.norm_squared()).sum::<f64>().sqrt();
        let r = residual(&s, &x);
        assert!(r < 1e-14 * g, "residual {r} against {g}");
    }

    #[test]
    fn pinned_unknowns_are_zero_and_the_rest_solve_the_reduced_system() {
        for cyclic in [false, true] {
            let n = 9;
            let mut s = spd_system(n, cyclic);
            let full = s.clone();
            for i in [0, 4, 8] {
                s.pin(i);
            }
            let x = s.into_solution().unwrap();
            let free: Vec<_> = (0..n).filter(|i| ![0, 4, 8].contains(i)).collect();
            for i in [0, 4, 8] {
                assert_eq!(x[i], Matrix2x3::zeros());
            }
            // The free rows of the full system hold with the pinned unknowns at zero.
            let h = dense(&full);
            for &i in &free {
                for r in 0..2 {
                    for c in 0..3 {
                        let row: f64 = (0..n * 2)
                            .map(|k| h[(i * 2 + r, k)] * x[k / 2][(k % 2, c)])
                            .sum();
                        assert!((row - full.rhs[i][(r, c)]).abs() < 1e-12, "{cyclic} {i}");
                    }
                }
            }
        }
    }

    #[test]
    fn indefinite_is_reported() {
        for (n, cyclic) in [(6, false), (8, true), (4, true)] {
            let mut s = spd_system(n, cyclic);
            s.diag[2] = -s.diag[2];
            assert_eq!(s.into_solution().err(), Some(NotPositiveDefinite));
        }
    }

    #[test]
    fn one_by_one_blocks() {
        let mut s = BlockPentadiagonal::<1>::zeros(7, true);
        for i in 0..7 {
            s.diag[i][0] = 6.0 + 0.01 * i as f64;
            s.rhs[i] = SVector::from([i as f64]);
            s.first[i][0] = -4.0;
            s.second[i][0] = 1.0;
        }
        let x = s.clone().into_solution().unwrap();
        assert!(residual(&s, &x) < 1e-9);
    }
}

//! The twist subspaces of the gliding optimisation: rotations about the common normal
//! (eq. 36) and twists whose path-normal complex contains the common normal (eq. 44),
//! the latter as an orthonormal 5-dimensional null-space basis per pose (the errata's
//! replacement for eq. 45; it gives the minimiser of the Lagrange system (46)-(50)).

use crate::kinematics::Line;
use nalgebra::{SMatrix, Vector6};

/// `(c, cbar) = gamma (n, nbar)`: rotation about the common normal (eq. 36).
pub fn rotation_basis(normal: &Line) -> SMatrix<f64, 6, 1> {
    let mut b = SMatrix::<f64, 6, 1>::zeros();
    b.fixed_rows_mut::<3>(0).copy_from(&normal.dir);
    b.fixed_rows_mut::<3>(3).copy_from(&normal.moment);
    b
}

/// An orthonormal basis of the twists with `c . nbar + cbar . n = 0` (eq. 44), from the
/// Householder reflection that maps the constraint vector onto a coordinate axis.
pub fn gliding_basis(normal: &Line) -> SMatrix<f64, 6, 5> {
    let mut g = Vector6::zeros();
    g.fixed_rows_mut::<3>(0).copy_from(&normal.moment);
    g.fixed_rows_mut::<3>(3).copy_from(&normal.dir);
    let g = g.normalize();
    let k = g.iamax();
    let mut w = g;
    w[k] += g[k].signum();
    let h = SMatrix::<f64, 6, 6>::identity() - (2.0 / w.norm_squared()) * w * w.transpose();
    let mut basis = SMatrix::<f64, 6, 5>::zeros();
    for (col, c) in (0..6).filter(|&c| c != k).enumerate() {
        basis.set_column(col, &h.column(c));
    }
    basis
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    #[test]
    fn gliding_basis_is_orthonormal_and_satisfies_the_constraint() {
        let l = Line::through(
            &Vector3::new(0.3, -1.2, 0.7),
            &Vector3::new(0.2, 0.3, -0.9).normalize(),
        );
        let b = gliding_basis(&l);
        assert!((b.transpose() * b - SMatrix::<f64, 5, 5>::identity()).norm() < 1e-14);
        for c in b.column_iter() {
            let (cc, cbar) = (c.fixed_rows::<3>(0), c.fixed_rows::<3>(3));
            assert!((cc.dot(&l.moment) + cbar.dot(&l.dir)).abs() < 1e-14);
        }
        // The rotation about the normal itself satisfies the constraint, so lies in the span.
        let r = rotation_basis(&l);
        let proj = b * (b.transpose() * r);
        assert!((proj - r).norm() < 1e-14);
    }
}

//! The twist subspaces of the gliding optimisation: rotations about the common normal
//! (eq. 36) and twists whose path-normal complex contains the common normal (eq. 44),
//! the latter as an orthonormal 5-dimensional null-space basis per pose (the errata's
//! replacement for eq. 45; it gives the minimiser of the Lagrange system (46)-(50)).

use crate::kinematics::Line;
use crate::motion::{TwistSubspace, TwistVector};
use nalgebra::{SMatrix, Vector5, Vector6};

/// `(c, cbar) = gamma (n, nbar)`: rotation about the common normal (eq. 36).
pub fn rotation_basis(normal: &Line) -> SMatrix<f64, 6, 1> {
    let mut b = SMatrix::<f64, 6, 1>::zeros();
    b.fixed_rows_mut::<3>(0).copy_from(&normal.dir);
    b.fixed_rows_mut::<3>(3).copy_from(&normal.moment);
    b
}

/// An orthonormal basis of the twists with `c . nbar + cbar . n = 0` (eq. 44): the first five
/// columns of the Householder reflection `H = I - beta w w^T` that maps the unit constraint
/// vector `g` onto the last axis, `w = g + sign(g_6) e_6` (no cancellation whatever `g_6`, so
/// `|w|^2 >= 2`). `H` is kept as `w` and `beta`: restricting to the basis is two rank-one
/// updates, and the basis itself is never formed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlidingBasis {
    w: Vector6<f64>,
    beta: f64,
}

/// The [`GlidingBasis`] of the common normal `normal`.
pub fn gliding_basis(normal: &Line) -> GlidingBasis {
    let mut g = Vector6::zeros();
    g.fixed_rows_mut::<3>(0).copy_from(&normal.moment);
    g.fixed_rows_mut::<3>(3).copy_from(&normal.dir);
    let mut w = g.normalize();
    w[5] += w[5].signum();
    GlidingBasis {
        w,
        beta: 2.0 / w.norm_squared(),
    }
}

impl GlidingBasis {
    /// `H x`.
    #[inline]
    fn reflect(&self, x: &Vector6<f64>) -> Vector6<f64> {
        x - (self.beta * self.w.dot(x)) * self.w
    }

    /// The basis as a matrix.
    pub fn matrix(&self) -> SMatrix<f64, 6, 5> {
        SMatrix::<f64, 6, 5>::from_fn(|r, c| {
            f64::from(u8::from(r == c)) - self.beta * self.w[r] * self.w[c]
        })
    }
}

impl TwistSubspace<5> for GlidingBasis {
    /// The first five rows and columns of `H m H_right`.
    fn reduce(&self, m: &SMatrix<f64, 6, 6>, right: &Self) -> SMatrix<f64, 5, 5> {
        let mh = m - (right.beta * (m * right.w)) * right.w.transpose();
        let hmh = mh - (self.beta * self.w) * (mh.tr_mul(&self.w)).transpose();
        hmh.fixed_view::<5, 5>(0, 0).into()
    }
    fn restrict(&self, g: &TwistVector) -> Vector5<f64> {
        self.reflect(g).fixed_rows::<5>(0).into()
    }
    fn extend(&self, y: &Vector5<f64>) -> TwistVector {
        let mut z = Vector6::zeros();
        z.fixed_rows_mut::<5>(0).copy_from(y);
        self.reflect(&z)
    }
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
        let b = gliding_basis(&l).matrix();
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

    /// The restriction by the reflection is the one by the basis matrix, for normals along
    /// and across the last axis and between two different bases.
    #[test]
    fn reflection_form_matches_the_basis_matrix() {
        let m = SMatrix::<f64, 6, 6>::from_fn(|r, c| ((r * 7 + c * 3) % 11) as f64 - 4.5);
        let g = TwistVector::new(1.0, -2.0, 0.5, 3.0, 0.25, -1.5);
        let y = Vector5::new(0.3, -1.0, 2.0, 0.7, -0.4);
        let normals = [
            (Vector3::new(0.3, -1.2, 0.7), Vector3::new(0.2, 0.3, -0.9)),
            (Vector3::new(5.0, 0.1, 0.2), Vector3::new(0.0, 0.0, 1.0)),
            (Vector3::new(0.0, 0.0, 0.0), Vector3::new(-1.0, 0.1, 0.0)),
            (Vector3::new(0.0, 0.0, 0.0), Vector3::new(0.0, 0.0, -1.0)),
            (Vector3::new(0.1, 0.2, -6.0), Vector3::new(0.6, -0.8, 0.0)),
        ];
        let bases: Vec<_> = normals
            .iter()
            .map(|(p, d)| gliding_basis(&Line::through(p, &d.normalize())))
            .collect();
        for a in &bases {
            let ma = a.matrix();
            assert!((a.restrict(&g) - ma.transpose() * g).norm() < 1e-14);
            assert!((a.extend(&y) - ma * y).norm() < 1e-14);
            for b in &bases {
                let expected = ma.transpose() * m * b.matrix();
                assert!((a.reduce(&m, b) - expected).norm() < 1e-13);
            }
        }
    }
}

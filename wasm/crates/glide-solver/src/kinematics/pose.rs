//! Rigid poses `x -> R x + t` (scene format "Poses"), as nalgebra isometries.

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};

/// A rigid pose mapping body coordinates to fixed coordinates.
pub type Pose = Isometry3<f64>;

/// The pose whose rotation maps the orthonormal frame `from` (columns) onto `to` and which
/// maps the body point `from_point` to `to_point`.
pub fn pose_from_frames(
    from: &Matrix3<f64>,
    from_point: &Vector3<f64>,
    to: &Matrix3<f64>,
    to_point: &Vector3<f64>,
) -> Pose {
    let r = Rotation3::from_matrix_unchecked(to * from.transpose());
    let q = UnitQuaternion::from_rotation_matrix(&r);
    let t = to_point - q * from_point;
    Isometry3::from_parts(Translation3::from(t), q)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_and_points_are_matched() {
        let from = Matrix3::identity();
        let r = Rotation3::from_euler_angles(0.3, -0.4, 1.1);
        let to = *r.matrix();
        let p = pose_from_frames(
            &from,
            &Vector3::new(1.0, 2.0, 3.0),
            &to,
            &Vector3::new(-1.0, 0.0, 0.5),
        );
        assert!((p.rotation.to_rotation_matrix().matrix() - to).norm() < 1e-12);
        let image = p * nalgebra::Point3::new(1.0, 2.0, 3.0);
        assert!((image.coords - Vector3::new(-1.0, 0.0, 0.5)).norm() < 1e-12);
    }
}

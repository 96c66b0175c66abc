//! Velocity fields `v(x) = cbar + c × x` of instantaneous motions and the helical
//! displacement they determine (paper eqs. 9-10 and 25-27).

use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};

/// The pair `(c, cbar)` of a linear velocity field.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Twist {
    /// Angular velocity (the Darboux vector).
    pub c: Vector3<f64>,
    /// Velocity of the origin.
    pub cbar: Vector3<f64>,
}

/// Below this `|c|` a twist is treated as a pure translation.
const PURE_TRANSLATION: f64 = 1e-15;

impl Twist {
    /// The velocity of point `x`.
    pub fn velocity(&self, x: &Vector3<f64>) -> Vector3<f64> {
        self.cbar + self.c.cross(x)
    }
}

/// The helical displacement of eqs. (25)-(27): rotation through `arctan |c|` about the axis
/// of `(c, cbar)` (eq. 10), with translation `alpha p` along it. It agrees with the velocity
/// field to first order, so it retracts the affine update `x + v(x)` onto a rigid motion.
pub fn helical_displacement(tw: &Twist) -> Isometry3<f64> {
    let w = tw.c.norm();
    if w < PURE_TRANSLATION {
        return Isometry3::from_parts(Translation3::from(tw.cbar), UnitQuaternion::identity());
    }
    let axis = tw.c / w;
    let pitch = tw.c.dot(&tw.cbar) / (w * w);
    let moment = (tw.cbar - pitch * tw.c) / w;
    let on_axis = axis.cross(&moment);
    let alpha = w.atan();
    let rot = UnitQuaternion::from_axis_angle(&Unit::new_unchecked(axis), alpha);
    // x -> rot (x - a) + a + alpha p axis
    let t = on_axis - rot * on_axis + alpha * pitch * axis;
    Isometry3::from_parts(Translation3::from(t), rot)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Point3;

    #[test]
    fn small_twists_match_their_velocity_field() {
        let tw = Twist { c: Vector3::new(0.3, -0.2, 0.5), cbar: Vector3::new(1.0, 0.4, -0.7) };
        for s in [1e-3, 1e-4] {
            let small = Twist { c: tw.c * s, cbar: tw.cbar * s };
            let m = helical_displacement(&small);
            let x = Vector3::new(0.7, -1.2, 2.0);
            let moved = (m * Point3::from(x)).coords;
            let err = (moved - x - small.velocity(&x)).norm();
            assert!(err < 10.0 * s * s, "s = {s}: {err}");
        }
    }

    #[test]
    fn pure_rotation_keeps_its_axis_fixed() {
        let p = Vector3::new(1.0, 2.0, 0.0);
        let n = Vector3::z();
        let tw = Twist { c: 0.4 * n, cbar: 0.4 * p.cross(&n) };
        let m = helical_displacement(&tw);
        let on_axis = Point3::from(p + 3.0 * n);
        assert!((m * on_axis - on_axis).norm() < 1e-14);
        assert!((m.rotation.angle() - 0.4f64.atan()).abs() < 1e-14);
    }

    #[test]
    fn pure_translation() {
        let tw = Twist { c: Vector3::zeros(), cbar: Vector3::new(1.0, 2.0, 3.0) };
        let m = helical_displacement(&tw);
        assert!((m * Point3::origin()).coords == tw.cbar);
    }
}

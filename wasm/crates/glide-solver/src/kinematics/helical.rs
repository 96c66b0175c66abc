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

impl Twist {
    /// The velocity of point `x`.
    pub fn velocity(&self, x: &Vector3<f64>) -> Vector3<f64> {
        self.cbar + self.c.cross(x)
    }
}

/// The helical displacement of eqs. (25)-(27): rotation through `alpha = arctan |c|` about the
/// axis of `(c, cbar)` (eq. 10), with translation `alpha p` along it. It agrees with the velocity
/// field to first order, so it retracts the affine update `x + v(x)` onto a rigid motion.
///
/// Written without the axis point `c x cbar / |c|^2`, which is huge for small `|c|`: with
/// `h = sqrt(1 + |c|^2)` the translation is
/// `cbar_perp / h + (c x cbar) / (h (h + 1)) + (alpha / |c|) cbar_par`, stable down to `c = 0`.
pub fn helical_displacement(tw: &Twist) -> Isometry3<f64> {
    let w = tw.c.norm();
    if w == 0.0 {
        return Isometry3::from_parts(Translation3::from(tw.cbar), UnitQuaternion::identity());
    }
    let axis = tw.c / w;
    let h = (1.0 + w * w).sqrt();
    let alpha = w.atan();
    let par = axis.dot(&tw.cbar) * axis;
    let perp = tw.cbar - par;
    let t = perp / h + tw.c.cross(&tw.cbar) / (h * (h + 1.0)) + (alpha / w) * par;
    let rot = UnitQuaternion::from_axis_angle(&Unit::new_unchecked(axis), alpha);
    Isometry3::from_parts(Translation3::from(t), rot)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Point3;

    #[test]
    fn small_twists_match_their_velocity_field() {
        let tw = Twist {
            c: Vector3::new(0.3, -0.2, 0.5),
            cbar: Vector3::new(1.0, 0.4, -0.7),
        };
        for s in [1e-3, 1e-4] {
            let small = Twist {
                c: tw.c * s,
                cbar: tw.cbar * s,
            };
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
        let tw = Twist {
            c: 0.4 * n,
            cbar: 0.4 * p.cross(&n),
        };
        let m = helical_displacement(&tw);
        let on_axis = Point3::from(p + 3.0 * n);
        assert!((m * on_axis - on_axis).norm() < 1e-14);
        assert!((m.rotation.angle() - 0.4f64.atan()).abs() < 1e-14);
    }

    /// The axis-point form, exact for moderate twists, agrees with the stable form.
    #[test]
    fn agrees_with_the_axis_point_form() {
        let tw = Twist {
            c: Vector3::new(0.3, -0.2, 0.5),
            cbar: Vector3::new(1.0, 0.4, -0.7),
        };
        let w = tw.c.norm();
        let axis = tw.c / w;
        let pitch = tw.c.dot(&tw.cbar) / (w * w);
        let on_axis = tw.c.cross(&tw.cbar) / (w * w);
        let alpha = w.atan();
        let rot = UnitQuaternion::from_axis_angle(&Unit::new_unchecked(axis), alpha);
        let x = Vector3::new(0.7, -1.2, 2.0);
        let expected = rot * (x - on_axis) + on_axis + alpha * pitch * axis;
        let got = (helical_displacement(&tw) * Point3::from(x)).coords;
        assert!((got - expected).norm() < 1e-14);
    }

    /// Integrates the screw flow `x' = (alpha / |c|) v(x)` over unit time with RK4.
    fn flow(tw: &Twist, x: Vector3<f64>) -> Vector3<f64> {
        let w = tw.c.norm();
        let s = w.atan() / w;
        let f = |y: Vector3<f64>| s * tw.velocity(&y);
        let n = 200;
        let h = 1.0 / n as f64;
        (0..n).fold(x, |y, _| {
            let k1 = f(y);
            let k2 = f(y + h / 2.0 * k1);
            let k3 = f(y + h / 2.0 * k2);
            let k4 = f(y + h * k3);
            y + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        })
    }

    /// Regression: the axis-point form lost 1e-3 at |c| = 1e-13 (its axis point is 1e12 away);
    /// the stable form matches the screw flow at every scale.
    #[test]
    fn matches_the_screw_flow_down_to_tiny_rotations() {
        for scale in [1.0, 1e-4, 1e-9, 1e-13] {
            let tw = Twist {
                c: Vector3::new(0.1, -0.2, 0.05) * scale,
                cbar: Vector3::new(0.3, 0.1, -0.2),
            };
            let x = Vector3::new(5.0, -3.0, 1.0);
            let moved = (helical_displacement(&tw) * Point3::from(x)).coords;
            assert!((moved - flow(&tw, x)).norm() < 1e-13, "scale {scale}");
        }
    }

    #[test]
    fn pure_translation() {
        let tw = Twist {
            c: Vector3::zeros(),
            cbar: Vector3::new(1.0, 2.0, 3.0),
        };
        let m = helical_displacement(&tw);
        assert!((m * Point3::origin()).coords == tw.cbar);
    }
}

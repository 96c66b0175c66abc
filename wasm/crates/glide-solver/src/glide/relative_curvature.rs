//! The second-order change of the contact gap under a small rigid motion of the moving
//! surface: the relative curvature of the two surfaces at their contact. It completes the
//! Newton step of the constrained optimisation (the contact-restoring translation of eq. 51 is
//! of second order in the step), and its positivity says the contact is isolated (no local
//! gouging: the moving surface is curved more strongly than the fixed one at the contact).

use super::ContactJets;
use crate::kinematics::Pose;
use crate::surface::{Frame, Jet};
use nalgebra::{Matrix2, SMatrix, UnitQuaternion, Vector3};

/// The second fundamental form, with respect to the unit normal `n`, of the surface of `jet` in
/// the orthonormal tangent frame `(t1, t2)`, all in the jet's own coordinates: with
/// `T = (S_u, S_v)` and `P = (T^T T)^-1 T^T (t1, t2)` (the parameter change along `t1` and
/// `t2`), it is `P^T II P`. `None` where the parametrisation is singular.
fn second_form(
    jet: &Jet,
    n: &Vector3<f64>,
    t1: &Vector3<f64>,
    t2: &Vector3<f64>,
) -> Option<Matrix2<f64>> {
    let (su, sv) = (&jet.su, &jet.sv);
    let first = Matrix2::new(su.dot(su), su.dot(sv), su.dot(sv), sv.dot(sv));
    let along = Matrix2::new(su.dot(t1), su.dot(t2), sv.dot(t1), sv.dot(t2));
    let p = first.try_inverse()? * along;
    let uv = n.dot(&jet.suv);
    Some(p.transpose() * Matrix2::new(n.dot(&jet.suu), uv, uv, n.dot(&jet.svv)) * p)
}

/// Both surfaces' second fundamental forms at a contact, with respect to the fixed surface's
/// normal `n` (towards the moving surface) in its tangent frame `(e1, e2)`: near the contact
/// the fixed surface is `z = x^T A x / 2` and the moving one `z = x^T C x / 2`.
pub struct ContactCurvature {
    /// The fixed surface's frame at the contact.
    pub frame: Frame,
    /// `A`.
    pub fixed: Matrix2<f64>,
    /// `C`.
    pub moving: Matrix2<f64>,
}

/// The [`ContactCurvature`] of a contact with the moving surface turned by `rotation`; `None`
/// where the fixed surface has no normal or a parametrisation is singular.
pub fn contact_curvature(
    jets: &ContactJets,
    rotation: &UnitQuaternion<f64>,
) -> Option<ContactCurvature> {
    let frame = jets.fixed.frame()?;
    let fixed = second_form(&jets.fixed, &frame.n, &frame.e1, &frame.e2)?;
    // The moving jet is in the body's coordinates: the frame is turned back into them (three
    // vectors), not the jet's five derivatives forward.
    let back = rotation.inverse();
    let moving = second_form(
        &jets.moving,
        &(back * frame.n),
        &(back * frame.e1),
        &(back * frame.e2),
    )?;
    Some(ContactCurvature {
        frame,
        fixed,
        moving,
    })
}

/// The Hessian, in the twist `(c, cbar)` about `origin`, of the gap between the surfaces after
/// the helical displacement of the twist, for twists that keep contact to first order. `None`
/// when the contact is not isolated to second order (the relative curvature is not positive
/// definite: the surfaces osculate or the moving surface would gouge the fixed one).
/// `jets` are the surfaces' jets at the contact of `pose`.
pub fn gap_hessian(
    jets: &ContactJets,
    pose: &Pose,
    origin: &Vector3<f64>,
) -> Option<SMatrix<f64, 6, 6>> {
    let ContactCurvature {
        frame,
        fixed: a,
        moving: c,
    } = contact_curvature(jets, &pose.rotation)?;
    let m = c - a;
    let m_inv = m.cholesky()?.inverse();
    // z = (w1, w2, v1, v2): the angular velocity and the contact point's velocity, tangential parts.
    let p = jets.fixed.p - origin;
    let mut z = SMatrix::<f64, 4, 6>::zeros();
    for (row, t) in [frame.e1, frame.e2].iter().enumerate() {
        z.fixed_view_mut::<1, 3>(row, 0).copy_from(&t.transpose());
        // v_p = cbar + c x p, so v_p . t = cbar . t + c . (p x t)
        z.fixed_view_mut::<1, 3>(row + 2, 0)
            .copy_from(&p.cross(t).transpose());
        z.fixed_view_mut::<1, 3>(row + 2, 3)
            .copy_from(&t.transpose());
    }
    // gap = -1/2 b^T M^-1 b + 1/2 v^T C v - 1/2 (w1 v2 - w2 v1), with b = C v - (-w2, w1).
    let k = SMatrix::<f64, 2, 4>::new(
        0.0,
        1.0,
        c[(0, 0)],
        c[(0, 1)],
        -1.0,
        0.0,
        c[(1, 0)],
        c[(1, 1)],
    );
    let mut hq = -(k.transpose() * m_inv * k);
    let mut vv = hq.fixed_view_mut::<2, 2>(2, 2);
    vv += c;
    hq[(0, 3)] -= 0.5;
    hq[(3, 0)] -= 0.5;
    hq[(1, 2)] += 0.5;
    hq[(2, 1)] += 0.5;
    Some(z.transpose() * hq * z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::glide::{contact_pose, gliding_basis, restore_contact};
    use crate::kinematics::{helical_displacement, Line, Twist};
    use crate::scene::ContactParams;
    use crate::surface::Surface;
    use crate::surface::{Ellipsoid, Torus, Wave};
    use nalgebra::{Vector2, Vector5, Vector6};

    /// The predicted gap after a small constrained twist matches the translation that
    /// restoring contact actually needs, to third order.
    fn check<F: Surface, M: Surface>(
        fixed: &F,
        moving: &M,
        a: Vector2<f64>,
        b: Vector2<f64>,
        angle: f64,
    ) {
        let pose = contact_pose(fixed, moving, a, b, angle).unwrap();
        let c = ContactParams {
            fixed_uv: a,
            moving_uv: b,
        };
        let origin = Vector3::new(0.3, -0.2, 0.1);
        let h = gap_hessian(&ContactJets::at(fixed, moving, &c), &pose, &origin).unwrap();
        let pj = fixed.jet(a);
        let n = pj.normal().unwrap();
        let basis = gliding_basis(&Line::through(&(pj.p - origin), &n));
        for dir in [
            Vector5::new(1.0, 0.3, -0.5, 0.2, 0.7),
            Vector5::new(-0.2, 1.0, 0.4, -0.8, 0.1),
        ] {
            let x: Vector6<f64> = basis * dir.normalize();
            let mut errs = Vec::new();
            for s in [2e-3, 1e-3] {
                let t = x * s;
                // exp(t): the helical displacement with rotation |c| (not arctan |c|).
                let w = t.fixed_rows::<3>(0).norm();
                let k = if w > 0.0 { w / w.atan() } else { 1.0 };
                let tw = Twist {
                    c: t.fixed_rows::<3>(0) * k,
                    cbar: t.fixed_rows::<3>(3) * k,
                };
                let shift = nalgebra::Translation3::from(origin);
                let moved = shift * helical_displacement(&tw) * shift.inverse() * pose;
                let r = restore_contact(fixed, moving, &moved, a, b).unwrap();
                let gap = -(r.pose.translation.vector - moved.translation.vector).dot(&n);
                let predicted = 0.5 * t.dot(&(h * t));
                errs.push((gap - predicted).abs() / predicted.abs().max(1e-300));
            }
            // Third-order remainder: the relative error halves with the step.
            assert!(errs[1] < 0.05 && errs[1] < 0.7 * errs[0] + 1e-6, "{errs:?}");
        }
    }

    #[test]
    fn predicts_the_gap_after_a_constrained_twist() {
        let cutter = Torus::preset_cutter();
        check(
            &Wave::default(),
            &cutter,
            Vector2::new(0.4, -1.1),
            Vector2::new(1.0, -1.0),
            0.3,
        );
        check(
            &Ellipsoid::default(),
            &cutter,
            Vector2::new(1.0, 0.5),
            Vector2::new(2.0, -0.8),
            1.2,
        );
    }

    /// The cutter's flat bottom circle against the concave inner equator of a torus: the
    /// cutter would gouge, the contact is not isolated.
    #[test]
    fn gouging_contact_is_detected() {
        let torus = Torus::preset_torus();
        let cutter = Torus::preset_cutter();
        let (a, b) = (
            Vector2::new(0.0, std::f64::consts::PI),
            Vector2::new(0.0, -std::f64::consts::FRAC_PI_2),
        );
        let c = ContactParams {
            fixed_uv: a,
            moving_uv: b,
        };
        let along = contact_pose(&torus, &cutter, a, b, 0.0).unwrap();
        let jets = ContactJets::at(&torus, &cutter, &c);
        assert!(gap_hessian(&jets, &along, &Vector3::zeros()).is_none());
        // The same cutter on the outer equator, convex there: isolated.
        let a = Vector2::new(0.0, 0.0);
        let c = ContactParams {
            fixed_uv: a,
            moving_uv: b,
        };
        let outer = contact_pose(&torus, &cutter, a, b, 0.0).unwrap();
        let jets = ContactJets::at(&torus, &cutter, &c);
        assert!(gap_hessian(&jets, &outer, &Vector3::zeros()).is_some());
    }
}

//! Position insertion (paper Sect. 4.2): between neighbouring poses, a pose whose barycentre
//! comes from one variational subdivision step of the barycentres (eq. 14) and whose rotation
//! is half the relative rotation (eqs. 15-16).

use super::FeatureSet;
use crate::kinematics::Pose;
use crate::linalg::NotPositiveDefinite;
use crate::variational::Sequences;
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};

/// The rotation half-way from `a` to `b` along the shortest arc (eq. 15).
///
/// The square root of the relative rotation `r = (cos(t/2), sin(t/2) u)`, taken with `cos >= 0`
/// (the shorter way round), is `1 + r` normalised: `2 cos(t/4) (cos(t/4), sin(t/4) u)`. No
/// trigonometry, and no `acos` losing digits at small angles.
pub fn half_rotation(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>) -> UnitQuaternion<f64> {
    let rel = (b * a.inverse()).into_inner();
    let rel = if rel.w < 0.0 { -rel } else { rel };
    UnitQuaternion::new_normalize(Quaternion::new(1.0 + rel.w, rel.i, rel.j, rel.k)) * a
}

/// One variational subdivision step (second differences) of a polygon in space: the inserted
/// points, `n - 1` open or `n` closed.
pub fn subdivide_points(
    points: &[Vector3<f64>],
    closed: bool,
) -> Result<Vec<Vector3<f64>>, NotPositiveDefinite> {
    let n = points.len();
    let m = if closed { n } else { n - 1 };
    let mid: Vec<_> = (0..m)
        .map(|i| (points[i] + points[(i + 1) % n]) / 2.0)
        .collect();
    let seq = Sequences {
        k: 1,
        weights: &[1.0],
        old: points,
        new: &mid,
        closed,
    };
    let d = seq.minimise_points()?;
    Ok(mid.iter().zip(&d).map(|(q, d)| q + d).collect())
}

/// Initial inserted poses between neighbours of `poses` (eq. 13).
pub fn insert_poses(
    poses: &[Pose],
    features: &FeatureSet,
    closed: bool,
) -> Result<Vec<Pose>, NotPositiveDefinite> {
    let s = features.barycentre();
    let centres: Vec<_> = poses.iter().map(|p| (p * s).coords).collect();
    let inserted = subdivide_points(&centres, closed)?;
    let n = poses.len();
    Ok(inserted
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let r = half_rotation(&poses[i].rotation, &poses[(i + 1) % n].rotation);
            Isometry3::from_parts(Translation3::from(c - r * s.coords), r)
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Point3;

    #[test]
    fn half_rotation_squares_to_the_relative_rotation() {
        let a = UnitQuaternion::from_euler_angles(0.2, 0.5, -1.0);
        let b = UnitQuaternion::from_euler_angles(-0.7, 0.1, 2.0);
        let h = half_rotation(&a, &b);
        let step = h * a.inverse();
        assert!((step * step).angle_to(&(b * a.inverse())) < 1e-12);
        assert!(step.angle() <= std::f64::consts::FRAC_PI_2 + 1e-12);
    }

    #[test]
    fn inserted_barycentre_is_the_subdivided_one() {
        let f = FeatureSet::uniform(&[
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(0.0, 2.0, 0.0),
            Point3::new(0.0, 0.0, 3.0),
        ]);
        let poses: Vec<Pose> = (0..4)
            .map(|i| {
                let t = i as f64;
                Isometry3::from_parts(
                    Translation3::new(t, t * t * 0.3, 0.0),
                    UnitQuaternion::from_euler_angles(0.0, 0.0, 0.4 * t),
                )
            })
            .collect();
        let ins = insert_poses(&poses, &f, false).unwrap();
        let s = f.barycentre();
        let centres: Vec<_> = poses.iter().map(|p| (p * s).coords).collect();
        let expected = subdivide_points(&centres, false).unwrap();
        for (p, e) in ins.iter().zip(&expected) {
            assert!(((p * s).coords - e).norm() < 1e-12);
        }
    }
}

//! Position insertion for gliding motions (paper Sect. 5.2): new contact points on both
//! surfaces by one step of the surface-curve scheme (Alg. 1), and copies of Phi touching Psi
//! there with opposite normals, turned about the common normal like their neighbours.

use super::contact_pose;
use crate::curve::{subdivide_step, CurveOptions};
use crate::error::NumericError;
use crate::kinematics::Pose;
use crate::motion::half_rotation;
use crate::scene::ContactParams;
use crate::surface::Surface;

/// The inserted poses and their contacts.
pub struct Inserted {
    pub poses: Vec<Pose>,
    pub contacts: Vec<ContactParams>,
}

/// Inserts a contact pose between each pair of neighbours.
pub fn insert_contact_poses<F: Surface + ?Sized, M: Surface + ?Sized>(
    fixed: &F,
    moving: &M,
    poses: &[Pose],
    contacts: &[ContactParams],
    closed: bool,
    opts: &CurveOptions,
    step: usize,
) -> Result<Inserted, NumericError> {
    let a: Vec<_> = contacts.iter().map(|c| c.fixed_uv).collect();
    let b: Vec<_> = contacts.iter().map(|c| c.moving_uv).collect();
    let a_new = subdivide_step(fixed, &a, closed, opts, step)?.inserted;
    let b_new = subdivide_step(moving, &b, closed, opts, step)?.inserted;
    let n = poses.len();
    let mut out = Inserted { poses: Vec::with_capacity(a_new.len()), contacts: Vec::with_capacity(a_new.len()) };
    for (i, (fa, mb)) in a_new.iter().zip(&b_new).enumerate() {
        let fail = |reason: String| NumericError::Pose { step, index: i, reason };
        let frame = fixed.jet(*fa).frame().ok_or_else(|| fail("the fixed surface has no normal at the new contact point".into()))?;
        let mframe = moving.jet(*mb).frame().ok_or_else(|| fail("the moving surface has no normal at the new contact point".into()))?;
        // The angle about the common normal that best matches the neighbours' mean rotation.
        let mean = half_rotation(&poses[i].rotation, &poses[(i + 1) % n].rotation);
        let f1 = mean * mframe.e1;
        let angle = f1.dot(&frame.e2).atan2(f1.dot(&frame.e1));
        let pose = contact_pose(fixed, moving, *fa, *mb, angle).map_err(|e| fail(e.to_string()))?;
        out.poses.push(pose);
        out.contacts.push(ContactParams { fixed_uv: *fa, moving_uv: *mb });
    }
    Ok(out)
}

//! Tilting a key pose to keep the clearance (docs/avoid.md, `"keys": "tilt"`): a key pose that
//! collides may change its contact on the moving surface and its angle about the normal, not
//! its contact point on the fixed surface. Among those poses (a 3-parameter family, each in
//! exact contact by construction, the contact pose of the scene format) the solver takes the one
//! nearest to the given key in the fairness energy's metric (the squared feature-point moves of
//! eq. 28) that keeps the clearance and the cutting region, by the augmented Lagrangian of
//! [`crate::motion::Penalty`] with the witnesses of [`LevelAvoidance`].

use super::{
    contact_pose_at, Clearance, ContactJets, LevelAvoidance, PoseReport, Poses, StepAvoidance,
};
use crate::kinematics::Pose;
use crate::motion::{backtrack, frame, FeatureSet, Homologous, Linearised, Outer, TwistVector};
use crate::scene::{ContactParams, ContactPose};
use crate::surface::Surface;
use nalgebra::{Matrix3, SMatrix, Vector2, Vector3};

/// The step of the central differences of the contact pose in its three parameters (the moving
/// contact's `(u, v)` and the angle, all of order 1).
const DIFFERENCE_STEP: f64 = 1e-6;
/// Damping of the tilt's Gauss-Newton system, times its diagonal's mean: a surface of revolution
/// (a cutter) gives the same pose for a turn of its contact about the axis and the opposite turn
/// of the angle, a direction the system does not see.
const TILT_DAMPING: f64 = 1e-10;

/// A key pose after the tilt: its contact and angle, the pose, and how the tilt ended.
#[derive(Clone, Debug, PartialEq)]
pub struct TiltedKey {
    /// The key's contact, its fixed surface parameters those given, and its angle.
    pub contact: ContactPose,
    /// The pose (the contact pose of `contact`).
    pub pose: Pose,
    /// The clearance there and whether a constraint was active at the end (the key moved).
    pub avoidance: StepAvoidance,
    /// Whether the tilt reached a KKT point of its problem (constraints held to the
    /// clearance's tolerance, the Gauss-Newton steps stationary).
    pub converged: bool,
}

/// The contact pose with the fixed contact `fixed_uv` and the tilt parameters `p` (moving
/// `(u, v)`, angle), its contact and jets; `None` off the moving surface's domain or where a
/// normal vanishes.
fn tilted<F: Surface + ?Sized, M: Surface + ?Sized>(
    fixed: &F,
    moving: &M,
    fixed_uv: Vector2<f64>,
    p: &Vector3<f64>,
) -> Option<(Pose, ContactParams, ContactJets)> {
    let domain = moving.domain();
    let moving_uv = domain.canonicalize(Vector2::new(p.x, p.y));
    if !domain.contains(moving_uv) {
        return None;
    }
    let contact = ContactParams {
        fixed_uv,
        moving_uv,
    };
    let jets = ContactJets::at(fixed, moving, &contact);
    let pose = contact_pose_at(&jets, p.z).ok()?;
    Some((pose, contact, jets))
}

/// The twist (about `origin`) of the contact pose `at` (that of `p`) per unit change of each tilt parameter, by
/// central differences: column `j` is `(omega, cbar)` with a point `x` moving by `omega x (x -
/// origin) + cbar`.
fn tilt_jacobian<F: Surface + ?Sized, M: Surface + ?Sized>(
    fixed: &F,
    moving: &M,
    fixed_uv: Vector2<f64>,
    p: &Vector3<f64>,
    at: &Pose,
    origin: &Vector3<f64>,
) -> Option<SMatrix<f64, 6, 3>> {
    let middle = at.translation.vector;
    let mut t = SMatrix::<f64, 6, 3>::zeros();
    for j in 0..3 {
        let mut e = Vector3::zeros();
        e[j] = DIFFERENCE_STEP;
        let (plus, _, _) = tilted(fixed, moving, fixed_uv, &(p + e))?;
        let (minus, _, _) = tilted(fixed, moving, fixed_uv, &(p - e))?;
        let omega =
            (plus.rotation * minus.rotation.inverse()).scaled_axis() / (2.0 * DIFFERENCE_STEP);
        let dt = (plus.translation.vector - minus.translation.vector) / (2.0 * DIFFERENCE_STEP);
        let cbar = dt - omega.cross(&(middle - origin));
        t.fixed_view_mut::<3, 1>(0, j).copy_from(&omega);
        t.fixed_view_mut::<3, 1>(3, j).copy_from(&cbar);
    }
    Some(t)
}

/// One pose as the avoidance reads a level's.
struct One {
    poses: [Pose; 1],
    contacts: [ContactParams; 1],
    jets: [ContactJets; 1],
}

impl One {
    fn view(&self) -> Poses<'_> {
        Poses {
            poses: &self.poses,
            contacts: &self.contacts,
            jets: &self.jets,
        }
    }
}

/// A constraint in the tilt parameters, laid out as a twist's first three coordinates so that
/// [`crate::motion::Penalty`] reads it (the other three are zero).
fn in_tilt(value: f64, gradient: &Vector3<f64>, hessian: &Matrix3<f64>) -> Linearised {
    let mut g = TwistVector::zeros();
    g.fixed_rows_mut::<3>(0).copy_from(gradient);
    let mut h = SMatrix::<f64, 6, 6>::zeros();
    h.fixed_view_mut::<3, 3>(0, 0).copy_from(hessian);
    Linearised {
        value,
        gradient: g,
        hessian: h,
    }
}

/// Tilts the key pose `key` (the scene's contact pose) until `clearance` holds there, or as far
/// as the augmented Lagrangian gets: the nearest pose (squared feature-point moves of
/// `features` from the key, eq. 28) with the fixed contact `key.fixed_uv`, every witness
/// `>= 0` and the moving contact inside the cutting region. `tolerance` is the scene's (eq. 28)
/// for the inner loop, `max_iterations` its most steps per outer step. `None` where the key's
/// own pose cannot be built (its normals vanish).
pub fn tilt_key<F: Surface + ?Sized, M: Surface + ?Sized, C: Clearance>(
    fixed: &F,
    moving: &M,
    clearance: &C,
    features: &FeatureSet,
    key: &ContactPose,
    tolerance: f64,
    max_iterations: usize,
) -> Option<TiltedKey> {
    let fixed_uv = key.fixed_uv;
    let mut p = Vector3::new(key.moving_uv.x, key.moving_uv.y, key.angle);
    let (given, contact, jets) = tilted(fixed, moving, fixed_uv, &p)?;
    let body = Homologous::centred(features, &[given]);
    let origin = body.origin;
    let (mut pose, mut contact, mut jets) = (given, contact, jets);
    let poses = |pose: &Pose, contact: &ContactParams, jets: &ContactJets| One {
        poses: [*pose],
        contacts: [*contact],
        jets: [*jets],
    };
    let distance = |pose: &Pose| body.squared_moves(&[given], &[*pose]);
    let ranged = clearance.contact_range().is_some();
    let mut a = LevelAvoidance::start(
        clearance,
        poses(&pose, &contact, &jets).view(),
        origin,
        body.moments.mass,
        |_| false,
    );
    let mut outer = 0;
    let mut stuck = None;
    let mut converged = false;
    // The key itself is the nearest pose: the first outer step searches the body there.
    while outer < crate::motion::MAX_OUTER_STEPS {
        outer += 1;
        match a.outer(poses(&pose, &contact, &jets).view()) {
            Outer::Done => {
                converged = true;
                break;
            }
            Outer::Again => {}
            Outer::Stuck { violation } => {
                stuck = Some(violation);
                break;
            }
        }
        let mut stationary = false;
        for _ in 0..max_iterations {
            let Some(t) = tilt_jacobian(fixed, moving, fixed_uv, &p, &pose, &origin) else {
                break;
            };
            // Gauss-Newton on the feature points' moves: x_k moves by V_k T dp.
            let (r, tr) = frame(&pose);
            let (r0, t0) = frame(&given);
            let mut h = Matrix3::<f64>::zeros();
            let mut rhs = Vector3::<f64>::zeros();
            for (x, w) in features.points.iter().zip(&features.weights) {
                let at = r * x.coords + tr;
                let residual = at - (r0 * x.coords + t0);
                let mut v = SMatrix::<f64, 3, 6>::zeros();
                v.fixed_view_mut::<3, 3>(0, 0)
                    .copy_from(&(-(at - origin).cross_matrix()));
                v.fixed_view_mut::<3, 3>(0, 3)
                    .copy_from(&Matrix3::identity());
                let j = v * t;
                h += *w * j.transpose() * j;
                rhs -= *w * j.transpose() * residual;
            }
            // The constraints in the tilt parameters: the contact range bounds the moving
            // contact's v directly; a witness's gradient goes through the twist.
            let cs: Vec<Linearised> = a
                .constraints(0)
                .iter()
                .enumerate()
                .map(|(k, c)| {
                    if ranged && k < 2 {
                        let s = if k == 0 { 1.0 } else { -1.0 };
                        in_tilt(c.value, &Vector3::new(0.0, s, 0.0), &Matrix3::zeros())
                    } else {
                        in_tilt(
                            c.value,
                            &(t.transpose() * c.gradient),
                            &(t.transpose() * c.hessian * t),
                        )
                    }
                })
                .collect();
            if let Some((more, g)) = a.penalty.terms(0, &cs, false) {
                h += more.fixed_view::<3, 3>(0, 0);
                rhs += g.fixed_rows::<3>(0);
            }
            let damping = TILT_DAMPING * (h.trace() / 3.0).max(f64::MIN_POSITIVE);
            h += Matrix3::identity() * damping;
            let Some(step) = h.cholesky().map(|c| c.solve(&rhs)) else {
                break;
            };
            let merit0 = distance(&pose) + a.merit();
            let saved = a.save();
            let base = (p, pose, contact, jets);
            let accepted = backtrack(merit0, |scale| {
                let q = base.0 + step * scale;
                let (qp, qc, qj) = tilted(fixed, moving, fixed_uv, &q)?;
                (p, pose, contact, jets) = (q, qp, qc, qj);
                Some(distance(&pose) + a.evaluate(poses(&pose, &contact, &jets).view()))
            });
            if accepted.is_none() {
                (p, pose, contact, jets) = base;
                a.restore(saved);
                stationary = true;
                break;
            }
            if body.squared_moves(&[base.1], &[pose]) < tolerance {
                stationary = true;
                break;
            }
        }
        if !stationary {
            break;
        }
    }
    let (report, active): (PoseReport, bool) = a.summary()[0];
    Some(TiltedKey {
        contact: ContactPose {
            fixed_uv,
            moving_uv: contact.moving_uv,
            angle: p.z,
        },
        pose,
        avoidance: StepAvoidance {
            poses: vec![(report, active)],
            outer_steps: outer,
            stuck,
        },
        converged,
    })
}

//! Collision-free gliding (docs/avoid.md): the constrained phase of a subdivision step keeps
//! every inserted pose's body clear of the fixed surface and the obstacles, and its contact on
//! the tool inside the cutting region, through the augmented Lagrangian of
//! [`crate::motion::Penalty`]. The clearance itself (which points of the body come near what,
//! and how their distance changes with the pose) is the body's: a [`Clearance`], given by the
//! layer that knows the tool.

use super::{ContactJets, GapModel};
use crate::kinematics::Pose;
use crate::motion::{Linearised, Outer, Penalty, TwistVector};
use crate::scene::ContactParams;
use nalgebra::{SMatrix, Vector3};

/// The inserted poses of a step as they are: poses, contacts and the surfaces' jets there.
#[derive(Clone, Copy, Debug)]
pub struct Poses<'a> {
    /// The poses.
    pub poses: &'a [Pose],
    /// Their contact parameters.
    pub contacts: &'a [ContactParams],
    /// The surfaces' jets at the contacts.
    pub jets: &'a [ContactJets],
}

/// One pose of a gliding motion, as the clearance reads it.
#[derive(Clone, Copy, Debug)]
pub struct PoseAt<'a> {
    /// The pose.
    pub pose: &'a Pose,
    /// Its contact parameters.
    pub contact: &'a ContactParams,
    /// The surfaces' jets at the contact.
    pub jets: &'a ContactJets,
}

/// What a clearance constraint measures the distance to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// The fixed surface.
    Fixed,
    /// Obstacle `k` of the scene.
    Obstacle(usize),
}

/// The clearance of the body at one pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseReport {
    /// The lowest constraint value: the distance above its level (0 for a cutter's cutting end
    /// against the fixed surface, the clearance else) where it is smallest; `INFINITY` where
    /// nothing comes near.
    pub lowest: f64,
    /// The part of the body where it is, and what it is near.
    pub part: &'static str,
    /// What it is near.
    pub source: Source,
    /// The smallest distance of what keeps the clearance (a tool's parts above the cutting end
    /// from the fixed surface, the body from the obstacles); `INFINITY` where nothing comes near.
    pub clearance: f64,
}

/// The clearance of the moving body at a pose: its constraints `g >= 0` (clearance minus the
/// clearance required), each at a *witness*, a point of the body where the distance to the
/// fixed surface or an obstacle is locally smallest, tracked from one evaluation to the next.
pub trait Clearance {
    /// The witnesses of one pose (and what the body caches with them).
    type Witnesses: Clone + Default;

    /// Adds to `w` the points of the body at `at` whose clearance is below the required one plus
    /// `margin` (times the required clearance's scale, the body's own), where no witness is yet;
    /// returns how many it added. A search of the whole body: the expensive part.
    fn discover(&self, at: &PoseAt, margin: f64, w: &mut Self::Witnesses) -> usize;

    /// Every witness of `w` moved to its local minimum at `at`, as a constraint linearised in
    /// the pose's twist about `origin`, in the witnesses' order (appended to `out`). The gradient's
    /// translation part is the unit direction in which the distance grows at the witness.
    fn constraints(
        &self,
        at: &PoseAt,
        origin: &Vector3<f64>,
        w: &mut Self::Witnesses,
        out: &mut Vec<Linearised>,
    );

    /// The clearance at a pose from its witnesses and their constraints (as
    /// [`Clearance::constraints`] wrote them).
    fn summarise(&self, w: &Self::Witnesses, constraints: &[Linearised]) -> PoseReport;

    /// The range of the moving surface's second parameter where it may touch (a cutter's cutting
    /// region `v'` in `[-pi/2, 0]`), if it has one.
    fn contact_range(&self) -> Option<(f64, f64)>;

    /// How far below the required clearance a final pose may stay.
    fn tolerance(&self) -> f64;

    /// The scale of the body (a cutter's corner radius `r`) that margins are relative to.
    fn scale(&self) -> f64;

    /// How far from the moving frame's origin the body reaches: a pose change moves no point of
    /// it by more than the translation plus the rotation angle times this.
    fn reach(&self) -> f64;
}

/// Discovery margin (times [`Clearance::scale`]): points of the body closer than the required
/// clearance plus this are tracked before they are reached.
pub const DISCOVERY_MARGIN: f64 = 0.5;

/// The avoidance's state over one subdivision step: the witnesses and multipliers of the
/// inserted poses, and their constraints at the poses as they are.
pub struct LevelAvoidance<'a, C: Clearance> {
    clearance: &'a C,
    origin: Vector3<f64>,
    witnesses: Vec<C::Witnesses>,
    /// The multipliers and penalty weights of the inserted poses' constraints.
    pub penalty: Penalty,
    /// Each inserted pose's constraints at the current poses: the contact range's two bounds
    /// (where the clearance has a range), then the witnesses'.
    current: Vec<Vec<Linearised>>,
    /// The constraints as the step's system reads them (see [`LevelAvoidance::linearise`]).
    system: Vec<Vec<Linearised>>,
    /// Where each pose was when the body was last searched there.
    searched: Vec<Option<Pose>>,
    /// The poses held where they are (an approximating level's pinned ones): they have no
    /// constraints here; they are kept, and checked with the key poses.
    held: Vec<bool>,
}

/// What a copy of the state needs to go back to it (a rejected step).
pub struct Saved<W> {
    witnesses: Vec<W>,
    current: Vec<Vec<Linearised>>,
}

impl<'a, C: Clearance> LevelAvoidance<'a, C> {
    /// The state at the variable poses `new` (their contacts and jets): no witnesses (the
    /// first outer step searches the body at the free optimum), no multipliers. `mass` is the
    /// feature points' mass, `origin` the working frame's; the poses `held` marks have no
    /// constraints (they do not move).
    pub fn start(
        clearance: &'a C,
        new: Poses,
        origin: Vector3<f64>,
        mass: f64,
        held: impl Fn(usize) -> bool,
    ) -> LevelAvoidance<'a, C> {
        let n = new.poses.len();
        let mut a = LevelAvoidance {
            clearance,
            origin,
            witnesses: vec![C::Witnesses::default(); n],
            penalty: Penalty::new(n, mass),
            current: vec![Vec::new(); n],
            system: Vec::new(),
            searched: vec![None; n],
            held: (0..n).map(held).collect(),
        };
        a.evaluate(new);
        a
    }

    /// The constraints at `m` (the inserted poses as they are now) become the current ones;
    /// returns their merit (the sum of the augmented Lagrangian terms).
    pub fn evaluate(&mut self, m: Poses) -> f64 {
        let mut merit = 0.0;
        for i in 0..m.poses.len() {
            let at = at(&m, i);
            let cs = &mut self.current[i];
            cs.clear();
            if self.held[i] {
                continue;
            }
            if let Some((lo, hi)) = self.clearance.contact_range() {
                let v = within_range(m.contacts[i].moving_uv.y, lo, hi);
                for value in [v - lo, hi - v] {
                    cs.push(Linearised {
                        value,
                        gradient: TwistVector::zeros(),
                        hessian: SMatrix::zeros(),
                    });
                }
            }
            self.clearance
                .constraints(&at, &self.origin, &mut self.witnesses[i], cs);
            merit += self.penalty.merit(i, cs);
        }
        merit
    }

    /// The merit of the current constraints (those of the poses [`Self::evaluate`] last saw,
    /// or [`Self::restore`] put back): what [`Self::evaluate`] returned there, without moving
    /// the witnesses again.
    pub fn merit(&self) -> f64 {
        self.current
            .iter()
            .enumerate()
            .map(|(i, cs)| self.penalty.merit(i, cs))
            .sum()
    }

    /// The current constraints completed for the step's system from the gap models at the
    /// poses (`None` where the contact is not isolated) and the common normals `normals`: the
    /// contact range's gradient is the drift of the moving contact's second parameter, and a
    /// witness's curvature gains the second-order part of the contact-restoring translation
    /// (`-gap n` moves the witness's distance by `-gap (n . n_w)`).
    pub fn linearise(&mut self, gaps: &[Option<GapModel>], normals: &[Vector3<f64>]) {
        let ranged = self.clearance.contact_range().is_some();
        self.system = self
            .current
            .iter()
            .enumerate()
            .map(|(i, cs)| {
                cs.iter()
                    .enumerate()
                    .map(|(k, c)| {
                        let mut c = *c;
                        match &gaps[i] {
                            Some(m) if ranged && k < 2 => {
                                let dv = m.drift.row(3).transpose();
                                c.gradient = if k == 0 { dv } else { -dv };
                            }
                            Some(m) => {
                                let along = c.gradient.fixed_rows::<3>(3).dot(&normals[i]);
                                c.hessian -= along * m.hessian;
                            }
                            None => {}
                        }
                        c
                    })
                    .collect()
            })
            .collect();
    }

    /// Pose `i`'s constraints at the poses [`Self::evaluate`] last saw, linearised in its twist
    /// about the working origin (the contact range's two bounds first, with a zero gradient:
    /// the range is a bound on a contact parameter, not on the pose).
    pub fn constraints(&self, i: usize) -> &[Linearised] {
        &self.current[i]
    }

    /// The terms of inserted pose `i` in the step's system (see [`Penalty::terms`]).
    pub fn terms(&self, i: usize, newton: bool) -> Option<(SMatrix<f64, 6, 6>, TwistVector)> {
        self.penalty.terms(i, &self.system[i], newton)
    }

    /// The witnesses and constraints as they are (a line search's starting point).
    pub fn save(&self) -> Saved<C::Witnesses> {
        Saved {
            witnesses: self.witnesses.clone(),
            current: self.current.clone(),
        }
    }

    /// Back to what [`Self::save`] kept.
    pub fn restore(&mut self, saved: Saved<C::Witnesses>) {
        self.witnesses = saved.witnesses;
        self.current = saved.current;
    }

    /// The outer step at a stationary point `m` of the merit: the whole body searched again at
    /// every pose that has moved by more than the clearance's tolerance since it was last (new
    /// witnesses where it comes near; each part's lowest point is a witness, so once they all
    /// hold, the pose keeps its clearance), then the multipliers updated.
    pub fn outer(&mut self, m: Poses) -> Outer {
        let mut found = 0;
        let (tolerance, reach) = (self.clearance.tolerance(), self.clearance.reach());
        for i in 0..m.poses.len() {
            if self.held[i]
                || self.searched[i]
                    .is_some_and(|was| displacement(&was, &m.poses[i], reach) <= tolerance)
            {
                continue;
            }
            self.searched[i] = Some(m.poses[i]);
            found += self
                .clearance
                .discover(&at(&m, i), DISCOVERY_MARGIN, &mut self.witnesses[i]);
        }
        if found > 0 {
            self.evaluate(m);
        }
        let out = self
            .penalty
            .update(&self.current, 0.5 * self.clearance.tolerance());
        // The multipliers changed: so did the merit of the poses as they are.
        self.evaluate(m);
        out
    }

    /// The clearance of each inserted pose and whether a constraint is active there (has a
    /// multiplier).
    pub fn summary(&self) -> Vec<(PoseReport, bool)> {
        let skip = if self.clearance.contact_range().is_some() {
            2
        } else {
            0
        };
        self.current
            .iter()
            .enumerate()
            .map(|(i, cs)| {
                let report = self
                    .clearance
                    .summarise(&self.witnesses[i], &cs[skip.min(cs.len())..]);
                let active = self.penalty.lambda[i].iter().any(|&l| l > 0.0);
                (report, active)
            })
            .collect()
    }
}

/// How far a point of a body that reaches `reach` from its frame's origin moves at most from
/// pose `was` to pose `now`: `|t' - t| + theta reach`, `theta` the angle of the rotation between
/// them (a point `p` moves by `(R' - R) p + t' - t`, and `|R' - R| <= theta`).
pub fn displacement(was: &Pose, now: &Pose, reach: f64) -> f64 {
    let turn = now.rotation * was.rotation.inverse();
    (now.translation.vector - was.translation.vector).norm() + turn.angle() * reach
}

/// Pose `i` of `m`.
fn at<'a>(m: &Poses<'a>, i: usize) -> PoseAt<'a> {
    PoseAt {
        pose: &m.poses[i],
        contact: &m.contacts[i],
        jets: &m.jets[i],
    }
}

/// The periodic angle `v` in the turn nearest to the range `[lo, hi]`'s middle.
pub fn within_range(v: f64, lo: f64, hi: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let mid = (lo + hi) / 2.0;
    mid + (v - mid + PI).rem_euclid(TAU) - PI
}

/// How the avoidance of one subdivision step ended.
#[derive(Clone, Debug, PartialEq)]
pub struct StepAvoidance {
    /// Per inserted pose: its clearance and whether a constraint is active there.
    pub poses: Vec<(PoseReport, bool)>,
    /// Outer steps (multiplier updates) taken.
    pub outer_steps: usize,
    /// Where the constraints could not be met: the worst violation left.
    pub stuck: Option<f64>,
}

/// No clearance to keep (the type of [`super::subdivide_glide`]'s absent one).
pub enum NoClearance {}

impl Clearance for NoClearance {
    type Witnesses = ();
    fn discover(&self, _: &PoseAt, _: f64, _: &mut ()) -> usize {
        match *self {}
    }
    fn constraints(&self, _: &PoseAt, _: &Vector3<f64>, _: &mut (), _: &mut Vec<Linearised>) {
        match *self {}
    }
    fn summarise(&self, _: &(), _: &[Linearised]) -> PoseReport {
        match *self {}
    }
    fn contact_range(&self) -> Option<(f64, f64)> {
        match *self {}
    }
    fn tolerance(&self) -> f64 {
        match *self {}
    }
    fn scale(&self) -> f64 {
        match *self {}
    }
    fn reach(&self) -> f64 {
        match *self {}
    }
}

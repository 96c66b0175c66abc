//! Whole-tool collision (`cam.md`, check `collision`): does any point of the tool body away
//! from the contact lie below the fixed surface at a pose?
//!
//! **Method and bound.** Each part of the body is a surface of revolution over
//! `(phi, t)` in `[0, 2 pi] x [0, 1]` (see [`Tool::parts`]). A cell `[phi0, phi1] x [t0, t1]`
//! lies within `rho_max (phi1 - phi0) / 2 + len (t1 - t0) / 2` of the point at its centre
//! (along the circle of latitude, then along the generatrix; a chord is never longer than
//! its arc), `rho_max` bounding the radius over the cell and `len` the generatrix length. The
//! signed distance `s` to the fixed surface (negative below it, the side its normal points
//! away from) is 1-Lipschitz, so a cell whose centre has `s >= radius - MISS` holds no point
//! deeper than `MISS` = [`MISSED_DEPTH`] `r`: it is cleared. Other cells are halved (the
//! longer side) until their radius is at most [`LEAF_RADIUS`] `r`; such a leaf, not cleared,
//! has `s < LEAF - MISS = -0.005 r` at its centre, a penetration that is reported. Hence no
//! penetration deeper than `0.01 r` is missed; the reported depth is a lower bound of the
//! deepest one, within `0.005 r` of it. The corner torus is not checked within [`CONTACT_ZONE`]
//! `r` of the contact (cells entirely inside that ball are skipped, leaves centred in it are
//! not reported).
//!
//! Cells that the Lipschitz bound does not clear may be cleared to second order: with `n` the
//! fixed surface's normal at the centre's foot point and `kappa` its curvature bound
//! ([`Surface::curvature_bound`]), `s(y) >= s(c) + n.(y - c) - kappa |y - c|^2` wherever the
//! cell lies within `1 / (2 kappa)` of the surface (the Hessian of `s` is at most `2 kappa`
//! there), and `n.(y - c)` is bounded below by the body's first derivatives at the centre times
//! the cell's half-widths minus the second-derivative remainder (`rho_max` along the circle,
//! the generatrix length for the mixed term, `len^2 / r` along the corner arc). Near the
//! contact, where body and surface are tangent, this clears cells far larger than the
//! Lipschitz bound does.
//!
//! **Spines and bounding balls.** Before the cells, two parts are cleared in one dimension. The
//! corner torus is the tube of radius `r` about its core circle: every point of it lies within
//! `r` of the core circle, so `s >= s(q) - r` there, `q` on the core arc over it, and an arc
//! whose points are all farther than `r - MISS` from the surface (the same first and second order
//! bounds, with the circle's speed and curvature) clears the whole slice of the torus over it at
//! the cost of one projection. The shank is a solid cylinder: a slice of half-length `h` lies
//! within `sqrt(h^2 + (d_s / 2)^2)` of its centre `c` on the axis, and, to second order, its
//! points `y` have `n.(y - c) >= -|n.a| h - |n x a| d_s / 2` (`a` the axis). Only slices these
//! do not clear (next to the contact, where the tube touches the surface, or at the shank's foot
//! beside the cutting end) are handed to the cells, once their half-length is at most
//! [`CONTACT_ZONE`] `r` (the corner) or the shank's radius. Every other part is skipped whole
//! where the ball about the axis that holds it is clear (the shank's top, a holder far above).
//! Poses where a penetration is found are the rare ones; on a clear path the corner and the
//! shank typically cost a few dozen projections in all, the flat bottom's cells the rest.
//!
//! `s` is the distance to the foot point found by [`project`] (seeded from the contact, then
//! from the parent cell), signed by the fixed surface's normal there: exact where the foot is
//! the nearest point, as it is for the tool's neighbourhood of a height field or a convex
//! surface.
//!
//! **Reach.** The check looks at the body within the fixed surface's *reach*: its bounding box
//! ([`Surface::bounding_box`]) widened on every side by [`REACH`] times the box's diagonal. A
//! slice, cell or part whose bounding ball misses the reach is cleared without a projection, and
//! one whose centre lies beyond it is halved without one (a projection from far away says little
//! and costs most), so the cost follows the part, not the tool: a shank or holder a million units
//! long costs the few halvings that bring its slices down to the reach's size. Points beyond the
//! reach are farther from every point of the surface than the part is large; they are taken to be
//! outside it (exact for a closed surface, whose inside lies in its box). A body that goes below
//! an open surface crosses it inside the reach, where the penetration is found; its depth is then
//! measured within the reach (a lower bound of the depth beyond it). A foot point beyond the
//! domain's edge gives the larger of the distances from the formula's extension and from the box.
//!
//! **Budget.** [`Collider::check`] reads the solve's [`Budget`] every [`BUDGET_STRIDE`]
//! projections; once it is spent it stops with what it has (the deepest penetration found so
//! far, which is real) and says the pose was not fully checked.

use super::tool::{Part, Profile, Tool};
use crate::kinematics::Pose;
use crate::projection::{project, Projection, ProjectionError};
use crate::scene::ContactParams;
use crate::surface::{BoundingBox, Surface};
use crate::Budget;
use nalgebra::{Vector2, Vector3};
use std::cell::Cell as Counter;
use std::f64::consts::TAU;

/// A penetration deeper than this times `r` is never missed.
pub const MISSED_DEPTH: f64 = 0.01;
/// Cells are halved down to this radius, times `r`.
pub const LEAF_RADIUS: f64 = 0.005;
/// The corner torus within this distance, times `r`, of the contact is not checked.
pub const CONTACT_ZONE: f64 = 0.1;
/// Penetrations up to this times the cutter diameter are contact, not collision.
pub const COLLISION_THRESHOLD: f64 = 1e-6;
/// The fixed surface's reach: its bounding box widened by this times the box's diagonal.
pub const REACH: f64 = 1.0;
/// Projections between two readings of the budget's clock.
pub const BUDGET_STRIDE: usize = 32;
/// Most cells a slice of a part starts with along its generatrix (they are halved from there).
const MAX_INITIAL_CELLS: usize = 64;

/// The deepest penetration found at one pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Penetration {
    /// Depth below the fixed surface, along its normal, in scene units.
    pub depth: f64,
    /// The body part it is in.
    pub part: &'static str,
}

struct Cell {
    part: usize,
    phi: (f64, f64),
    t: (f64, f64),
    seed: Vector2<f64>,
}

impl Cell {
    /// The two halves of the cell along `phi` (`across`) or `t`, seeded from `seed`.
    fn halves(&self, across: bool, seed: Vector2<f64>) -> [Cell; 2] {
        let half = |phi, t| Cell {
            part: self.part,
            phi,
            t,
            seed,
        };
        if across {
            let mid = (self.phi.0 + self.phi.1) / 2.0;
            [
                half((self.phi.0, mid), self.t),
                half((mid, self.phi.1), self.t),
            ]
        } else {
            let mid = (self.t.0 + self.t.1) / 2.0;
            [
                half(self.phi, (self.t.0, mid)),
                half(self.phi, (mid, self.t.1)),
            ]
        }
    }
}

/// The signed distance of `x` from `fixed` and its foot's parameters, or `None` where no foot
/// point was found. Where the foot lies beyond the domain's edge, `x` is over no part of the
/// surface: the larger of its unsigned distances from the formula's extension and from the
/// surface's bounding box `bounds` (each at most its distance from the surface itself, so the
/// clearing bound stays valid) is returned, positive.
fn signed_distance<F: Surface + ?Sized>(
    fixed: &F,
    bounds: &BoundingBox,
    x: &Vector3<f64>,
    seed: Vector2<f64>,
    tolerance: f64,
) -> Option<(f64, Vector2<f64>, Option<Vector3<f64>>)> {
    match foot(fixed, x, seed, tolerance) {
        Ok(p) => {
            let (d, n) = (x - p.jet.p, p.jet.normal()?);
            Some((d.norm().copysign(d.dot(&n)), p.uv, Some(n)))
        }
        Err(ProjectionError::LeftDomain { uv }) => Some((
            (x - fixed.point(uv)).norm().max(bounds.distance(x)),
            seed,
            None,
        )),
        Err(_) => None,
    }
}

/// The foot point of `x` on `fixed`, searched from `seed`, else from the surface's own seed
/// for `x` where that search fails.
pub(super) fn foot<F: Surface + ?Sized>(
    fixed: &F,
    x: &Vector3<f64>,
    seed: Vector2<f64>,
    tolerance: f64,
) -> Result<Projection, ProjectionError> {
    match project(fixed, x, seed, tolerance) {
        Err(ProjectionError::NotConverged { .. } | ProjectionError::Singular { .. }) => {
            project(fixed, x, fixed.seed(x), tolerance)
        }
        other => other,
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum SpineKind {
    /// The corner's core circle of radius `R` in the plane `z = 0`, `w` in turns.
    Circle,
    /// The shank's axis from `z0` to `z1`.
    Axis { z0: f64, z1: f64 },
}

/// A curve every point of a part lies within `radius` of (see the module's *Spines*), over
/// `w` in `[0, 1]`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Spine {
    kind: SpineKind,
    /// The core circle's radius (`Circle`).
    big_r: f64,
    radius: f64,
    /// Slices no longer than twice this are handed to the cells.
    handoff: f64,
}

impl Spine {
    /// The spine of `part` of `tool`: the corner's core circle, the shank's axis; else none.
    fn of(tool: &Tool, part: &Part) -> Option<Spine> {
        match (part.name, part.profile) {
            ("corner", _) => Some(Spine {
                kind: SpineKind::Circle,
                big_r: tool.big_r,
                radius: tool.r,
                handoff: CONTACT_ZONE * tool.r,
            }),
            ("shank", Profile::Segment { from, to }) => Some(Spine {
                kind: SpineKind::Axis {
                    z0: from.1,
                    z1: to.1,
                },
                big_r: 0.0,
                radius: from.0,
                handoff: from.0.max(CONTACT_ZONE * tool.r),
            }),
            _ => None,
        }
    }

    /// The point at `w`, its derivative in `w`, the speed `|p'|` and a bound of `|p''|`.
    fn jet(&self, w: f64) -> (Vector3<f64>, Vector3<f64>, f64, f64) {
        match self.kind {
            SpineKind::Circle => {
                let (sp, cp) = (TAU * w).sin_cos();
                let speed = TAU * self.big_r;
                (
                    Vector3::new(self.big_r * cp, self.big_r * sp, 0.0),
                    Vector3::new(-speed * sp, speed * cp, 0.0),
                    speed,
                    speed * TAU,
                )
            }
            SpineKind::Axis { z0, z1 } => (
                Vector3::new(0.0, 0.0, z0 + w * (z1 - z0)),
                Vector3::new(0.0, 0.0, z1 - z0),
                (z1 - z0).abs(),
                0.0,
            ),
        }
    }
}

/// Counts projections and reads the budget every [`BUDGET_STRIDE`] of them.
struct Meter<'a, 'b> {
    budget: Option<&'a Budget<'b>>,
    projections: Counter<usize>,
    spent: Counter<bool>,
}

impl Meter<'_, '_> {
    /// Whether the budget is spent, counting one more projection.
    fn spent(&self) -> bool {
        if !self.spent.get() {
            let n = self.projections.get() + 1;
            self.projections.set(n);
            if n.is_multiple_of(BUDGET_STRIDE) && self.budget.is_some_and(Budget::exceeded) {
                self.spent.set(true);
            }
        }
        self.spent.get()
    }
}

/// What the spine pass needs of the pose.
struct SpineContext<'a, F: Surface + ?Sized> {
    fixed: &'a F,
    pose: &'a Pose,
    kappa: f64,
    tolerance: f64,
    /// The fixed surface's bounding box and reach.
    bounds: &'a BoundingBox,
    reach: &'a BoundingBox,
}

impl<F: Surface + ?Sized> SpineContext<'_, F> {
    fn distance(
        &self,
        x: &Vector3<f64>,
        seed: Vector2<f64>,
    ) -> Option<(f64, Vector2<f64>, Option<Vector3<f64>>)> {
        signed_distance(self.fixed, self.bounds, x, seed, self.tolerance)
    }

    /// Whether the ball about the axis that holds `part` (a segment's surface of revolution)
    /// misses the reach or holds no point below the signed distance `clear_to`: one projection
    /// for a part far above.
    fn ball_clear(&self, part: &Part, seed: Vector2<f64>, meter: &Meter, clear_to: f64) -> bool {
        let Profile::Segment { from, to } = part.profile else {
            return false;
        };
        let centre = nalgebra::Point3::new(0.0, 0.0, (from.1 + to.1) / 2.0);
        let radius = ((to.1 - from.1) / 2.0).hypot(from.0.max(to.0));
        let x = self.pose * centre;
        if self.reach.misses_ball(&x.coords, radius) {
            return true;
        }
        self.reach.contains(&x.coords)
            && !meter.spent()
            && self
                .distance(&x.coords, seed)
                .is_some_and(|(s, _, _)| s >= radius + clear_to)
    }

    /// The slices `[w0, w1]` of `spine` over `[0, 1]` that may hold a point below the signed
    /// distance `clear_to`, for the cells; `None` once the budget is spent.
    fn uncleared(
        &self,
        spine: &Spine,
        seed: Vector2<f64>,
        meter: &Meter,
        clear_to: f64,
    ) -> Option<Vec<(f64, f64)>> {
        let mut out = Vec::new();
        let mut stack = vec![(0.0, 1.0, seed)];
        while let Some((w0, w1, seed)) = stack.pop() {
            let m = (w0 + w1) / 2.0;
            let h = (w1 - w0) / 2.0;
            let (p, dp, speed, curve) = spine.jet(m);
            let half = speed * h;
            let x = self.pose * nalgebra::Point3::from(p);
            // The slice lies within `half` of its centre's spine point, plus the spine's radius.
            let ball = match spine.kind {
                SpineKind::Circle => half + spine.radius,
                SpineKind::Axis { .. } => half.hypot(spine.radius),
            };
            if self.reach.misses_ball(&x.coords, ball) {
                continue;
            }
            // A centre beyond the reach is not projected (far from the part, its projection
            // says little and costs most): the slice is halved.
            if !self.reach.contains(&x.coords) {
                if half <= spine.handoff {
                    out.push((w0, w1));
                } else {
                    stack.push((w0, m, seed));
                    stack.push((m, w1, seed));
                }
                continue;
            }
            if meter.spent() {
                return None;
            }
            let found = self.distance(&x.coords, seed);
            let cleared = found.is_some_and(|(s, _, normal)| {
                let nl = normal.map(|n| self.pose.rotation.inverse() * n);
                let tube = 0.5 / self.kappa;
                match spine.kind {
                    // The tube: every point within `radius` of the core arc.
                    SpineKind::Circle => {
                        let s = s - spine.radius;
                        s >= half + clear_to
                            // Second order, as for the cells (inside the tube of radius
                            // 1 / (2 kappa) of the fixed surface).
                            || nl.is_some_and(|nl| {
                                s.abs() + spine.radius + half <= tube
                                    && s - nl.dot(&dp).abs() * h
                                        - 0.5 * curve * h * h
                                        - self.kappa * half * half
                                        >= clear_to
                            })
                    }
                    // The solid cylinder's slice: within sqrt(half^2 + radius^2) of its centre,
                    // its offsets along the axis (up to half) and across it (up to radius).
                    SpineKind::Axis { .. } => {
                        s >= ball + clear_to
                            || nl.is_some_and(|nl| {
                                s.abs() + ball <= tube
                                    && s - nl.z.abs() * half
                                        - nl.x.hypot(nl.y) * spine.radius
                                        - self.kappa * ball * ball
                                        >= clear_to
                            })
                    }
                }
            });
            if cleared {
                continue;
            }
            if half <= spine.handoff {
                out.push((w0, w1));
                continue;
            }
            let next = found.map_or(seed, |f| f.1);
            stack.push((w0, m, next));
            stack.push((m, w1, next));
        }
        Some(out)
    }
}

/// The check at one pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Checked {
    /// The deepest penetration found (if deeper than [`COLLISION_THRESHOLD`] `D`).
    pub worst: Option<Penetration>,
    /// Whether the whole body was checked; `false` where the budget ran out first (then a
    /// penetration may have been missed, and `worst` is the deepest one found before).
    pub complete: bool,
}

/// The whole-tool check of one tool against one fixed surface, for any number of poses: the
/// body's parts, the surface's curvature bound and reach, found once.
pub struct Collider<'a, F: Surface + ?Sized> {
    fixed: &'a F,
    tool: &'a Tool,
    parts: Vec<Part>,
    kappa: f64,
    bounds: BoundingBox,
    reach: BoundingBox,
}

impl<'a, F: Surface + ?Sized> Collider<'a, F> {
    /// The check of `tool` against `fixed` (its reach from the surface's bounding box).
    pub fn new(fixed: &'a F, tool: &'a Tool) -> Self {
        let bounds = fixed.bounding_box();
        Collider {
            fixed,
            tool,
            parts: tool.parts(),
            // Where the bound is 0 (a plane) the tube is all of space.
            kappa: fixed.curvature_bound().max(f64::MIN_POSITIVE),
            reach: bounds.widened(REACH * bounds.diagonal()),
            bounds,
        }
    }

    /// The region of space the check looks at (see the module's *Reach*).
    pub fn reach(&self) -> BoundingBox {
        self.reach
    }

    /// The deepest penetration of the body (away from the contact) into the fixed surface at
    /// `pose`, if deeper than [`COLLISION_THRESHOLD`] `D`; never misses one deeper than
    /// [`MISSED_DEPTH`] `r` within the reach, unless `budget` runs out first (then
    /// [`Checked::complete`] is `false`).
    pub fn check(
        &self,
        pose: &Pose,
        contact: &ContactParams,
        contact_on_tool: &Vector3<f64>,
        budget: Option<&Budget>,
    ) -> Checked {
        let tool = self.tool;
        let mut deepest = Deepest {
            worst: None,
            miss: MISSED_DEPTH * tool.r,
            leaf: LEAF_RADIUS * tool.r,
            threshold: COLLISION_THRESHOLD * tool.diameter(),
            names: self.parts.iter().map(|p| p.name).collect(),
        };
        let levels = vec![Some(0.0); self.parts.len()];
        let complete = self.search(
            pose,
            contact,
            contact_on_tool,
            &levels,
            &mut deepest,
            budget,
        );
        Checked {
            worst: deepest.worst,
            complete,
        }
    }

    /// The search of the module's *Method* at `pose`: every part with a level (`levels[i]` of
    /// part `i`, `None`: not searched) is covered by cells, each cleared where its signed
    /// distance from the fixed surface minus the level is bounded below by `findings.floor`,
    /// the rest halved down to leaves, which `findings` is given (and, before, every centre
    /// projected). The corner is not searched within [`CONTACT_ZONE`] `r` of the contact.
    /// Returns whether the search was complete: `false` where `budget` ran out first.
    pub fn search(
        &self,
        pose: &Pose,
        contact: &ContactParams,
        contact_on_tool: &Vector3<f64>,
        levels: &[Option<f64>],
        findings: &mut dyn Findings,
        budget: Option<&Budget>,
    ) -> bool {
        let (fixed, tool, parts) = (self.fixed, self.tool, &self.parts);
        let r = tool.r;
        let (leaf, zone) = (findings.leaf_radius(), CONTACT_ZONE * r);
        let threshold = COLLISION_THRESHOLD * tool.diameter();
        let tolerance = 1e-3 * threshold;
        let kappa = self.kappa;
        let meter = Meter {
            budget,
            projections: Counter::new(0),
            spent: Counter::new(false),
        };
        let mut stack: Vec<Cell> = Vec::new();
        let ctx = SpineContext {
            fixed,
            pose,
            kappa,
            tolerance,
            bounds: &self.bounds,
            reach: &self.reach,
        };
        for (i, part) in parts.iter().enumerate() {
            let Some(level) = levels[i] else { continue };
            let clear_to = level + findings.floor(i);
            // Start from cells about as long as they are wide (at most MAX_INITIAL_CELLS along
            // a slice: a long part's far cells are then cleared whole, by the reach).
            let around = TAU * part.max_rho(tool, 0.0, 1.0).max(r);
            let n_phi = 8usize;
            let length = part.length(tool);
            let spine = Spine::of(tool, part);
            let slices = match &spine {
                Some(sp) => match ctx.uncleared(sp, contact.fixed_uv, &meter, clear_to) {
                    Some(slices) => slices,
                    None => return false,
                },
                // Other parts: none of it where its bounding ball is clear.
                None if ctx.ball_clear(part, contact.fixed_uv, &meter, clear_to) => Vec::new(),
                None if meter.spent.get() => return false,
                None => vec![(0.0, 1.0)],
            };
            for (w0, w1) in slices {
                let mut push = |phi: (f64, f64), t: (f64, f64)| {
                    stack.push(Cell {
                        part: i,
                        phi,
                        t,
                        seed: contact.fixed_uv,
                    })
                };
                match spine {
                    // A slice of the corner: phi in [w0, w1] turns, all of the generatrix.
                    Some(Spine {
                        kind: SpineKind::Circle,
                        ..
                    }) => {
                        push((TAU * w0, TAU * w1), (0.0, 1.0));
                    }
                    _ => {
                        let n_t = ((w1 - w0) * length * n_phi as f64 / around)
                            .ceil()
                            .clamp(1.0, MAX_INITIAL_CELLS as f64)
                            as usize;
                        for a in 0..n_phi {
                            for b in 0..n_t {
                                let t = |k: usize| w0 + (w1 - w0) * k as f64 / n_t as f64;
                                push(
                                    (
                                        TAU * a as f64 / n_phi as f64,
                                        TAU * (a + 1) as f64 / n_phi as f64,
                                    ),
                                    (t(b), t(b + 1)),
                                );
                            }
                        }
                    }
                }
            }
        }
        while let Some(cell) = stack.pop() {
            let part: &Part = &parts[cell.part];
            let level = levels[cell.part].unwrap_or_default();
            let (phi, t) = ((cell.phi.0 + cell.phi.1) / 2.0, (cell.t.0 + cell.t.1) / 2.0);
            let local = part.point(tool, phi, t);
            let across = part.max_rho(tool, cell.t.0, cell.t.1) * (cell.phi.1 - cell.phi.0) / 2.0;
            let along = part.length(tool) * (cell.t.1 - cell.t.0) / 2.0;
            let radius = across + along;
            let near_contact = part.name == "corner" && (local - contact_on_tool).norm() < zone;
            if near_contact && (local - contact_on_tool).norm() + radius < zone {
                continue;
            }
            let x = pose * nalgebra::Point3::from(local);
            if self.reach.misses_ball(&x.coords, radius) {
                continue;
            }
            // As for the spines: a centre beyond the reach is not projected, the cell halved.
            if !self.reach.contains(&x.coords) {
                if radius > leaf {
                    stack.extend(cell.halves(across >= along, cell.seed));
                }
                continue;
            }
            if meter.spent() {
                return false;
            }
            let (distance, seed, normal) = match ctx.distance(&x.coords, cell.seed) {
                Some(found) => found,
                None if radius <= leaf => continue,
                None => (f64::NEG_INFINITY, cell.seed, None),
            };
            let s = distance - level;
            let found = Leaf {
                part: cell.part,
                phi,
                t,
                seed,
                distance: s,
            };
            // The centre is a point of the body: what it shows (for the whole-tool check, a
            // penetration) may tighten the floor the cells are cleared to.
            if s.is_finite() {
                findings.centre(found, near_contact);
            }
            let floor = findings.floor(cell.part);
            if s >= radius + floor {
                continue;
            }
            // Second order: s(y) >= s(c) + n.(y - c) - kappa |y - c|^2 inside the fixed surface's
            // tube of radius 1 / (2 kappa), with n.(y - c) bounded by the cell's Taylor expansion.
            if let Some(n) = normal {
                if distance.abs() + radius <= 0.5 / kappa {
                    let nl = pose.rotation.inverse() * n;
                    let (p_phi, p_t) = part.derivatives(tool, phi, t);
                    let (h_phi, h_t) =
                        ((cell.phi.1 - cell.phi.0) / 2.0, (cell.t.1 - cell.t.0) / 2.0);
                    let rho_max = part.max_rho(tool, cell.t.0, cell.t.1);
                    let linear = nl.dot(&p_phi).abs() * h_phi + nl.dot(&p_t).abs() * h_t;
                    let body = 0.5
                        * (rho_max * h_phi * h_phi
                            + 2.0 * part.length(tool) * h_phi * h_t
                            + part.second_t_bound(tool) * h_t * h_t);
                    if s - linear - body - kappa * radius * radius >= floor {
                        continue;
                    }
                }
            }
            if radius <= leaf {
                findings.leaf(found, near_contact);
                continue;
            }
            stack.extend(cell.halves(across >= along, seed));
        }
        true
    }
}

/// What a search of the body records, and how far it clears: the whole-tool check keeps the
/// deepest penetration, the clearance (`crate::cam::clearance`) the lowest leaf of each part.
pub trait Findings {
    /// A cell of part `part` is cleared where its signed distance above the part's level is
    /// bounded below by this.
    fn floor(&self, part: usize) -> f64;
    /// Cells are halved down to this radius.
    fn leaf_radius(&self) -> f64;
    /// A leaf the search could not clear (`near_contact`: centred within [`CONTACT_ZONE`] `r`
    /// of the contact, on the corner).
    fn leaf(&mut self, leaf: Leaf, near_contact: bool);
    /// The centre of a cell (of any size) the search projected, before it is cleared or halved:
    /// a point of the body whose distance is known.
    fn centre(&mut self, _centre: Leaf, _near_contact: bool) {}
}

/// A smallest cell that a search could not clear.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Leaf {
    /// Its part, an index into [`Tool::parts`].
    pub part: usize,
    /// Its centre on the part: the angle about the axis.
    pub phi: f64,
    /// Its centre on the part: the part's own length parameter.
    pub t: f64,
    /// The fixed surface's parameters at the centre's foot point (or the search's seed there).
    pub seed: Vector2<f64>,
    /// The centre's signed distance above the part's level.
    pub distance: f64,
}

/// The deepest penetration found so far (the whole-tool check).
struct Deepest {
    worst: Option<Penetration>,
    miss: f64,
    leaf: f64,
    threshold: f64,
    names: Vec<&'static str>,
}

impl Findings for Deepest {
    /// Clear the cell if it holds no point deeper than MISS, nor (once a penetration is known)
    /// one deeper than 1.1 times the worst so far plus MISS.
    fn floor(&self, _: usize) -> f64 {
        -self.miss - self.worst.map_or(0.0, |w| 1.1 * w.depth)
    }
    fn leaf_radius(&self) -> f64 {
        self.leaf
    }
    /// Every leaf's centre was given to [`Findings::centre`] first.
    fn leaf(&mut self, _: Leaf, _: bool) {}
    /// The centre is a point of the body: its depth is a penetration found (the deepest so far
    /// bounds what the cells still have to find).
    fn centre(&mut self, centre: Leaf, near_contact: bool) {
        let s = centre.distance;
        if !near_contact && -s > self.threshold && self.worst.is_none_or(|w| -s > w.depth) {
            self.worst = Some(Penetration {
                depth: -s,
                part: self.names[centre.part],
            });
        }
    }
}

/// The deepest penetration of `tool`'s body (away from the contact) into `fixed` at `pose`, if
/// deeper than [`COLLISION_THRESHOLD`] `D`; never misses one deeper than [`MISSED_DEPTH`] `r`
/// within the reach. Without a budget: for many poses, [`Collider`] finds the parts once.
pub fn collision<F: Surface + ?Sized>(
    fixed: &F,
    tool: &Tool,
    pose: &Pose,
    contact: &ContactParams,
    contact_on_tool: &Vector3<f64>,
) -> Option<Penetration> {
    Collider::new(fixed, tool)
        .check(pose, contact, contact_on_tool, None)
        .worst
}

/// The search of the module's *Method* ([`Collider::search`]) of `tool`'s body at `pose`,
/// without a budget: every part with a level (`levels[i]` of part `i`, `None`: not searched)
/// is covered by cells cleared down to `findings.floor` above the level, the rest halved down
/// to leaves, which `findings` is given.
pub fn search<F: Surface + ?Sized>(
    fixed: &F,
    tool: &Tool,
    pose: &Pose,
    contact: &ContactParams,
    contact_on_tool: &Vector3<f64>,
    levels: &[Option<f64>],
    findings: &mut dyn Findings,
) {
    Collider::new(fixed, tool).search(pose, contact, contact_on_tool, levels, findings, None);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surface::Plane;
    use nalgebra::Translation3;

    /// A vertical tool standing on a plane at its flat bottom, then lowered by `d`.
    #[test]
    fn a_tool_sunk_into_a_plane_collides_by_the_sinking() {
        let tool = Tool::new(0.3, 0.1, None);
        let contact = ContactParams {
            fixed_uv: Vector2::new(0.0, 0.0),
            moving_uv: Vector2::new(0.0, -std::f64::consts::FRAC_PI_2),
        };
        let on_tool = Vector3::new(0.3, 0.0, -0.1);
        let at =
            |d: f64| Pose::from_parts(Translation3::new(-0.3, 0.0, 0.1 - d), Default::default());
        assert_eq!(
            collision(&Plane, &tool, &at(-0.02), &contact, &on_tool),
            None
        );
        let p = collision(&Plane, &tool, &at(0.05), &contact, &on_tool).unwrap();
        assert!(p.depth <= 0.05 && p.depth > 0.05 / 1.1 - 0.001, "{p:?}");
        assert_eq!(p.part, "flat bottom");
    }
}

//! The clearance of the moving body at a pose, with its derivatives in the pose (docs/avoid.md):
//! the [`Clearance`] that the avoidance of the gliding levels reads.
//!
//! **What is measured.** The body is the tool (`cam.md`: the parts of [`Tool::parts`]) or,
//! without a tool, the moving surface itself. Against the fixed surface (the signed distance on
//! its normal's side) the parts above the cutting end (shank, holder) keep the clearance `c`,
//! the cutting end (corner torus, flat bottom, its top) keeps 0 outside [`CONTACT_ZONE`] `r` of
//! the contact; the moving surface keeps 0 outside a tenth of its size. Every part keeps `c`
//! from every obstacle.
//!
//! **Witnesses.** Each constraint is the distance at a witness: a point of a part where the
//! distance is locally smallest, found by Newton's method on the part's parameters `w` from
//! where it was last (the minimum moves little between the optimisation's iterations). At the
//! minimum `f(w) = d(X(w))`, `X` the body point at the pose and `d` the distance field (the
//! fixed surface's signed distance through its foot point, or an obstacle's), the derivative in
//! the pose's twist `xi = (c, cbar)` is that of the point alone (the minimum's own motion is of
//! second order): `d' = n . (cbar + c x x)`, `n` the field's unit gradient, and the second
//! derivative is `V^T H_d V` (`V` the point's velocity in `xi`, `H_d` the field's Hessian) plus
//! the helical motion's curvature along `n`.
//!
//! **Discovery.** New witnesses are found by searching the whole body: against the fixed surface
//! by the whole-tool search of [`super::collision`] (per part from its level, the lowest leaf
//! of each part, see [`Lowest`]), or for the moving surface by a grid of its points; against an
//! obstacle by the points of a grid on each chunk of a part whose bounding ball comes near it.

use super::collision::{foot, search, Findings, Leaf, CONTACT_ZONE, LEAF_RADIUS};
use super::solids::{obstacle_witness, Solid};
use super::tool::{Part, Tool};
use crate::glide::{displacement, Clearance, PoseAt, PoseReport, Source, DISCOVERY_MARGIN};
use crate::kinematics::Pose;
use crate::motion::{obstacle_distance, summed_curvature, FieldPoint, Linearised, TwistVector};
use crate::projection::ProjectionError;
use crate::scene::Obstacle;
use crate::surface::{Domain, Jet, ParamRange, Surface};
use nalgebra::{Matrix2, Matrix3, Point3, SMatrix, Vector2, Vector3};
use std::f64::consts::TAU;

/// Newton steps a witness takes per evaluation at most.
pub const MAX_WITNESS_STEPS: usize = 12;
/// A witness has converged once its step is below this (in its part's parameters).
const WITNESS_TOLERANCE: f64 = 1e-12;
/// Leaf radius of the whole-tool search for witnesses, times `r`: leaves are refined by Newton's
/// method, so they need only lie in the basin of their minimum.
const DISCOVERY_LEAF: f64 = 0.05;
/// Most seeds (grid points lower than their neighbours) of one chunk near an obstacle.
const OBSTACLE_SEEDS: usize = 4;
/// Grid of the moving surface's parameter domain (without a tool), per side.
const SURFACE_GRID: usize = 20;
/// Tangential residual of the foot points, times the body's scale: the distances are exact to
/// its square.
const PROJECTION_TOLERANCE: f64 = 1e-9;
/// Without a tool, the contact's neighbourhood on the moving surface: this times its size.
pub const SURFACE_CONTACT_ZONE: f64 = 0.1;

/// A point of the body where a distance is locally smallest.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Witness {
    /// What the distance is measured to.
    pub source: Source,
    /// The body part (an index into the tool's parts; 0 for the moving surface).
    pub part: usize,
    /// The part's parameters (`(phi, t)` on a tool part).
    pub w: Vector2<f64>,
    /// The fixed surface's parameters at the foot point (fixed surface only).
    pub seed: Vector2<f64>,
    /// The obstacle's point nearest to the tool's solid `part` (a tool against an obstacle).
    pub point: Vector3<f64>,
    /// Whether it still measures something: a witness that runs into the contact's
    /// neighbourhood is the contact itself, and stops.
    pub alive: bool,
}

/// The witnesses of one pose, with what the searches there showed: per tool part, the pose
/// of its last search and how far above its level against the fixed surface every point of
/// it lay there (its *slack*). Moving the pose by `delta` (see [`displacement`]) lowers no
/// point by more than `delta`, so while `slack - delta` stays above the tolerance the part
/// cannot come below its level beside its witnesses, and its search is not repeated.
#[derive(Clone, Debug, Default)]
pub struct Tracked {
    /// The witnesses.
    pub list: Vec<Witness>,
    /// Per tool part (empty until the first search): its last search's pose and slack.
    searched: Vec<Option<(Pose, f64)>>,
    /// Per witness: the pose it was last measured at and a lower bound of its constraint
    /// there (its value), for [`Clearance::bounded_constraints`] to bound it by at a pose
    /// nearby; `None` while it is unmeasured or stopped.
    measured: Vec<Option<(Pose, f64)>>,
}

/// The moving body as the clearance sees it.
enum Body {
    Tool {
        tool: Tool,
        parts: Vec<Part>,
        /// The tool as convex solids, for the obstacles.
        solids: Vec<Solid>,
        /// Each part's level against the fixed surface: 0 for the cutting end, `c` above.
        fixed_levels: Vec<f64>,
    },
    Surface {
        /// The surface's size: the radius of the ball about the grid's centre that holds it.
        size: f64,
    },
}

/// A piece of the moving surface for obstacle discovery: a ball (moving frame) that holds it
/// and its grid of points with their parameters.
struct Chunk {
    part: usize,
    centre: Vector3<f64>,
    radius: f64,
    points: Vec<(Vector2<f64>, Vector3<f64>)>,
    /// The grid's rows and columns (`points[row * columns + column]`), and whether the rows
    /// close round.
    rows: usize,
    columns: usize,
    round: bool,
    /// How far a point of the chunk is from the nearest grid point at most.
    spacing: f64,
}

impl Chunk {
    /// The grid points whose `value` is at most their neighbours' and below `below`, lowest
    /// first, at most `count` of them: one seed per basin the grid sees.
    fn local_minima(&self, value: &[f64], below: f64, count: usize) -> Vec<usize> {
        let (rows, cols) = (self.rows, self.columns);
        let mut out: Vec<usize> = (0..value.len())
            .filter(|&i| {
                let (r, c) = (i / cols, i % cols);
                let v = value[i];
                let mut neighbours = Vec::with_capacity(4);
                if c > 0 {
                    neighbours.push(i - 1);
                }
                if c + 1 < cols {
                    neighbours.push(i + 1);
                }
                if r > 0 {
                    neighbours.push(i - cols);
                } else if self.round {
                    neighbours.push((rows - 1) * cols + c);
                }
                if r + 1 < rows {
                    neighbours.push(i + cols);
                } else if self.round {
                    neighbours.push(c);
                }
                v < below && neighbours.iter().all(|&j| v <= value[j])
            })
            .collect();
        out.sort_by(|&a, &b| value[a].total_cmp(&value[b]));
        out.truncate(count);
        out
    }
}

/// The clearance of a tool or a moving surface against a fixed surface and obstacles.
pub struct BodyClearance<'a, F: ?Sized, M: ?Sized> {
    fixed: &'a F,
    moving: &'a M,
    body: Body,
    obstacles: &'a [Obstacle],
    clearance: f64,
    chunks: Vec<Chunk>,
    /// The fixed surface's projection tolerance.
    projection: f64,
    /// See [`Clearance::reach`].
    reach: f64,
}

impl<'a, F: Surface + ?Sized, M: Surface + ?Sized> BodyClearance<'a, F, M> {
    /// The clearance `c` of `tool` (or, `None`, of `moving` itself) against `fixed` and
    /// `obstacles`.
    pub fn new(
        fixed: &'a F,
        moving: &'a M,
        tool: Option<Tool>,
        obstacles: &'a [Obstacle],
        clearance: f64,
    ) -> Self {
        let (body, chunks) = match tool {
            Some(tool) => {
                let parts = tool.parts();
                let fixed_levels = parts
                    .iter()
                    .map(|p| if cutting_end(p) { 0.0 } else { clearance })
                    .collect();
                (
                    Body::Tool {
                        tool,
                        parts,
                        solids: Solid::of(&tool),
                        fixed_levels,
                    },
                    Vec::new(),
                )
            }
            None => {
                let chunk = surface_chunk(moving);
                (Body::Surface { size: chunk.radius }, vec![chunk])
            }
        };
        let projection = PROJECTION_TOLERANCE * body_scale(&body);
        let balls: Vec<_> = match &body {
            Body::Tool { solids, .. } => solids.iter().map(Solid::ball).collect(),
            Body::Surface { .. } => chunks.iter().map(|c| (c.centre, c.radius)).collect(),
        };
        let reach = balls.iter().map(|(c, r)| c.norm() + r).fold(0.0, f64::max);
        BodyClearance {
            fixed,
            moving,
            body,
            obstacles,
            clearance,
            chunks,
            projection,
            reach,
        }
    }

    /// The body's jet on `part` at `w`, in the moving frame.
    fn jet(&self, part: usize, w: Vector2<f64>) -> Jet {
        match &self.body {
            Body::Tool { tool, parts, .. } => parts[part].jet(tool, w.x, w.y),
            Body::Surface { .. } => self.moving.jet(w),
        }
    }

    /// The parameter domain of `part`.
    fn domain(&self, _part: usize) -> Domain {
        match &self.body {
            Body::Tool { .. } => Domain {
                u: ParamRange::Periodic {
                    start: 0.0,
                    period: TAU,
                },
                v: ParamRange::Bounded {
                    min: 0.0,
                    max: 1.0,
                    open: false,
                },
                seam: crate::surface::Seam::None,
            },
            Body::Surface { .. } => self.moving.domain(),
        }
    }

    /// The level a witness's distance is measured from.
    fn level(&self, source: Source, part: usize) -> f64 {
        match (source, &self.body) {
            (Source::Fixed, Body::Tool { fixed_levels, .. }) => fixed_levels[part],
            (Source::Fixed, Body::Surface { .. }) => 0.0,
            (Source::Obstacle(_), _) => self.clearance,
        }
    }

    /// The contact's neighbourhood on the body (radius), where `part` has one.
    fn contact_zone(&self, source: Source, part: usize) -> Option<f64> {
        match (source, &self.body) {
            (Source::Fixed, Body::Tool { tool, parts, .. }) if parts[part].name == "corner" => {
                Some(CONTACT_ZONE * tool.r)
            }
            (Source::Fixed, Body::Surface { size }) => Some(SURFACE_CONTACT_ZONE * size),
            _ => None,
        }
    }

    /// The distance field of `source` at `x` (fixed frame), and the foot point's parameters.
    fn field(
        &self,
        source: Source,
        x: &Vector3<f64>,
        seed: Vector2<f64>,
    ) -> Option<(FieldPoint, Vector2<f64>)> {
        match source {
            Source::Obstacle(k) => Some((obstacle_distance(&self.obstacles[k], x), seed)),
            Source::Fixed => fixed_field(self.fixed, x, seed, self.projection),
        }
    }

    /// The witness's distance and its derivatives in the part's parameters at `w`: value,
    /// gradient and Hessian of `f(w) = d(X(w))`, with the field there and the body point.
    fn local(
        &self,
        pose: &Pose,
        wit: &Witness,
        w: Vector2<f64>,
        seed: Vector2<f64>,
    ) -> Option<Local> {
        let jet = self.jet(wit.part, w);
        let rot = pose.rotation;
        let x = (pose * nalgebra::Point3::from(jet.p)).coords;
        let (f, seed) = self.field(wit.source, &x, seed)?;
        let (xu, xv) = (rot * jet.su, rot * jet.sv);
        let n = f.normal;
        let g = Vector2::new(n.dot(&xu), n.dot(&xv));
        let h = Matrix2::new(
            xu.dot(&(f.hessian * xu)) + n.dot(&(rot * jet.suu)),
            xu.dot(&(f.hessian * xv)) + n.dot(&(rot * jet.suv)),
            xv.dot(&(f.hessian * xu)) + n.dot(&(rot * jet.suv)),
            xv.dot(&(f.hessian * xv)) + n.dot(&(rot * jet.svv)),
        );
        Some(Local {
            w,
            seed,
            x,
            local: jet.p,
            field: f,
            tangents: [xu, xv],
            g,
            h,
        })
    }

    /// Newton's method for the witness's local minimum from where it is (bounded parameters
    /// kept in range, a coordinate at its bound held there while the gradient pushes out).
    fn refine(&self, pose: &Pose, wit: &mut Witness) -> Option<Local> {
        let domain = self.domain(wit.part);
        let mut cur = self.local(pose, wit, wit.w, wit.seed)?;
        for _ in 0..MAX_WITNESS_STEPS {
            let free = [
                free_coordinate(&domain.u, cur.w.x, cur.g.x),
                free_coordinate(&domain.v, cur.w.y, cur.g.y),
            ];
            let step = newton_step(&cur.h, &cur.g, free);
            // Converged where it is (the witness of an unmoved pose, or one whose last step
            // was the converging one): no trial to evaluate.
            if step.norm() < WITNESS_TOLERANCE * (1.0 + cur.w.norm()) {
                break;
            }
            let mut scale = 1.0;
            let mut next = None;
            for _ in 0..8 {
                let w = clamp(&domain, cur.w + scale * step);
                let d = w - cur.w;
                match self.local(pose, wit, w, cur.seed) {
                    Some(l) if l.field.value <= cur.field.value + 1e-4 * cur.g.dot(&d) => {
                        next = Some((l, d.norm()));
                        break;
                    }
                    _ => scale /= 2.0,
                }
            }
            let Some((l, moved)) = next else { break };
            cur = l;
            if moved < WITNESS_TOLERANCE * (1.0 + cur.w.norm()) {
                break;
            }
        }
        wit.w = cur.w;
        wit.seed = cur.seed;
        Some(cur)
    }

    /// The witnesses of the tool's parts against the fixed surface below their levels plus
    /// `margin`: the lowest local minimum the whole-tool search finds on each part, clearing
    /// cells that hold nothing `miss` below that (see [`Lowest`]).
    ///
    /// Only the parts `wanted` marks are searched; returns, with the witnesses, each searched
    /// part's slack (how far above its level the search showed every point of it to lie:
    /// its margin plus its lowest minimum's value, at most its margin less `miss`).
    fn tool_witnesses(
        &self,
        at: &PoseAt,
        margin: f64,
        miss: f64,
        wanted: &[bool],
    ) -> (Vec<Witness>, Vec<Option<f64>>) {
        let Body::Tool {
            tool,
            parts,
            fixed_levels,
            ..
        } = &self.body
        else {
            return (Vec::new(), Vec::new());
        };
        // The cutting end touches the fixed surface at the contact: within any margin of it
        // next to the contact's neighbourhood, so it is searched for points below its level
        // only.
        let margins: Vec<f64> = parts
            .iter()
            .map(|p| if cutting_end(p) { 0.0 } else { margin })
            .collect();
        let levels: Vec<_> = fixed_levels
            .iter()
            .zip(&margins)
            .zip(wanted)
            .map(|((l, m), &w)| w.then_some(l + m))
            .collect();
        let on_tool = self.moving.point(at.contact.moving_uv);
        let refine = |wit: &mut Witness| {
            let l = self.refine(at.pose, wit)?;
            let zone = self.contact_zone(wit.source, wit.part);
            if zone.is_some_and(|z| (l.local - on_tool).norm() < z) {
                return None;
            }
            Some(l.field.value - levels[wit.part].unwrap_or_default())
        };
        let mut lowest = Lowest {
            best: vec![None; parts.len()],
            miss,
            leaf: DISCOVERY_LEAF * tool.r,
            refine: &refine,
        };
        search(
            self.fixed,
            tool,
            at.pose,
            at.contact,
            &on_tool,
            &levels,
            &mut lowest,
        );
        let slack = (0..parts.len())
            .map(|i| {
                let lowest = lowest.best[i].map_or(-miss, |b| b.0.min(-miss));
                wanted[i].then_some(margins[i] + lowest)
            })
            .collect();
        (
            lowest.best.into_iter().flatten().map(|b| b.1).collect(),
            slack,
        )
    }

    /// New witnesses at `at` (see [`Clearance::discover`]), searching the tool's parts that
    /// `wanted` marks (every part without a tool); returns how many it added and the searched
    /// parts' slacks (see [`Self::tool_witnesses`]).
    fn find(
        &self,
        at: &PoseAt,
        margin: f64,
        miss: f64,
        ws: &mut Vec<Witness>,
        wanted: &[bool],
    ) -> (usize, Vec<Option<f64>>) {
        let before = ws.len();
        let mut slack = Vec::new();

        let add = |ws: &mut Vec<Witness>, source, part, w, seed| {
            if !self.known(ws, source, part, w) {
                ws.push(Witness {
                    source,
                    part,
                    w,
                    seed,
                    point: Vector3::zeros(),
                    alive: true,
                });
            }
        };
        // The fixed surface.
        match &self.body {
            Body::Tool { .. } => {
                let (found, s) = self.tool_witnesses(at, margin, miss, wanted);
                slack = s;
                for wit in found {
                    add(ws, Source::Fixed, wit.part, wit.w, wit.seed);
                }
            }
            Body::Surface { size } => {
                let zone = SURFACE_CONTACT_ZONE * size;
                let on_body = self.moving.point(at.contact.moving_uv);
                let mut seed = at.contact.fixed_uv;
                let mut lowest: Option<(f64, Vector2<f64>, Vector2<f64>)> = None;
                for (w, p) in &self.chunks[0].points {
                    if (p - on_body).norm() < zone {
                        continue;
                    }
                    let x = (at.pose * nalgebra::Point3::from(*p)).coords;
                    if let Some((f, s)) = self.field(Source::Fixed, &x, seed) {
                        seed = s;
                        if lowest.is_none_or(|l| f.value < l.0) {
                            lowest = Some((f.value, *w, s));
                        }
                    }
                }
                if let Some((value, w, s)) = lowest {
                    if value < margin + self.chunks[0].spacing {
                        add(ws, Source::Fixed, 0, w, s);
                    }
                }
            }
        }
        // The obstacles: against the tool's solids, one witness per obstacle and solid; against
        // the moving surface, the grid points of each chunk near one lower than their
        // neighbours.
        if let Body::Tool { solids, .. } = &self.body {
            for k in 0..self.obstacles.len() {
                for (j, solid) in solids.iter().enumerate() {
                    let source = Source::Obstacle(k);
                    if ws.iter().any(|w| w.source == source && w.part == j) {
                        continue;
                    }
                    ws.push(Witness {
                        source,
                        part: j,
                        w: Vector2::zeros(),
                        seed: Vector2::zeros(),
                        point: (at.pose * Point3::from(solid.ball().0)).coords,
                        alive: true,
                    });
                }
            }
            return (ws.len() - before, slack);
        }
        let level = self.clearance + margin;
        for (k, o) in self.obstacles.iter().enumerate() {
            for c in &self.chunks {
                let centre = (at.pose * nalgebra::Point3::from(c.centre)).coords;
                if obstacle_distance(o, &centre).value >= c.radius + level {
                    continue;
                }
                let value: Vec<f64> = c
                    .points
                    .iter()
                    .map(|(_, p)| {
                        let x = (at.pose * nalgebra::Point3::from(*p)).coords;
                        obstacle_distance(o, &x).value
                    })
                    .collect();
                for i in c.local_minima(&value, level + c.spacing, OBSTACLE_SEEDS) {
                    add(
                        ws,
                        Source::Obstacle(k),
                        c.part,
                        c.points[i].0,
                        at.contact.fixed_uv,
                    );
                }
            }
        }
        (ws.len() - before, slack)
    }

    /// The clearance of the body at `at`, searched afresh to [`clearance_tolerance`]: the final
    /// check of a pose.
    pub fn report(&self, at: &PoseAt) -> PoseReport {
        let mut t = Tracked::default();
        self.find(
            at,
            DISCOVERY_MARGIN * self.scale(),
            self.tolerance(),
            &mut t.list,
            &vec![true; self.parts()],
        );
        let mut cs = Vec::new();
        self.constraints(at, &Vector3::zeros(), &mut t, &mut cs);
        self.summary(&t.list, &cs)
    }

    /// [`Clearance::summarise`].
    fn summary(&self, ws: &[Witness], cs: &[Linearised]) -> PoseReport {
        let mut out = PoseReport {
            lowest: f64::INFINITY,
            part: "",
            source: Source::Fixed,
            clearance: f64::INFINITY,
        };
        for (w, c) in ws.iter().zip(cs) {
            if c.value < out.lowest {
                out.lowest = c.value;
                out.part = match (w.source, &self.body) {
                    (Source::Obstacle(_), Body::Tool { solids, .. }) => solids[w.part].name(),
                    _ => self.part_name(w.part),
                };
                out.source = w.source;
            }
            if self.level(w.source, w.part) == self.clearance || self.clearance == 0.0 {
                out.clearance = out.clearance.min(c.value + self.clearance);
            }
        }
        out
    }

    /// The number of body parts (the tool's, or 1 for the moving surface).
    fn parts(&self) -> usize {
        match &self.body {
            Body::Tool { parts, .. } => parts.len(),
            Body::Surface { .. } => 1,
        }
    }

    /// Whether the part named `name` belongs to the tool's cutting end.
    pub fn is_cutting_end(&self, name: &str) -> bool {
        match &self.body {
            Body::Tool { parts, .. } => parts.iter().any(|p| p.name == name && cutting_end(p)),
            Body::Surface { .. } => true,
        }
    }

    /// The name of a body part, for messages.
    pub fn part_name(&self, part: usize) -> &'static str {
        match &self.body {
            Body::Tool { parts, .. } => parts[part].name,
            Body::Surface { .. } => "moving surface",
        }
    }

    /// The constraint of obstacle `k` against the tool's `solid` at its witness (moved to the
    /// obstacle's point nearest the solid): `d - c`, `d` the solid's distance there. The tool
    /// moves, the point does not, so the point moves against the tool: `d' = -n . (cbar + c x
    /// y)`; the second derivative is as for a body point, less the witness's own motion over
    /// its free coordinates. Far from the solid's bounding ball, the ball's distance bounds it.
    fn solid_constraint(
        &self,
        pose: &Pose,
        origin: &Vector3<f64>,
        solid: &Solid,
        k: usize,
        wit: &mut Witness,
    ) -> Linearised {
        let o = &self.obstacles[k];
        let (centre, radius) = solid.ball();
        let centre = (pose * Point3::from(centre)).coords;
        let bound = obstacle_distance(o, &centre).value - radius;
        if bound > self.clearance + DISCOVERY_MARGIN * self.scale() {
            return Linearised {
                value: bound - self.clearance,
                gradient: TwistVector::zeros(),
                hessian: SMatrix::zeros(),
            };
        }
        // The solid's distance is convex: the witness goes on from where it was.
        let (y, f, free) = obstacle_witness(o, solid, pose, wit.point);
        wit.point = y;
        let n = f.normal;
        let q = y - origin;
        let v = velocity(&q);
        let mut gradient = TwistVector::zeros();
        gradient.fixed_rows_mut::<3>(0).copy_from(&(-q.cross(&n)));
        gradient.fixed_rows_mut::<3>(3).copy_from(&(-n));
        let mut hessian =
            v.transpose() * f.hessian * v + summed_curvature(&(n * q.transpose()), &n);
        if free.contains(&true) {
            // The free coordinates' block of the Hessian, the identity elsewhere: its inverse
            // is the block's inverse there (no allocation for a 3 x 3 at most).
            let hh = Matrix3::from_fn(|a, b| {
                if free[a] && free[b] {
                    f.hessian[(a, b)]
                } else {
                    f64::from(u8::from(a == b))
                }
            });
            if let Some(c) = hh.cholesky() {
                let inv = c.inverse();
                let mixed = [0, 1, 2].map(|i| {
                    let e = Vector3::from_fn(|r, _| f64::from(u8::from(r == i)));
                    let mut t = -(v.transpose() * (f.hessian * e));
                    let turn = n.cross(&e);
                    for r in 0..3 {
                        t[r] += turn[r];
                    }
                    t
                });
                for a in (0..3).filter(|&a| free[a]) {
                    for b in (0..3).filter(|&b| free[b]) {
                        hessian -= inv[(a, b)] * mixed[a] * mixed[b].transpose();
                    }
                }
            }
        }
        Linearised {
            value: f.value - self.clearance,
            gradient,
            hessian,
        }
    }

    /// The constraints of the witnesses of `t` at `at` (see [`Clearance::constraints`]); with
    /// `floors`, bounded where they may be (see [`Clearance::bounded_constraints`]).
    fn measure(
        &self,
        at: &PoseAt,
        origin: &Vector3<f64>,
        t: &mut Tracked,
        floors: Option<&[f64]>,
        out: &mut Vec<Linearised>,
    ) {
        let ws = &mut t.list;
        t.measured.resize(ws.len(), None);
        // Only a witness that runs into the contact's neighbourhood needs the contact point,
        // and the witnesses measured together share their pose's displacement.
        let on_body = std::cell::OnceCell::new();
        let mut moved: Option<(Pose, f64)> = None;
        let near = 1e-6 * body_scale(&self.body);
        for k in 0..ws.len() {
            let (done, rest) = ws.split_at_mut(k);
            let wit = &mut rest[0];
            if let (Some(floors), Some((was, value))) = (floors, t.measured[k]) {
                let delta = match moved {
                    Some((p, d)) if p == was => d,
                    _ => {
                        let d = displacement(&was, at.pose, self.reach);
                        moved = Some((was, d));
                        d
                    }
                };
                let bound = value - delta;
                if bound > floors.get(k).copied().unwrap_or(0.0) {
                    out.push(Linearised {
                        value: bound,
                        gradient: TwistVector::zeros(),
                        hessian: SMatrix::zeros(),
                    });
                    continue;
                }
            }
            if let (Source::Obstacle(o), Body::Tool { solids, .. }) = (wit.source, &self.body) {
                let c = self.solid_constraint(at.pose, origin, &solids[wit.part], o, wit);
                t.measured[k] = Some((*at.pose, c.value));
                out.push(c);
                continue;
            }
            let found = if wit.alive {
                self.refine(at.pose, wit)
            } else {
                None
            };
            // Two witnesses that met are one: the later one stops.
            let found = found.filter(|l| {
                !done.iter().any(|d| {
                    d.alive
                        && d.source == wit.source
                        && d.part == wit.part
                        && (self.jet(d.part, d.w).p - l.local).norm() < near
                })
            });
            let zone = self.contact_zone(wit.source, wit.part);
            let l = match found {
                Some(l)
                    if zone.is_none_or(|z| {
                        let on_body =
                            on_body.get_or_init(|| self.moving.point(at.contact.moving_uv));
                        (l.local - on_body).norm() >= z
                    }) =>
                {
                    l
                }
                _ => {
                    wit.alive = false;
                    t.measured[k] = None;
                    out.push(Linearised {
                        value: f64::INFINITY,
                        gradient: TwistVector::zeros(),
                        hessian: SMatrix::zeros(),
                    });
                    continue;
                }
            };
            let n = l.field.normal;
            let q = l.x - origin;
            let mut gradient = TwistVector::zeros();
            gradient.fixed_rows_mut::<3>(0).copy_from(&q.cross(&n));
            gradient.fixed_rows_mut::<3>(3).copy_from(&n);
            let v = velocity(&q);
            let mut hessian =
                v.transpose() * l.field.hessian * v + summed_curvature(&(n * q.transpose()), &n);
            // The minimum moves with the pose: `g = min_w f(xi, w)` has the Hessian
            // `f_xixi - f_xiw f_ww^-1 f_wxi` over the witness's free coordinates, with
            // `f_xiw_a = V^T H_d X_a + ((X_a x n), 0)` (the point moves, its tangent turns).
            let domain = self.domain(wit.part);
            let free = [
                free_coordinate(&domain.u, l.w.x, l.g.x),
                free_coordinate(&domain.v, l.w.y, l.g.y),
            ];
            let mixed: Vec<TwistVector> = l
                .tangents
                .iter()
                .map(|xa| {
                    let mut m = v.transpose() * (l.field.hessian * xa);
                    let turn = xa.cross(&n);
                    for k in 0..3 {
                        m[k] += turn[k];
                    }
                    m
                })
                .collect();
            match (free[0], free[1]) {
                (true, true) => {
                    if let Some(inv) = l.h.cholesky().map(|c| c.inverse()) {
                        for a in 0..2 {
                            for b in 0..2 {
                                hessian -= inv[(a, b)] * mixed[a] * mixed[b].transpose();
                            }
                        }
                    }
                }
                (true, false) | (false, true) => {
                    let a = usize::from(!free[0]);
                    if l.h[(a, a)] > 0.0 {
                        hessian -= (1.0 / l.h[(a, a)]) * mixed[a] * mixed[a].transpose();
                    }
                }
                (false, false) => {}
            }
            let value = l.field.value - self.level(wit.source, wit.part);
            t.measured[k] = Some((*at.pose, value));
            out.push(Linearised {
                value,
                gradient,
                hessian,
            });
        }
    }

    /// Whether `w` on `part` is within a tenth of the body's scale of a live witness of
    /// `source` there (it would find the same minimum).
    fn known(&self, ws: &[Witness], source: Source, part: usize, w: Vector2<f64>) -> bool {
        let p = self.jet(part, w).p;
        let near = 0.1 * body_scale(&self.body);
        ws.iter().any(|k| {
            k.alive
                && k.source == source
                && k.part == part
                && (self.jet(part, k.w).p - p).norm() < near
        })
    }
}

/// The witness's state at one parameter pair (see [`BodyClearance::local`]).
struct Local {
    w: Vector2<f64>,
    seed: Vector2<f64>,
    /// The body point, fixed frame and moving frame.
    x: Vector3<f64>,
    local: Vector3<f64>,
    field: FieldPoint,
    /// The body's tangents at the point, fixed frame.
    tangents: [Vector3<f64>; 2],
    g: Vector2<f64>,
    h: Matrix2<f64>,
}

/// The lowest local minimum of each part (the clearance's findings of the whole-tool search):
/// each leaf whose centre is below the lowest minimum found on its part so far is refined by
/// Newton's method at once, so that the search clears every cell that holds nothing below the
/// part's level minus `miss`, nor below its lowest minimum so far (branch and bound).
pub struct Lowest<'a> {
    /// Per part: the lowest minimum's value above the part's level, and its witness.
    pub best: Vec<Option<(f64, Witness)>>,
    /// How far below a part's level a cell's bound may reach and still be cleared.
    pub miss: f64,
    /// The size of the smallest cells the search splits.
    pub leaf: f64,
    /// A witness's local minimum above its part's level (`None`: none outside the contact's
    /// neighbourhood).
    pub refine: &'a dyn Fn(&mut Witness) -> Option<f64>,
}

impl Findings for Lowest<'_> {
    fn floor(&self, part: usize) -> f64 {
        self.best[part].map_or(-self.miss, |b| b.0.min(-self.miss))
    }
    fn leaf_radius(&self) -> f64 {
        self.leaf
    }
    fn leaf(&mut self, leaf: Leaf, near_contact: bool) {
        let best = self.best[leaf.part].map_or(f64::INFINITY, |b| b.0);
        if near_contact || leaf.distance >= best {
            return;
        }
        let mut wit = Witness {
            source: Source::Fixed,
            part: leaf.part,
            w: Vector2::new(leaf.phi, leaf.t),
            seed: leaf.seed,
            point: Vector3::zeros(),
            alive: true,
        };
        if let Some(value) = (self.refine)(&mut wit) {
            if value < best {
                self.best[leaf.part] = Some((value, wit));
            }
        }
    }
}

impl<F: Surface + ?Sized, M: Surface + ?Sized> Clearance for BodyClearance<'_, F, M> {
    type Witnesses = Tracked;

    /// Searches again only the parts whose last search's slack no longer covers the pose's
    /// displacement since (see [`Tracked`]): the cutting end, which touches at the contact,
    /// whenever the pose moved; a part far above its level not until the pose moved by about
    /// its margin.
    fn discover(&self, at: &PoseAt, margin: f64, t: &mut Tracked) -> usize {
        let (n, reach, tolerance) = (self.parts(), self.reach(), self.tolerance());
        t.searched.resize(n, None);
        let wanted: Vec<bool> = t
            .searched
            .iter()
            .map(|s| {
                s.is_none_or(|(was, slack)| slack - displacement(&was, at.pose, reach) < tolerance)
            })
            .collect();
        let (found, slack) = self.find(
            at,
            margin * self.scale(),
            LEAF_RADIUS * self.scale(),
            &mut t.list,
            &wanted,
        );
        for (s, slack) in t.searched.iter_mut().zip(slack) {
            if let Some(slack) = slack {
                *s = Some((*at.pose, slack));
            }
        }
        found
    }

    fn constraints(
        &self,
        at: &PoseAt,
        origin: &Vector3<f64>,
        t: &mut Tracked,
        out: &mut Vec<Linearised>,
    ) {
        self.measure(at, origin, t, None, out);
    }

    /// A witness's distance changes by at most the pose's displacement (no point of the body
    /// moves farther, and the distances are 1-Lipschitz in the point): one whose last measured
    /// value less the displacement since stays above its floor is bounded so, not moved.
    fn bounded_constraints(
        &self,
        at: &PoseAt,
        origin: &Vector3<f64>,
        t: &mut Tracked,
        floors: &[f64],
        out: &mut Vec<Linearised>,
    ) {
        self.measure(at, origin, t, Some(floors), out);
    }

    fn summarise(&self, t: &Tracked, constraints: &[Linearised]) -> PoseReport {
        self.summary(&t.list, constraints)
    }

    fn contact_range(&self) -> Option<(f64, f64)> {
        match self.body {
            Body::Tool { .. } => Some((-std::f64::consts::FRAC_PI_2, 0.0)),
            Body::Surface { .. } => None,
        }
    }

    fn tolerance(&self) -> f64 {
        clearance_tolerance(self.clearance)
    }

    fn scale(&self) -> f64 {
        body_scale(&self.body)
    }

    fn reach(&self) -> f64 {
        self.reach
    }
}

/// The velocity of the point `q` (about the working origin) in the twist: `v = cbar + c x q =
/// V xi`, `V = [-[q]x, I]`.
fn velocity(q: &Vector3<f64>) -> SMatrix<f64, 3, 6> {
    let mut v = SMatrix::<f64, 3, 6>::zeros();
    v.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(-q.cross_matrix()));
    v.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&Matrix3::identity());
    v
}

/// How far below the clearance `c` a final pose may stay: `1e-3 c + 1e-9`.
pub fn clearance_tolerance(c: f64) -> f64 {
    1e-3 * c + 1e-9
}

/// The body's scale: the tool's corner radius, a tenth of the moving surface's size.
fn body_scale(body: &Body) -> f64 {
    match body {
        Body::Tool { tool, .. } => tool.r,
        Body::Surface { size } => 0.1 * size,
    }
}

/// Whether `part` belongs to the cutting end (it keeps 0 from the fixed surface, not `c`).
fn cutting_end(part: &Part) -> bool {
    matches!(part.name, "corner" | "flat bottom" | "cutter top")
}

/// The signed distance field of `fixed` at `x`: through the foot point found from `seed`, the
/// Hessian from the surface's curvature there (`-K (I - s K)^-1` in its tangent plane, `K` the
/// second fundamental form in an orthonormal frame).
fn fixed_field<F: Surface + ?Sized>(
    fixed: &F,
    x: &Vector3<f64>,
    seed: Vector2<f64>,
    tolerance: f64,
) -> Option<(FieldPoint, Vector2<f64>)> {
    let p = match foot(fixed, x, seed, tolerance) {
        Ok(p) => p,
        // Over no part of the surface: the distance from its edge, unsigned.
        Err(ProjectionError::LeftDomain { uv }) => {
            let d = x - fixed.point(uv);
            let len = d.norm();
            return (len > 0.0).then(|| {
                let n = d / len;
                (
                    FieldPoint {
                        value: len,
                        normal: n,
                        hessian: (Matrix3::identity() - n * n.transpose()) / len,
                    },
                    seed,
                )
            });
        }
        Err(_) => return None,
    };
    let jet = p.jet;
    let frame = jet.frame()?;
    let d = x - jet.p;
    let s = d.norm().copysign(d.dot(&frame.n));
    let first = Matrix2::new(
        jet.su.dot(&jet.su),
        jet.su.dot(&jet.sv),
        jet.su.dot(&jet.sv),
        jet.sv.dot(&jet.sv),
    );
    let along = Matrix2::new(
        jet.su.dot(&frame.e1),
        jet.su.dot(&frame.e2),
        jet.sv.dot(&frame.e1),
        jet.sv.dot(&frame.e2),
    );
    let map = first.try_inverse()? * along;
    let n = frame.n;
    let second = Matrix2::new(
        n.dot(&jet.suu),
        n.dot(&jet.suv),
        n.dot(&jet.suv),
        n.dot(&jet.svv),
    );
    let k = map.transpose() * second * map;
    let h2 = match (Matrix2::identity() - s * k).try_inverse() {
        Some(inv) => -k * inv,
        None => Matrix2::zeros(),
    };
    let t = SMatrix::<f64, 3, 2>::from_columns(&[frame.e1, frame.e2]);
    let hessian = t * h2 * t.transpose();
    Some((
        FieldPoint {
            value: s,
            normal: n,
            hessian: 0.5 * (hessian + hessian.transpose()),
        },
        p.uv,
    ))
}

/// Whether coordinate `x` of range `r` may move: not at a bound with the gradient `g` pushing
/// out of it.
fn free_coordinate(r: &ParamRange, x: f64, g: f64) -> bool {
    match *r {
        ParamRange::Bounded { min, max, .. } => !((x <= min && g > 0.0) || (x >= max && g < 0.0)),
        ParamRange::Periodic { .. } => true,
    }
}

/// The Newton step `-H^-1 g` on the free coordinates (a steepest-descent step of the same
/// length scale where `H` is not positive definite there), at most a quarter of a unit long.
fn newton_step(h: &Matrix2<f64>, g: &Vector2<f64>, free: [bool; 2]) -> Vector2<f64> {
    let mask = Vector2::new(f64::from(u8::from(free[0])), f64::from(u8::from(free[1])));
    let g = g.component_mul(&mask);
    let mut hm = *h;
    for i in 0..2 {
        if !free[i] {
            for j in 0..2 {
                hm[(i, j)] = f64::from(u8::from(i == j));
                hm[(j, i)] = f64::from(u8::from(i == j));
            }
        }
    }
    let step = match hm.cholesky() {
        Some(c) => -c.solve(&g),
        None => -g / (h.norm() + g.norm()).max(f64::MIN_POSITIVE),
    };
    let step = step.component_mul(&mask);
    let len = step.norm();
    if len > 0.25 {
        step * (0.25 / len)
    } else {
        step
    }
}

/// `w` with its bounded coordinates clamped into `domain`.
fn clamp(domain: &Domain, w: Vector2<f64>) -> Vector2<f64> {
    let c = |r: &ParamRange, x: f64| match *r {
        ParamRange::Bounded { min, max, .. } => x.clamp(min, max),
        ParamRange::Periodic { .. } => x,
    };
    Vector2::new(c(&domain.u, w.x), c(&domain.v, w.y))
}

/// The moving surface as one chunk: a [`SURFACE_GRID`] grid over its domain (bounded ranges
/// from end to end, periodic ones round once), its bounding ball about the grid's centre.
fn surface_chunk<M: Surface + ?Sized>(moving: &M) -> Chunk {
    let d = moving.domain();
    let n = SURFACE_GRID;
    let at = |r: &ParamRange, k: usize| match *r {
        ParamRange::Bounded { min, max, open } => {
            let (a, b) = if open {
                let m = 1e-3 * (max - min);
                (min + m, max - m)
            } else {
                (min, max)
            };
            a + (b - a) * k as f64 / (n - 1) as f64
        }
        ParamRange::Periodic { start, period } => start + period * k as f64 / n as f64,
    };
    let mut points = Vec::with_capacity(n * n);
    for i in 0..n {
        for j in 0..n {
            let w = Vector2::new(at(&d.u, i), at(&d.v, j));
            points.push((w, moving.point(w)));
        }
    }
    let centre = points.iter().map(|p| p.1).sum::<Vector3<f64>>() / points.len() as f64;
    let radius = points
        .iter()
        .map(|p| (p.1 - centre).norm())
        .fold(0.0, f64::max);
    // The largest distance between grid neighbours bounds how far a point is from the grid.
    let mut spacing: f64 = 0.0;
    for i in 0..n {
        for j in 0..n {
            let p = points[i * n + j].1;
            if i + 1 < n {
                spacing = spacing.max((points[(i + 1) * n + j].1 - p).norm());
            }
            if j + 1 < n {
                spacing = spacing.max((points[i * n + j + 1].1 - p).norm());
            }
        }
    }
    Chunk {
        part: 0,
        centre,
        radius,
        points,
        rows: n,
        columns: n,
        round: false,
        spacing,
    }
}

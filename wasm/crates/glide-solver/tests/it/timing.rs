//! Key times and approximation (docs/timing.md) in all three modes, against an independent
//! computation of the weighted energy: the divided differences, weights and normalisation of the
//! spec written out here on the feature points' trajectories (not the solver's stencils or
//! closed forms), each level's first-order optimality by central differences of that energy in
//! every free entry's own degrees of freedom, the invariance of the result under affine changes
//! of the times, the hold of stiff and pinned entries, and closed inputs that wind.

use crate::common::{example_scene as scene, Frozen};
use glide_solver::baseline::{motion_baseline, BaselineKind};
use glide_solver::glide::{contact_pose, glide_features, key_motion};
use glide_solver::io::{example, scene_from_value};
use glide_solver::kinematics::Pose;
use glide_solver::scene::{Input, Level, Scene, SolveResult};
use glide_solver::surface::{AnySurface, Surface};
use glide_solver::timing::{Approximation, ChordPower, Timeline, Timing};
use glide_solver::{solve_with_timing, Budget};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector2, Vector3};
use serde_json::json;

/// `s` solved at `timing`, on a clock that never advances.
fn solve(s: &Scene, timing: &Timing) -> SolveResult {
    let budget = Budget::new(&Frozen, s.common.options.time_budget_ms);
    solve_with_timing(s, timing, &budget).unwrap()
}

/// Irregular key times for `n0` inputs (closed: with the period's end), increments between
/// 0.7 and 1.9 of 0.7 seconds, starting at 3. (Much more irregular, the fair curve through the
/// Moebius strip's points runs off the strip.)
fn irregular(n0: usize, closed: bool) -> Timeline {
    let m = if closed { n0 + 1 } else { n0 };
    let mut t = 3.0;
    let times = (0..m)
        .map(|i| {
            let now = t;
            t += 0.7 * (1.3 + 0.6 * (2.1 * i as f64).sin());
            now
        })
        .collect();
    Timeline::given(times, closed)
}

fn timing(timeline: Timeline, stiffness: Option<Vec<Option<f64>>>) -> Timing {
    let closed = timeline.closed();
    Timing {
        timeline,
        approximation: stiffness.map(|s| Approximation::new(s, closed).unwrap()),
    }
}

/// The tracks a scene's energy is measured on: weighted points in the moving body (motion and
/// glide), or the curve's points themselves (`None`).
enum Tracks<'a> {
    Curve(&'a AnySurface),
    Body(Vec<(Point3<f64>, f64)>),
}

/// What one entry of a level is, as the tracks see it: the points it puts each track at.
fn track_points(tracks: &Tracks, level: &Level, j: usize) -> Vec<Vector3<f64>> {
    match tracks {
        Tracks::Curve(s) => vec![s.point(level.uv[j])],
        Tracks::Body(f) => f.iter().map(|(x, _)| (level.poses[j] * x).coords).collect(),
    }
}

fn track_weights(tracks: &Tracks) -> Vec<f64> {
    match tracks {
        Tracks::Curve(_) => vec![1.0],
        Tracks::Body(f) => f.iter().map(|(_, w)| *w).collect(),
    }
}

/// docs/timing.md's energy terms, written out: with the level's times normalised to a mean key
/// spacing of 1 (`s = (tau - t_0) / h`), `w_j |D_j|^2` summed over the tracks at each interior
/// entry `j` (closed: every entry, the period added across the wrap), and
/// `lambda_i |P(i 2^l) - G_i|^2` at the input entries.
struct SpecEnergy {
    /// Normalised times of the level's entries.
    s: Vec<f64>,
    /// The normalised period (closed).
    period: Option<f64>,
    weights: Vec<f64>,
    level: usize,
    /// Per input entry: its stiffness (`None`: pinned or interpolating) and its given points.
    data: Vec<(Option<f64>, Vec<Vector3<f64>>)>,
}

impl SpecEnergy {
    fn new(
        timeline: &Timeline,
        level: usize,
        tracks: &Tracks,
        given: &Level,
        stiffness: Option<&[Option<f64>]>,
    ) -> Self {
        let key = timeline.key_times();
        let closed = timeline.closed();
        let n0 = if closed { key.len() - 1 } else { key.len() };
        let h = if closed {
            (key[n0] - key[0]) / n0 as f64
        } else {
            (key[n0 - 1] - key[0]) / (n0 - 1) as f64
        };
        let s = timeline
            .level_times(level)
            .iter()
            .map(|t| (t - key[0]) / h)
            .collect();
        let data = (0..n0)
            .map(|i| {
                let lambda = stiffness.and_then(|st| st[i]);
                (lambda, track_points(tracks, given, i))
            })
            .collect();
        SpecEnergy {
            s,
            period: closed.then(|| (key[n0] - key[0]) / h),
            weights: track_weights(tracks),
            level,
            data,
        }
    }

    fn n(&self) -> usize {
        self.s.len()
    }

    /// `w_j |D_j|^2` at entry `j` of the points `p` (`p(k)`: the tracks' points at entry `k`),
    /// zero where there is no second difference.
    fn fairness_term(&self, j: usize, p: &dyn Fn(usize) -> Vec<Vector3<f64>>) -> f64 {
        let n = self.n();
        let (before, after) = match self.period {
            Some(period) => {
                let b = (j + n - 1) % n;
                let a = (j + 1) % n;
                let tb = self.s[b] - if j == 0 { period } else { 0.0 };
                let ta = self.s[a] + if j + 1 == n { period } else { 0.0 };
                (Some((b, tb)), Some((a, ta)))
            }
            None => (
                j.checked_sub(1).map(|b| (b, self.s[b])),
                (j + 1 < n).then(|| (j + 1, self.s[j + 1])),
            ),
        };
        let (Some((b, tb)), Some((a, ta))) = (before, after) else {
            return 0.0;
        };
        let (x, y) = (self.s[j] - tb, ta - self.s[j]);
        let (pb, pj, pa) = (p(b), p(j), p(a));
        let w = (x + y) / 2.0;
        (0..pj.len())
            .map(|k| {
                let d = 2.0 / (x + y) * ((pa[k] - pj[k]) / y - (pj[k] - pb[k]) / x);
                self.weights[k] * w * d.norm_squared()
            })
            .sum()
    }

    /// `lambda_i |P(i 2^l) - G_i|^2` where entry `j` is input `i`'s.
    fn data_term(&self, j: usize, p: &dyn Fn(usize) -> Vec<Vector3<f64>>) -> f64 {
        let step = 1 << self.level;
        if !j.is_multiple_of(step) {
            return 0.0;
        }
        match &self.data[j / step] {
            (Some(lambda), g) => {
                let pj = p(j);
                lambda
                    * (0..g.len())
                        .map(|k| self.weights[k] * (pj[k] - g[k]).norm_squared())
                        .sum::<f64>()
            }
            (None, _) => 0.0,
        }
    }

    /// `E_l = 2^(-3 l) sum_j w_j |D_j|^2`.
    fn e_l(&self, p: &dyn Fn(usize) -> Vec<Vector3<f64>>) -> f64 {
        (0..self.n()).map(|j| self.fairness_term(j, p)).sum::<f64>() / 8f64.powi(self.level as i32)
    }

    /// The terms of `A_l` (or `2^(3 l) E_l`, without data) that entry `j` enters.
    fn local(&self, j: usize, p: &dyn Fn(usize) -> Vec<Vector3<f64>>, data: bool) -> f64 {
        let n = self.n();
        let near: Vec<usize> = if self.period.is_some() {
            vec![(j + n - 1) % n, j, (j + 1) % n]
        } else {
            (j.saturating_sub(1)..=(j + 1).min(n - 1)).collect()
        };
        let fair: f64 = near.iter().map(|&k| self.fairness_term(k, p)).sum();
        fair + if data { self.data_term(j, p) } else { 0.0 }
    }
}

/// An entry's own degrees of freedom as `(count, perturbed entry)`: a curve point's parameters,
/// a pose's six (a small rotation and translation), a gliding pose's contact parameters on both
/// surfaces and its angle about the normal (contact stays exact).
trait Chart {
    fn dof(&self) -> usize;
    /// The tracks' points of entry `j` moved by `h` along degree of freedom `k`.
    fn moved(&self, level: &Level, j: usize, k: usize, h: f64) -> Vec<Vector3<f64>>;
}

struct CurveChart<'a>(&'a AnySurface);

impl Chart for CurveChart<'_> {
    fn dof(&self) -> usize {
        2
    }
    fn moved(&self, level: &Level, j: usize, k: usize, h: f64) -> Vec<Vector3<f64>> {
        let mut uv = level.uv[j];
        uv[k] += h;
        vec![self.0.point(uv)]
    }
}

struct PoseChart(Vec<(Point3<f64>, f64)>);

fn on_body(features: &[(Point3<f64>, f64)], p: &Pose) -> Vec<Vector3<f64>> {
    features.iter().map(|(x, _)| (p * x).coords).collect()
}

impl Chart for PoseChart {
    fn dof(&self) -> usize {
        6
    }
    fn moved(&self, level: &Level, j: usize, k: usize, h: f64) -> Vec<Vector3<f64>> {
        let mut d = [0.0; 6];
        d[k] = h;
        let p = &level.poses[j];
        let rotation = UnitQuaternion::from_scaled_axis(Vector3::new(d[0], d[1], d[2]));
        let moved = Isometry3::from_parts(
            Translation3::from(p.translation.vector + Vector3::new(d[3], d[4], d[5])),
            rotation * p.rotation,
        );
        on_body(&self.0, &moved)
    }
}

struct GlideChart<'a> {
    fixed: &'a AnySurface,
    moving: &'a AnySurface,
    features: Vec<(Point3<f64>, f64)>,
}

impl GlideChart<'_> {
    /// The angle about the common normal that puts the moving frame's first axis where the
    /// pose has it (the scene format's contact pose construction).
    fn angle(&self, level: &Level, j: usize) -> f64 {
        let c = &level.contacts[j];
        let pf = self.fixed.jet(c.fixed_uv).frame().unwrap();
        let qf = self.moving.jet(c.moving_uv).frame().unwrap();
        let f1 = level.poses[j].rotation * qf.e1;
        f1.dot(&pf.e2).atan2(f1.dot(&pf.e1))
    }

    fn pose(&self, level: &Level, j: usize, k: usize, h: f64) -> Pose {
        let c = &level.contacts[j];
        let mut x = [
            c.fixed_uv.x,
            c.fixed_uv.y,
            c.moving_uv.x,
            c.moving_uv.y,
            self.angle(level, j),
        ];
        x[k] += h;
        contact_pose(
            self.fixed,
            self.moving,
            Vector2::new(x[0], x[1]),
            Vector2::new(x[2], x[3]),
            x[4],
        )
        .unwrap()
    }
}

impl Chart for GlideChart<'_> {
    fn dof(&self) -> usize {
        5
    }
    fn moved(&self, level: &Level, j: usize, k: usize, h: f64) -> Vec<Vector3<f64>> {
        on_body(&self.features, &self.pose(level, j, k, h))
    }
}

/// The largest central-difference derivative of the local energy over the entries `free` and
/// their degrees of freedom, and the same over `reference` entries (or, where that is empty, of
/// the fairness part alone over `free`), as a scale to compare it with.
fn gradients(
    spec: &SpecEnergy,
    chart: &dyn Chart,
    level: &Level,
    tracks: &Tracks,
    free: &[usize],
    reference: &[usize],
    data: bool,
) -> (f64, f64) {
    let h = 1e-6;
    let derivative = |j: usize, k: usize, with_data: bool| {
        let at = |shift: f64| {
            let p = |m: usize| {
                if m == j {
                    chart.moved(level, j, k, shift)
                } else {
                    track_points(tracks, level, m)
                }
            };
            spec.local(j, &p, with_data)
        };
        (at(h) - at(-h)) / (2.0 * h)
    };
    let worst = |entries: &[usize], with_data: bool| {
        entries
            .iter()
            .flat_map(|&j| (0..chart.dof()).map(move |k| (j, k)))
            .map(|(j, k)| derivative(j, k, with_data).abs())
            .fold(0.0, f64::max)
    };
    let g = worst(free, data);
    let scale = if reference.is_empty() {
        worst(free, false)
    } else {
        worst(reference, data)
    };
    (g, scale)
}

/// The tracks, chart and given level of a scene.
fn setup(s: &Scene) -> (Tracks<'_>, Box<dyn Chart + '_>, Level) {
    match &s.input {
        Input::Curve(c) => {
            let level = Level {
                uv: c.points.clone(),
                ..Level::default()
            };
            (
                Tracks::Curve(&c.surface.surface),
                Box::new(CurveChart(&c.surface.surface)),
                level,
            )
        }
        Input::Motion(m) => {
            let f: Vec<_> = m.features.iter().map(|x| (*x, 1.0)).collect();
            let level = Level {
                poses: m.poses.clone(),
                ..Level::default()
            };
            (Tracks::Body(f.clone()), Box::new(PoseChart(f)), level)
        }
        Input::Glide(g) => {
            let fs = glide_features(g, &s.common.options);
            let f: Vec<_> = fs
                .points
                .iter()
                .copied()
                .zip(fs.weights.iter().copied())
                .collect();
            let keys = key_motion(g).unwrap();
            let level = Level {
                poses: keys.poses,
                contacts: keys.contacts,
                ..Level::default()
            };
            let chart = GlideChart {
                fixed: &g.fixed.surface,
                moving: &g.moving.surface,
                features: f.clone(),
            };
            (Tracks::Body(f), Box::new(chart), level)
        }
    }
}

/// Every mode, open and closed; closed curves that wind round the torus and cross the Moebius
/// strip's seam, an open one over an ellipsoid's pole, a glide round the torus.
const CASES: [&str; 8] = [
    "curve-wave",
    "curve-torus",
    "curve-moebius",
    "curve-ellipsoid",
    "gripper-open",
    "gripper-closed",
    "cutter-wave",
    "cutter-torus-closed",
];

/// Every level reports `E_l` of the spec, computed here from the divided differences.
#[test]
fn level_energies_are_the_specs_weighted_divided_differences() {
    for name in CASES {
        let s = scene(name);
        let (tracks, _, given) = setup(&s);
        let timeline = irregular(s.input.len(), s.common.closed);
        let r = solve(&s, &timing(timeline.clone(), None));
        for (l, level) in r.levels.iter().enumerate() {
            let spec = SpecEnergy::new(&timeline, l, &tracks, &given, None);
            let e = spec.e_l(&|j| track_points(&tracks, level, j));
            assert!(
                (level.energy - e).abs() <= 1e-12 * e,
                "{name} level {l}: {} vs {e}",
                level.energy
            );
        }
    }
}

/// How close to zero a level's derivative must be, relative to its scale: the tangential method
/// (curves) converges linearly and stops once a step lowers the energy by at most the scene's
/// tolerance, Newton's method (motions, glides) converges quadratically.
fn stationary(s: &Scene) -> f64 {
    match s.input {
        Input::Curve(_) => 1e-4,
        _ => 1e-6,
    }
}

/// Interpolating with non-uniform times, each level is a stationary point of `E_l` in its
/// inserted entries: the energy's derivative there is negligible beside its derivative in the
/// old entries, which stay where they were.
#[test]
fn interpolating_levels_are_stationary_in_their_inserted_entries() {
    for name in CASES {
        let s = scene(name);
        let (tracks, chart, given) = setup(&s);
        let timeline = irregular(s.input.len(), s.common.closed);
        let r = solve(&s, &timing(timeline.clone(), None));
        for (l, level) in r.levels.iter().enumerate().skip(1) {
            let spec = SpecEnergy::new(&timeline, l, &tracks, &given, None);
            let n = spec.n();
            let inserted: Vec<_> = (1..n).step_by(2).collect();
            let old: Vec<_> = (0..n).step_by(2).collect();
            let (g, scale) = gradients(&spec, &*chart, level, &tracks, &inserted, &old, false);
            assert!(
                g <= stationary(&s) * scale,
                "{name} level {l}: derivative {g} against {scale}"
            );
        }
    }
}

/// The stiffness of the approximating cases: moderate, the first input pinned (closed: and
/// the third), one input free of any pull. Glides are pulled harder and every input: pulled
/// less, a smoothed contact rolls over the cutter's rim into its saddle region, where contact
/// is lost (docs/timing.md). So is the curve on the Moebius strip, whose points lie near the
/// strip's edge: smoothed more, it runs off it.
fn stiffness(s: &Scene) -> Vec<Option<f64>> {
    let (n0, closed) = (s.input.len(), s.common.closed);
    let glide = matches!(s.input, Input::Glide(_));
    let bounded = match &s.input {
        Input::Curve(c) => c.surface.preset == "moebius",
        _ => false,
    };
    let lambda = if glide || bounded { 1e3 } else { 2.0 };
    (0..n0)
        .map(|i| match i {
            0 => None,
            2 if closed => None,
            1 if !glide && !bounded => Some(0.0),
            _ => Some(lambda * (1.0 + 0.5 * (i % 3) as f64)),
        })
        .collect()
}

/// Approximating, every level (the input smoothed included) is a stationary point of `A_l` in
/// all its entries but the pinned ones; the pinned ones stay exactly where they were given.
#[test]
fn approximating_levels_are_stationary_in_every_free_entry() {
    for name in CASES {
        let s = scene(name);
        let (tracks, chart, given) = setup(&s);
        let (n0, closed) = (s.input.len(), s.common.closed);
        for timeline in [Timeline::uniform(n0, closed), irregular(n0, closed)] {
            let st = stiffness(&s);
            let r = solve(&s, &timing(timeline.clone(), Some(st.clone())));
            assert!(r.stats.converged, "{name}: {:?}", r.stats.notes);
            eprintln!(
                "{name}: {:?} {:?}",
                r.stats.notes,
                r.levels
                    .iter()
                    .map(|l| l.iterations.clone())
                    .collect::<Vec<_>>()
            );
            for (l, level) in r.levels.iter().enumerate() {
                let spec = SpecEnergy::new(&timeline, l, &tracks, &given, Some(&st));
                let pinned = |j: usize| j.is_multiple_of(1 << l) && st[j >> l].is_none();
                let free: Vec<_> = (0..spec.n()).filter(|&j| !pinned(j)).collect();
                let (g, scale) = gradients(&spec, &*chart, level, &tracks, &free, &[], true);
                assert!(
                    g <= stationary(&s) * scale,
                    "{name} level {l}: derivative {g} against {scale}"
                );
                for (i, _) in st.iter().enumerate().filter(|(_, x)| x.is_none()) {
                    let j = i << l;
                    assert_eq!(
                        track_points(&tracks, level, j),
                        track_points(&tracks, &given, i)
                    );
                }
            }
        }
    }
}

/// The largest difference between two results' entries (points and parameters, poses as
/// translation and quaternion, contact parameters) over every level, relative to 1 + the size.
fn difference(a: &SolveResult, b: &SolveResult) -> f64 {
    assert_eq!(a.levels.len(), b.levels.len());
    let rel = |x: f64, y: f64| (x - y).abs() / (1.0 + x.abs());
    let mut worst: f64 = 0.0;
    for (la, lb) in a.levels.iter().zip(&b.levels) {
        for (p, q) in la.uv.iter().zip(&lb.uv) {
            worst = worst.max(rel(p.x, q.x)).max(rel(p.y, q.y));
        }
        for (p, q) in la.poses.iter().zip(&lb.poses) {
            let (s, t) = (p.rotation.coords, q.rotation.coords);
            for k in 0..4 {
                worst = worst.max(rel(s[k], t[k]));
            }
            for k in 0..3 {
                worst = worst.max(rel(p.translation.vector[k], q.translation.vector[k]));
            }
        }
        for (p, q) in la.contacts.iter().zip(&lb.contacts) {
            for k in 0..2 {
                worst = worst
                    .max(rel(p.fixed_uv[k], q.fixed_uv[k]))
                    .max(rel(p.moving_uv[k], q.moving_uv[k]));
            }
        }
    }
    worst
}

/// `t -> offset + scale t` of a timeline's key times.
fn affine(t: &Timeline, offset: f64, scale: f64) -> Timeline {
    let times = t.key_times().iter().map(|x| offset + scale * x).collect();
    Timeline::given(times, t.closed())
}

/// Uniform times, absent or given (and given shifted and scaled), give the same result, and so
/// do non-uniform times shifted and scaled, interpolating and approximating: only the
/// normalised times enter the energy and the stiffness.
#[test]
fn times_given_shifted_and_scaled_give_the_same_result() {
    for name in CASES {
        let s = scene(name);
        let (n0, closed) = (s.input.len(), s.common.closed);
        for st in [None, Some(stiffness(&s))] {
            let base = solve(&s, &timing(Timeline::uniform(n0, closed), st.clone()));
            let uniform = Timeline::uniform(n0, closed);
            for t in [
                uniform.clone(),
                affine(&uniform, -4.25, 0.37),
                affine(&uniform, 1e3, 7.0),
            ] {
                let r = solve(&s, &timing(t, st.clone()));
                let d = difference(&base, &r);
                assert!(d <= 1e-12, "{name} {st:?}: uniform times differ by {d}");
            }
            let irregular = irregular(n0, closed);
            let a = solve(&s, &timing(irregular.clone(), st.clone()));
            let b = solve(&s, &timing(affine(&irregular, -17.5, 0.013), st.clone()));
            let d = difference(&a, &b);
            assert!(
                d <= 1e-12,
                "{name} {st:?}: shifted and scaled times differ by {d}"
            );
        }
    }
}

/// The RMS distance of the tracks' points of two entries (a curve: the point distance).
fn track_distance(tracks: &Tracks, a: &[Vector3<f64>], b: &[Vector3<f64>]) -> f64 {
    let w = track_weights(tracks);
    let sum: f64 = (0..a.len())
        .map(|k| w[k] * (a[k] - b[k]).norm_squared())
        .sum();
    (sum / w.iter().sum::<f64>()).sqrt()
}

/// A stiffness of 1e9 holds every input to about its inverse, while every entry is free; the
/// key deviations the solver reports are those computed here from the final level.
#[test]
fn a_stiffness_of_1e9_holds_the_inputs_and_the_deviations_are_as_computed() {
    for name in CASES {
        let s = scene(name);
        let (tracks, _, given) = setup(&s);
        let (n0, closed) = (s.input.len(), s.common.closed);
        for (lambda, bound) in [(1e9, 1e-6), (5.0, f64::INFINITY)] {
            let st = vec![Some(lambda); n0];
            let r = solve(&s, &timing(irregular(n0, closed), Some(st)));
            let last = r.levels.last().unwrap();
            let steps = r.levels.len() - 1;
            let direct: Vec<f64> = (0..n0)
                .map(|i| {
                    let (p, g) = (
                        track_points(&tracks, last, i << steps),
                        track_points(&tracks, &given, i),
                    );
                    track_distance(&tracks, &p, &g)
                })
                .collect();
            let reported = r.stats.key_deviation.clone().expect("approximating");
            for (i, (d, e)) in direct.iter().zip(&reported).enumerate() {
                assert!(
                    *d <= bound,
                    "{name}: input {i} moved by {d} at stiffness {lambda}"
                );
                assert!(
                    (d - e).abs() <= 1e-12 * (1.0 + d),
                    "{name} input {i}: {e} vs {d}"
                );
            }
        }
    }
}

/// Motions linear in time are reproduced at every level with any key times: a body
/// translating at constant velocity (Alg. 2), points moving at constant velocity on a plane
/// (Alg. 1) and a cutter gliding at constant velocity on a plane (Alg. 3); approximating
/// changes nothing either (their energy is zero and they pass through the inputs).
#[test]
fn motions_linear_in_time_are_reproduced_with_any_times() {
    let times = [0.0, 0.4, 2.0, 2.3, 5.0];
    let at = |t: f64| Vector3::new(-1.5 + 0.55 * t, -0.5 + 0.25 * t, 0.2 * t);
    let q = UnitQuaternion::from_euler_angles(0.3, -0.2, 0.9);
    let motion = json!({
        "mode": "motion", "steps": 3,
        "features": [[0.3, 0.0, 0.0], [0.0, 0.4, 0.0], [0.0, 0.0, 0.5], [0.2, 0.2, 0.2]],
        "poses": times.iter().map(|&t| {
            let p = at(t);
            json!({ "q": [q.w, q.i, q.j, q.k], "t": [p.x, p.y, p.z] })
        }).collect::<Vec<_>>(),
    });
    let curve = json!({
        "mode": "curve", "steps": 3, "fixed": { "preset": "plane" },
        "points": times.iter().map(|&t| { let p = at(t); [p.x, p.y] }).collect::<Vec<_>>(),
    });
    let mut glide = example("cutter-wave").unwrap();
    glide["fixed"] = json!({ "preset": "plane" });
    glide["contacts"] = times
        .iter()
        .map(|&t| {
            let p = at(t);
            json!({ "fixed_uv": [p.x, p.y], "moving_uv": [0.3, -1.2], "angle": 0.4 })
        })
        .collect();
    for v in [motion, curve, glide] {
        let s = scene_from_value(&v).unwrap();
        let timeline = Timeline::given(times.to_vec(), false);
        // The baselines' splines on the key times are the same motion.
        if let Input::Motion(m) = &s.input {
            for kind in [BaselineKind::Linear, BaselineKind::Spline] {
                let b = motion_baseline(&m.poses, &timeline, 3, kind).unwrap();
                let offset = m.poses[0].translation.vector - at(times[0]);
                for (p, t) in b.iter().zip(timeline.level_times(3)) {
                    assert!((p.translation.vector - at(t) - offset).norm() < 1e-12);
                    assert!(p.rotation.angle_to(&q) < 1e-12);
                }
            }
        }
        for st in [
            None,
            Some(vec![None, Some(3.0), Some(0.0), Some(1e4), None]),
        ] {
            let r = solve(&s, &timing(timeline.clone(), st));
            for (l, level) in r.levels.iter().enumerate() {
                for (j, t) in timeline.level_times(l).into_iter().enumerate() {
                    let (p, want) = match &s.input {
                        Input::Curve(c) => {
                            let p = c.surface.surface.point(level.uv[j]);
                            (p, Vector3::new(at(t).x, at(t).y, 0.0))
                        }
                        Input::Motion(m) => {
                            let offset = m.poses[0].translation.vector - at(times[0]);
                            assert!(level.poses[j].rotation.angle_to(&q) < 1e-12);
                            (level.poses[j].translation.vector, at(t) + offset)
                        }
                        Input::Glide(_) => {
                            let c = &level.contacts[j];
                            (
                                Vector3::new(c.fixed_uv.x, c.fixed_uv.y, 0.0),
                                Vector3::new(at(t).x, at(t).y, 0.0),
                            )
                        }
                    };
                    assert!(
                        (p - want).norm() < 1e-10,
                        "{} level {l} entry {j}: {p} vs {want}",
                        v["mode"]
                    );
                }
            }
        }
    }
}

/// Chord and centripetal times from the input: curve entries by the straight distance of their
/// points, motion entries by the RMS distance of the feature points (computed here); a zero
/// distance is refused naming `times` and the two entries.
#[test]
fn chord_times_are_the_distances_and_coincident_entries_are_refused() {
    for name in [
        "curve-wave",
        "curve-torus",
        "gripper-open",
        "gripper-closed",
    ] {
        let s = scene(name);
        let (tracks, _, given) = setup(&s);
        let closed = s.common.closed;
        let n0 = s.input.len();
        let distances: Vec<f64> = (0..if closed { n0 } else { n0 - 1 })
            .map(|i| {
                let (a, b) = (
                    track_points(&tracks, &given, i),
                    track_points(&tracks, &given, (i + 1) % n0),
                );
                track_distance(&tracks, &a, &b)
            })
            .collect();
        let solver = match &s.input {
            Input::Curve(c) => {
                glide_solver::curve::key_distances(&c.surface.surface, &c.points, closed)
            }
            Input::Motion(m) => glide_solver::motion::key_distances(
                &glide_solver::motion::scene_features(
                    &glide_solver::motion::FeatureSet::uniform(&m.features),
                    s.common.options.feature_points,
                ),
                &m.poses,
                closed,
            ),
            Input::Glide(_) => unreachable!(),
        };
        for (d, e) in distances.iter().zip(&solver) {
            assert!((d - e).abs() <= 1e-12 * d, "{name}: {d} vs {e}");
        }
        let t = Timeline::chord(&solver, ChordPower::Centripetal, closed).unwrap();
        let increments: Vec<f64> = t.key_times().windows(2).map(|w| w[1] - w[0]).collect();
        for (d, e) in distances.iter().zip(&increments) {
            assert!((d.sqrt() - e).abs() <= 1e-12 * e, "{name}: centripetal");
        }
        let mut repeated = solver.clone();
        repeated[1] = 0.0;
        let e = Timeline::chord(&repeated, ChordPower::Chord, closed).unwrap_err();
        assert_eq!(e.path, "times");
        assert!(e.reason.contains("entries 1 and 2"), "{}", e.reason);
    }
}

/// The example `name` with the fields of `extra` set.
fn with(name: &str, extra: &serde_json::Value) -> serde_json::Value {
    crate::common::example_with(name, extra)
}

/// The scene's own `times` and `approximate` reach the solve: a scene that sets them gives
/// the result of the timing they stand for, every level with its times, and the key
/// deviations (zero where pinned).
#[test]
fn the_scenes_times_and_approximate_are_what_is_solved() {
    for name in ["gripper-open", "cutter-torus-closed", "curve-wave"] {
        let s = scene(name);
        let (n0, closed) = (s.input.len(), s.common.closed);
        let t = irregular(n0, closed);
        let st: Vec<Option<f64>> = (0..n0).map(|i| (i % 3 != 0).then_some(40.0)).collect();
        let v = with(name, &json!({ "times": t.key_times(), "approximate": st }));
        let r = crate::common::solve_ok(&crate::common::scene(&v));
        let direct = solve(&s, &timing(t.clone(), Some(st.clone())));
        assert_eq!(difference(&r, &direct), 0.0, "{name}");
        for (l, level) in r.levels.iter().enumerate() {
            assert_eq!(level.times, t.level_times(l), "{name} {l}");
        }
        let deviation = r.stats.key_deviation.as_ref().expect("approximating");
        assert_eq!(deviation.len(), n0);
        for (i, d) in deviation.iter().enumerate() {
            if st[i].is_none() {
                assert!(*d <= 1e-12, "{name}: pinned input {i} moved by {d}");
            } else {
                assert!(*d > 1e-9, "{name}: input {i} not smoothed ({d})");
            }
        }
        let text = r.to_json();
        assert!(text.contains("\"times\":[") && text.contains("\"key_deviation\":["));
    }
}

/// Without `times` and `approximate` every level reports the times `j 2^-l` and the result has
/// no `stats.key_deviation`; `"uniform"` and uniform times given as an array give the same
/// entries.
#[test]
fn the_default_timing_reports_level_times_j_over_2_to_the_l() {
    for name in ["gripper-closed", "cutter-wave", "curve-moebius"] {
        let (s, r) = crate::common::solved_example(name);
        for (l, level) in r.levels.iter().enumerate() {
            let step = 0.5_f64.powi(i32::try_from(l).unwrap());
            let entries = level.poses.len().max(level.points.len());
            let expected: Vec<f64> = (0..entries).map(|j| j as f64 * step).collect();
            assert_eq!(level.times, expected, "{name} level {l}");
        }
        let text = r.to_json();
        assert!(!text.contains("key_deviation"), "{name}");
        let (n0, closed) = (s.input.len(), s.common.closed);
        let word = crate::common::solve_ok(&crate::common::scene(&with(
            name,
            &json!({ "times": "uniform" }),
        )));
        // A frozen clock: every time in both texts is 0.
        assert_eq!(word.to_json(), text, "{name}");
        let given: Vec<f64> = Timeline::uniform(n0, closed).key_times().to_vec();
        let array = crate::common::solve_ok(&crate::common::scene(&with(
            name,
            &json!({ "times": given }),
        )));
        assert!(difference(&array, &r) <= 1e-12, "{name}");
    }
}

/// `"chord"` and `"centripetal"` are the times made of the distances between the input
/// entries, closed ones with the closing distance (a motion, a glide round the torus, a curve
/// on the wave).
#[test]
fn the_chord_words_give_the_chord_times() {
    for name in ["gripper-closed", "cutter-torus-closed", "curve-wave"] {
        let s = scene(name);
        let closed = s.common.closed;
        let (tracks, _, given) = setup(&s);
        let n0 = s.input.len();
        let distances: Vec<f64> = (0..if closed { n0 } else { n0 - 1 })
            .map(|i| {
                let (a, b) = (
                    track_points(&tracks, &given, i),
                    track_points(&tracks, &given, (i + 1) % n0),
                );
                track_distance(&tracks, &a, &b)
            })
            .collect();
        for (word, power) in [("chord", 1.0), ("centripetal", 0.5)] {
            let v = with(name, &json!({ "times": word, "steps": 2 }));
            let r = crate::common::solve_ok(&crate::common::scene(&v));
            let keys = r.levels[0].times.clone();
            assert_eq!(keys.len(), n0);
            let mut t = 0.0;
            for (i, d) in distances.iter().enumerate().take(n0 - 1) {
                assert!((keys[i] - t).abs() <= 1e-9 * (1.0 + t), "{name} {word} {i}");
                t += d.powf(power);
            }
            let last = &r.levels[2];
            let entries = last.poses.len().max(last.uv.len());
            assert_eq!(last.times.len(), entries, "{name}");
        }
    }
}

/// Bad `times` and `approximate` are refused naming `times`, `times[i]` or `approximate[i]`
/// and the reason: the wrong count, not increasing, non-finite, increments too unequal,
/// coincident entries with chord times, an unknown word; a stiffness <= 0, negative, all
/// `null`, the wrong count, above 1e12, too few held entries.
#[test]
fn bad_times_and_approximate_are_refused_naming_the_field() {
    let nan = json!("NaN");
    let mut repeated = example("gripper-open").unwrap();
    repeated["poses"][2] = repeated["poses"][1].clone();
    repeated["times"] = json!("chord");
    let cases: Vec<(serde_json::Value, &str, &str)> = vec![
        (
            with("gripper-open", &json!({"times": [0, 1, 2]})),
            "times",
            "needs 5 times",
        ),
        (
            with(
                "gripper-closed",
                &json!({"times": [0, 1, 2, 3, 4, 5, 6, 7]}),
            ),
            "times",
            "the last one the time at which it is back at entry 0",
        ),
        (
            with("gripper-open", &json!({"times": [0, 1, 1, 2, 3]})),
            "times[2]",
            "increase strictly",
        ),
        (
            with("gripper-open", &json!({"times": [0, 1, nan, 2, 3]})),
            "times[2]",
            "",
        ),
        (
            with("gripper-open", &json!({"times": [0, 1, 2, 3, 1e7]})),
            "times[4]",
            "",
        ),
        (
            with("gripper-open", &json!({"times": [0, 1e-5, 2, 3, 4]})),
            "times",
            "more than 1e4 times",
        ),
        (with("gripper-open", &json!({"times": "even"})), "times", ""),
        (repeated, "times", "entries 1 and 2 coincide"),
        (
            with("gripper-open", &json!({"approximate": 0})),
            "approximate",
            "",
        ),
        (
            with("gripper-open", &json!({"approximate": -1})),
            "approximate",
            "",
        ),
        (
            with("gripper-open", &json!({"approximate": 1e13})),
            "approximate",
            "",
        ),
        (
            with("gripper-open", &json!({"approximate": [1, null, -2, 1, 1]})),
            "approximate[2]",
            "",
        ),
        (
            with(
                "gripper-open",
                &json!({"approximate": [null, null, null, null, null]}),
            ),
            "approximate",
            "only null",
        ),
        (
            with("gripper-open", &json!({"approximate": [1, 1, 1]})),
            "approximate",
            "one entry per input entry (5)",
        ),
        (
            with("gripper-open", &json!({"approximate": [0, 0, 0, 1, 0]})),
            "approximate",
            "at least 2 entries",
        ),
    ];
    for (v, path, reason) in cases {
        let got = scene_from_value(&v)
            .map_err(glide_solver::SolveError::from)
            .and_then(|s| crate::common::solve(&s).map(|_| ()));
        match got {
            Err(glide_solver::SolveError::Input(e)) => {
                assert_eq!(e.path, path, "{v}: {e}");
                assert!(e.reason.contains(reason), "{path}: {}", e.reason);
            }
            other => panic!("{path} {reason}: not refused as bad input: {other:?}"),
        }
    }
}

/// Found by the fuzz smoke test: the noisy gripper example with its last key moved to x = 1e6
/// passed validation and was refused only by its solve (chord increments a ratio above 1e4
/// apart). Validation now works the chord times out and refuses it, naming `times`.
#[test]
fn regression_chord_times_too_unequal_are_refused_by_validation() {
    let mut v = example("gripper-noisy-smoothed").unwrap();
    v["poses"][8]["t"][0] = json!(1e6);
    let e = scene_from_value(&v).unwrap_err();
    assert_eq!(e.path, "times", "{e}");
    assert!(e.to_string().contains("a ratio above 1e4"), "{e}");
}

/// The smoothed gripper's pinned ends (its first and last input) are its given poses at every
/// level, bit for bit, and their deviations exactly zero: a pinned pose must not move by the
/// rounding of a step that leaves it where it is.
#[test]
fn regression_the_smoothed_grippers_pinned_ends_are_exact() {
    let (s, r) = crate::common::solved_example("gripper-noisy-smoothed");
    let Input::Motion(m) = &s.input else {
        panic!("a motion example")
    };
    let deviation = r.stats.key_deviation.as_ref().expect("approximating");
    assert_eq!((deviation[0], deviation[8]), (0.0, 0.0));
    for (l, level) in r.levels.iter().enumerate() {
        assert_eq!(level.poses[0], m.poses[0], "level {l}");
        assert_eq!(level.poses[8 << l], m.poses[8], "level {l}");
    }
}

//! Collision-free gliding (docs/avoid.md), checked against an independent clearance: the tool
//! body sampled densely (and finely again round each part's lowest sample) against the wave's
//! height field (the foot point by Newton's method on the height formula written out here) and
//! the obstacles' own distance; none of the solver's geometry is used.
//!
//! Valley scenes (a long tool leaning towards the rising wall of a steep wave's trough) and clamp
//! scenes (a box beside the path) whose free glide collides: every final pose keeps the
//! clearance, contact is exact, the motion is as smooth as a free glide's, kept key poses are
//! bit for bit the given ones; an unreachable clearance keeps its collision runs and says why.

use crate::common::solve;
use glide_solver::glide::{contact_error, glide_features};
use glide_solver::io::{example, scene_from_value};
use glide_solver::kinematics::Pose;
use glide_solver::motion::FeatureSet;
use glide_solver::scene::{
    Avoid, GlideInput, Input, KeyRule, Obstacle, ProblemKind, Scene, SolveResult,
};
use nalgebra::{Point3, Vector3};
use proptest::prelude::*;
use serde_json::{json, Value};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// The steep wave `a sin(k u) cos(k v)` of the valley scenes.
const A: f64 = 0.8;
const K: f64 = 1.0;

/// A cutter leaning 60 degrees from the normal (contact at `v' = -pi/6`) towards the wall of
/// the wave's trough at `u = -pi/2`, moving along the trough through four key poses; its shank
/// (0.5 wide, the default stickout 3.2) dips into the wall between the middle keys.
fn valley() -> Value {
    let c =
        |v: f64| json!({"fixed_uv": [-1.5, v], "moving_uv": [0.0, -PI / 6.0], "angle": FRAC_PI_2});
    json!({"mode": "glide", "steps": 3,
        "fixed": {"preset": "wave", "params": {"a": A, "k": K}},
        "moving": {"preset": "cutter"},
        "contacts": [c(-1.5), c(-0.8), c(0.8), c(1.5)],
        "tool": {"shank_diameter": 0.5}})
}

/// The cutter on the Table 2 wave path with a holder, a clamp (a box) standing beside the path
/// between the second and third key poses.
fn clamp() -> Value {
    let mut s = example("cutter-wave").unwrap();
    s["steps"] = json!(3);
    s["tool"] = json!({"shank_diameter": 0.5, "stickout": 1.2, "holder_diameter": 1.2, "holder_length": 1.0});
    s
}

/// The clamp of [`clamp`].
fn clamp_box() -> Obstacle {
    Obstacle::Box {
        min: Point3::new(0.72, -0.40, 1.4),
        max: Point3::new(1.22, 0.10, 2.2),
    }
}

fn glide(s: &Scene) -> &GlideInput {
    match &s.input {
        Input::Glide(g) => g,
        _ => panic!("a glide scene"),
    }
}

/// `v` as a scene with `avoid` (clearance `c`, `keys`) and `obstacles`.
fn scene(v: &Value, avoid: Option<(f64, KeyRule)>, obstacles: &[Obstacle]) -> Scene {
    let mut s = scene_from_value(v).unwrap();
    let Input::Glide(g) = &mut s.input else {
        panic!("a glide scene")
    };
    g.avoid = avoid.map(|(clearance, keys)| Avoid { clearance, keys });
    g.obstacles = obstacles.to_vec();
    s
}

// ---------------------------------------------------------------------------------------------
// The independent clearance.

/// The tool of `cam.md`: corner torus `(R, r)`, flat bottom, shank, optional holder.
struct Body {
    big_r: f64,
    r: f64,
    shank: f64,
    top: f64,
    holder: Option<(f64, f64)>,
}

/// One part of the body, sampled: `point(s, t)` for `s` round it and `t` along it, both in
/// `[0, 1]`; whether it belongs to the cutting end; its size round and along.
struct Sampled<'a> {
    point: Box<dyn Fn(f64, f64) -> Vector3<f64> + 'a>,
    cutting: bool,
    round: f64,
    along: f64,
}

impl Body {
    fn of(g: &GlideInput) -> Body {
        let (big_r, r) = glide_solver::scene::cutter_radii(&g.moving).unwrap();
        let tool = g.tool.unwrap();
        Body {
            big_r,
            r,
            shank: tool.shank_diameter / 2.0,
            top: tool.stickout - r,
            holder: tool.holder,
        }
    }

    fn parts(&self) -> Vec<Sampled<'_>> {
        let rev = |rho: f64, z: f64, s: f64| {
            let phi = TAU * s;
            Vector3::new(rho * phi.cos(), rho * phi.sin(), z)
        };
        let (big_r, r, rs, top) = (self.big_r, self.r, self.shank, self.top);
        let mut parts = vec![
            Sampled {
                point: Box::new(move |s, t| {
                    let v = -FRAC_PI_2 + PI * t;
                    rev(big_r + r * v.cos(), r * v.sin(), s)
                }),
                cutting: true,
                round: TAU * (big_r + r),
                along: PI * r,
            },
            Sampled {
                point: Box::new(move |s, t| rev(big_r * t, -r, s)),
                cutting: true,
                round: TAU * big_r,
                along: big_r,
            },
            Sampled {
                point: Box::new(move |s, t| rev(rs + (big_r - rs).max(0.0) * t, r, s)),
                cutting: true,
                round: TAU * big_r,
                along: (big_r - rs).max(0.0),
            },
            Sampled {
                point: Box::new(move |s, t| rev(rs, top * t, s)),
                cutting: false,
                round: TAU * rs,
                along: top,
            },
        ];
        match self.holder {
            None => parts.push(Sampled {
                point: Box::new(move |s, t| rev(rs * t, top, s)),
                cutting: false,
                round: TAU * rs,
                along: rs,
            }),
            Some((dh, lh)) => {
                let rh = dh / 2.0;
                parts.push(Sampled {
                    point: Box::new(move |s, t| rev(rs + (rh - rs) * t, top, s)),
                    cutting: false,
                    round: TAU * rh,
                    along: rh - rs,
                });
                parts.push(Sampled {
                    point: Box::new(move |s, t| rev(rh, top + lh * t, s)),
                    cutting: false,
                    round: TAU * rh,
                    along: lh,
                });
                parts.push(Sampled {
                    point: Box::new(move |s, t| rev(rh * t, top + lh, s)),
                    cutting: false,
                    round: TAU * rh,
                    along: rh,
                });
            }
        }
        parts
    }
}

/// The wave's height and its derivatives at `(u, v)`: `h, h_u, h_v, h_uu, h_uv, h_vv`.
fn wave(a: f64, k: f64, u: f64, v: f64) -> [f64; 6] {
    let (su, cu) = (k * u).sin_cos();
    let (sv, cv) = (k * v).sin_cos();
    [
        a * su * cv,
        a * k * cu * cv,
        -a * k * su * sv,
        -a * k * k * su * cv,
        -a * k * k * cu * sv,
        -a * k * k * su * cv,
    ]
}

/// The signed distance of `x` from the height field `z = a sin(k u) cos(k v)`: the foot point
/// by damped Newton steps on the squared distance from `(x, y)` (each step shortened until it
/// lowers the distance), signed by the upward normal.
fn height_distance(a: f64, k: f64, x: &Vector3<f64>) -> f64 {
    let squared = |u: f64, v: f64| {
        let h = wave(a, k, u, v)[0];
        (u - x.x).powi(2) + (v - x.y).powi(2) + (h - x.z).powi(2)
    };
    let (mut u, mut v) = (x.x, x.y);
    for _ in 0..60 {
        let [h, hu, hv, huu, huv, hvv] = wave(a, k, u, v);
        let d = h - x.z;
        let g = [(u - x.x) + d * hu, (v - x.y) + d * hv];
        let m = [
            1.0 + hu * hu + d * huu,
            hu * hv + d * huv,
            1.0 + hv * hv + d * hvv,
        ];
        let det = m[0] * m[2] - m[1] * m[1];
        let (mut du, mut dv) = if det > 1e-12 && m[0] > 0.0 {
            (
                -(m[2] * g[0] - m[1] * g[1]) / det,
                -(m[0] * g[1] - m[1] * g[0]) / det,
            )
        } else {
            (-g[0], -g[1])
        };
        let now = squared(u, v);
        let mut shortened = 0;
        while squared(u + du, v + dv) > now && shortened < 40 {
            du /= 2.0;
            dv /= 2.0;
            shortened += 1;
        }
        u += du;
        v += dv;
        if du.hypot(dv) < 1e-15 {
            break;
        }
    }
    let [h, hu, hv, ..] = wave(a, k, u, v);
    let foot = Vector3::new(u, v, h);
    let n = Vector3::new(-hu, -hv, 1.0).normalize();
    let d = x - foot;
    d.norm().copysign(d.dot(&n))
}

/// An obstacle's distance, written out: outside a box the distance from it, inside minus the
/// distance from its nearest face; a sphere's from its centre minus the radius.
fn obstacle_distance(o: &Obstacle, x: &Vector3<f64>) -> f64 {
    match *o {
        Obstacle::Sphere { center, radius } => (x - center.coords).norm() - radius,
        Obstacle::Box { min, max } => {
            let below = min.coords - x;
            let above = x - max.coords;
            let out = Vector3::from_fn(|i, _| below[i].max(above[i]).max(0.0));
            if out.norm() > 0.0 {
                out.norm()
            } else {
                (0..3)
                    .map(|i| below[i].max(above[i]))
                    .fold(f64::NEG_INFINITY, f64::max)
            }
        }
    }
}

/// The lowest clearance at one pose, against the clearance it must keep: per source (the
/// fixed surface, each obstacle), the smallest `distance - level` over the sampled body (the
/// cutting end's level 0 against the fixed surface, outside `0.1 r` of the contact point; every
/// other level `c`), refined on a finer grid round each part's lowest sample. `None` sources
/// are skipped (a scene without the fixed surface's height field).
fn lowest_clearance(
    body: &Body,
    pose: &Pose,
    contact_on_tool: &Vector3<f64>,
    c: f64,
    fixed: Option<(f64, f64)>,
    obstacles: &[Obstacle],
) -> f64 {
    let mut worst = f64::INFINITY;
    let zone = 0.1 * body.r;
    for part in body.parts() {
        if part.along <= 0.0 {
            continue;
        }
        let n_s = ((part.round / 0.01).ceil() as usize).max(16);
        let n_t = ((part.along / 0.01).ceil() as usize).max(4);
        let measure = |s: f64, t: f64| -> f64 {
            let local = (part.point)(s.rem_euclid(1.0), t.clamp(0.0, 1.0));
            let x = (pose * Point3::from(local)).coords;
            let mut m = f64::INFINITY;
            if let Some((a, k)) = fixed {
                if !(part.cutting && (local - contact_on_tool).norm() < zone) {
                    let level = if part.cutting { 0.0 } else { c };
                    m = m.min(height_distance(a, k, &x) - level);
                }
            }
            for o in obstacles {
                m = m.min(obstacle_distance(o, &x) - c);
            }
            m
        };
        let mut best = (f64::INFINITY, 0.0, 0.0);
        for i in 0..n_s {
            for j in 0..=n_t {
                let (s, t) = (i as f64 / n_s as f64, j as f64 / n_t as f64);
                let m = measure(s, t);
                if m < best.0 {
                    best = (m, s, t);
                }
            }
        }
        // Finer, round the lowest sample.
        let (ds, dt) = (1.0 / n_s as f64, 1.0 / n_t as f64);
        for i in -20..=20 {
            for j in -20..=20 {
                let m = measure(best.1 + ds * i as f64 / 10.0, best.2 + dt * j as f64 / 10.0);
                best.0 = best.0.min(m);
            }
        }
        worst = worst.min(best.0);
    }
    worst
}

/// The lowest clearance of every final pose of `r`, independently.
fn final_clearances(s: &Scene, r: &SolveResult) -> Vec<f64> {
    let g = glide(s);
    let body = Body::of(g);
    let c = g.avoid.map_or(0.0, |a| a.clearance);
    let fixed = match g.fixed.preset.as_str() {
        "wave" => Some((
            g.fixed.params.get("a").copied().unwrap_or(0.3),
            g.fixed.params.get("k").copied().unwrap_or(1.2),
        )),
        "plane" => Some((0.0, 1.0)),
        _ => None,
    };
    let last = r.levels.last().unwrap();
    last.poses
        .iter()
        .zip(&last.contacts)
        .map(|(p, ct)| {
            let on_tool = glide_solver::surface::Surface::point(&g.moving.surface, ct.moving_uv);
            lowest_clearance(&body, p, &on_tool, c, fixed, &g.obstacles)
        })
        .collect()
}

// ---------------------------------------------------------------------------------------------
// The checks.

/// Largest third difference of the trajectories of `points` over a pose sequence (as the
/// smoothness test of the free glides measures it).
fn max_third_difference(poses: &[Pose], points: &FeatureSet) -> f64 {
    let n = poses.len();
    let mut worst: f64 = 0.0;
    for x in &points.points {
        let t: Vec<Vector3<f64>> = poses.iter().map(|p| (p * x).coords).collect();
        for i in 0..n - 3 {
            worst = worst.max((t[i + 3] - 3.0 * t[i + 2] + 3.0 * t[i + 1] - t[i]).norm());
        }
    }
    worst
}

/// `rho`: eight times the largest third difference of the last level over the level before's
/// (about 1 for a C2 motion, 2 where the second derivative jumps).
fn rho(s: &Scene, r: &SolveResult) -> f64 {
    let f = glide_features(glide(s), &s.common.options);
    let l = r.levels.len() - 1;
    8.0 * max_third_difference(&r.levels[l].poses, &f)
        / max_third_difference(&r.levels[l - 1].poses, &f)
}

/// Contact is exact at every final pose.
fn assert_contact(s: &Scene, r: &SolveResult) {
    let g = glide(s);
    let last = r.levels.last().unwrap();
    for (p, c) in last.poses.iter().zip(&last.contacts) {
        let (gap, angle) = contact_error(
            &g.fixed.surface,
            &g.moving.surface,
            p,
            c.fixed_uv,
            c.moving_uv,
        );
        assert!(gap < 1e-9 && angle < 1e-8, "gap {gap}, angle {angle}");
    }
}

/// Every contact on the tool stays in its cutting region `v'` in `[-pi/2, 0]`.
fn assert_cutting(r: &SolveResult) {
    for c in &r.levels.last().unwrap().contacts {
        let v = (c.moving_uv.y + PI).rem_euclid(TAU) - PI;
        assert!((-FRAC_PI_2 - 1e-9..=1e-9).contains(&v), "v' = {v}");
    }
}

/// The key poses of every level are bit for bit the given ones.
fn assert_keys_kept(r: &SolveResult) {
    let keys = &r.levels[0].poses;
    for (l, level) in r.levels.iter().enumerate() {
        for (i, k) in keys.iter().enumerate() {
            assert_eq!(&level.poses[i << l], k, "level {l}, key {i}");
            assert_eq!(level.contacts[i << l], r.levels[0].contacts[i]);
        }
    }
}

fn collisions(r: &SolveResult) -> Vec<&glide_solver::scene::Problem> {
    r.stats
        .problems
        .iter()
        .filter(|p| p.kind == ProblemKind::Collision)
        .collect()
}

/// A scene whose free glide collides, solved with `avoid`: every final pose is clear by the
/// independent check, contact exact, the cutting region kept, the keys kept, converged, smooth.
fn check_avoided(v: &Value, c: f64, obstacles: &[Obstacle]) -> (SolveResult, SolveResult) {
    let free_scene = scene(v, None, obstacles);
    let free = solve(&free_scene).unwrap();
    let free_worst = final_clearances(&scene(v, Some((c, KeyRule::Keep)), obstacles), &free)
        .into_iter()
        .fold(f64::INFINITY, f64::min);
    assert!(
        free_worst < -0.01,
        "the free glide should collide: {free_worst}"
    );
    // Without `avoid` the collision is reported (the tool against the fixed surface, the
    // obstacles).
    assert!(!collisions(&free).is_empty(), "{:?}", free.stats.problems);
    let s = scene(v, Some((c, KeyRule::Keep)), obstacles);
    let r = solve(&s).unwrap();
    let tolerance = 1e-3 * c + 1e-9;
    let lowest = final_clearances(&s, &r);
    for (i, m) in lowest.iter().enumerate() {
        assert!(
            *m >= -tolerance - 1e-12,
            "pose {i}: {m} below the clearance"
        );
    }
    assert!(collisions(&r).is_empty(), "{:?}", r.stats.problems);
    assert!(r.stats.converged, "{:?}", r.stats.notes);
    assert_contact(&s, &r);
    assert_cutting(&r);
    assert_keys_kept(&r);
    let avoid = r.stats.avoid.clone().unwrap();
    assert!(
        avoid.active_poses > 0 && avoid.energy_ratio > 1.0,
        "{avoid:?}"
    );
    assert!((avoid.clearance - c).abs() < 1e-15);
    let min = avoid.min_clearance.unwrap();
    assert!(min >= c - tolerance && min < c + 1e-6, "{avoid:?}");
    (free, r)
}

#[test]
fn a_long_tool_in_a_valley_keeps_its_clearance_from_the_rising_wall() {
    let (free, r) = check_avoided(&valley(), 0.05, &[]);
    assert!(!collisions(&free).is_empty());
    println!("valley: {:?}", r.stats.avoid);
}

#[test]
fn a_tool_beside_a_clamp_keeps_its_clearance_from_it() {
    let (_, r) = check_avoided(&clamp(), 0.02, &[clamp_box()]);
    println!("clamp: {:?}", r.stats.avoid);
}

/// The motion stays as smooth as a free glide's (`rho < 1.75`, the free glides' bound), one
/// level finer.
#[test]
fn the_avoiding_motion_is_smooth() {
    for (v, c, obstacles) in [(valley(), 0.05, vec![]), (clamp(), 0.02, vec![clamp_box()])] {
        let mut v = v;
        v["steps"] = json!(5);
        let s = scene(&v, Some((c, KeyRule::Keep)), &obstacles);
        let r = solve(&s).unwrap();
        let ratio = rho(&s, &r);
        println!("rho {ratio:.3}");
        assert!(ratio < 1.75, "rho {ratio}");
    }
}

/// A clearance no tilt inside the cutting region can reach: the best motion comes back with
/// its collision runs and a note saying why.
#[test]
fn an_unreachable_clearance_keeps_its_collision_runs_and_says_why() {
    let s = scene(&valley(), Some((0.6, KeyRule::Keep)), &[]);
    let r = solve(&s).unwrap();
    assert!(!collisions(&r).is_empty());
    let notes: Vec<String> = r.stats.notes.iter().map(|n| n.to_string()).collect();
    assert!(
        notes.iter().any(|n| n.contains("is not reached")),
        "{notes:?}"
    );
    assert_contact(&s, &r);
    assert_keys_kept(&r);
}

/// A key pose that collides is kept (as the rule says) and named.
#[test]
fn a_kept_key_pose_that_collides_is_named() {
    let mut v = valley();
    v["contacts"][1]["fixed_uv"] = json!([-1.5, 0.0]);
    v["contacts"][1]["moving_uv"] = json!([0.0, -0.15]);
    let s = scene(&v, Some((0.05, KeyRule::Keep)), &[]);
    let r = solve(&s).unwrap();
    let notes: Vec<String> = r.stats.notes.iter().map(|n| n.to_string()).collect();
    assert!(
        notes
            .iter()
            .any(|n| n.starts_with("key pose 1 collides") && n.contains("allow keys to tilt")),
        "{notes:?}"
    );
    assert!(collisions(&r).iter().any(|p| p.from <= 8 && 8 <= p.to));
    assert_keys_kept(&r);
}

/// Without `avoid`, results are as before (the field is absent).
#[test]
fn without_avoid_nothing_changes() {
    let s = scene(&valley(), None, &[]);
    let r = solve(&s).unwrap();
    assert!(r.stats.avoid.is_none());
    let text = r.to_json();
    assert!(!text.contains("\"avoid\""));
}

/// A path over a plane between two key poses, a random obstacle near its middle.
fn plane_path(angle: f64, obstacle: Obstacle) -> Scene {
    let c =
        |u: f64, a: f64| json!({"fixed_uv": [u, 0.0], "moving_uv": [0.0, -PI / 4.0], "angle": a});
    let v = json!({"mode": "glide", "steps": 2, "max_iterations": 30,
        "fixed": {"preset": "plane"}, "moving": {"preset": "cutter"},
        "contacts": [c(-1.0, 0.0), c(1.0, angle)],
        "tool": {"shank_diameter": 0.5, "stickout": 1.5}});
    scene(&v, Some((0.0, KeyRule::Keep)), &[obstacle])
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

    /// Random obstacles near a path: no final pose is inside an obstacle (by the independent
    /// check) without a reported collision run covering it.
    #[test]
    fn no_pose_inside_an_obstacle_goes_unreported(
        angle in -1.0f64..1.0,
        x in -0.6f64..0.6, y in -0.6f64..0.6, z in 0.0f64..1.2,
        size in 0.1f64..0.5,
        sphere in any::<bool>(),
    ) {
        let centre = Point3::new(x, y, z);
        let o = if sphere {
            Obstacle::Sphere { center: centre, radius: size }
        } else {
            let h = Vector3::new(size, 0.7 * size, 1.3 * size);
            Obstacle::Box { min: centre - h, max: centre + h }
        };
        let s = plane_path(angle, o);
        let r = solve(&s).unwrap();
        let g = glide(&s);
        let body = Body::of(g);
        let last = r.levels.last().unwrap();
        let runs = collisions(&r);
        for (i, (p, c)) in last.poses.iter().zip(&last.contacts).enumerate() {
            let on_tool = glide_solver::surface::Surface::point(&g.moving.surface, c.moving_uv);
            let m = lowest_clearance(&body, p, &on_tool, 0.0, None, &g.obstacles);
            if m < -1e-6 {
                prop_assert!(
                    runs.iter().any(|q| q.from <= i && i <= q.to),
                    "pose {} is {} inside the obstacle, no run: {:?}", i, -m, r.stats.problems
                );
            }
        }
    }
}

/// The valley with key pose 1 put in the trough's middle, nearly upright (`v' = -0.15`): its
/// shank lies in the rising wall, so as a kept key it collides.
fn valley_with_a_colliding_key() -> Value {
    let mut v = valley();
    v["contacts"][1]["fixed_uv"] = json!([-1.5, 0.0]);
    v["contacts"][1]["moving_uv"] = json!([0.0, -0.15]);
    v
}

/// `"keys": "tilt"`: the key pose that collides as a kept key (and is named so) tilts clear: its
/// contact point on the fixed surface stays where it was given (to 1e-12), its contact on the
/// tool and its angle change, every final pose keeps the clearance by the independent check,
/// contact is exact, the cutting region kept, converged, and the other keys are as given, bit
/// for bit. The tilted key is reported among the moved poses.
#[test]
fn a_colliding_key_pose_tilts_clear_keeping_its_fixed_contact() {
    let v = valley_with_a_colliding_key();
    let c = 0.05;
    let kept = solve(&scene(&v, Some((c, KeyRule::Keep)), &[])).unwrap();
    assert!(kept
        .stats
        .notes
        .iter()
        .any(|n| n.to_string().starts_with("key pose 1 collides")));
    let s = scene(&v, Some((c, KeyRule::Tilt)), &[]);
    let r = solve(&s).unwrap();
    let notes: Vec<String> = r.stats.notes.iter().map(|n| n.to_string()).collect();
    assert!(!notes.iter().any(|n| n.contains("collides")), "{notes:?}");
    let tolerance = 1e-3 * c + 1e-9;
    let lowest = final_clearances(&s, &r);
    let worst = lowest.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(worst >= -tolerance - 1e-12, "{worst}: {lowest:?}");
    assert!(collisions(&r).is_empty(), "{:?}", r.stats.problems);
    assert!(r.stats.converged, "{notes:?}");
    assert_contact(&s, &r);
    assert_cutting(&r);
    let g = glide(&s);
    let steps = r.levels.len() - 1;
    let fixed_point = |uv| glide_solver::surface::Surface::point(&g.fixed.surface, uv);
    for (l, level) in r.levels.iter().enumerate() {
        for (k, given) in g.contacts.iter().enumerate() {
            let (pose, contact) = (&level.poses[k << l], &level.contacts[k << l]);
            let at = fixed_point(contact.fixed_uv);
            assert!(
                (at - fixed_point(given.fixed_uv)).norm() < 1e-12,
                "level {l}, key {k}: the fixed contact moved"
            );
            if k != 1 {
                assert_eq!(pose, &kept.levels[0].poses[k], "level {l}, key {k}");
            }
        }
    }
    let tilted = r.levels[0].contacts[1];
    let given = g.contacts[1];
    let moved_on_tool = (tilted.moving_uv - given.moving_uv).norm();
    assert!(moved_on_tool > 1e-3, "the key did not tilt: {tilted:?}");
    let a = r.stats.avoid.clone().unwrap();
    assert!(a.moved.iter().any(|m| m.pose == 1 << steps), "{a:?}");
    let key_clear = a
        .moved
        .iter()
        .find(|m| m.pose == 1 << steps)
        .and_then(|m| m.clearance)
        .unwrap();
    assert!(key_clear >= c - tolerance, "{key_clear}");
    println!(
        "tilted key 1: moving contact {:?} -> {:?}, worst clearance {worst:.3e}, key clearance \
         {key_clear:.6}, {a:?}",
        given.moving_uv, tilted.moving_uv
    );
}

/// `"keys": "tilt"` with a clearance no tilt of the colliding key inside the cutting region can
/// reach: the key is kept as given and the note says that no tilt cleared it.
#[test]
fn a_key_no_tilt_can_clear_is_kept_and_named() {
    let s = scene(
        &valley_with_a_colliding_key(),
        Some((0.6, KeyRule::Tilt)),
        &[],
    );
    let r = solve(&s).unwrap();
    let notes: Vec<String> = r.stats.notes.iter().map(|n| n.to_string()).collect();
    assert!(
        notes.iter().any(|n| n.starts_with("key pose 1 collides")
            && n.contains("no tilt of it inside the cutting region clears it")),
        "{notes:?}"
    );
    assert!(!collisions(&r).is_empty());
    assert_keys_kept(&r);
    let keys = glide_solver::glide::key_motion(glide(&s)).unwrap();
    assert_eq!(r.levels[0].poses, keys.poses);
    assert_contact(&s, &r);
}

/// `"keys": "tilt"` where every key already keeps the clearance: nothing tilts, the result is
/// that of `"keep"`, bit for bit.
#[test]
fn tilt_leaves_keys_that_are_clear_as_they_are() {
    let kept = solve(&scene(&valley(), Some((0.05, KeyRule::Keep)), &[])).unwrap();
    let tilt = solve(&scene(&valley(), Some((0.05, KeyRule::Tilt)), &[])).unwrap();
    assert_eq!(kept.levels.len(), tilt.levels.len());
    for (a, b) in kept.levels.iter().zip(&tilt.levels) {
        assert_eq!(a.poses, b.poses);
        assert_eq!(a.contacts, b.contacts);
    }
    assert_eq!(kept.stats.avoid, tilt.stats.avoid);
    assert_keys_kept(&tilt);
}

/// The RMS feature-point distance between two poses (`stats.key_deviation`'s measure).
fn rms_distance(points: &FeatureSet, a: &Pose, b: &Pose) -> f64 {
    let total: f64 = points.weights.iter().sum();
    let sum: f64 = points
        .points
        .iter()
        .zip(&points.weights)
        .map(|(x, w)| w * (a * x - b * x).norm_squared())
        .sum();
    (sum / total).sqrt()
}

/// `avoid` with `approximate`: the valley approximated with its end keys pinned keeps the
/// clearance at every final pose (the free key entries included) by the independent check,
/// contact exact, the cutting region kept, converged; the pinned keys are exact, and
/// `stats.key_deviation` is each key's RMS feature-point distance from its given pose.
#[test]
fn an_approximated_valley_keeps_its_clearance() {
    let mut v = valley();
    v["approximate"] = json!([null, 100.0, 100.0, null]);
    let c = 0.05;
    let free = solve(&scene(&v, None, &[])).unwrap();
    let s = scene(&v, Some((c, KeyRule::Keep)), &[]);
    let free_worst = final_clearances(&s, &free)
        .into_iter()
        .fold(f64::INFINITY, f64::min);
    assert!(
        free_worst < -0.01,
        "the free approximation should collide: {free_worst}"
    );
    let r = solve(&s).unwrap();
    let tolerance = 1e-3 * c + 1e-9;
    let lowest = final_clearances(&s, &r);
    let worst = lowest.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(worst >= -tolerance - 1e-12, "{worst}: {lowest:?}");
    assert!(collisions(&r).is_empty(), "{:?}", r.stats.problems);
    assert!(r.stats.converged, "{:?}", r.stats.notes);
    assert_contact(&s, &r);
    assert_cutting(&r);
    let g = glide(&s);
    let keys = glide_solver::glide::key_motion(g).unwrap();
    let steps = r.levels.len() - 1;
    let last = &r.levels[steps];
    for k in [0, 3] {
        assert_eq!(last.poses[k << steps], keys.poses[k], "pinned key {k}");
    }
    let f = glide_features(g, &s.common.options);
    let deviation = r.stats.key_deviation.clone().unwrap();
    for (k, d) in deviation.iter().enumerate() {
        let want = rms_distance(&f, &last.poses[k << steps], &keys.poses[k]);
        assert!(
            (d - want).abs() <= 1e-12 * (1.0 + want),
            "key {k}: {d} vs {want}"
        );
    }
    // The avoidance changed the motion (its energy is above the free approximation's); the
    // moved poses are those active at the final level, which its optimum may leave free.
    let a = r.stats.avoid.clone().unwrap();
    assert!(a.energy_ratio > 1.0, "{a:?}");
    assert_eq!(a.moved.len(), a.active_poses);
    println!(
        "approximated valley: worst {worst:.3e}, deviations {deviation:?}, {a:?}, free worst \
         {free_worst:.4}"
    );
}

/// Approximating, a colliding key that is free (a stiffness) is one more free pose: it moves
/// clear with no note; pinned (`null`) it is a kept key: with `"keep"` named, with `"tilt"`
/// tilted clear, its fixed contact kept, and its deviation the tilt's RMS distance.
#[test]
fn approximating_a_free_colliding_key_moves_it_and_a_pinned_one_tilts() {
    let c = 0.05;
    let tolerance = 1e-3 * c + 1e-9;
    let notes =
        |r: &SolveResult| -> Vec<String> { r.stats.notes.iter().map(|n| n.to_string()).collect() };
    // Clear, in contact, converged, and no note of a colliding key.
    let clear = |s: &Scene, r: &SolveResult| {
        let worst = final_clearances(s, r)
            .into_iter()
            .fold(f64::INFINITY, f64::min);
        assert!(worst >= -tolerance - 1e-12, "{worst}");
        assert!(collisions(r).is_empty(), "{:?}", r.stats.problems);
        assert!(r.stats.converged, "{:?}", r.stats.notes);
        assert!(
            !notes(r).iter().any(|n| n.contains("collides")),
            "{:?}",
            notes(r)
        );
        assert_contact(s, r);
        assert_cutting(r);
    };
    let mut v = valley_with_a_colliding_key();
    v["approximate"] = json!([null, 100.0, 100.0, null]);
    let s = scene(&v, Some((c, KeyRule::Keep)), &[]);
    let r = solve(&s).unwrap();
    clear(&s, &r);
    v["approximate"] = json!([null, null, 100.0, null]);
    let kept = solve(&scene(&v, Some((c, KeyRule::Keep)), &[])).unwrap();
    assert!(notes(&kept)
        .iter()
        .any(|n| n.starts_with("key pose 1 collides")));
    let s = scene(&v, Some((c, KeyRule::Tilt)), &[]);
    let r = solve(&s).unwrap();
    clear(&s, &r);
    let g = glide(&s);
    let steps = r.levels.len() - 1;
    let last = &r.levels[steps];
    assert_eq!(last.contacts[1 << steps].fixed_uv, g.contacts[1].fixed_uv);
    let keys = glide_solver::glide::key_motion(g).unwrap();
    assert_eq!(last.poses[0], keys.poses[0]);
    let f = glide_features(g, &s.common.options);
    let deviation = r.stats.key_deviation.clone().unwrap();
    let tilt = rms_distance(&f, &last.poses[1 << steps], &keys.poses[1]);
    assert!(tilt > 1e-3 && (deviation[1] - tilt).abs() <= 1e-12 * (1.0 + tilt));
    assert_eq!(deviation[0], 0.0);
    println!(
        "pinned key 1 tilted: deviation {tilt:.6}, {:?}",
        r.stats.avoid
    );
}

/// Motion mode, `obstacles` with `approximate`: the gripper's approximated motion (end keys
/// pinned) keeps every feature point out of the sphere at every final pose, the free key
/// entries included; the pinned keys are exact.
#[test]
fn an_approximated_gripper_keeps_its_feature_points_out_of_a_sphere() {
    let mut v = example("gripper-open").unwrap();
    let n = v["poses"].as_array().unwrap().len();
    let mut stiffness = vec![json!(100.0); n];
    stiffness[0] = Value::Null;
    stiffness[n - 1] = Value::Null;
    v["approximate"] = Value::Array(stiffness);
    let mut s = scene_from_value(&v).unwrap();
    let free = solve(&s).unwrap();
    let Input::Motion(m) = &mut s.input else {
        panic!("a motion scene")
    };
    let points = m.features.clone();
    let given = m.poses.clone();
    let steps = free.levels.len() - 1;
    let mid = free.levels[1].poses[3];
    let centre = mid * points[0];
    let radius = 0.15;
    assert!(
        sphere_clearance(&free.levels[steps].poses, &points, centre, radius) < -0.1,
        "the free motion misses it"
    );
    let r = solved_clear_of(&mut s, &points, centre, radius);
    let last = &r.levels[r.levels.len() - 1].poses;
    for k in [0, n - 1] {
        assert_eq!(last[k << steps], given[k], "pinned key {k}");
    }
    println!(
        "approximated gripper: energy ratio {}",
        r.stats.energy / free.stats.energy
    );
}

/// The scene fields reach the solve: `avoid` and `obstacles` as JSON give the result of the
/// same scene built in code, with `stats.avoid` written.
#[test]
fn avoid_and_obstacles_are_read_from_the_scene() {
    let mut v = clamp();
    v["avoid"] = json!({"clearance": 0.05});
    v["obstacles"] = json!([{"box": {"min": [0.72, -0.40, 1.4], "max": [1.22, 0.10, 2.2]}}]);
    let read = solve(&scene_from_value(&v).unwrap()).unwrap();
    let built = solve(&scene(
        &clamp(),
        Some((0.05, KeyRule::Keep)),
        &[clamp_box()],
    ))
    .unwrap();
    assert_eq!(
        read.levels.last().unwrap().poses,
        built.levels.last().unwrap().poses
    );
    let text = read.to_json();
    let doc: Value = serde_json::from_str(&text).unwrap();
    let avoid = &doc["stats"]["avoid"];
    assert_eq!(avoid["clearance"], json!(0.05));
    assert!(avoid["min_clearance"].as_f64().unwrap() >= 0.05 - (1e-3 * 0.05 + 1e-9));
    assert!(avoid["active_poses"].as_u64().unwrap() > 0);
    assert!(avoid["energy_ratio"].as_f64().unwrap() >= 1.0 - 1e-9);
    // Each moved pose by its index, as many as `active_poses`.
    let moved = avoid["moved"].as_array().unwrap();
    assert_eq!(moved.len() as u64, avoid["active_poses"].as_u64().unwrap());
    assert!(moved.iter().all(|m| m["pose"].is_u64()));
}

/// The least distance of `points` (body frame) at `poses` outside the sphere `(centre, radius)`.
fn sphere_clearance(
    poses: &[Pose],
    points: &[Point3<f64>],
    centre: Point3<f64>,
    radius: f64,
) -> f64 {
    poses
        .iter()
        .flat_map(|p| points.iter().map(move |x| (p * x - centre).norm() - radius))
        .fold(f64::INFINITY, f64::min)
}

/// `s` solved with the sphere as its only obstacle: every one of `points` keeps outside it at
/// every final pose, with no collision run left, converged.
fn solved_clear_of(
    s: &mut Scene,
    points: &[Point3<f64>],
    centre: Point3<f64>,
    radius: f64,
) -> SolveResult {
    let Input::Motion(m) = &mut s.input else {
        panic!("a motion scene")
    };
    m.obstacles = vec![Obstacle::Sphere {
        center: centre,
        radius,
    }];
    let r = solve(s).unwrap();
    let last = &r.levels[r.levels.len() - 1].poses;
    let clear = sphere_clearance(last, points, centre, radius);
    assert!(clear >= -1e-9, "{clear}");
    assert!(collisions(&r).is_empty(), "{:?}", r.stats.problems);
    assert!(r.stats.converged, "{:?}", r.stats.notes);
    r
}

/// Motion mode: a sphere in the way of the gripper's free motion (between its second and third
/// key poses, clear of them): every feature point of every final pose stays outside it (by the
/// points' own distance from the sphere), the key poses are kept, and without the sphere in the
/// scene's obstacles the free motion goes through it.
#[test]
fn the_gripper_keeps_its_feature_points_out_of_a_sphere() {
    let v = example("gripper-open").unwrap();
    let mut s = scene_from_value(&v).unwrap();
    let free = solve(&s).unwrap();
    let Input::Motion(m) = &mut s.input else {
        panic!("a motion scene")
    };
    let points = m.features.clone();
    let steps = free.levels.len() - 1;
    // The sphere about a feature point of the inserted pose between keys 1 and 2, at level 1.
    let mid = free.levels[1].poses[3];
    let centre = mid * points[0];
    let radius = 0.15;
    let inside = |poses: &[Pose]| sphere_clearance(poses, &points, centre, radius);
    assert!(inside(&free.levels[0].poses) > 0.0, "a key is inside");
    assert!(
        inside(&free.levels[steps].poses) < -0.1,
        "the free motion misses it"
    );
    let r = solved_clear_of(&mut s, &points, centre, radius);
    for (l, level) in r.levels.iter().enumerate() {
        for (i, k) in r.levels[0].poses.iter().enumerate() {
            assert_eq!(&level.poses[i << l], k);
        }
    }
    // Its fairness energy is above the free motion's, not far.
    assert!(r.stats.energy > free.stats.energy && r.stats.energy < 3.0 * free.stats.energy);
    println!(
        "gripper: energy ratio {}",
        r.stats.energy / free.stats.energy
    );
}

/// The example of a long tool in a valley: without `avoid` its free glide has a `collision`
/// run; as given it keeps its clearance with no problem left, converged.
#[test]
fn the_valley_example_collides_without_avoid_and_is_clear_with_it() {
    let v = example("avoid-long-tool-valley").unwrap();
    let r = solve(&scene_from_value(&v).unwrap()).unwrap();
    let a = r.stats.avoid.clone().unwrap();
    let c = v["avoid"]["clearance"].as_f64().unwrap();
    assert!(a.min_clearance.unwrap() >= c - (1e-3 * c + 1e-9), "{a:?}");
    assert!(r.stats.problems.is_empty(), "{:?}", r.stats.problems);
    assert!(r.stats.converged && a.active_poses > 0);
    // The moved poses one by one: inserted poses (the key poses are kept), in order, each
    // reporting a clearance that holds, and holding it by the independent measure too.
    let steps = r.levels.len() - 1;
    assert_eq!(a.moved.len(), a.active_poses);
    assert!(a.moved.windows(2).all(|w| w[0].pose < w[1].pose));
    let independent = final_clearances(&scene_from_value(&v).unwrap(), &r);
    let tolerance = 1e-3 * c + 1e-9;
    for m in &a.moved {
        assert!(m.pose % (1 << steps) != 0, "key pose {} moved", m.pose);
        let x = m.clearance.unwrap();
        assert!(x >= c - tolerance, "pose {}: {x}", m.pose);
        assert!(
            independent[m.pose] >= -tolerance,
            "pose {}: {}",
            m.pose,
            independent[m.pose]
        );
    }
    let mut free = v.clone();
    free.as_object_mut().unwrap().remove("avoid");
    let f = solve(&scene_from_value(&free).unwrap()).unwrap();
    assert!(!collisions(&f).is_empty(), "{:?}", f.stats.problems);
}

/// A box mesh as the gripper's body, with no feature points: the obstacles keep the mesh's
/// vertices outside (its six inertia points lie inside the body and would not), named as
/// vertices in the collision runs of the free motion.
#[test]
fn a_mesh_body_keeps_its_vertices_out_of_a_sphere() {
    let v = example("gripper-open").unwrap();
    let mut s = scene_from_value(&v).unwrap();
    let Input::Motion(m) = &mut s.input else {
        panic!("a motion scene")
    };
    let corners: Vec<Point3<f64>> = (0..8)
        .map(|i| {
            let h = |bit: usize, x: f64| if i & bit == 0 { -x } else { x };
            Point3::new(h(1, 0.5), h(2, 0.3), h(4, 0.2) + 0.2)
        })
        .collect();
    // The twelve triangles of the box, outward.
    let triangles = vec![
        [0, 2, 1],
        [1, 2, 3],
        [4, 5, 6],
        [5, 7, 6],
        [0, 1, 4],
        [1, 5, 4],
        [2, 6, 3],
        [3, 6, 7],
        [0, 4, 2],
        [2, 4, 6],
        [1, 3, 5],
        [3, 7, 5],
    ];
    m.features.clear();
    m.body = Some(glide_solver::scene::BodyMesh {
        vertices: corners.clone(),
        triangles,
    });
    let free = solve(&s).unwrap();
    let steps = free.levels.len() - 1;
    let mid = free.levels[1].poses[3];
    let (centre, radius) = (mid * corners[7], 0.15);
    let inside = |poses: &[Pose]| sphere_clearance(poses, &corners, centre, radius);
    assert!(inside(&free.levels[0].poses) > 0.0, "a key is inside");
    assert!(
        inside(&free.levels[steps].poses) < -0.1,
        "the free motion misses it"
    );
    let r = solved_clear_of(&mut s, &corners, centre, radius);
    // A sphere about a vertex of key pose 1 (kept as given) cannot be avoided: its run names
    // the vertex.
    let key = r.levels[0].poses[1];
    let Input::Motion(m) = &mut s.input else {
        unreachable!()
    };
    m.obstacles = vec![Obstacle::Sphere {
        center: key * corners[7],
        radius,
    }];
    let stuck = solve(&s).unwrap();
    assert!(
        collisions(&stuck)
            .iter()
            .any(|p| p.message.contains("collision: vertex 7 lies")),
        "{:?}",
        stuck.stats.problems
    );
}

/// Regression, found by `no_pose_inside_an_obstacle_goes_unreported` (the exact input): a sphere
/// across a short plane path that level 2 does not converge on. Its poses moved after their last
/// check, which the report then used: poses 1 and 3 lay 0.084 and 0.219 inside the sphere, with
/// no collision run and a least clearance of -7e-11. A level that stops short is measured again.
#[test]
fn an_unconverged_level_reports_the_poses_it_left_inside_an_obstacle() {
    let o = Obstacle::Sphere {
        center: Point3::new(0.022474157055468985, 0.0, 0.7319065777772797),
        radius: 0.4961340333014943,
    };
    let s = plane_path(-0.27655856807062185, o);
    let r = solve(&s).unwrap();
    assert!(!r.levels.last().unwrap().converged);
    let g = glide(&s);
    let body = Body::of(g);
    let last = r.levels.last().unwrap();
    let runs = collisions(&r);
    let mut lowest = f64::INFINITY;
    let mut inside = 0;
    for (i, (p, c)) in last.poses.iter().zip(&last.contacts).enumerate() {
        let on_tool = glide_solver::surface::Surface::point(&g.moving.surface, c.moving_uv);
        let m = lowest_clearance(&body, p, &on_tool, 0.0, None, &g.obstacles);
        lowest = lowest.min(m);
        if m < -1e-6 {
            inside += 1;
            assert!(
                runs.iter().any(|q| q.from <= i && i <= q.to),
                "pose {i} is {} inside the obstacle, no run: {:?}",
                -m,
                r.stats.problems
            );
        }
    }
    assert!(inside > 0, "the case should leave a pose inside");
    let reported = r.stats.avoid.as_ref().unwrap().min_clearance.unwrap();
    assert!(
        (reported - lowest).abs() < 1e-3,
        "{reported} against {lowest}"
    );
}

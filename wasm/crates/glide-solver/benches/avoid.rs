//! Benchmarks of collision-free gliding (docs/avoid.md): a 65-pose glide past a wall (a box
//! beside the path that the free glide's holder runs into), the avoidance active at a part of
//! its poses; one past two walls, active at a third of its poses; and the valley and clamp
//! scenes of the tests; each prints its `stats.avoid` once
//! (active poses, energy ratio to the free glide). Results: docs/benchmarks/avoid.md.

use criterion::{criterion_group, criterion_main, Criterion};
use glide_solver::io::{example, scene_from_value};
use glide_solver::scene::{Avoid, Input, KeyRule, Obstacle, Scene};
use glide_solver::solve;
use nalgebra::Point3;
use serde_json::{json, Value};
use std::f64::consts::{FRAC_PI_2, PI};
use std::hint::black_box;

fn with_avoid(v: &Value, clearance: f64, obstacles: Vec<Obstacle>) -> Scene {
    let mut s = scene_from_value(v).unwrap();
    let Input::Glide(g) = &mut s.input else {
        panic!("a glide scene")
    };
    g.avoid = Some(Avoid {
        clearance,
        keys: KeyRule::Keep,
    });
    g.obstacles = obstacles;
    s
}

/// A cutter leaning 45 degrees with a holder, straight over a plane through three key poses (5
/// steps, 65 poses); a wall (a box) beside the middle of the path, 0.1 into the free glide's
/// holder. Clearance 0.1.
fn wall() -> Scene {
    let c = |u: f64| json!({"fixed_uv": [u, 0.0], "moving_uv": [0.0, -PI / 4.0], "angle": 0.0});
    let v = json!({"mode": "glide", "steps": 5,
        "fixed": {"preset": "plane"}, "moving": {"preset": "cutter"},
        "contacts": [c(-1.8), c(-1.3), c(1.8)],
        "tool": {"shank_diameter": 0.5, "stickout": 1.2, "holder_diameter": 1.2, "holder_length": 1.0}});
    let wall = Obstacle::Box {
        min: Point3::new(-0.6, -2.42, 0.3),
        max: Point3::new(1.1, -1.42, 2.5),
    };
    with_avoid(&v, 0.1, vec![wall])
}

/// The goal's case: a 65-pose glide (3 keys, 5 steps) with the avoidance active at a third of its
/// poses. The cutter of [`wall`] over a plane, its path bending away from two walls (boxes), one
/// beside each half of it, 0.1 into the free glide's holder. Clearance 0.1.
fn two_walls() -> Scene {
    let c =
        |u: f64, v: f64| json!({"fixed_uv": [u, v], "moving_uv": [0.0, -PI / 4.0], "angle": 0.0});
    let v = json!({"mode": "glide", "steps": 5,
        "fixed": {"preset": "plane"}, "moving": {"preset": "cutter"},
        "contacts": [c(-1.95, 0.0), c(0.0, 0.2), c(1.95, 0.0)],
        "tool": {"shank_diameter": 0.5, "stickout": 1.2, "holder_diameter": 1.2, "holder_length": 1.0}});
    let wall = |a: f64, b: f64| Obstacle::Box {
        min: Point3::new(a, -2.42, 0.3),
        max: Point3::new(b, -1.42, 2.5),
    };
    with_avoid(&v, 0.1, vec![wall(-1.1, -0.7), wall(0.7, 1.1)])
}

/// The valley of the tests: a long tool leaning towards the rising wall of a steep wave's trough.
fn valley() -> Scene {
    let c =
        |v: f64| json!({"fixed_uv": [-1.5, v], "moving_uv": [0.0, -PI / 6.0], "angle": FRAC_PI_2});
    let v = json!({"mode": "glide", "steps": 3,
        "fixed": {"preset": "wave", "params": {"a": 0.8, "k": 1.0}},
        "moving": {"preset": "cutter"},
        "contacts": [c(-1.5), c(-0.8), c(0.8), c(1.5)],
        "tool": {"shank_diameter": 0.5}});
    with_avoid(&v, 0.05, vec![])
}

/// The clamp of the tests: a box beside the Table 2 wave path, a holder on the tool.
fn clamp() -> Scene {
    let mut v = example("cutter-wave").unwrap();
    v["steps"] = json!(3);
    v["tool"] = json!({"shank_diameter": 0.5, "stickout": 1.2, "holder_diameter": 1.2, "holder_length": 1.0});
    let b = Obstacle::Box {
        min: Point3::new(0.72, -0.40, 1.4),
        max: Point3::new(1.22, 0.10, 2.2),
    };
    with_avoid(&v, 0.02, vec![b])
}

/// The energy ratio to the free motion of every glide example solved with `avoid` (clearance
/// 0, keys kept), printed once: the price of the avoidance where the example's motion is clear.
fn example_ratios() {
    for name in glide_solver::io::EXAMPLE_NAMES {
        let mut v = example(name).unwrap();
        if v["mode"] != "glide" {
            continue;
        }
        v["avoid"] = json!({});
        let r = solve(&scene_from_value(&v).unwrap()).unwrap();
        let a = r.stats.avoid.unwrap();
        let collisions = r
            .stats
            .problems
            .iter()
            .filter(|p| p.kind == glide_solver::scene::ProblemKind::Collision)
            .count();
        eprintln!(
            "avoid/example {name}: energy ratio {:.4}, {} active, min clearance {:?}, collision runs {collisions}, {:.1} ms",
            a.energy_ratio, a.active_poses, a.min_clearance, r.stats.time_ms
        );
    }
}

fn avoid(c: &mut Criterion) {
    example_ratios();
    for (name, scene) in [
        ("wall-65-poses", wall()),
        ("two-walls-65-poses", two_walls()),
        ("valley-25-poses", valley()),
        ("clamp-25-poses", clamp()),
    ] {
        let r = solve(&scene).unwrap();
        let a = r.stats.avoid.unwrap();
        eprintln!(
            "avoid/{name}: {} poses, {} active, energy ratio {:.4}, min clearance {:?}, converged {}, problems {}",
            r.levels.last().unwrap().poses.len(),
            a.active_poses,
            a.energy_ratio,
            a.min_clearance,
            r.stats.converged,
            r.stats.problems.len()
        );
        c.bench_function(&format!("avoid/{name}"), |b| {
            b.iter(|| solve(black_box(&scene)).unwrap())
        });
        // The same scene without the avoidance, for comparison.
        let mut free = scene.clone();
        if let Input::Glide(g) = &mut free.input {
            g.avoid = None;
        }
        c.bench_function(&format!("avoid/{name}-free"), |b| {
            b.iter(|| solve(black_box(&free)).unwrap())
        });
    }
}

criterion_group!(benches, avoid);
criterion_main!(benches);

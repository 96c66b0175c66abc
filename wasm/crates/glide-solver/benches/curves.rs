//! Mode `curve` timings: the paper's four Table 1 cases (projection included, unlike the paper's
//! figures), both methods, and a closed torus curve of 10 to 10000 input points, 3 steps, for
//! linear scaling. Results and the paper's figures: docs/benchmarks/curves.md.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use glide_solver::scene::{parse_scene, Scene};
use serde_json::{json, Value};
use std::f64::consts::TAU;
use std::hint::black_box;

/// A curve scene; `options` adds or overrides top-level fields.
fn scene(preset: &str, closed: bool, steps: usize, points: Vec<[f64; 2]>, options: Value) -> Scene {
    let mut v = json!({
        "mode": "curve", "closed": closed, "steps": steps, "fixed": { "preset": preset },
        "points": points,
    });
    if let (Some(m), Value::Object(o)) = (v.as_object_mut(), options) {
        m.extend(o);
    }
    parse_scene(&v.to_string()).unwrap()
}

/// A closed curve winding once around the torus's axis and twice around its tube.
fn torus_loop(n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|i| {
            let t = TAU * i as f64 / n as f64;
            [
                (t + 0.1 * (2.0 * t).sin()) % TAU,
                (2.0 * t + 0.4 * (3.0 * t).sin()).rem_euclid(TAU),
            ]
        })
        .collect()
}

/// The inputs of tests/curve.rs, resembling the paper's Fig. 2.
fn table1(options: Value) -> Vec<(&'static str, Scene)> {
    let moebius = [0.2, 1.1, 2.0, 3.3, 4.3, 5.4]
        .iter()
        .map(|&u: &f64| [u, 0.5 * (u / 2.0).cos() + 0.25 * (1.5 * u).sin()])
        .collect();
    let wave = (0..12)
        .map(|i| {
            let t = i as f64 / 11.0;
            [
                -2.5 + 5.0 * t,
                2.0 * (1.5 * TAU * t).sin() * (1.0 - 0.3 * t),
            ]
        })
        .collect();
    let ellipsoid = vec![
        [0.0, -0.6],
        [0.8, 0.1],
        [1.6, 0.7],
        [2.6, 1.2],
        [3.8, 1.0],
        [4.6, 0.3],
        [5.2, -0.4],
    ];
    vec![
        (
            "moebius 7/97",
            scene("moebius", true, 4, moebius, options.clone()),
        ),
        (
            "torus 20/305",
            scene("torus", true, 4, torus_loop(19), options.clone()),
        ),
        (
            "wave 12/353",
            scene("wave", false, 5, wave, options.clone()),
        ),
        (
            "ellipsoid 7/97",
            scene("ellipsoid", false, 4, ellipsoid, options),
        ),
    ]
}

fn iterations(scene: &Scene) -> Vec<usize> {
    let r = glide_solver::solve(scene).unwrap();
    r.levels[1..].iter().map(|l| l.iterations[0]).collect()
}

fn bench_table1(c: &mut Criterion) {
    for method in ["tangential", "parameter_domain"] {
        let mut group = c.benchmark_group(format!("table1_{method}"));
        for (name, scene) in table1(json!({ "method": method })) {
            eprintln!(
                "{name} ({method}): optimisation steps per level {:?}",
                iterations(&scene)
            );
            group.bench_function(name, |b| {
                b.iter(|| glide_solver::solve(black_box(&scene)).unwrap())
            });
        }
        group.finish();
    }
}

fn bench_scaling(c: &mut Criterion) {
    // With the default T a dense input's initial points already meet it (one minimisation per
    // level), so the work per point shrinks with n; T = 0 and M = 3 fix it at three
    // minimisations and projections per level.
    let variants = [
        ("torus_loop_3_steps", json!({})),
        (
            "torus_loop_3_steps_3_iterations",
            json!({ "tolerance": 0.0, "max_iterations": 3 }),
        ),
    ];
    for (group_name, options) in variants {
        let mut group = c.benchmark_group(group_name);
        group.sample_size(20);
        for n in [10, 100, 1000, 10000] {
            let scene = scene("torus", true, 3, torus_loop(n), options.clone());
            eprintln!(
                "{group_name} {n}: optimisation steps per level {:?}",
                iterations(&scene)
            );
            group.throughput(Throughput::Elements(n as u64));
            group.bench_with_input(BenchmarkId::from_parameter(n), &scene, |b, s| {
                b.iter(|| glide_solver::solve(black_box(s)).unwrap())
            });
        }
        group.finish();
    }
}

criterion_group!(benches, bench_table1, bench_scaling);
criterion_main!(benches);

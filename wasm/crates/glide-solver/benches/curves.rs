//! Mode `curve` timings: the paper's four Table 1 cases (projection included, unlike the paper's
//! figures) and a closed torus curve of 10 to 10000 input points, 3 steps, for linear scaling.
//! Results and the paper's figures: docs/benchmarks/curves.md.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use glide_solver::scene::{parse_scene, Scene};
use serde_json::json;
use std::f64::consts::TAU;
use std::hint::black_box;

fn scene(preset: &str, closed: bool, steps: usize, points: Vec<[f64; 2]>) -> Scene {
    let v = json!({
        "mode": "curve", "closed": closed, "steps": steps, "fixed": { "preset": preset }, "points": points,
    });
    parse_scene(&v.to_string()).unwrap()
}

/// A closed curve winding once around the torus's axis and twice around its tube.
fn torus_loop(n: usize, steps: usize) -> Scene {
    let points = (0..n)
        .map(|i| {
            let t = TAU * i as f64 / n as f64;
            [
                (t + 0.1 * (2.0 * t).sin()) % TAU,
                (2.0 * t + 0.4 * (3.0 * t).sin()).rem_euclid(TAU),
            ]
        })
        .collect();
    scene("torus", true, steps, points)
}

/// The inputs of tests/curve.rs, resembling the paper's Fig. 2.
fn table1() -> Vec<(&'static str, Scene)> {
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
        ("moebius 7/97", scene("moebius", true, 4, moebius)),
        ("torus 20/305", torus_loop(19, 4)),
        ("wave 12/353", scene("wave", false, 5, wave)),
        ("ellipsoid 7/97", scene("ellipsoid", false, 4, ellipsoid)),
    ]
}

fn iterations(scene: &Scene) -> Vec<usize> {
    let r = glide_solver::solve(scene).unwrap();
    r.levels[1..].iter().map(|l| l.iterations[0]).collect()
}

fn bench_table1(c: &mut Criterion) {
    let mut group = c.benchmark_group("table1");
    for (name, scene) in table1() {
        eprintln!(
            "{name}: optimisation steps per level {:?}",
            iterations(&scene)
        );
        group.bench_function(name, |b| {
            b.iter(|| glide_solver::solve(black_box(&scene)).unwrap())
        });
    }
    group.finish();
}

fn bench_scaling(c: &mut Criterion) {
    let mut group = c.benchmark_group("torus_loop_3_steps");
    group.sample_size(20);
    for n in [10, 100, 1000, 10000] {
        let scene = torus_loop(n, 3);
        eprintln!(
            "torus loop of {n}: optimisation steps per level {:?}",
            iterations(&scene)
        );
        group.throughput(Throughput::Elements(n as u64));
        group.bench_with_input(BenchmarkId::from_parameter(n), &scene, |b, s| {
            b.iter(|| glide_solver::solve(black_box(s)).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench_table1, bench_scaling);
criterion_main!(benches);

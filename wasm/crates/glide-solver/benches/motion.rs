//! Benchmarks of unconstrained motion design (Alg. 2): the gripper of the paper's Fig. 7 and
//! a scaling run over the number of key poses. Results: docs/benchmarks/motion.md.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use glide_solver::examples::example;
use glide_solver::scene::scene_from_value;
use glide_solver::solve;
use serde_json::{json, Value};
use std::hint::black_box;

fn fig7(c: &mut Criterion) {
    for name in ["gripper-open", "gripper-closed"] {
        let scene = scene_from_value(&example(name).unwrap()).unwrap();
        c.bench_function(&format!("motion/fig7/{name}"), |b| {
            b.iter(|| solve(black_box(&scene)).unwrap())
        });
    }
}

/// A closed motion of `n` key poses on a wobbly loop, turning steadily, 3 steps.
fn loop_scene(n: usize) -> Value {
    let poses: Vec<Value> = (0..n)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / n as f64;
            let r = n as f64 / 2.0;
            let angle = 3.0 * t;
            let (s, c) = (angle / 2.0).sin_cos();
            json!({ "q": [c, 0.0, s * 0.6, s * 0.8], "t": [r * t.cos(), r * t.sin(), (5.0 * t).sin()] })
        })
        .collect();
    let mut scene = example("gripper-closed").unwrap();
    scene["poses"] = Value::from(poses);
    scene
}

fn scaling(c: &mut Criterion) {
    let mut group = c.benchmark_group("motion/scaling");
    group.sample_size(10);
    for n in [10, 100, 1000, 10000] {
        let scene = scene_from_value(&loop_scene(n)).unwrap();
        group.bench_with_input(BenchmarkId::from_parameter(n), &scene, |b, s| {
            b.iter(|| solve(black_box(s)).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, fig7, scaling);
criterion_main!(benches);

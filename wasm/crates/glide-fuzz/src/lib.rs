//! The fuzz targets of the project's parsers and the stages they feed (docs/testing.md,
//! Fuzzing), one module per target, each a `run(data)` that panics on a failure: libFuzzer runs
//! them through the cargo-fuzz crate `wasm/fuzz` (the test command's bounded run), and
//! [`harness`] runs the same functions without libFuzzer, over the committed seeds (every
//! `cargo test`) and bounded random mutations of them (where no C++ compiler builds libFuzzer).

pub mod bspline;
pub mod cad_iges;
pub mod cad_obj;
pub mod cad_step;
pub mod cad_stl;
pub mod formula;
pub mod harness;
pub mod machine;
mod mutate;
pub mod scene;
pub mod tool;

pub use harness::{fuzz, Failure, Report};

/// A fuzz target: its name (the cargo-fuzz `[[bin]]` and the seeds' folder) and its function.
#[derive(Clone, Copy)]
pub struct Target {
    /// The name.
    pub name: &'static str,
    /// One input through the target; panics on a failure.
    pub run: fn(&[u8]),
}

/// Every target.
pub const TARGETS: [Target; 9] = [
    Target {
        name: "scene",
        run: scene::run,
    },
    Target {
        name: "formula",
        run: formula::run,
    },
    Target {
        name: "bspline",
        run: bspline::run,
    },
    Target {
        name: "tool",
        run: tool::run,
    },
    Target {
        name: "machine",
        run: machine::run,
    },
    Target {
        name: "cad_step",
        run: cad_step::run,
    },
    Target {
        name: "cad_iges",
        run: cad_iges::run,
    },
    Target {
        name: "cad_stl",
        run: cad_stl::run,
    },
    Target {
        name: "cad_obj",
        run: cad_obj::run,
    },
];

/// Whether every number in `v` is finite (a JSON `null` stands for one that is not).
pub(crate) fn finite_json(v: &serde_json::Value) -> bool {
    use serde_json::Value;
    match v {
        Value::Null => false,
        Value::Number(n) => n.as_f64().is_some_and(f64::is_finite),
        Value::Array(a) => a.iter().all(finite_json),
        Value::Object(m) => m.values().all(finite_json),
        _ => true,
    }
}

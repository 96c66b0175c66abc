//! WebAssembly bindings of the glide solver, called from the app's module Web Worker.
//! Thin adapter: JSON scenes in, JSON results out; meshes and poses as typed arrays.
//! No geometry is computed here: every function forwards to `glide_solver`.
//!
//! A panic (the profile aborts: the instance traps and is unusable afterwards) is reported
//! first through the panic hook installed at start: it calls `globalThis.__glidePanic(message)`
//! when the host defined it (the worker does, to tell the app what happened before it restarts
//! the worker), else `console.error`.

use glide_solver::examples::{example as solver_example, EXAMPLE_NAMES};
use glide_solver::glide::contact_pose as solver_contact_pose;
use glide_solver::projection::{project as solver_project, ProjectionError, DEFAULT_PROJECTION_TOLERANCE};
use glide_solver::scene::{
    parse_scene, surface_from_json, MAX_INPUT_ENTRIES, MAX_ITERATIONS, MAX_OUTPUT_ENTRIES, MAX_STEPS,
};
use glide_solver::surface::{tessellate as tessellate_surface, Mesh as SolverMesh, ParamRange, Seam, Surface};
use glide_solver::{solve_with_clock, Clock};
use nalgebra::{Vector2, Vector3};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// `performance.now()` of the global scope (window or worker: sub-millisecond), else `Date.now()`.
struct JsClock {
    now: Option<(js_sys::Function, JsValue)>,
}

impl JsClock {
    fn new() -> Self {
        let perf = js_sys::Reflect::get(&js_sys::global(), &JsValue::from_str("performance"))
            .ok()
            .filter(|p| p.is_object());
        let now = perf.and_then(|p| {
            js_sys::Reflect::get(&p, &JsValue::from_str("now"))
                .ok()
                .and_then(|f| f.dyn_into::<js_sys::Function>().ok())
                .map(|f| (f, p))
        });
        JsClock { now }
    }
}

impl Clock for JsClock {
    fn now_ms(&self) -> f64 {
        match &self.now {
            Some((f, this)) => f.call0(this).ok().and_then(|v| v.as_f64()).unwrap_or_else(js_sys::Date::now),
            None => js_sys::Date::now(),
        }
    }
}

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = console, js_name = error)]
    fn console_error(message: &str);
}

/// Name of the global function the panic hook reports to.
const PANIC_REPORTER: &str = "__glidePanic";

fn report_panic(message: &str) {
    let reporter = js_sys::Reflect::get(&js_sys::global(), &JsValue::from_str(PANIC_REPORTER))
        .ok()
        .and_then(|f| f.dyn_into::<js_sys::Function>().ok());
    match reporter {
        Some(f) => {
            let _ = f.call1(&JsValue::NULL, &JsValue::from_str(message));
        }
        None => console_error(message),
    }
}

/// Installs the panic hook (runs when the module is instantiated).
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| report_panic(&info.to_string())));
}

/// Panics with `message`: lets the app's tests check that a crash of the solver is reported
/// and the worker restarted. Never called otherwise.
#[wasm_bindgen]
pub fn debug_panic(message: &str) {
    panic!("{message}");
}

fn to_js(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// Validates and solves a scene (JSON text); returns the result as JSON text, or throws an
/// Error whose message names the offending field.
#[wasm_bindgen]
pub fn solve(scene_json: &str) -> Result<String, JsError> {
    let scene = parse_scene(scene_json).map_err(to_js)?;
    let result = solve_with_clock(&scene, &JsClock::new()).map_err(to_js)?;
    Ok(result.to_json())
}

/// Validates a scene; returns `undefined` when it is good, else the error message.
#[wasm_bindgen]
pub fn validate(scene_json: &str) -> Option<String> {
    parse_scene(scene_json).err().map(|e| e.to_string())
}

/// A triangle mesh for drawing.
#[wasm_bindgen]
pub struct Mesh(SolverMesh);

#[wasm_bindgen]
impl Mesh {
    #[wasm_bindgen(getter)]
    pub fn positions(&self) -> Vec<f32> {
        self.0.positions.clone()
    }
    #[wasm_bindgen(getter)]
    pub fn normals(&self) -> Vec<f32> {
        self.0.normals.clone()
    }
    #[wasm_bindgen(getter)]
    pub fn uvs(&self) -> Vec<f32> {
        self.0.uvs.clone()
    }
    #[wasm_bindgen(getter)]
    pub fn indices(&self) -> Vec<u32> {
        self.0.indices.clone()
    }
}

/// Tessellates a surface (`{"preset": ..., "params": {...}}` as JSON) with `nu` x `nv` quads.
#[wasm_bindgen]
pub fn tessellate(surface_json: &str, nu: usize, nv: usize) -> Result<Mesh, JsError> {
    let spec = surface_from_json(surface_json).map_err(to_js)?;
    Ok(Mesh(tessellate_surface(&spec.surface, nu.min(512), nv.min(512))))
}

/// The contact pose (scene format "Contact poses") of the moving surface touching the fixed
/// surface at `(fu, fv)` with its point `(mu, mv)`, turned by `angle` about the common normal.
/// Returns `[w, x, y, z, tx, ty, tz]`: the unit quaternion and the translation.
#[wasm_bindgen]
pub fn contact_pose(
    fixed_json: &str,
    moving_json: &str,
    fu: f64,
    fv: f64,
    mu: f64,
    mv: f64,
    angle: f64,
) -> Result<Vec<f64>, JsError> {
    let fixed = surface_from_json(fixed_json).map_err(to_js)?;
    let moving = surface_from_json(moving_json).map_err(to_js)?;
    let pose = solver_contact_pose(
        &fixed.surface,
        &moving.surface,
        Vector2::new(fu, fv),
        Vector2::new(mu, mv),
        angle,
    )
    .map_err(to_js)?;
    let q = pose.rotation.quaternion();
    let t = pose.translation.vector;
    Ok(vec![q.w, q.i, q.j, q.k, t.x, t.y, t.z])
}

/// The point and unit normal of a surface at `(u, v)`: `[x, y, z, nx, ny, nz]`; the normal is
/// `[0, 0, 0]` where the parametrisation is singular.
#[wasm_bindgen]
pub fn surface_point(surface_json: &str, u: f64, v: f64) -> Result<Vec<f64>, JsError> {
    let spec = surface_from_json(surface_json).map_err(to_js)?;
    let jet = spec.surface.jet(Vector2::new(u, v));
    let n = jet.normal().unwrap_or_default();
    Ok(vec![jet.p.x, jet.p.y, jet.p.z, n.x, n.y, n.z])
}

fn range_json(r: ParamRange) -> serde_json::Value {
    match r {
        ParamRange::Bounded { min, max, open } => {
            serde_json::json!({ "kind": "bounded", "min": min, "max": max, "open": open })
        }
        ParamRange::Periodic { start, period } => {
            serde_json::json!({ "kind": "periodic", "start": start, "period": period })
        }
    }
}

/// The parameter domain of a surface as JSON:
/// `{"u": RANGE, "v": RANGE, "seam": "none" | "moebius_flip" | "pole_reflection"}` with
/// `RANGE` = `{"kind": "bounded", "min", "max", "open"}` or `{"kind": "periodic", "period"}`.
#[wasm_bindgen]
pub fn surface_domain(surface_json: &str) -> Result<String, JsError> {
    let spec = surface_from_json(surface_json).map_err(to_js)?;
    let d = spec.surface.domain();
    let seam = match d.seam {
        Seam::None => "none",
        Seam::MoebiusFlip => "moebius_flip",
        Seam::PoleReflection => "pole_reflection",
    };
    Ok(serde_json::json!({ "u": range_json(d.u), "v": range_json(d.v), "seam": seam }).to_string())
}

/// Parameters of a surface point for each `[u, v]` pair of `uvs` (flat): `[x, y, z, ...]`.
#[wasm_bindgen]
pub fn surface_points(surface_json: &str, uvs: &[f64]) -> Result<Vec<f64>, JsError> {
    let spec = surface_from_json(surface_json).map_err(to_js)?;
    let mut out = Vec::with_capacity(uvs.len() / 2 * 3);
    for uv in uvs.chunks_exact(2) {
        let p = spec.surface.point(Vector2::new(uv[0], uv[1]));
        out.extend([p.x, p.y, p.z]);
    }
    Ok(out)
}

fn clamp_range(r: ParamRange, x: f64) -> f64 {
    match r {
        ParamRange::Bounded { min, max, open: false } => x.clamp(min, max),
        ParamRange::Bounded { min, max, open: true } => {
            let inset = (max - min) * 1e-6;
            x.clamp(min + inset, max - inset)
        }
        ParamRange::Periodic { .. } => x,
    }
}

/// The orthogonal projection (paper eq. 7) of the point `(x, y, z)` onto a surface, by Newton's
/// method from the parameters `(seed_u, seed_v)` (e.g. where a ray hit the drawn mesh).
/// Returns `[u, v, px, py, pz, distance, clamped]`: the foot point's canonical parameters and
/// position, its distance to the point, and `clamped = 1` when the foot point lay outside a
/// bounded domain and the nearest parameters inside it were taken instead (a drag past the
/// edge of the wave stops at its edge). Throws where no foot point is found.
#[wasm_bindgen]
pub fn project(surface_json: &str, x: f64, y: f64, z: f64, seed_u: f64, seed_v: f64) -> Result<Vec<f64>, JsError> {
    let spec = surface_from_json(surface_json).map_err(to_js)?;
    let target = Vector3::new(x, y, z);
    let (uv, clamped) =
        match solver_project(&spec.surface, &target, Vector2::new(seed_u, seed_v), DEFAULT_PROJECTION_TOLERANCE) {
            Ok(p) => (p.uv, false),
            Err(ProjectionError::LeftDomain { uv }) => {
                let d = spec.surface.domain();
                (Vector2::new(clamp_range(d.u, uv.x), clamp_range(d.v, uv.y)), true)
            }
            Err(e) => return Err(to_js(e)),
        };
    let p = spec.surface.point(uv);
    Ok(vec![uv.x, uv.y, p.x, p.y, p.z, (p - target).norm(), if clamped { 1.0 } else { 0.0 }])
}

/// Names of the solver's example scenes, as a JSON array.
#[wasm_bindgen]
pub fn example_names() -> String {
    serde_json::to_string(&EXAMPLE_NAMES).expect("names are strings")
}

/// An example scene (JSON text) by name, or `undefined`.
#[wasm_bindgen]
pub fn example(name: &str) -> Option<String> {
    solver_example(name).map(|v| v.to_string())
}

/// The limits the solver puts on a scene, as JSON: the app's controls take their ranges from
/// here instead of keeping copies.
#[wasm_bindgen]
pub fn limits() -> String {
    serde_json::json!({
        "max_steps": MAX_STEPS,
        "max_iterations": MAX_ITERATIONS,
        "max_input_entries": MAX_INPUT_ENTRIES,
        "max_output_entries": MAX_OUTPUT_ENTRIES,
    })
    .to_string()
}

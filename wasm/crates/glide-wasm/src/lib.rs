//! WebAssembly bindings of the glide solver, called from the app's module Web Worker.
//! Thin adapter: JSON scenes in, JSON results out; meshes as typed arrays.

use glide_solver::scene::{parse_scene, surface_from_json};
use glide_solver::surface::{tessellate as tessellate_surface, Mesh as SolverMesh};
use glide_solver::{solve_with_clock, Clock};
use wasm_bindgen::prelude::*;

struct DateClock;

impl Clock for DateClock {
    fn now_ms(&self) -> f64 {
        js_sys::Date::now()
    }
}

fn to_js(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// Validates and solves a scene (JSON text); returns the result as JSON text, or throws an
/// Error whose message names the offending field.
#[wasm_bindgen]
pub fn solve(scene_json: &str) -> Result<String, JsError> {
    let scene = parse_scene(scene_json).map_err(to_js)?;
    let result = solve_with_clock(&scene, &DateClock).map_err(to_js)?;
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

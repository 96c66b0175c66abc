//! The `glide-result/1` document: every level's entries, iteration counts and statistics.

use crate::kinematics::Pose;
use nalgebra::{Vector2, Vector3};
use serde::ser::{SerializeMap, Serializer};
use serde::Serialize;

/// Contact point parameters of one gliding pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactParams {
    pub fixed_uv: Vector2<f64>,
    pub moving_uv: Vector2<f64>,
}

/// One subdivision level (level 0 is the input).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Level {
    /// Curve: points in space.
    pub points: Vec<Vector3<f64>>,
    /// Curve: their parameters.
    pub uv: Vec<Vector2<f64>>,
    /// Motion and glide: poses.
    pub poses: Vec<Pose>,
    /// Glide: contact parameters of each pose.
    pub contacts: Vec<ContactParams>,
    /// Optimisation steps spent at this level (glide: rotation phase, then constrained phase).
    pub iterations: Vec<usize>,
    /// Whether every optimisation at this level reached its tolerance within M steps.
    pub converged: bool,
    /// The fairness energy (sum of squared second differences) at this level.
    pub energy: f64,
    /// Solver time from the start of the solve to the end of this level, in milliseconds.
    pub time_ms: f64,
}

/// Statistics of a solve.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Stats {
    /// Solver time in milliseconds, excluding parsing and printing.
    pub time_ms: f64,
    /// Glide: max `|Psi(a) - (R Phi(b) + t)|` over the final poses.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_contact_gap: Option<f64>,
    /// Glide: max angle between `n_Psi(a)` and `-R n_Phi(b)` over the final poses.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_normal_angle: Option<f64>,
    /// Whether every level's optimisation reached the tolerance within M steps.
    pub converged: bool,
    /// Fairness energy of the final level (sum over feature points of squared second differences).
    pub energy: f64,
    /// Whether the time budget cut the solve short (the levels then stop early).
    pub budget_exceeded: bool,
    /// Things the user should know: unknown fields ignored, levels that did not converge,
    /// poses where contact could not be restored.
    pub notes: Vec<super::Note>,
}

/// The solver's answer to a scene.
#[derive(Clone, Debug, PartialEq)]
pub struct SolveResult {
    pub mode: super::Mode,
    pub closed: bool,
    pub levels: Vec<Level>,
    pub stats: Stats,
    /// Extension `baseline`: the naive interpolation the scene asked for.
    pub baseline: Option<BaselineResult>,
}

/// A baseline (scene format, "Baselines"): as many entries as the final level, in its format.
#[derive(Clone, Debug, PartialEq)]
pub struct BaselineResult {
    pub kind: crate::baseline::BaselineKind,
    /// The fairness energy of the entries, measured as `stats.energy` is.
    pub energy: f64,
    /// The entries (only their points, parameters, poses and contacts are used).
    pub entries: Level,
}

struct Arr<'a, T>(&'a [T], fn(&T) -> Vec<f64>);

impl<T> Serialize for Arr<'_, T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.0.iter().map(|x| (self.1)(x)))
    }
}

fn pose_json(p: &Pose) -> serde_json::Value {
    let q = p.rotation.quaternion();
    let t = p.translation.vector;
    serde_json::json!({ "q": [q.w, q.i, q.j, q.k], "t": [t.x, t.y, t.z] })
}

impl Level {
    /// The entries of the level (points and parameters, poses, contacts) into the map `m`.
    fn serialize_entries<M: SerializeMap>(&self, m: &mut M) -> Result<(), M::Error> {
        if !self.points.is_empty() {
            m.serialize_entry("points", &Arr(&self.points, |p| vec![p.x, p.y, p.z]))?;
            m.serialize_entry("uv", &Arr(&self.uv, |p| vec![p.x, p.y]))?;
        }
        if !self.poses.is_empty() {
            let poses: Vec<_> = self.poses.iter().map(pose_json).collect();
            m.serialize_entry("poses", &poses)?;
        }
        if !self.contacts.is_empty() {
            let c: Vec<_> = self
                .contacts
                .iter()
                .map(|c| {
                    serde_json::json!({
                        "fixed_uv": [c.fixed_uv.x, c.fixed_uv.y],
                        "moving_uv": [c.moving_uv.x, c.moving_uv.y],
                    })
                })
                .collect();
            m.serialize_entry("contacts", &c)?;
        }
        Ok(())
    }
}

impl Serialize for Level {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(None)?;
        self.serialize_entries(&mut m)?;
        m.serialize_entry("iterations", &self.iterations)?;
        m.serialize_entry("converged", &self.converged)?;
        m.serialize_entry("energy", &self.energy)?;
        m.serialize_entry("time_ms", &self.time_ms)?;
        m.end()
    }
}

impl Serialize for SolveResult {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("format", "glide-result/1")?;
        m.serialize_entry("mode", &self.mode)?;
        m.serialize_entry("closed", &self.closed)?;
        m.serialize_entry("levels", &self.levels)?;
        m.serialize_entry("stats", &self.stats)?;
        if let Some(b) = &self.baseline {
            m.serialize_entry("baseline", b)?;
        }
        m.end()
    }
}

impl Serialize for BaselineResult {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("kind", self.kind.name())?;
        m.serialize_entry("energy", &self.energy)?;
        self.entries.serialize_entries(&mut m)?;
        m.end()
    }
}

impl SolveResult {
    /// The result document as JSON text.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("results hold only finite numbers")
    }
}

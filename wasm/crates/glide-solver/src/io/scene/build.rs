//! The checks of a scene that need more than one field, or its surfaces (docs/scene-format.md,
//! "Errors"): the fields each mode needs, input counts, points inside their domains, contact
//! poses whose normals exist, feature points that determine a rotation, the CAM extensions'
//! cutter, the times' order and count, and the final level's size. The document read, the
//! scene of the data model built.

use super::doc::{
    ApproximateDoc, ContactDoc, MeshDoc, ObstacleDoc, ObstacleKind, PoseDoc, SceneDoc,
    SurfaceFields, TimesDoc, TimesWord, ToolDoc,
};
use super::error::join;
use crate::baseline::{rotations_close, BaselineError};
use crate::error::InputError;
use crate::kinematics::Pose;
use crate::motion::FeatureSet;
use crate::scene::{
    cutter_radii, level_len, Approximate, Avoid, BaselineKind, BodyMesh, Common, ContactPose,
    CurveInput, GlideInput, Input, KeyTimes, Mode, MotionInput, Note, Obstacle, Options, Scene,
    SurfaceSpec, ToolSpec, DEFAULT_CLEARANCE, DEFAULT_MAX_ITERATIONS, DEFAULT_STEPS,
    DEFAULT_STICKOUT_DIAMETERS, DEFAULT_TOLERANCE, MAX_FEATURES, MAX_INPUT_ENTRIES,
    MAX_MESH_TRIANGLES, MAX_MESH_VERTICES, MAX_OUTPUT_ENTRIES, MAX_TIME_INCREMENT_RATIO,
    MIN_CLOSED_ENTRIES, MIN_OPEN_ENTRIES,
};
use crate::surface::Surface;
use nalgebra::{Point3, Translation3, Vector2};

type R<T> = Result<T, InputError>;

/// Builds the scene of `doc`; `warnings` are what reading it noted (unknown fields).
pub(crate) fn scene(doc: SceneDoc) -> R<Scene> {
    let warnings = doc
        .unknown
        .keys()
        .map(|k| Note::UnknownField { field: k.clone() })
        .collect();
    let Some(mode) = doc.mode.map(|m| m.0) else {
        return Err(InputError::new(
            "mode",
            "missing field (one of \"curve\", \"motion\", \"glide\")",
        ));
    };
    let closed = doc.closed.unwrap_or(false);
    let steps = doc.steps.map_or(DEFAULT_STEPS, |s| s.0);
    let defaults = Options::default();
    let options = Options {
        curve_method: doc.method.map_or(defaults.curve_method, |m| m.0),
        feature_points: doc.feature_points.map_or(defaults.feature_points, |f| f.0),
        constrained_from_step: doc
            .constrained_from_step
            .map_or(defaults.constrained_from_step, |c| c.0),
        time_budget_ms: doc
            .time_budget_ms
            .map_or(defaults.time_budget_ms, |t| t.get()),
        baseline: doc.baseline.map(|b| b.0),
    };
    let obstacles = obstacles(doc.obstacles)?;
    let given = |field: &'static str, is: bool| is.then_some(field);
    let extensions = [
        given("tool", doc.tool.is_some()),
        given("units", doc.units.is_some()),
        given("avoid", doc.avoid.is_some()),
        given("body", doc.body.is_some()),
    ];
    let input = match mode {
        Mode::Curve => {
            let surface = fixed(doc.fixed)?;
            let points = required(doc.points, "points", "curve mode needs its input points")?;
            count(points.len(), closed, "points", "curve")?;
            let points = points
                .iter()
                .enumerate()
                .map(|(i, p)| surface_uv(p.0, &format!("points[{i}]"), &surface))
                .collect::<R<_>>()?;
            if !obstacles.is_empty() {
                return Err(InputError::new(
                    "obstacles",
                    "only a motion or glide scene takes obstacles",
                ));
            }
            Input::Curve(CurveInput { surface, points })
        }
        Mode::Motion => {
            let poses = required(doc.poses, "poses", "motion mode needs its input poses")?;
            count(poses.len(), closed, "poses", "motion")?;
            let poses = poses.into_iter().map(pose).collect();
            let body = doc.body.map(|b| mesh(b.mesh)).transpose()?;
            let features =
                match (doc.features, &body) {
                    (Some(f), _) => features(f)?,
                    (None, Some(_)) => Vec::new(),
                    (None, None) => return Err(InputError::new(
                        "features",
                        "missing field (motion mode needs the body's feature points, or a `body`)",
                    )),
                };
            Input::Motion(MotionInput {
                poses,
                features,
                body,
                obstacles,
            })
        }
        Mode::Glide => {
            let fixed = fixed(doc.fixed)?;
            let moving = surface(
                required(doc.moving, "moving", "glide mode needs the moving surface")?,
                "moving",
            )?;
            let contacts = required(
                doc.contacts,
                "contacts",
                "glide mode needs its key contact poses",
            )?;
            count(contacts.len(), closed, "contacts", "gliding motion")?;
            let contacts = contacts
                .into_iter()
                .enumerate()
                .map(|(i, c)| contact(c, &format!("contacts[{i}]"), &fixed, &moving))
                .collect::<R<_>>()?;
            let features = doc.features.map(features).transpose()?;
            let radii = cutter_radii(&moving);
            let tool = doc.tool.map(|t| tool(t, radii)).transpose()?;
            let units = doc.units.map(|u| u.0).unwrap_or_default();
            if doc.units.is_some() && radii.is_none() {
                return Err(not_a_cutter("units"));
            }
            let avoid = doc.avoid.map(|a| Avoid {
                clearance: a.clearance.map_or(DEFAULT_CLEARANCE, |c| c.get()),
                keys: a.keys.map(|k| k.0).unwrap_or_default(),
            });
            Input::Glide(GlideInput {
                fixed,
                moving,
                contacts,
                features,
                tool,
                units,
                avoid,
                obstacles,
            })
        }
    };
    for field in extensions.into_iter().flatten() {
        match (field, mode) {
            ("tool" | "units", Mode::Curve | Mode::Motion) => return Err(not_a_cutter(field)),
            ("avoid", Mode::Curve | Mode::Motion) => {
                return Err(InputError::new(field, "only a glide scene takes it"))
            }
            ("body", Mode::Curve | Mode::Glide) => {
                return Err(InputError::new(field, "only a motion scene takes it"))
            }
            _ => {}
        }
    }
    if let (Some(BaselineKind::Spline), Input::Motion(motion)) = (options.baseline, &input) {
        if closed && !rotations_close(&motion.poses) {
            return Err(InputError::new(
                "baseline",
                BaselineError::RotationsDoNotClose.to_string(),
            ));
        }
    }
    let n = input.len();
    let times = doc
        .times
        .map_or(Ok(KeyTimes::Uniform), |t| times(t, n, closed))?;
    let approximate = doc.approximate.map(|a| approximate(a, n)).transpose()?;
    let out = level_len(n, steps, closed);
    if out > MAX_OUTPUT_ENTRIES {
        return Err(InputError::new(
            "steps",
            format!("{steps} steps would give {out} entries at the final level, more than the limit of {MAX_OUTPUT_ENTRIES}"),
        ));
    }
    Ok(Scene {
        common: Common {
            closed,
            steps,
            max_iterations: doc.max_iterations.map_or(DEFAULT_MAX_ITERATIONS, |m| m.0),
            tolerance: doc.tolerance.map_or(DEFAULT_TOLERANCE, |t| t.get()),
            options,
            times,
            approximate,
        },
        input,
        warnings,
        name: doc.name,
        description: doc.description,
    })
}

fn required<T>(v: Option<T>, field: &str, why: &str) -> R<T> {
    v.ok_or_else(|| InputError::new(field, format!("missing field ({why})")))
}

fn not_a_cutter(field: &str) -> InputError {
    InputError::new(
        field,
        "only a glide scene whose moving surface is the `cutter` or `torus` preset takes it",
    )
}

/// The surface at field `path`, read from its JSON value.
fn surface(value: serde_json::Value, path: &str) -> R<SurfaceSpec> {
    let fields: SurfaceFields = super::read_value(&value, path)?;
    fields.kind(path)?.build(path)
}

/// The scene's `fixed` surface (curve and glide).
fn fixed(fields: Option<serde_json::Value>) -> R<SurfaceSpec> {
    surface(required(fields, "fixed", "the fixed surface")?, "fixed")
}

fn count(n: usize, closed: bool, path: &str, what: &str) -> R<()> {
    let min = if closed {
        MIN_CLOSED_ENTRIES
    } else {
        MIN_OPEN_ENTRIES
    };
    if n < min {
        let kind = if closed { "a closed" } else { "an open" };
        return Err(InputError::new(
            path,
            format!("{kind} {what} needs at least {min} entries, got {n}"),
        ));
    }
    if n > MAX_INPUT_ENTRIES {
        return Err(InputError::new(
            path,
            format!("at most {MAX_INPUT_ENTRIES} entries are accepted, got {n}"),
        ));
    }
    Ok(())
}

/// A parameter pair on `s`, checked against its domain and canonicalised.
fn surface_uv([u, w]: [f64; 2], path: &str, s: &SurfaceSpec) -> R<Vector2<f64>> {
    let uv = Vector2::new(u, w);
    let d = s.surface.domain();
    if !d.contains(uv) {
        return Err(InputError::new(
            path,
            format!(
                "({u}, {w}) is outside the domain of `{}` (u {}, v {})",
                s.preset,
                d.u.describe(),
                d.v.describe()
            ),
        ));
    }
    Ok(d.canonicalize(uv))
}

fn pose(p: PoseDoc) -> Pose {
    let [x, y, z] = p.t.0;
    Pose::from_parts(Translation3::new(x, y, z), p.q.0)
}

fn features(points: Vec<super::checked::Vector<3>>) -> R<Vec<Point3<f64>>> {
    if points.is_empty() {
        return Err(InputError::new(
            "features",
            "needs at least 3 feature points, got 0",
        ));
    }
    if points.len() > MAX_FEATURES {
        return Err(InputError::new(
            "features",
            format!(
                "at most {MAX_FEATURES} feature points are accepted, got {}",
                points.len()
            ),
        ));
    }
    let pts: Vec<_> = points.into_iter().map(|p| Point3::from(p.0)).collect();
    if !FeatureSet::uniform(&pts).determines_rotation() {
        return Err(InputError::new(
            "features",
            "the feature points lie on one line (or coincide), so they do not determine the body's rotation",
        ));
    }
    Ok(pts)
}

fn contact(c: ContactDoc, path: &str, fixed: &SurfaceSpec, moving: &SurfaceSpec) -> R<ContactPose> {
    let fixed_uv = surface_uv(c.fixed_uv.0, &format!("{path}.fixed_uv"), fixed)?;
    let moving_uv = surface_uv(c.moving_uv.0, &format!("{path}.moving_uv"), moving)?;
    for (uv, s, k) in [
        (fixed_uv, fixed, "fixed_uv"),
        (moving_uv, moving, "moving_uv"),
    ] {
        if s.surface.jet(uv).frame().is_none() {
            return Err(InputError::new(
                format!("{path}.{k}"),
                format!(
                    "`{}` has no normal at ({}, {}): the parametrisation is singular there",
                    s.preset, uv.x, uv.y
                ),
            ));
        }
    }
    Ok(ContactPose {
        fixed_uv,
        moving_uv,
        angle: c.angle.get(),
    })
}

/// The tool block of a glide whose moving surface is the cutter `radii` (docs/cam.md).
fn tool(t: ToolDoc, radii: Option<(f64, f64)>) -> R<ToolSpec> {
    let Some((big_r, r)) = radii else {
        return Err(not_a_cutter("tool"));
    };
    let d = 2.0 * (big_r + r);
    let shank_diameter = t.shank_diameter.map_or(d, |x| x.get());
    let stickout = t
        .stickout
        .map_or(DEFAULT_STICKOUT_DIAMETERS * d, |x| x.get());
    if stickout <= r {
        return Err(InputError::new(
            "tool.stickout",
            format!("must be longer than the corner radius r = {r} (the shank starts at the tool's equator), got {stickout}"),
        ));
    }
    let holder = match (t.holder_diameter, t.holder_length) {
        (None, None) => None,
        (Some(_), None) => {
            return Err(InputError::new(
                "tool.holder_length",
                "missing field (a holder needs its diameter and length)",
            ))
        }
        (None, Some(_)) => {
            return Err(InputError::new(
                "tool.holder_diameter",
                "missing field (a holder needs its diameter and length)",
            ))
        }
        (Some(dh), Some(_)) if dh.get() < shank_diameter => {
            return Err(InputError::new(
                "tool.holder_diameter",
                format!(
                    "must be at least the shank diameter {shank_diameter}, got {}",
                    dh.get()
                ),
            ))
        }
        (Some(dh), Some(lh)) => Some((dh.get(), lh.get())),
    };
    Ok(ToolSpec {
        shank_diameter,
        stickout,
        holder,
    })
}

/// The key times of `n` input entries (docs/timing.md, "Key times").
fn times(t: TimesDoc, n: usize, closed: bool) -> R<KeyTimes> {
    let given = match t {
        TimesDoc::Word(TimesWord::Uniform) => return Ok(KeyTimes::Uniform),
        TimesDoc::Word(TimesWord::Chord) => return Ok(KeyTimes::Chord),
        TimesDoc::Word(TimesWord::Centripetal) => return Ok(KeyTimes::Centripetal),
        TimesDoc::Given(t) => t,
    };
    let want = if closed { n + 1 } else { n };
    if given.len() != want {
        let why = if closed {
            format!("a closed input of {n} entries needs {want} times (the last one the time at which it is back at entry 0)")
        } else {
            format!("an input of {n} entries needs {want} times")
        };
        return Err(InputError::new(
            "times",
            format!("{why}, got {}", given.len()),
        ));
    }
    for i in 1..given.len() {
        if given[i] <= given[i - 1] {
            return Err(InputError::new(
                format!("times[{i}]"),
                format!(
                    "must be greater than times[{}] = {} (the times increase strictly), got {}",
                    i - 1,
                    given[i - 1],
                    given[i]
                ),
            ));
        }
    }
    let increments: Vec<f64> = given.windows(2).map(|w| w[1] - w[0]).collect();
    let (lo, hi) = increments
        .iter()
        .fold((f64::INFINITY, 0.0_f64), |(lo, hi), &d| {
            (lo.min(d), hi.max(d))
        });
    if hi > MAX_TIME_INCREMENT_RATIO * lo {
        return Err(InputError::new(
            "times",
            format!(
                "the largest increment {} is more than {MAX_TIME_INCREMENT_RATIO:e} times the smallest {}",
                super::checked::shown(hi),
                super::checked::shown(lo)
            ),
        ));
    }
    Ok(KeyTimes::Given(given))
}

/// The stiffness of each of `n` input entries (docs/timing.md, "Approximation").
fn approximate(a: ApproximateDoc, n: usize) -> R<Approximate> {
    let stiffness = match a {
        ApproximateDoc::All(lambda) => vec![Some(lambda); n],
        ApproximateDoc::Each(each) => {
            if each.len() != n {
                return Err(InputError::new(
                    "approximate",
                    format!("needs one entry per input entry ({n}), got {}", each.len()),
                ));
            }
            if each.iter().all(Option::is_none) {
                return Err(InputError::new(
                    "approximate",
                    "needs at least one number (null keeps an entry interpolated), got only null",
                ));
            }
            each
        }
    };
    Ok(Approximate { stiffness })
}

fn obstacles(list: Option<Vec<ObstacleDoc>>) -> R<Vec<Obstacle>> {
    list.unwrap_or_default()
        .into_iter()
        .enumerate()
        .map(|(i, o)| obstacle(o, &format!("obstacles[{i}]")))
        .collect()
}

fn obstacle(o: ObstacleDoc, path: &str) -> R<Obstacle> {
    let kind = match (o.sphere, o.cuboid) {
        (Some(s), None) => ObstacleKind::Sphere(s),
        (None, Some(b)) => ObstacleKind::Box(b),
        (Some(_), Some(_)) => {
            return Err(InputError::new(
                path,
                "has both `sphere` and `box`: an obstacle is of one kind",
            ))
        }
        (None, None) => {
            return Err(InputError::new(
                join(path, "sphere"),
                "missing field (an obstacle is a `sphere` or a `box`)",
            ))
        }
    };
    Ok(match kind {
        ObstacleKind::Sphere(s) => Obstacle::Sphere {
            center: Point3::from(s.center.0),
            radius: s.radius.get(),
        },
        ObstacleKind::Box(b) => {
            let (min, max) = (b.min.0, b.max.0);
            if let Some(k) = (0..3).find(|&k| min[k] > max[k]) {
                return Err(InputError::new(
                    format!("{path}.box.min"),
                    format!(
                        "must be at most max in every coordinate, but min[{k}] = {} > max[{k}] = {}",
                        min[k], max[k]
                    ),
                ));
            }
            Obstacle::Box {
                min: Point3::from(min),
                max: Point3::from(max),
            }
        }
    })
}

/// A body mesh (docs/cad.md, "Bodies from meshes"): its limits and its indices in range.
fn mesh(m: MeshDoc) -> R<BodyMesh> {
    let nv = m.vertices.len();
    if nv > MAX_MESH_VERTICES {
        return Err(InputError::new(
            "body.mesh.vertices",
            format!("at most {MAX_MESH_VERTICES} vertices are accepted, got {nv}"),
        ));
    }
    if m.triangles.len() > MAX_MESH_TRIANGLES {
        return Err(InputError::new(
            "body.mesh.triangles",
            format!(
                "at most {MAX_MESH_TRIANGLES} triangles are accepted, got {}",
                m.triangles.len()
            ),
        ));
    }
    if m.triangles.is_empty() {
        return Err(InputError::new(
            "body.mesh.triangles",
            "needs at least 1 triangle, got 0",
        ));
    }
    let mut triangles = Vec::with_capacity(m.triangles.len());
    for (i, t) in m.triangles.iter().enumerate() {
        if let Some(&v) = t.0.iter().find(|&&v| v >= nv) {
            return Err(InputError::new(
                format!("body.mesh.triangles[{i}]"),
                format!("vertex index {v} is out of range (the mesh has {nv} vertices)"),
            ));
        }
        triangles.push(t.0.map(|v| u32::try_from(v).expect("below the vertex limit")));
    }
    Ok(BodyMesh {
        vertices: m.vertices.into_iter().map(|v| Point3::from(v.0)).collect(),
        triangles,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{KeyRule, Units};
    use serde_json::{json, Value};

    /// The scene `example` with `extra` fields set, built (before the refusal of fields this
    /// build does not solve yet).
    fn built(example: &str, extra: Value) -> R<Scene> {
        let mut s = crate::io::example(example).unwrap();
        for (k, v) in extra.as_object().unwrap() {
            s[k] = v.clone();
        }
        scene(super::super::read_value(&s, "")?)
    }

    fn refused(example: &str, extra: Value) -> (String, String) {
        let e = built(example, extra).unwrap_err();
        (e.path, e.reason)
    }

    fn path(example: &str, extra: Value) -> String {
        refused(example, extra).0
    }

    #[test]
    fn tool_defaults_follow_the_cutter() {
        let s = built("cutter-wave", json!({"tool": {}, "units": "inch"})).unwrap();
        let Input::Glide(g) = s.input else {
            panic!("a glide scene")
        };
        let t = g.tool.unwrap();
        assert_eq!((t.shank_diameter, t.stickout, t.holder), (0.8, 3.2, None));
        assert_eq!(g.units, Units::Inch);
    }

    #[test]
    fn bad_tool_blocks_name_the_field() {
        let p = |v: Value| path("cutter-wave", v);
        assert_eq!(
            p(json!({"tool": {"shank_diameter": -1}})),
            "tool.shank_diameter"
        );
        assert_eq!(
            p(json!({"tool": {"holder_diameter": 0.5, "holder_length": 1}})),
            "tool.holder_diameter"
        );
        assert_eq!(
            p(json!({"tool": {"holder_diameter": 2}})),
            "tool.holder_length"
        );
        assert_eq!(p(json!({"tool": {"stickout": 0.05}})), "tool.stickout");
        assert_eq!(p(json!({"tool": {"stickout": 1e7}})), "tool.stickout");
        assert_eq!(p(json!({"tool": {"flutes": 2}})), "tool.flutes");
        assert_eq!(p(json!({"units": "cm"})), "units");
        assert_eq!(
            p(json!({"tool": {}, "moving": {"preset": "sphere"}})),
            "tool"
        );
        assert_eq!(path("gripper-open", json!({"units": "mm"})), "units");
    }

    #[test]
    fn key_times_are_read_and_checked() {
        let s = built("cutter-wave", json!({"times": [0, 1, 2.5, 4]})).unwrap();
        assert_eq!(s.common.times, KeyTimes::Given(vec![0.0, 1.0, 2.5, 4.0]));
        let s = built("cutter-wave", json!({"times": "chord"})).unwrap();
        assert_eq!(s.common.times, KeyTimes::Chord);
        let s = built("cutter-torus-closed", json!({"times": "uniform"})).unwrap();
        assert_eq!(s.common.times, KeyTimes::Uniform);
        let r = |v: Value| refused("cutter-wave", json!({ "times": v }));
        assert_eq!(r(json!([0, 1, 2])).0, "times");
        assert!(r(json!([0, 1, 2])).1.contains("needs 4 times, got 3"));
        assert_eq!(r(json!([0, 1, 1, 2])).0, "times[2]");
        assert_eq!(r(json!([0, 2, 1, 3])).0, "times[2]");
        assert_eq!(r(json!([0, 1, 2, 2e6])).0, "times[3]");
        assert_eq!(r(json!([0, 1, 2, "x"])).0, "times[3]");
        let (p, why) = r(json!([0, 1e-5, 1, 2]));
        assert_eq!(p, "times");
        assert!(why.contains("more than 1e4 times the smallest"), "{why}");
        assert_eq!(
            r(json!("linear")),
            (
                "times".into(),
                "must be \"uniform\", \"chord\", \"centripetal\" or an array of times, got \"linear\"".into()
            )
        );
        // A closed input: one more time, the one at which it is back at entry 0.
        let closed = |v: Value| built("cutter-torus-closed", json!({ "times": v }));
        let n = match closed(json!("uniform")).unwrap().input {
            Input::Glide(g) => g.contacts.len(),
            _ => unreachable!(),
        };
        let times: Vec<f64> = (0..=n).map(|i| i as f64).collect();
        assert!(closed(json!(times)).is_ok());
        assert_eq!(closed(json!(times[..n])).unwrap_err().path, "times");
    }

    #[test]
    fn approximation_is_read_one_stiffness_per_entry() {
        let s = built("cutter-wave", json!({"approximate": 5})).unwrap();
        assert_eq!(s.common.approximate.unwrap().stiffness, vec![Some(5.0); 4]);
        let s = built("cutter-wave", json!({"approximate": [null, 1, 0, null]})).unwrap();
        assert_eq!(
            s.common.approximate.unwrap().stiffness,
            vec![None, Some(1.0), Some(0.0), None]
        );
        let p = |v: Value| path("cutter-wave", json!({ "approximate": v }));
        assert_eq!(p(json!(0)), "approximate");
        assert_eq!(p(json!(-1)), "approximate");
        assert_eq!(p(json!(2e12)), "approximate");
        assert_eq!(p(json!([1, 2, 3])), "approximate");
        assert_eq!(p(json!([null, null, null, null])), "approximate");
        assert_eq!(p(json!([1, -1, 1, 1])), "approximate[1]");
        assert_eq!(p(json!([1, 1, 1, 2e12])), "approximate[3]");
        assert_eq!(p(json!([1, "x", 1, 1])), "approximate[1]");
        assert_eq!(p(json!("x")), "approximate");
    }

    #[test]
    fn avoidance_and_obstacles_are_read_and_checked() {
        let s = built(
            "cutter-wave",
            json!({"avoid": {"clearance": 0.2, "keys": "tilt"},
                   "obstacles": [{"sphere": {"center": [0, 0, 1], "radius": 0.5}},
                                 {"box": {"min": [0, 0, 0], "max": [1, 1, 1]}}]}),
        )
        .unwrap();
        let Input::Glide(g) = s.input else {
            panic!("a glide scene")
        };
        assert_eq!(
            g.avoid,
            Some(Avoid {
                clearance: 0.2,
                keys: KeyRule::Tilt
            })
        );
        assert_eq!(g.obstacles.len(), 2);
        let s = built("cutter-wave", json!({"avoid": {}, "obstacles": []})).unwrap();
        let Input::Glide(g) = s.input else {
            panic!("a glide scene")
        };
        assert_eq!(g.avoid, Some(Avoid::default()));
        assert!(g.obstacles.is_empty());
        let p = |v: Value| path("cutter-wave", v);
        assert_eq!(p(json!({"avoid": {"clearance": -1}})), "avoid.clearance");
        assert_eq!(p(json!({"avoid": {"keys": "bend"}})), "avoid.keys");
        assert_eq!(p(json!({"avoid": {"margin": 1}})), "avoid.margin");
        assert_eq!(path("gripper-open", json!({"avoid": {}})), "avoid");
        let ball = json!({"sphere": {"center": [0, 0, 1], "radius": 0.5}});
        let obstacles = |third: Value| json!({"obstacles": [ball, ball, third]});
        assert_eq!(
            p(obstacles(
                json!({"sphere": {"center": [0, 0, 1], "radius": 0}})
            )),
            "obstacles[2].sphere.radius"
        );
        assert_eq!(
            p(obstacles(
                json!({"sphere": {"center": [0, 0, 1], "radius": -0.5}})
            )),
            "obstacles[2].sphere.radius"
        );
        assert_eq!(
            p(obstacles(
                json!({"sphere": {"center": [0, 0], "radius": 1}})
            )),
            "obstacles[2].sphere.center"
        );
        assert_eq!(
            p(obstacles(
                json!({"box": {"min": [0, 2, 0], "max": [1, 1, 1]}})
            )),
            "obstacles[2].box.min"
        );
        assert_eq!(p(obstacles(json!({"cone": {}}))), "obstacles[2].cone");
        assert_eq!(p(obstacles(json!({}))), "obstacles[2].sphere");
        assert_eq!(
            p(obstacles(
                json!({"sphere": {"center": [0, 0, 1], "radius": 1},
                               "box": {"min": [0, 0, 0], "max": [1, 1, 1]}})
            )),
            "obstacles[2]"
        );
        assert_eq!(path("curve-wave", obstacles(ball.clone())), "obstacles");
    }

    #[test]
    fn a_body_mesh_is_read_and_checked() {
        let mesh = |vertices: Value, triangles: Value| json!({"body": {"mesh": {"vertices": vertices, "triangles": triangles}}});
        let square = json!([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]);
        let s = built(
            "gripper-open",
            mesh(square.clone(), json!([[0, 1, 2], [0, 2, 3]])),
        )
        .unwrap();
        let Input::Motion(m) = s.input else {
            panic!("a motion scene")
        };
        assert_eq!(m.body.unwrap().triangles, vec![[0, 1, 2], [0, 2, 3]]);
        // A body may replace the feature points.
        let mut scene = crate::io::example("gripper-open").unwrap();
        scene.as_object_mut().unwrap().remove("features");
        scene["body"] = mesh(square.clone(), json!([[0, 1, 2]]))["body"].clone();
        let s = super::scene(super::super::read_value(&scene, "").unwrap()).unwrap();
        let Input::Motion(m) = s.input else {
            panic!("a motion scene")
        };
        assert!(m.features.is_empty() && m.body.is_some());
        let p = |v: Value| path("gripper-open", v);
        let mut bad = vec![json!([0, 1, 2]); 6];
        bad[5] = json!([0, 1, 4]);
        assert_eq!(
            p(mesh(square.clone(), json!(bad))),
            "body.mesh.triangles[5]"
        );
        bad[5] = json!([0, 1]);
        assert_eq!(
            p(mesh(square.clone(), json!(bad))),
            "body.mesh.triangles[5]"
        );
        assert_eq!(
            p(mesh(square.clone(), json!([[0, 1, -2]]))),
            "body.mesh.triangles[0][2]"
        );
        assert_eq!(
            p(mesh(json!([[0, 0, 0], [1, 0, "x"]]), json!([[0, 1, 1]]))),
            "body.mesh.vertices[1][2]"
        );
        assert_eq!(p(mesh(square.clone(), json!([]))), "body.mesh.triangles");
        let many = vec![[0.0, 0.0, 0.0]; MAX_MESH_VERTICES + 1];
        assert_eq!(
            p(mesh(json!(many), json!([[0, 1, 2]]))),
            "body.mesh.vertices"
        );
        let many = vec![[0, 1, 2]; MAX_MESH_TRIANGLES + 1];
        assert_eq!(p(mesh(square.clone(), json!(many))), "body.mesh.triangles");
        assert_eq!(
            p(json!({"body": {"mesh": {"vertices": square}, "colour": 1}})),
            "body.colour"
        );
        assert_eq!(
            path("cutter-wave", mesh(json!([[0, 0, 0]]), json!([[0, 0, 0]]))),
            "body"
        );
    }

    #[test]
    fn avoidance_combines_with_tilted_keys_obstacles_times_and_approximation() {
        let ball = json!([{"sphere": {"center": [0, 0, 1], "radius": 0.5}}]);
        let approximate = json!(1);
        let fine = |example: &str, v: Value| {
            let mut s = crate::io::example(example).unwrap();
            for (k, x) in v.as_object().unwrap() {
                s[k] = x.clone();
            }
            crate::io::scene_from_value(&s)
        };
        assert!(fine("cutter-wave", json!({"times": "uniform", "obstacles": []})).is_ok());
        assert!(fine("gripper-open", json!({"obstacles": []})).is_ok());
        assert!(fine("cutter-wave", json!({"avoid": {}, "obstacles": ball})).is_ok());
        assert!(fine("gripper-open", json!({"obstacles": ball})).is_ok());
        assert!(fine("cutter-wave", json!({"avoid": {}, "times": "chord"})).is_ok());
        assert!(fine("cutter-wave", json!({"times": "chord"})).is_ok());
        assert!(fine("cutter-wave", json!({"approximate": approximate})).is_ok());
        assert!(fine("cutter-wave", json!({"avoid": {"keys": "tilt"}})).is_ok());
        assert!(fine(
            "cutter-wave",
            json!({"avoid": {}, "approximate": approximate})
        )
        .is_ok());
        assert!(fine(
            "gripper-open",
            json!({"obstacles": ball, "approximate": approximate})
        )
        .is_ok());
        assert!(fine(
            "cutter-wave",
            json!({"obstacles": ball, "approximate": approximate})
        )
        .is_ok());
        let body = json!({"mesh": {"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                                   "triangles": [[0, 1, 2]]}});
        assert!(fine("gripper-open", json!({ "body": body })).is_ok());
    }
}

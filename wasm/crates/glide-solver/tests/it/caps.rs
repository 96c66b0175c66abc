//! Every number of a scene is capped (docs/scene-format.md, "Numbers"): each numeric field of
//! the scene format, old and new, set to 1e7, -1e7, 1e-300 and a string, is refused naming that
//! field, or accepted where the value is legal. The fields come from scenes that hold every
//! field; that they do is checked against the scene types generated from the solver's document
//! types (`web/src/scene/types.ts`), so a new field fails here until it is listed.

use glide_solver::io::{example, scene_from_value};
use serde_json::{json, Value};
use std::collections::{BTreeMap, BTreeSet};

/// Scenes that together hold every field of the scene format.
fn full_scenes() -> Vec<Value> {
    let mut glide = example("cutter-wave").unwrap();
    glide["tolerance"] = json!(1e-12);
    glide["constrained_from_step"] = json!(2);
    glide["time_budget_ms"] = json!(5000);
    glide["features"] = json!([[0.1, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.1]]);
    glide["tool"] = json!({"shank_diameter": 0.8, "stickout": 3.0,
                           "holder_diameter": 2.0, "holder_length": 1.0});
    glide["units"] = json!("mm");
    glide["moving"]["params"] = json!({"R": 0.3, "r": 0.1});
    glide["moving"]["scale"] = json!(1.0);
    glide["fixed"]["params"] = json!({"a": 0.3, "k": 1.2});
    glide["baseline"] = json!("linear");
    glide["feature_points"] = json!("given");
    glide["times"] = json!([0.0, 1.0, 2.0, 3.0]);
    glide["approximate"] = json!([null, 1.0, 1.0, null]);
    glide["avoid"] = json!({"clearance": 0.1, "keys": "keep"});
    glide["obstacles"] = json!([
        {"sphere": {"center": [0.0, 0.0, 2.0], "radius": 0.5}},
        {"box": {"min": [1.0, 1.0, 1.0], "max": [2.0, 2.0, 2.0]}}
    ]);
    let mut motion = example("gripper-open").unwrap();
    motion["approximate"] = json!(10.0);
    motion["obstacles"] = json!([{"sphere": {"center": [0.0, 0.0, 2.0], "radius": 0.5}}]);
    motion["body"] = json!({"mesh": {"vertices": [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
                                     "triangles": [[0, 1, 2]]}});
    let mut curve = example("curve-wave").unwrap();
    curve["method"] = json!("tangential");
    let mut nurbs = example("cutter-blade-flank").unwrap();
    let control = nurbs["fixed"]["bspline"]["control"]
        .as_array()
        .unwrap()
        .clone();
    nurbs["fixed"]["bspline"]["weights"] = control
        .iter()
        .map(|row| vec![1.0; row.as_array().unwrap().len()])
        .collect();
    let mut formula = example("cutter-saddle-bump").unwrap();
    formula["fixed"]["periodic"] = json!([false, false]);
    formula["fixed"]["scale"] = json!(2.0);
    nurbs["fixed"]["scale"] = json!(0.5);
    vec![glide, motion, curve, formula, nurbs]
}

/// What setting a field to a value must give.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Expect {
    /// Refused, naming the field itself.
    Field,
    /// Refused, naming the field's object or array at this depth above it (1: its parent).
    Up(usize),
    /// Refused, naming this other field (a check across fields).
    At(&'static str),
    /// Accepted (or refused only because the build does not solve that field yet).
    Legal,
}

use Expect::{At, Field, Legal, Up};

/// Each numeric field (indices as `[]`) and what 1e7, -1e7, 1e-300 and a string give there.
const FIELDS: &[(&str, [Expect; 4])] = &[
    ("steps", [Field, Field, Field, Field]),
    ("max_iterations", [Field, Field, Field, Field]),
    ("tolerance", [Field, Field, Legal, Field]),
    ("constrained_from_step", [Field, Field, Field, Field]),
    ("time_budget_ms", [Field, Field, Legal, Field]),
    // A scale of 1e-300 leaves no normal at the first contact (singular, as for `r`).
    (
        "fixed.scale",
        [Field, Field, At("contacts[0].fixed_uv"), Field],
    ),
    (
        "moving.scale",
        [Field, Field, At("contacts[0].moving_uv"), Field],
    ),
    ("fixed.params.a", [Field, Field, Legal, Field]),
    ("fixed.params.k", [Field, Field, Legal, Field]),
    ("fixed.params.h", [Field, Field, Legal, Field]),
    ("fixed.params.s", [Field, Field, Legal, Field]),
    ("fixed.params.w", [Field, Field, Legal, Field]),
    (
        "moving.params.R",
        [Field, Field, At("moving.params.r"), Field],
    ),
    (
        "moving.params.r",
        [Field, Field, At("contacts[0].moving_uv"), Field],
    ),
    (
        "fixed.u[]",
        [Field, Field, At("contacts[0].fixed_uv"), Field],
    ),
    (
        "fixed.v[]",
        [Field, Field, At("contacts[0].fixed_uv"), Field],
    ),
    ("fixed.bspline.degree[]", [Field, Field, Field, Field]),
    ("fixed.bspline.knots_u[]", [Field, Field, Up(1), Field]),
    ("fixed.bspline.knots_v[]", [Field, Field, Up(1), Field]),
    ("fixed.bspline.control[][][]", [Field, Field, Legal, Field]),
    (
        "fixed.bspline.weights[][]",
        [Field, Field, At("fixed.bspline.control"), Field],
    ),
    ("points[][]", [Field, Field, Legal, Field]),
    ("poses[].q[]", [Field, Field, Up(1), Field]),
    ("poses[].t[]", [Field, Field, Legal, Field]),
    ("features[][]", [Field, Field, Legal, Field]),
    ("contacts[].fixed_uv[]", [Field, Field, Legal, Field]),
    ("contacts[].moving_uv[]", [Field, Field, Legal, Field]),
    ("contacts[].angle", [Field, Field, Legal, Field]),
    ("tool.shank_diameter", [Field, Field, Legal, Field]),
    ("tool.stickout", [Field, Field, Field, Field]),
    ("tool.holder_diameter", [Field, Field, Field, Field]),
    ("tool.holder_length", [Field, Field, Legal, Field]),
    ("times[]", [Field, Field, Legal, Field]),
    ("approximate", [Legal, Field, Legal, Field]),
    ("approximate[]", [Legal, Field, Legal, Field]),
    ("avoid.clearance", [Field, Field, Legal, Field]),
    ("obstacles[].sphere.center[]", [Field, Field, Legal, Field]),
    ("obstacles[].sphere.radius", [Field, Field, Legal, Field]),
    ("obstacles[].box.min[]", [Field, Field, Legal, Field]),
    (
        "obstacles[].box.max[]",
        [Field, Field, At("obstacles[1].box.min"), Field],
    ),
    ("body.mesh.vertices[][]", [Field, Field, Legal, Field]),
    ("body.mesh.triangles[][]", [Up(1), Field, Field, Field]),
];

/// The object types of the generated scene types that scenes hold, and where.
const OBJECTS: &[(&str, &str)] = &[
    ("SceneJson", ""),
    ("PoseJson", "poses[]"),
    ("ContactPoseJson", "contacts[]"),
    ("ToolJson", "tool"),
    ("AvoidJson", "avoid"),
    ("SphereJson", "obstacles[].sphere"),
    ("BoxJson", "obstacles[].box"),
    ("BodyJson", "body"),
    ("MeshJson", "body.mesh"),
    ("PresetSurfaceJson", "moving"),
    ("FormulaSurfaceJson", "fixed"),
    ("BSplineSurfaceJson", "fixed"),
    ("BSplineJson", "fixed.bspline"),
];

/// The object types of the generated file that are not parts of a scene.
const NOT_IN_SCENES: &[&str] = &[
    "ResultJson",
    "LevelJson",
    "ContactJson",
    "StatsJson",
    "AvoidStatsJson",
    "MovedPoseJson",
    "ProblemJson",
    "BaselineJson",
    "DomainJson",
    "ParamRangeJson",
];

/// `path` with indices as `[]`.
fn normalised(path: &[Key]) -> String {
    let mut out = String::new();
    for k in path {
        match k {
            Key::Index(_) => out.push_str("[]"),
            Key::Name(n) if out.is_empty() => out.push_str(n),
            Key::Name(n) => {
                out.push('.');
                out.push_str(n);
            }
        }
    }
    out
}

#[derive(Clone, Debug, PartialEq)]
enum Key {
    Name(String),
    Index(usize),
}

/// `path` as a scene's messages write it.
fn written(path: &[Key]) -> String {
    let mut out = String::new();
    for k in path {
        match k {
            Key::Index(i) => {
                out.push('[');
                out.push_str(&i.to_string());
                out.push(']');
            }
            Key::Name(n) if out.is_empty() => out.push_str(n),
            Key::Name(n) => {
                out.push('.');
                out.push_str(n);
            }
        }
    }
    out
}

/// Every key path of `v`, the first entry of each array only; numeric leaves flagged.
fn walk(v: &Value, path: &mut Vec<Key>, out: &mut Vec<(Vec<Key>, bool)>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                path.push(Key::Name(k.clone()));
                out.push((path.clone(), x.is_number()));
                walk(x, path, out);
                path.pop();
            }
        }
        Value::Array(a) => {
            // `approximate` and `obstacles` hold entries of different kinds: every one.
            let all =
                matches!(path.last(), Some(Key::Name(n)) if n == "obstacles" || n == "approximate");
            for (i, x) in a.iter().enumerate().take(if all { a.len() } else { 1 }) {
                path.push(Key::Index(i));
                out.push((path.clone(), x.is_number()));
                walk(x, path, out);
                path.pop();
            }
        }
        _ => {}
    }
}

fn set(v: &mut Value, path: &[Key], x: Value) {
    let mut t = v;
    for k in path {
        t = match k {
            Key::Name(n) => &mut t[n.as_str()],
            Key::Index(i) => &mut t[*i],
        };
    }
    *t = x;
}

/// The object types of `web/src/scene/types.ts` and their fields.
fn generated_objects() -> BTreeMap<String, Vec<String>> {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../web/src/scene/types.ts"
    );
    let text = std::fs::read_to_string(path).unwrap();
    let mut out = BTreeMap::new();
    let mut current: Option<(String, Vec<String>)> = None;
    for line in text.lines() {
        if let Some(rest) = line.strip_prefix("export type ") {
            if let Some(name) = rest.strip_suffix(" = {") {
                current = Some((name.to_string(), Vec::new()));
            }
        } else if line == "};" {
            if let Some((name, fields)) = current.take() {
                out.insert(name, fields);
            }
        } else if let (Some((_, fields)), Some(field)) = (
            current.as_mut(),
            line.strip_prefix("  ")
                .and_then(|l| l.split([':', '?']).next()),
        ) {
            if !field.starts_with(['/', '*', ' ']) && !field.is_empty() {
                fields.push(field.to_string());
            }
        }
    }
    out
}

#[test]
fn the_full_scenes_hold_every_field_of_the_scene_types() {
    let mut keys = BTreeSet::new();
    for s in full_scenes() {
        assert!(
            scene_from_value(&s).is_ok(),
            "a full scene is valid: {:?}",
            scene_from_value(&s).err()
        );
        let mut found = Vec::new();
        walk(&s, &mut Vec::new(), &mut found);
        keys.extend(found.iter().map(|(p, _)| normalised(p)));
    }
    let objects = generated_objects();
    assert!(
        objects.contains_key("SceneJson"),
        "read the generated types"
    );
    for (name, fields) in &objects {
        if NOT_IN_SCENES.contains(&name.as_str()) {
            continue;
        }
        let Some((_, at)) = OBJECTS.iter().find(|(n, _)| n == name) else {
            panic!("the generated type {name} is not placed in OBJECTS (or NOT_IN_SCENES)");
        };
        for f in fields {
            if f == "preset" && *name != "PresetSurfaceJson" {
                continue;
            }
            let key = if at.is_empty() {
                f.clone()
            } else {
                format!("{at}.{f}")
            };
            assert!(
                keys.contains(&key),
                "no full scene has `{key}` ({name}.{f})"
            );
        }
    }
}

#[test]
fn the_field_list_is_every_numeric_field_of_the_full_scenes() {
    let mut numeric = BTreeSet::new();
    for s in full_scenes() {
        let mut found = Vec::new();
        walk(&s, &mut Vec::new(), &mut found);
        numeric.extend(found.iter().filter(|f| f.1).map(|(p, _)| normalised(p)));
    }
    let listed: BTreeSet<String> = FIELDS.iter().map(|f| f.0.to_string()).collect();
    assert_eq!(numeric, listed);
}

#[test]
fn every_numeric_field_is_capped() {
    let values = [json!(1e7), json!(-1e7), json!(1e-300), json!("a string")];
    let mut wrong = Vec::new();
    for s in full_scenes() {
        let mut found = Vec::new();
        walk(&s, &mut Vec::new(), &mut found);
        for (path, _) in found.into_iter().filter(|f| f.1) {
            let field = normalised(&path);
            let expect = FIELDS.iter().find(|f| f.0 == field).unwrap().1;
            for (x, want) in values.iter().zip(expect) {
                let mut scene = s.clone();
                set(&mut scene, &path, x.clone());
                let got = scene_from_value(&scene);
                let ok = match (&got, want) {
                    (Ok(_), Legal) => true,
                    (Err(_), Legal) => false,
                    (Err(e), Field) => e.path == written(&path),
                    (Err(e), Up(n)) => e.path == written(&path[..path.len() - n]),
                    (Err(e), At(p)) => e.path == p,
                    (Ok(_), _) => false,
                };
                if !ok {
                    wrong.push(format!(
                        "{} = {x}: want {want:?}, got {got:?}",
                        written(&path)
                    ));
                }
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// The failure that asked for this test: a stickout of 1e7 was accepted (and then ran past
/// its time budget); every number above 1e6 is refused.
#[test]
fn tool_stickout_1e7_is_refused_naming_the_field() {
    let mut scene = example("cutter-wave").unwrap();
    scene["tool"] = json!({"stickout": 1e7});
    let e = scene_from_value(&scene).unwrap_err();
    assert_eq!(
        e.to_string(),
        "tool.stickout: must be at most 1e6, got 10000000"
    );
}

/// A scene document over [`MAX_SCENE_BYTES`] is refused before it is parsed (a valid scene
/// padded with spaces past the limit), naming the document and the limit.
#[test]
fn a_scene_over_the_size_limit_is_refused_before_it_is_parsed() {
    use glide_solver::scene::MAX_SCENE_BYTES;
    let mut text = glide_solver::io::example("cutter-wave")
        .unwrap()
        .to_string();
    glide_solver::io::parse_scene(&text).expect("the scene itself is valid");
    text.push_str(&" ".repeat(MAX_SCENE_BYTES + 1 - text.len()));
    let e = glide_solver::io::parse_scene(&text).unwrap_err();
    assert_eq!(e.path, "(document)");
    assert_eq!(
        e.reason,
        format!(
            "the document has {} bytes, more than the limit of {MAX_SCENE_BYTES}",
            MAX_SCENE_BYTES + 1
        )
    );
}

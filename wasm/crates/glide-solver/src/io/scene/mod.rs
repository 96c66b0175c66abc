//! Reading a `glide-scene/1` document into the data model (docs/scene-format.md): serde reads
//! the document into its types ([`doc`]), each value checked as it is read and every refusal
//! carrying its field's path (`serde_path_to_error`); then the checks that need several fields
//! or the surfaces build the scene ([`build`]).

mod build;
mod checked;
pub(crate) mod doc;
mod error;
mod surface;

pub use checked::{MAX_STIFFNESS, UNIT_QUATERNION_TOLERANCE};

use crate::error::InputError;
use crate::scene::{Scene, SurfaceSpec, MAX_SCENE_BYTES};
use doc::{SceneDoc, SurfaceFields};
use serde::de::DeserializeOwned;

/// Reads a `T` from `text`, refusals at the field `root` (empty: the document itself). The text
/// is read as JSON first, so that malformed JSON (a number beyond the range of a double, too)
/// is refused before anything else, wherever it is.
fn read_text<T: DeserializeOwned>(text: &str, root: &str) -> Result<T, InputError> {
    let mut de = serde_json::Deserializer::from_str(text);
    let value: serde_json::Value = serde_path_to_error::deserialize(&mut de)
        .map_err(|e| error::input_error(&e, Some(text), root))?;
    de.end().map_err(|e| error::malformed(&e, root))?;
    read_value(&value, root)
}

/// Reads a `T` from `value`, refusals at the field `root`.
fn read_value<T: DeserializeOwned>(value: &serde_json::Value, root: &str) -> Result<T, InputError> {
    serde_path_to_error::deserialize(value).map_err(|e| error::input_error(&e, None, root))
}

fn scene_from_doc(doc: SceneDoc) -> Result<Scene, InputError> {
    let scene = build::scene(doc)?;
    // Chord-like key times come from the input entries' distances: a scene whose distances
    // give none (coincident entries, increments too unequal) is refused here, not at its solve.
    crate::solve::scene_timing(&scene)?;
    Ok(scene)
}

/// Parses and validates a scene from JSON text; a text over [`MAX_SCENE_BYTES`] is refused
/// before it is parsed.
pub fn parse_scene(text: &str) -> Result<Scene, InputError> {
    if text.len() > MAX_SCENE_BYTES {
        return Err(too_large(text.len()));
    }
    scene_from_doc(read_text(text, "")?)
}

/// The refusal of a scene document of `bytes` bytes, over [`MAX_SCENE_BYTES`].
pub fn too_large(bytes: usize) -> InputError {
    InputError::new(
        "(document)",
        format!("the document has {bytes} bytes, more than the limit of {MAX_SCENE_BYTES}"),
    )
}

/// Validates an already parsed JSON value as a scene.
pub fn scene_from_value(value: &serde_json::Value) -> Result<Scene, InputError> {
    scene_from_doc(read_value(value, "")?)
}

/// Parses and validates one surface (a SURFACE object as JSON) given alone; errors name the
/// field below `surface`.
pub fn surface_from_json(text: &str) -> Result<SurfaceSpec, InputError> {
    surface_from_json_at(text, "surface")
}

/// [`surface_from_json`] for the surface at field `path` of a scene (`fixed`, `moving`): errors
/// name the field below `path`, as in a scene.
pub fn surface_from_json_at(text: &str, path: &str) -> Result<SurfaceSpec, InputError> {
    let fields: SurfaceFields = read_text(text, path)?;
    fields.kind(path)?.build(path)
}

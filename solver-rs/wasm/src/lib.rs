//! The WebAssembly bindings of `tsuru-core`: the only crate that knows
//! wasm-bindgen.
//!
//! JavaScript sees one class, `Paper`, that owns a [`Folding`] (the sheet,
//! the open gesture, the settling since the last change), with its methods
//! in one `impl` block per core module (this crate's files mirror the
//! core's), each a one-line delegate; results are typed structs with
//! getters; operations cross as bytes (a log in the share link's binary
//! format, see `tsuru_core::operation`); errors are JS `Error`s with a
//! `reason` field (a short stable code) besides the message. Vertices,
//! edges and faces are plain numeric handles; bulk data leaves as flat
//! typed arrays with the strides written on each method. The typed
//! TypeScript face of all this is web/solver/paper.ts.

use glam::{DVec2, DVec3};
use tsuru_core::recording::{Folding, OperationError};
use wasm_bindgen::prelude::*;

mod hinges;
mod model;
mod recording;
mod settle;
mod sheet;
mod split;
mod springs;

pub use hinges::Hinges;
pub use recording::{Commit, Replay};
pub use settle::SettleReport;
pub use sheet::{RotationAxis, SolveReport};

#[wasm_bindgen(js_name = Paper)]
#[derive(Default)]
pub struct PaperHandle {
    folding: Folding,
}

#[wasm_bindgen]
extern "C" {
    /// JavaScript's own `Error`, to throw with a `reason` field.
    #[wasm_bindgen(js_name = Error)]
    type ErrorObject;
    #[wasm_bindgen(constructor, js_class = "Error")]
    fn new(message: &str) -> ErrorObject;
    #[wasm_bindgen(method, setter = reason)]
    fn set_reason(this: &ErrorObject, reason: &str);
    #[wasm_bindgen(method, setter = step)]
    fn set_step(this: &ErrorObject, step: u32);
}

/// An `Error` with a `reason`.
pub(crate) fn fail(reason: &str, message: &str) -> JsValue {
    let error = ErrorObject::new(message);
    error.set_reason(reason);
    error.into()
}

pub(crate) fn operation_error(e: OperationError) -> JsValue {
    fail(e.reason, &e.message)
}

pub(crate) fn step_error(reason: &str, message: &str, step: usize) -> JsValue {
    let error = ErrorObject::new(message);
    error.set_reason(reason);
    error.set_step(step as u32);
    error.into()
}

/// Stride 4 (x0, y0, x1, y1) to segments, parsed in this one place.
pub(crate) fn segments_of(flat: &[f64]) -> Vec<[DVec2; 2]> {
    flat.chunks_exact(4).map(|s| [DVec2::new(s[0], s[1]), DVec2::new(s[2], s[3])]).collect()
}

/// Stride 3 (x, y, z), as three.js reads it.
pub(crate) fn positions_f32(points: &[DVec3]) -> Vec<f32> {
    points.iter().flat_map(|p| [p.x as f32, p.y as f32, p.z as f32]).collect()
}

pub(crate) fn vec3(p: &[f64]) -> Result<DVec3, JsValue> {
    match *p {
        [x, y, z] => Ok(DVec3::new(x, y, z)),
        _ => Err(fail("not-a-point", "a point is three numbers")),
    }
}

/// The constants Rust owns, for the page and the scripts.
#[wasm_bindgen]
pub struct Limits;

#[wasm_bindgen]
impl Limits {
    /// An empty face slot in `edgeFaces()` (a boundary edge has one face).
    #[wasm_bindgen(getter = NO_FACE)]
    pub fn no_face() -> u32 {
        tsuru_core::model::NO_FACE
    }
    /// A replay that would make more faces stops with an error.
    #[wasm_bindgen(getter = MAX_FACES)]
    pub fn max_faces() -> u32 {
        tsuru_core::settle::MAX_FACES as u32
    }
    /// Most segments a crease pattern from a file may have.
    #[wasm_bindgen(getter = MAX_PATTERN_SEGMENTS)]
    pub fn max_pattern_segments() -> u32 {
        tsuru_core::import::MAX_SEGMENTS as u32
    }
    /// The step fold angles are read and recorded to (degrees).
    #[wasm_bindgen(getter = ANGLE_STEP_DEGREES)]
    pub fn angle_step_degrees() -> f64 {
        1.0 / tsuru_core::operation::ANGLE_STEPS_PER_DEGREE
    }
    /// How far (crease-pattern units) a point may lie from a crease segment and be on it.
    #[wasm_bindgen(getter = SEGMENT_TOLERANCE)]
    pub fn segment_tolerance() -> f64 {
        tsuru_core::kinematics::SEGMENT_TOLERANCE
    }
    /// The log's grid: crease-pattern coordinates are kept in steps of 1/GRID.
    #[wasm_bindgen(getter = GRID)]
    pub fn grid() -> f64 {
        tsuru_core::operation::GRID
    }
    /// Squash factors are kept in steps of 1/FACTOR_STEPS.
    #[wasm_bindgen(getter = FACTOR_STEPS)]
    pub fn factor_steps() -> f64 {
        tsuru_core::operation::FACTOR_STEPS
    }
    /// Most operations, and most crease segments, a log may hold.
    #[wasm_bindgen(getter = MAX_OPERATIONS)]
    pub fn max_operations() -> u32 {
        tsuru_core::operation::MAX_OPERATIONS as u32
    }
    #[wasm_bindgen(getter = MAX_SEGMENTS)]
    pub fn max_segments() -> u32 {
        tsuru_core::operation::MAX_SEGMENTS as u32
    }
}

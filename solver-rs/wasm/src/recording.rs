//! Recorded operations (`tsuru_core::recording`, `operation`, `settle`'s
//! replay): gestures committed as the log records them, operations in and
//! out as bytes (a log in the share link's binary format).

use glam::DVec2;
use wasm_bindgen::prelude::*;

use crate::split::{orthographic, perspective};
use crate::{fail, operation_error, step_error, vec3, PaperHandle};
use tsuru_core::operation::{encode_operation, read_log, read_operation_bytes, DecodeError, Operation};
use tsuru_core::recording::{Folding, Gesture};
use tsuru_core::settle::MAX_FACES;

fn decode_error(e: DecodeError) -> JsValue {
    fail(e.reason(), &e.to_string())
}

fn operation_of(bytes: &[u8]) -> Result<Operation, JsValue> {
    read_operation_bytes(bytes).map_err(decode_error)
}

/// Collapses planned for a press: operation k (a log of one) lands the
/// press at `landings[3k..3k+3]`.
#[wasm_bindgen]
pub struct CollapsePlans {
    operations: Vec<Vec<u8>>,
    landings: Vec<f64>,
}

#[wasm_bindgen]
impl CollapsePlans {
    #[wasm_bindgen(getter)]
    pub fn count(&self) -> u32 {
        self.operations.len() as u32
    }
    pub fn operation(&self, k: u32) -> Vec<u8> {
        self.operations.get(k as usize).cloned().unwrap_or_default()
    }
    #[wasm_bindgen(getter)]
    pub fn landings(&self) -> Vec<f64> {
        self.landings.clone()
    }
}

/// A committed gesture.
#[wasm_bindgen]
pub struct Commit {
    faces_split: u32,
    recorded: Option<Vec<u8>>,
}

#[wasm_bindgen]
impl Commit {
    /// Faces split by a fold line, 0 otherwise.
    #[wasm_bindgen(getter, js_name = facesSplit)]
    pub fn faces_split(&self) -> u32 {
        self.faces_split
    }
    /// What the log records, as a log of one operation; undefined when
    /// nothing changed (a fold line that cut nothing).
    #[wasm_bindgen(getter)]
    pub fn recorded(&self) -> Option<Vec<u8>> {
        self.recorded.clone()
    }
}

impl PaperHandle {
    fn commit(&mut self, gesture: &Gesture) -> Result<Commit, JsValue> {
        let commit = self.folding.commit(gesture).map_err(operation_error)?;
        Ok(Commit { faces_split: commit.faces_split, recorded: commit.recorded.as_ref().map(encode_operation) })
    }
}

#[wasm_bindgen(js_class = Paper)]
impl PaperHandle {
    /// Commits a fold line seen in perspective (see `splitPerspective`):
    /// recorded on the live paper, the paper back to its state before, the
    /// recorded operation applied — what a replay gives.
    #[wasm_bindgen(js_name = commitPerspective)]
    /// `sense`: none or 0 a plain crease, 1 a valley and −1 a mountain
    /// precrease, as the viewer sees it.
    pub fn commit_perspective(&mut self, eye: &[f64], ray_a: &[f64], ray_b: &[f64], sense: Option<i8>) -> Result<Commit, JsValue> {
        self.commit(&Gesture::fold_line(perspective(eye, ray_a, ray_b)?, sense.unwrap_or(0)))
    }

    /// The same with an orthographic camera.
    #[wasm_bindgen(js_name = commitOrthographic)]
    pub fn commit_orthographic(&mut self, a: &[f64], b: &[f64], view: &[f64], sense: Option<i8>) -> Result<Commit, JsValue> {
        self.commit(&Gesture::fold_line(orthographic(a, b, view)?, sense.unwrap_or(0)))
    }

    /// Commits a whole fold of `face` about its crease `edge` by `angle`
    /// (radians, right-handed about the edge's first → second vertex).
    #[wasm_bindgen(js_name = commitRotate)]
    pub fn commit_rotate(&mut self, face: u32, edge: u32, angle: f64) -> Result<Commit, JsValue> {
        self.commit(&Gesture::Rotate { face, edge, angle })
    }

    /// Commits a squash: every vertex towards the plane through `point`
    /// perpendicular to `direction` by `factor` of its distance (1 = flat).
    #[wasm_bindgen(js_name = commitSquash)]
    pub fn commit_squash(&mut self, direction: &[f64], point: &[f64], factor: f64) -> Result<Commit, JsValue> {
        self.commit(&Gesture::Squash { direction: vec3(direction)?, point: vec3(point)?, factor })
    }

    /// Commits an operation the engine planned (a compound fold, see
    /// `planReverseFold`), as it is: a log of one operation's bytes.
    #[wasm_bindgen(js_name = commitOperation)]
    pub fn commit_operation(&mut self, operation: &[u8]) -> Result<Commit, JsValue> {
        self.commit(&Gesture::Recorded(operation_of(operation)?))
    }

    /// Plans the collapses of the sheet's precreases that move the point
    /// `press` (world) of face `face`: each a recorded collapse to preview
    /// with `collapseFrame` and commit with `commitOperation`, with where it
    /// lands the press.
    #[wasm_bindgen(js_name = planCollapses)]
    pub fn plan_collapses(&self, face: u32, press: &[f64]) -> Result<CollapsePlans, JsValue> {
        let plans = self.folding.plan_collapses(face, vec3(press)?);
        Ok(CollapsePlans {
            operations: plans.iter().map(|(op, _)| encode_operation(op)).collect(),
            landings: plans.iter().flat_map(|(_, p)| [p.x, p.y, p.z]).collect(),
        })
    }

    /// Plans a reverse fold of the tip of face `face`'s flap beyond the line
    /// of its hinge crease `edge` (inside, or `outside`): the operation's
    /// bytes, to preview with `collapseFrame` and commit with `commitOperation`.
    #[wasm_bindgen(js_name = planReverseFold)]
    pub fn plan_reverse_fold(&self, face: u32, edge: u32, outside: bool) -> Result<Vec<u8>, JsValue> {
        Ok(encode_operation(&self.folding.plan_reverse_fold(face, edge, outside).map_err(operation_error)?))
    }

    /// Plans a compound fold (kind 0: a petal fold, 1: an open sink, 2: a squash fold, 3: a rabbit ear) turning
    /// face `face` over its crease `edge`, flat, the paper round it folding
    /// as little as it must: the operation's bytes, to preview with
    /// `collapseFrame` and commit with `commitOperation`.
    #[wasm_bindgen(js_name = planCompoundFold)]
    pub fn plan_compound_fold(&self, kind: u32, face: u32, edge: u32) -> Result<Vec<u8>, JsValue> {
        let kind = tsuru_core::operation::CompoundKind::from_code(u64::from(kind)).ok_or_else(|| JsValue::from_str("unknown compound fold"))?;
        Ok(encode_operation(&self.folding.plan_compound_fold(kind, face, edge).map_err(operation_error)?))
    }

    /// Commits, as one fold line of the log, the creases a petal fold
    /// pressed on face `face` at the world point `point` takes first when
    /// its flap has none of its own (the kite lines and the line across
    /// their ends, through every layer); nothing (0 faces split, nothing
    /// recorded) when it has.
    #[wasm_bindgen(js_name = commitPetalLines)]
    pub fn commit_petal_lines(&mut self, face: u32, point: &[f64]) -> Result<Commit, JsValue> {
        match self.folding.petal_lines(face, vec3(point)?) {
            Some(gesture) => self.commit(&gesture),
            None => Ok(Commit { faces_split: 0, recorded: None }),
        }
    }

    /// Commits, as one fold line of the log, the creases a squash fold of
    /// face `face`'s flap over the line of its crease `edge`, pressed at the
    /// world point `point`, takes first when the flap has none (the lines
    /// halving the angle between its spine and its hinge, through its own
    /// layers); nothing (0 faces split, nothing recorded) when it has.
    #[wasm_bindgen(js_name = commitSquashLines)]
    pub fn commit_squash_lines(&mut self, face: u32, edge: u32, point: &[f64]) -> Result<Commit, JsValue> {
        match self.folding.squash_lines(face, edge, vec3(point)?) {
            Some(gesture) => self.commit(&gesture),
            None => Ok(Commit { faces_split: 0, recorded: None }),
        }
    }

    /// Commits, as one fold line of the log, the creases a rabbit ear
    /// pressed on face `face` at the world point `point` and dragged towards
    /// the world point `towards` takes first when its triangle has none (the
    /// ear's spine on to the base and the lines halving the angles at the
    /// base's ends, through every layer); nothing when it has; refused when
    /// the triangle's sides beside the ear differ.
    #[wasm_bindgen(js_name = commitRabbitEarLines)]
    pub fn commit_rabbit_ear_lines(&mut self, face: u32, point: &[f64], towards: &[f64]) -> Result<Commit, JsValue> {
        match self.folding.rabbit_ear_lines(face, vec3(point)?, vec3(towards)?).map_err(operation_error)? {
            Some(gesture) => self.commit(&gesture),
            None => Ok(Commit { faces_split: 0, recorded: None }),
        }
    }

    /// Commits turning the model over (half a turn about the vertical line through its middle).
    #[wasm_bindgen(js_name = commitTurnOver)]
    pub fn commit_turn_over(&mut self) -> Result<Commit, JsValue> {
        self.commit(&Gesture::TurnOver)
    }

    /// Commits a collapse: every crease on crease-pattern segment k (stride
    /// 4) driven to `angles[k]` (radians, positive valley), the face at the
    /// crease-pattern point `face` ([u, v]) staying still.
    #[wasm_bindgen(js_name = commitCollapse)]
    pub fn commit_collapse(&mut self, face: &[f64], segments: &[f64], angles: &[f64]) -> Result<Commit, JsValue> {
        let [u, v] = *face else { return Err(fail("not-a-point", "a crease-pattern point is two numbers")) };
        if segments.len() != 4 * angles.len() {
            return Err(fail("bad-segments", "one angle per segment (x0, y0, x1, y1)"));
        }
        self.commit(&Gesture::Collapse { face: DVec2::new(u, v), segments: crate::segments_of(segments), angles: angles.to_vec() })
    }

    /// Ends the rotation gesture and commits it; returns the recorded fold.
    #[wasm_bindgen(js_name = endRotation)]
    pub fn end_rotation(&mut self) -> Result<Vec<u8>, JsValue> {
        Ok(encode_operation(&self.folding.end_rotation().map_err(operation_error)?))
    }

    /// The fold `commitRotate` would record, without making it.
    #[wasm_bindgen(js_name = recordFold)]
    pub fn record_fold(&self, face: u32, edge: u32, angle: f64) -> Result<Vec<u8>, JsValue> {
        Ok(encode_operation(&self.folding.record_fold(face, edge, angle).map_err(operation_error)?))
    }

    /// Opens a rotation gesture for a recorded fold (to animate it with
    /// `setRotation`); returns the angle it turns by, in that sense.
    #[wasm_bindgen(js_name = beginFold)]
    pub fn begin_fold(&mut self, operation: &[u8]) -> Result<f64, JsValue> {
        self.folding.begin_fold(&operation_of(operation)?).map_err(operation_error)
    }

    /// Positions (stride 3) `t` (0–1) of the way through a recorded
    /// collapse, without making it: a frame of its animation.
    #[wasm_bindgen(js_name = collapseFrame)]
    pub fn collapse_frame(&mut self, operation: &[u8], t: f64) -> Result<Vec<f32>, JsValue> {
        Ok(crate::positions_f32(&self.folding.collapse_frame(&operation_of(operation)?, t).map_err(operation_error)?))
    }

    /// Every face's layer once the planned reverse or compound fold (its
    /// bytes) is made, to draw its preview at past half of its way; undefined
    /// when it cannot be made.
    #[wasm_bindgen(js_name = previewLayers)]
    pub fn preview_layers(&mut self, operation: &[u8]) -> Result<Option<Vec<i32>>, JsValue> {
        Ok(self.folding.preview_layers(&operation_of(operation)?))
    }

    /// Applies a recorded operation (a log of one) to the live paper, not
    /// settled afterwards; returns the faces split (a fold line), the faces
    /// (a crease pattern) or 0.
    pub fn apply(&mut self, operation: &[u8]) -> Result<u32, JsValue> {
        Ok(self.folding.apply(&operation_of(operation)?).map_err(operation_error)?.faces_split)
    }

    /// The unit square creased along a crease pattern (stride 4, the sheet
    /// being [0,1]²), unfolded; throws ('crease-pattern') when it cannot be made.
    #[wasm_bindgen(js_name = fromCreasePattern)]
    pub fn from_crease_pattern(segments: &[f64]) -> Result<PaperHandle, JsValue> {
        let paper = tsuru_core::import::paper_from_crease_pattern(&crate::segments_of(segments))
            .map_err(|e| fail("crease-pattern", &e.to_string()))?;
        Ok(PaperHandle { folding: Folding::new(tsuru_core::Sheet::new(paper)) })
    }

    /// A whole log replayed from a fresh sheet (as `Replay` does).
    pub fn replay(log: &[u8], max_faces: Option<u32>) -> Result<PaperHandle, JsValue> {
        let mut replay = Replay::new(log, max_faces)?;
        while replay.step()? {}
        Ok(PaperHandle { folding: Folding::new(replay.replay.into_sheet()) })
    }
}

/// A log replayed one step at a time from a fresh sheet: the state after
/// every step, progress on the way.
#[wasm_bindgen]
pub struct Replay {
    replay: tsuru_core::settle::Replay,
}

#[wasm_bindgen]
impl Replay {
    /// From a log's bytes; a replay that would make more than `maxFaces`
    /// faces (default `Limits.MAX_FACES`) stops with an error.
    #[wasm_bindgen(constructor)]
    pub fn new(log: &[u8], max_faces: Option<u32>) -> Result<Replay, JsValue> {
        let ops = read_log(log).map_err(decode_error)?;
        Ok(Replay { replay: tsuru_core::settle::Replay::new(ops, max_faces.map_or(MAX_FACES, |n| n as usize)) })
    }

    /// Makes the next step and settles; false when none is left. Throws an
    /// Error with `reason` and `step` (its index) when a step cannot be made.
    pub fn step(&mut self) -> Result<bool, JsValue> {
        self.replay.step().map_err(|e| step_error(e.reason, &e.message, e.step))
    }

    /// The state now (the fresh settled sheet before the first step).
    pub fn snapshot(&self) -> Vec<u8> {
        tsuru_core::snapshot::encode(&self.replay.sheet().paper)
    }

    /// Steps made.
    #[wasm_bindgen(getter)]
    pub fn done(&self) -> u32 {
        self.replay.done() as u32
    }

    /// Steps in the log.
    #[wasm_bindgen(getter)]
    pub fn total(&self) -> u32 {
        self.replay.len() as u32
    }
}


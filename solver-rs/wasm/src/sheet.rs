//! What the UI drives (`tsuru_core::sheet`): the axis rule, the rotation
//! gesture, a whole fold at once, relaxing.

use wasm_bindgen::prelude::*;

use crate::{operation_error, PaperHandle};

/// What a relaxation did.
#[wasm_bindgen]
#[derive(Clone, Copy)]
pub struct SolveReport {
    report: tsuru_core::SolveReport,
}

#[wasm_bindgen]
impl SolveReport {
    #[wasm_bindgen(getter)]
    pub fn iterations(&self) -> u32 {
        self.report.iterations
    }
    /// The largest relative spring error of the positions reached.
    #[wasm_bindgen(getter, js_name = maxError)]
    pub fn max_error(&self) -> f64 {
        self.report.max_error
    }
    /// Converged to the tolerance.
    #[wasm_bindgen(getter)]
    pub fn settled(&self) -> bool {
        self.report.settled
    }
}

impl From<tsuru_core::SolveReport> for SolveReport {
    fn from(report: tsuru_core::SolveReport) -> Self {
        SolveReport { report }
    }
}

/// The rotation in progress: a point on its axis, the axis's unit direction
/// (from the edge's first vertex to its second), and the angle.
#[wasm_bindgen]
pub struct RotationAxis {
    origin: glam::DVec3,
    direction: glam::DVec3,
    angle: f64,
}

#[wasm_bindgen]
impl RotationAxis {
    /// [x, y, z].
    #[wasm_bindgen(getter)]
    pub fn origin(&self) -> Vec<f64> {
        self.origin.to_array().to_vec()
    }
    /// [x, y, z], unit length.
    #[wasm_bindgen(getter)]
    pub fn direction(&self) -> Vec<f64> {
        self.direction.to_array().to_vec()
    }
    /// Radians, right-handed about `direction`, relative to the pose at `beginRotation`.
    #[wasm_bindgen(getter)]
    pub fn angle(&self) -> f64 {
        self.angle
    }
}

#[wasm_bindgen(js_class = Paper)]
impl PaperHandle {
    /// The axis rule: the crease of `face` opposite the world point pressed
    /// on it, seen from the face's centre; -1 if the face has no crease.
    #[wasm_bindgen(js_name = axisFor)]
    pub fn axis_for(&self, face: u32, x: f64, y: f64, z: f64) -> i32 {
        self.folding.sheet.axis_for(face, glam::DVec3::new(x, y, z)).map_or(-1, |e| e as i32)
    }

    /// The axis rule with the press in crease-pattern coordinates.
    #[wasm_bindgen(js_name = axisForCreasePattern)]
    pub fn axis_for_cp(&self, face: u32, u: f64, v: f64) -> i32 {
        self.folding.sheet.axis_for_cp(face, glam::DVec2::new(u, v)).map_or(-1, |e| e as i32)
    }

    /// Opens a rotation gesture of `face` about its crease `edge` (settling
    /// what still settles first); throws if it is not one.
    #[wasm_bindgen(js_name = beginRotation)]
    pub fn begin_rotation(&mut self, face: u32, edge: u32) -> Result<(), JsValue> {
        self.folding.begin_rotation(face, edge).map_err(operation_error)
    }

    /// The angle (radians, right-handed about the axis from the edge's first
    /// vertex to its second) relative to the pose at `beginRotation`.
    /// True when the faces' layers changed with it (past a quarter turn the
    /// turning faces are drawn at the layers they land on).
    #[wasm_bindgen(js_name = setRotation)]
    pub fn set_rotation(&mut self, angle: f64) -> Result<bool, JsValue> {
        self.folding.set_rotation(angle).map_err(operation_error)
    }

    /// Whether the rotation in progress has stopped against paper in its
    /// way (a flap turned by hand does not pass through what stays).
    #[wasm_bindgen(js_name = rotationStopped)]
    pub fn rotation_stopped(&self) -> bool {
        self.folding.sheet.rotation_contact().is_some()
    }

    /// The rotation in progress, or undefined.
    #[wasm_bindgen(js_name = rotationAxis)]
    pub fn rotation_axis(&self) -> Option<RotationAxis> {
        self.folding.sheet.rotation_axis().map(|(origin, direction, angle)| RotationAxis { origin, direction, angle })
    }

    /// Drops the rotation gesture: the paper as it was before it. Whether one was open.
    #[wasm_bindgen(js_name = cancelRotation)]
    pub fn cancel_rotation(&mut self) -> Result<bool, JsValue> {
        self.folding.cancel_rotation().map_err(operation_error)
    }

    /// A whole fold at once, live and not recorded: increments of at most
    /// `maxStep` radians, each relaxed.
    #[wasm_bindgen(js_name = rotateFace)]
    pub fn rotate_face(&mut self, face: u32, edge: u32, angle: f64, max_step: f64) -> Result<SolveReport, JsValue> {
        Ok(self.folding.sheet.rotate_face(face, edge, angle, max_step).map_err(|e| operation_error(e.into()))?.into())
    }

    /// +1 when a positive `setRotation` angle of `face` about `edge` first
    /// moves its crease-pattern point `at` ([u, v]) towards `towards`
    /// ([x, y, z]), −1 otherwise.
    #[wasm_bindgen(js_name = turnSense)]
    pub fn turn_sense(&self, face: u32, edge: u32, at: &[f64], towards: &[f64]) -> Result<f64, JsValue> {
        let [u, v] = *at else { return Err(crate::fail("not-a-point", "a crease-pattern point is two numbers")) };
        self.folding.sheet.turn_sense(face, edge, glam::DVec2::new(u, v), crate::vec3(towards)?).map_err(|e| operation_error(e.into()))
    }

    /// The fold angle (±π) that turns `moving` across its crease `edge` by a
    /// half turn so that it first moves towards `towards` ([x, y, z]): a
    /// collapse's target; undefined when `edge` is no crease of `moving`.
    #[wasm_bindgen(js_name = halfTurnTowards)]
    pub fn half_turn_towards(&self, edge: u32, moving: u32, towards: &[f64]) -> Result<Option<f64>, JsValue> {
        Ok(tsuru_core::kinematics::half_turn_towards(&self.folding.sheet.paper, edge, moving, crate::vec3(towards)?))
    }

    /// [from, to]: `edge` as it runs in `face`'s counter-clockwise loop (the
    /// face on its left), the rule every fold-angle sign follows; empty when
    /// it is not an edge of the face.
    #[wasm_bindgen(js_name = edgeInLoop)]
    pub fn edge_in_loop(&self, face: u32, edge: u32) -> Vec<u32> {
        self.folding.sheet.paper.edge_in_loop(face, edge).map_or_else(Vec::new, |(from, to)| vec![from, to])
    }

    /// Relaxes within a budget of iterations to a tolerance (both required).
    pub fn relax(&mut self, max_iterations: u32, tolerance: f64) -> SolveReport {
        self.folding.sheet.relax(max_iterations, tolerance).into()
    }
}

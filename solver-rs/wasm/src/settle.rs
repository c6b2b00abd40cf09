//! Settling (`tsuru_core::settle`): the calls between operations, counted
//! from the last change, that the worker slices in time.

use wasm_bindgen::prelude::*;

use crate::PaperHandle;

/// How far settling has got since the last change.
#[wasm_bindgen]
#[derive(Clone, Copy)]
pub struct SettleReport {
    report: tsuru_core::settle::SettleReport,
}

#[wasm_bindgen]
impl SettleReport {
    /// Solver iterations since the last change.
    #[wasm_bindgen(getter)]
    pub fn iterations(&self) -> u32 {
        self.report.iterations
    }
    /// Converged.
    #[wasm_bindgen(getter)]
    pub fn settled(&self) -> bool {
        self.report.settled
    }
    /// Out of calls without converging (at rest all the same: a replay stops there too).
    #[wasm_bindgen(getter)]
    pub fn stuck(&self) -> bool {
        self.report.stuck
    }
    /// Settled or stuck: nothing more to do until the next change.
    #[wasm_bindgen(getter, js_name = atRest)]
    pub fn at_rest(&self) -> bool {
        self.report.at_rest()
    }
    /// The largest relative spring error now.
    #[wasm_bindgen(getter, js_name = maxError)]
    pub fn max_error(&self) -> f64 {
        self.report.max_error
    }
}

#[wasm_bindgen(js_class = Paper)]
impl PaperHandle {
    /// One call into the solver (none when at rest).
    #[wasm_bindgen(js_name = settleStep)]
    pub fn settle_step(&mut self) -> SettleReport {
        SettleReport { report: self.folding.settle_step() }
    }

    /// Settles until at rest, at once.
    #[wasm_bindgen(js_name = settleFinish)]
    pub fn settle_finish(&mut self) -> SettleReport {
        SettleReport { report: self.folding.settle_finish() }
    }

    /// Settles in one go as a replay does between steps; whether it converged.
    #[wasm_bindgen(js_name = settleFully)]
    pub fn settle_fully(&mut self) -> bool {
        tsuru_core::settle::settle_fully(&mut self.folding.sheet, &tsuru_core::settle::SETTLE)
    }

    /// Whether a rotation gesture is open (its states are no restore points).
    #[wasm_bindgen(getter, js_name = gestureOpen)]
    pub fn gesture_open(&self) -> bool {
        self.folding.gesture_open()
    }
}

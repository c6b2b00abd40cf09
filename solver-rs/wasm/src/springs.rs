//! The spring network (`tsuru_core::springs`).

use wasm_bindgen::prelude::*;

use crate::PaperHandle;

#[wasm_bindgen(js_class = Paper)]
impl PaperHandle {
    #[wasm_bindgen(js_name = springCount)]
    pub fn spring_count(&self) -> u32 {
        self.folding.sheet.network().len() as u32
    }

    /// Stride 2: the two vertices of every spring (all vertex pairs of each
    /// face, each pair once).
    pub fn springs(&self) -> Vec<u32> {
        self.folding.sheet.network().ends.iter().flatten().copied().collect()
    }

    /// One per spring, in `springs()` order: rest lengths (world units).
    #[wasm_bindgen(js_name = springRestLengths)]
    pub fn spring_rest_lengths(&self) -> Vec<f64> {
        self.folding.sheet.network().rest.clone()
    }

    /// The largest relative spring error now.
    #[wasm_bindgen(js_name = maxSpringError)]
    pub fn max_spring_error(&self) -> f64 {
        self.folding.sheet.max_spring_error()
    }

    /// Whether `beginRotation` moves the flap hinged with the face rigidly
    /// along (default true); false leaves all of it to the springs, as in
    /// the paper (benchmarks compare the two).
    #[wasm_bindgen(js_name = setPredictFlap)]
    pub fn set_predict_flap(&mut self, on: bool) {
        self.folding.sheet.def.predict_flap = on;
    }
}

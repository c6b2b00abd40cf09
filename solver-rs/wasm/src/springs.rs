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

    /// A measurement for `npm run bench` (issue 13): `rounds` passes of the
    /// solver's innermost loop over this paper's springs (`ceiling` false),
    /// or of the same arithmetic as a plain scalar loop (`ceiling` true):
    /// see `tsuru_core::springs::spring_products_probe`. Time two calls.
    #[wasm_bindgen(js_name = springLoopProbe)]
    pub fn spring_loop_probe(&self, rounds: u32, ceiling: bool) -> f64 {
        let sheet = &self.folding.sheet;
        tsuru_core::springs::spring_products_probe(sheet.network(), &sheet.paper.pos, rounds.min(100_000), ceiling)
    }

    /// Whether `beginRotation` moves the flap hinged with the face rigidly
    /// along (default true); false leaves all of it to the springs, as in
    /// the paper (benchmarks compare the two).
    #[wasm_bindgen(js_name = setPredictFlap)]
    pub fn set_predict_flap(&mut self, on: bool) {
        self.folding.sheet.def.predict_flap = on;
    }
}

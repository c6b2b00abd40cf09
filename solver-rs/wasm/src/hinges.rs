//! Hinges (`tsuru_core::hinges`): the lines a pressed face can turn about,
//! the faces that turn with it, and the rotation gesture of a flap.

use tsuru_core::hinges::Layers;
use wasm_bindgen::prelude::*;

use crate::{fail, operation_error, vec3, PaperHandle};

/// The hinges of a pressed face, as flat arrays: hinge k has the crease
/// `edges[k]` and the line's ends `ends[6k..6k+6]` (x, y, z twice); the
/// faces a turn about it takes are asked for the hinge chosen
/// (`movingFaces`). `preferred` is the hinge of the paper's axis rule (the
/// line of the crease opposite the press), or −1.
#[wasm_bindgen]
pub struct Hinges {
    edges: Vec<u32>,
    ends: Vec<f64>,
    preferred: i32,
}

#[wasm_bindgen]
impl Hinges {
    #[wasm_bindgen(getter)]
    pub fn edges(&self) -> Vec<u32> {
        self.edges.clone()
    }
    #[wasm_bindgen(getter)]
    pub fn ends(&self) -> Vec<f64> {
        self.ends.clone()
    }
    #[wasm_bindgen(getter)]
    pub fn preferred(&self) -> i32 {
        self.preferred
    }
}

fn layers_of(code: u32) -> Result<Layers, JsValue> {
    Layers::from_code(u64::from(code)).ok_or_else(|| fail("invalid", "layers are 0 (lifted), 1 (the flap alone) or 2 (all)"))
}

#[wasm_bindgen(js_class = Paper)]
impl PaperHandle {
    /// Every line of creases face `face` can turn about, pressed at the world
    /// point `press`; with `own`, the lines of its own creases (for a
    /// compound fold), whatever the paper round it.
    pub fn hinges(&self, face: u32, press: &[f64], own: bool) -> Result<Hinges, JsValue> {
        let (hinges, preferred) = self.folding.hinges(face, vec3(press)?, own);
        let preferred = preferred.map_or(-1, |k| k as i32);
        let mut out = Hinges { edges: Vec::new(), ends: Vec::new(), preferred };
        for hinge in &hinges {
            let (a, b) = hinge.line.ends();
            out.edges.push(hinge.edge);
            out.ends.extend([a.x, a.y, a.z, b.x, b.y, b.z]);
        }
        Ok(out)
    }

    /// The faces (sorted) that turn with face `face` about the line of its
    /// hinge crease `edge`: `layers` 0 lifted, 1 the flap alone, 2 all;
    /// `upward` folding towards the viewer. Throws with reason 'held' when a
    /// layer in the way is joined to paper that does not turn.
    #[wasm_bindgen(js_name = movingFaces)]
    pub fn moving_faces(&self, face: u32, edge: u32, layers: u32, upward: bool) -> Result<Vec<u32>, JsValue> {
        self.folding.moving_faces(face, edge, layers_of(layers)?, upward).map_err(operation_error)
    }

    /// Opens the rotation gesture of those faces about the line of `edge`
    /// (then `setRotation`, `endRotation`: committed as a hinge fold).
    #[wasm_bindgen(js_name = beginHingeRotation)]
    pub fn begin_hinge_rotation(&mut self, face: u32, edge: u32, layers: u32, upward: bool) -> Result<(), JsValue> {
        self.folding.begin_hinge_rotation(face, edge, layers_of(layers)?, upward).map_err(operation_error)
    }
}

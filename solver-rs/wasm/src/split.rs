//! Creasing through every layer (`tsuru_core::split`): a fold line seen
//! through a perspective or an orthographic camera.

use wasm_bindgen::prelude::*;

use crate::{vec3, PaperHandle};
use tsuru_core::split::{preview_cuts, Wedge};

/// The wedge of a perspective camera: the eye and the directions of the rays through the line's two ends.
pub(crate) fn perspective(eye: &[f64], ray_a: &[f64], ray_b: &[f64]) -> Result<Wedge, JsValue> {
    Ok(Wedge::Perspective { eye: vec3(eye)?, ray_a: vec3(ray_a)?, ray_b: vec3(ray_b)? })
}

/// The wedge of an orthographic camera: the line's two ends (on any plane facing the camera) and the view direction.
pub(crate) fn orthographic(a: &[f64], b: &[f64], view: &[f64]) -> Result<Wedge, JsValue> {
    Ok(Wedge::Orthographic { a: vec3(a)?, b: vec3(b)?, view: vec3(view)? })
}

#[wasm_bindgen(js_class = Paper)]
impl PaperHandle {
    /// Creases every layer under a fold line seen with an orthographic
    /// camera (the line's ends and the view direction), live (not recorded:
    /// `commitOrthographic` records). Returns the faces split (0: the line
    /// crossed no face edge to edge).
    #[wasm_bindgen(js_name = splitOrthographic)]
    pub fn split_orthographic(&mut self, a: &[f64], b: &[f64], view: &[f64]) -> Result<u32, JsValue> {
        self.folding.crease(&orthographic(a, b, view)?).map_err(crate::operation_error)
    }

    /// Stride 4: x0, y0, x1, y1 — the crease-pattern segments that
    /// a fold line seen in perspective would crease (`commitPerspective`),
    /// without creasing.
    #[wasm_bindgen(js_name = previewPerspective)]
    pub fn preview_perspective(&self, eye: &[f64], ray_a: &[f64], ray_b: &[f64]) -> Result<Vec<f32>, JsValue> {
        Ok(self.preview(&perspective(eye, ray_a, ray_b)?))
    }

    /// The same for a line seen with an orthographic camera (`splitOrthographic`).
    #[wasm_bindgen(js_name = previewOrthographic)]
    pub fn preview_orthographic(&self, a: &[f64], b: &[f64], view: &[f64]) -> Result<Vec<f32>, JsValue> {
        Ok(self.preview(&orthographic(a, b, view)?))
    }

    /// Creases along crease-pattern segments (stride 4: x0, y0, x1, y1),
    /// each cutting the face that holds its midpoint. Returns the faces split.
    #[wasm_bindgen(js_name = splitCreasePattern)]
    pub fn split_crease_pattern(&mut self, segments: &[f64]) -> Result<u32, JsValue> {
        self.folding.crease_along(&crate::segments_of(segments)).map_err(crate::operation_error)
    }
}

impl PaperHandle {
    fn preview(&self, wedge: &Wedge) -> Vec<f32> {
        preview_cuts(&self.folding.sheet.paper, wedge).into_iter().flat_map(|[p, q]| [p.x as f32, p.y as f32, q.x as f32, q.y as f32]).collect()
    }
}

//! The model as flat typed arrays (`tsuru_core::model`), one delegate each.

use wasm_bindgen::prelude::*;

use crate::PaperHandle;
use tsuru_core::layers::face_orders;

#[wasm_bindgen(js_class = Paper)]
impl PaperHandle {
    /// The unit square [0,1]² at z = 0, front side facing +z.
    #[wasm_bindgen(constructor)]
    pub fn new() -> PaperHandle {
        PaperHandle::default()
    }

    /// Restores a model exactly from `snapshot()` bytes; throws ('bad-snapshot') on bad bytes.
    #[wasm_bindgen(js_name = fromSnapshot)]
    pub fn from_snapshot(bytes: &[u8]) -> Result<PaperHandle, JsValue> {
        Ok(PaperHandle { folding: tsuru_core::recording::Folding::from_snapshot(bytes).map_err(crate::operation_error)? })
    }

    /// The model as bytes (positions as f64: restoring is bit-identical).
    pub fn snapshot(&self) -> Vec<u8> {
        tsuru_core::snapshot::encode(&self.folding.sheet.paper)
    }

    #[wasm_bindgen(js_name = faceCount)]
    pub fn face_count(&self) -> u32 {
        self.folding.sheet.paper.faces.len() as u32
    }

    #[wasm_bindgen(js_name = vertexCount)]
    pub fn vertex_count(&self) -> u32 {
        self.folding.sheet.paper.vertex_count() as u32
    }

    #[wasm_bindgen(js_name = edgeCount)]
    pub fn edge_count(&self) -> u32 {
        self.folding.sheet.paper.edges.len() as u32
    }

    #[wasm_bindgen(js_name = creaseCount)]
    pub fn crease_count(&self) -> u32 {
        self.folding.sheet.paper.crease_count() as u32
    }

    /// Stride 3: x, y, z of each vertex, in handle order.
    pub fn positions(&self) -> Vec<f32> {
        crate::positions_f32(&self.folding.sheet.paper.pos)
    }

    /// Stride 3, f64: the exact positions (for determinism checks and hashes).
    #[wasm_bindgen(js_name = positionsF64)]
    pub fn positions_f64(&self) -> Vec<f64> {
        self.folding.sheet.paper.pos.iter().flat_map(|p| [p.x, p.y, p.z]).collect()
    }

    /// Stride 2: x, y of each vertex on the unfolded sheet.
    #[wasm_bindgen(js_name = creasePatternPositions)]
    pub fn crease_pattern_positions(&self) -> Vec<f32> {
        self.folding.sheet.paper.cp.iter().flat_map(|p| [p.x as f32, p.y as f32]).collect()
    }

    /// Stride 2, f64: the exact crease-pattern positions.
    #[wasm_bindgen(js_name = creasePatternPositionsF64)]
    pub fn crease_pattern_positions_f64(&self) -> Vec<f64> {
        self.folding.sheet.paper.cp.iter().flat_map(|p| [p.x, p.y]).collect()
    }

    /// Stride 4: a, b, c, face — a fan over each convex face, counter-clockwise
    /// seen from the front, so (b − a) × (c − a) is the front normal.
    pub fn triangles(&self) -> Vec<u32> {
        self.folding.sheet.paper.triangles()
    }

    /// Stride 3: a, b, kind — kind 0 boundary, 1 flat (creased only),
    /// 2 mountain, 3 valley.
    pub fn edges(&self) -> Vec<u32> {
        self.folding.sheet.paper.edges.iter().flat_map(|e| [e.a, e.b, e.assignment().code()]).collect()
    }

    /// One per edge: the sense a crease was made with (1 valley, −1
    /// mountain, seen from the paper's front; 0 none or a boundary edge).
    #[wasm_bindgen(js_name = edgeSenses)]
    pub fn edge_senses(&self) -> Vec<i8> {
        self.folding.sheet.paper.edges.iter().map(|e| e.sense).collect()
    }

    /// Stride 2: the two faces of each edge (`Limits.NO_FACE` = none).
    #[wasm_bindgen(js_name = edgeFaces)]
    pub fn edge_faces(&self) -> Vec<u32> {
        self.folding.sheet.paper.edges.iter().flat_map(|e| e.faces).collect()
    }

    /// One per edge: the signed fold angle in degrees, positive valley,
    /// negative mountain, 0 for boundary edges.
    #[wasm_bindgen(js_name = foldAngles)]
    pub fn fold_angles(&self) -> Vec<f32> {
        self.folding.sheet.paper.edges.iter().map(|e| e.fold_angle.to_degrees() as f32).collect()
    }

    /// Variable stride: [n, v0 … v(n−1), n, …], each loop counter-clockwise
    /// in the crease pattern.
    #[wasm_bindgen(js_name = faceVertices)]
    pub fn face_vertices(&self) -> Vec<u32> {
        self.folding.sheet.paper.face_vertex_list()
    }

    /// Stride 3: each face's unit front normal from its current positions
    /// (Newell's method; zero for a degenerate face).
    #[wasm_bindgen(js_name = faceNormals)]
    pub fn face_normals(&self) -> Vec<f32> {
        let paper = &self.folding.sheet.paper;
        crate::positions_f32(&paper.face_normals_at(&paper.pos))
    }

    /// Stride 3: each face's unit front normal were the vertices at
    /// `positions` (stride 3, one per vertex handle, as `positions()` gives
    /// them): the normals of a frame shown but not made (`collapseFrame`).
    #[wasm_bindgen(js_name = faceNormalsOf)]
    pub fn face_normals_of(&self, positions: &[f32]) -> Result<Vec<f32>, JsValue> {
        let paper = &self.folding.sheet.paper;
        if positions.len() != paper.pos.len() * 3 {
            return Err(crate::fail("bad-positions", "faceNormalsOf: positions need three numbers per vertex"));
        }
        let points: Vec<_> = positions.chunks_exact(3).map(|p| glam::DVec3::new(p[0].into(), p[1].into(), p[2].into())).collect();
        Ok(crate::positions_f32(&paper.face_normals_at(&points)))
    }

    /// One per face: the stacking offset in layer units along the face's own
    /// front normal; draw face f displaced by ε · layer[f] · frontNormal[f].
    #[wasm_bindgen(js_name = faceLayers)]
    pub fn face_layers(&self) -> Vec<i32> {
        self.folding.sheet.paper.faces.iter().map(|f| f.layer).collect()
    }

    /// Stride 3: FOLD `faceOrders` [f, g, s] for every pair of stacked faces.
    #[wasm_bindgen(js_name = faceOrders)]
    pub fn face_orders(&self) -> Vec<i32> {
        face_orders(&self.folding.sheet.paper).into_iter().flatten().collect()
    }

    /// The face containing a crease-pattern point, or -1.
    #[wasm_bindgen(js_name = faceAt)]
    pub fn face_at(&self, u: f64, v: f64) -> i32 {
        self.folding.sheet.paper.face_at_point(u, v).map_or(-1, |f| f as i32)
    }

    /// The edge of `face` whose crease-pattern segment passes through the
    /// point (u, v), or -1: how a recorded fold finds its axis again.
    #[wasm_bindgen(js_name = edgeAt)]
    pub fn edge_at(&self, face: u32, u: f64, v: f64) -> i32 {
        self.folding.sheet.paper.edge_of_face_at_cp(face, glam::DVec2::new(u, v)).map_or(-1, |e| e as i32)
    }

    /// [u, v]: the crease-pattern point of a world point on `face` (empty: no such face).
    #[wasm_bindgen(js_name = creasePatternPointOf)]
    pub fn crease_pattern_point_of(&self, face: u32, x: f64, y: f64, z: f64) -> Vec<f64> {
        self.folding.sheet.paper.checked_cp_of_world(face, glam::DVec3::new(x, y, z)).map_or_else(Vec::new, |p| vec![p.x, p.y])
    }

    /// Whether the crease-pattern point [u, v] lies on the segment
    /// [x0, y0, x1, y1]: the one such predicate, with the solver's tolerance.
    #[wasm_bindgen(js_name = onSegment)]
    pub fn on_segment(point: &[f64], segment: &[f64]) -> bool {
        match (point, segment) {
            (&[u, v], &[x0, y0, x1, y1]) => {
                tsuru_core::model::on_segment(glam::DVec2::new(u, v), glam::DVec2::new(x0, y0), glam::DVec2::new(x1, y1))
            }
            _ => false,
        }
    }

    /// Panics inside the WASM module, for tests of the worker's crash
    /// recovery: with panic = "abort" this traps, as a real bug would.
    #[doc(hidden)]
    #[wasm_bindgen(js_name = panicForTesting)]
    pub fn panic_for_testing(&self) {
        panic!("panicForTesting");
    }
}

//! The paper model of the paper's section 3 (Fig. 3): vertices, edges, faces.
//!
//! Every vertex has two positions: where it is now in 3D (`pos`, drifting with
//! the springs) and where it lies on the unfolded sheet (`cp`, the
//! crease-pattern position, exact). The sheet is the unit square in
//! crease-pattern coordinates and world units are the same units, so rest
//! lengths are crease-pattern distances.
//!
//! Handles are plain indices into append-only arrays: a vertex, edge or face
//! handle keeps naming the same thing for the life of a model. Splitting a
//! face keeps its handle for one half and appends the other; splitting an
//! edge keeps its handle for the half that starts at its first vertex.

use glam::{DVec2, DVec3};

pub type VertexId = u32;
pub type EdgeId = u32;
pub type FaceId = u32;

/// Marks an empty face slot of an edge (a boundary edge has one face).
pub const NO_FACE: FaceId = u32::MAX;

/// Lengths below this (world units = crease-pattern units) count as zero:
/// intersections closer than this to a vertex reuse the vertex, and no edge is
/// ever made shorter than this.
pub const LENGTH_TOLERANCE: f64 = 1e-6;

/// How far (crease-pattern units) a point may lie from a crease-pattern
/// segment and count as on it: recorded points and segments are quantised
/// to 2⁻²⁰ (about 1e-6), far below this, and distinct creases of a model lie
/// far further apart.
pub const SEGMENT_TOLERANCE: f64 = 1e-5;

/// The distance from `p` to the segment a–b.
pub fn distance_to_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let d = b - a;
    let t = if d.length_squared() > 0.0 { ((p - a).dot(d) / d.length_squared()).clamp(0.0, 1.0) } else { 0.0 };
    p.distance(a + d * t)
}

/// The one "point on a crease segment" predicate.
pub fn on_segment(p: DVec2, a: DVec2, b: DVec2) -> bool {
    distance_to_segment(p, a, b) <= SEGMENT_TOLERANCE
}

/// Fold angles with a magnitude below this (radians) read as "flat": creased
/// but not folded. Above the spring noise of a settled model (~1e-5 rad).
pub const FLAT_ANGLE: f64 = 0.5 * std::f64::consts::PI / 180.0;

/// A crease folded at least this far (radians) keeps the sense of the fold
/// once unfolded, as paper does: a right angle.
pub const FOLD_REMEMBERED: f64 = 0.5 * std::f64::consts::PI;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Assignment {
    Boundary,
    /// Creased, not folded.
    Flat,
    Mountain,
    Valley,
}

impl Assignment {
    /// The code that crosses the WASM boundary (`edges()` stride 3).
    pub fn code(self) -> u32 {
        match self {
            Assignment::Boundary => 0,
            Assignment::Flat => 1,
            Assignment::Mountain => 2,
            Assignment::Valley => 3,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Edge {
    pub a: VertexId,
    pub b: VertexId,
    /// The faces using this edge; `faces[1] == NO_FACE` for a boundary edge.
    pub faces: [FaceId; 2],
    /// Rest length, from the crease-pattern positions.
    pub rest: f64,
    /// Signed fold angle in radians: positive valley, negative mountain, in
    /// [-π, π]. Kept between updates so that a flat fold (±π, where the
    /// dihedral alone is ambiguous) keeps the side it was folded to.
    pub fold_angle: f64,
    /// The sense the crease was made with, as paper is precreased (folded
    /// and unfolded): +1 valley, −1 mountain (seen from the paper's front),
    /// 0 a crease made without one. Kept whatever the crease's angle now.
    pub sense: i8,
}

impl Edge {
    pub fn is_crease(&self) -> bool {
        self.faces[1] != NO_FACE
    }

    pub fn assignment(&self) -> Assignment {
        if !self.is_crease() {
            Assignment::Boundary
        } else if self.fold_angle.abs() < FLAT_ANGLE {
            Assignment::Flat
        } else if self.fold_angle > 0.0 {
            Assignment::Valley
        } else {
            Assignment::Mountain
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Face {
    /// The loop, counter-clockwise in crease-pattern coordinates (so the
    /// front side of the paper is the side its normal points to).
    pub vertices: Vec<VertexId>,
    /// `edges[i]` joins `vertices[i]` and `vertices[(i + 1) % n]`.
    pub edges: Vec<EdgeId>,
    /// Stacking offset in layer units along the face's own front normal: a
    /// renderer draws the face displaced by `ε · layer · front_normal`, which
    /// keeps coplanar stacked faces apart in the order they were folded.
    pub layer: i32,
}

/// The sheet: topology, crease-pattern geometry and the current 3D state.
#[derive(Clone, Debug, PartialEq)]
pub struct Paper {
    /// Current 3D positions, one per vertex (hot: the solver writes these).
    pub pos: Vec<DVec3>,
    /// Crease-pattern positions, one per vertex (cold: exact, never drift).
    pub cp: Vec<DVec2>,
    pub edges: Vec<Edge>,
    pub faces: Vec<Face>,
}

impl Default for Paper {
    fn default() -> Self {
        Self::square()
    }
}

impl Paper {
    /// The unit square [0,1]² at z = 0, front side facing +z.
    pub fn square() -> Self {
        let corners = [
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 1.0),
        ];
        let mut paper = Paper {
            pos: corners.iter().map(|c| c.extend(0.0)).collect(),
            cp: corners.to_vec(),
            edges: Vec::new(),
            faces: Vec::new(),
        };
        let edges = (0..4u32)
            .map(|i| paper.push_edge(i, (i + 1) % 4, 0))
            .collect();
        paper.faces.push(Face {
            vertices: vec![0, 1, 2, 3],
            edges,
            layer: 0,
        });
        paper
    }

    pub fn vertex_count(&self) -> usize {
        self.pos.len()
    }

    pub fn crease_count(&self) -> usize {
        self.edges.iter().filter(|e| e.is_crease()).count()
    }

    /// Appends an edge used by `face` so far; rest length from the crease pattern.
    pub(crate) fn push_edge(&mut self, a: VertexId, b: VertexId, face: FaceId) -> EdgeId {
        let rest = self.cp[a as usize].distance(self.cp[b as usize]);
        self.edges.push(Edge {
            a,
            b,
            faces: [face, NO_FACE],
            rest,
            fold_angle: 0.0,
            sense: 0,
        });
        (self.edges.len() - 1) as EdgeId
    }

    pub(crate) fn push_vertex(&mut self, pos: DVec3, cp: DVec2) -> VertexId {
        self.pos.push(pos);
        self.cp.push(cp);
        (self.pos.len() - 1) as VertexId
    }

    /// Centroid of a face's current 3D vertices.
    pub fn face_centroid(&self, f: FaceId) -> DVec3 {
        let face = &self.faces[f as usize];
        face.vertices
            .iter()
            .map(|&v| self.pos[v as usize])
            .sum::<DVec3>()
            / face.vertices.len() as f64
    }

    /// Centroid of a face in the crease pattern.
    pub fn face_cp_centroid(&self, f: FaceId) -> DVec2 {
        let face = &self.faces[f as usize];
        face.vertices
            .iter()
            .map(|&v| self.cp[v as usize])
            .sum::<DVec2>()
            / face.vertices.len() as f64
    }

    /// The face's front normal from its current 3D positions (Newell's method:
    /// robust for slightly non-planar loops; unit length, or zero if degenerate).
    pub fn face_normal(&self, f: FaceId) -> DVec3 {
        self.face_normal_at(f, &self.pos)
    }

    /// Every face's front normal, were the vertices at `positions` (one per
    /// vertex handle, as `pos`): the normals of a frame that is shown but not
    /// made, such as a collapse part of the way through.
    pub fn face_normals_at(&self, positions: &[DVec3]) -> Vec<DVec3> {
        (0..self.faces.len() as FaceId).map(|f| self.face_normal_at(f, positions)).collect()
    }

    /// [`Paper::face_normal`] with the vertices at `positions`.
    pub fn face_normal_at(&self, f: FaceId, positions: &[DVec3]) -> DVec3 {
        let face = &self.faces[f as usize];
        let n = face.vertices.len();
        let mut normal = DVec3::ZERO;
        for i in 0..n {
            let p = positions[face.vertices[i] as usize];
            let q = positions[face.vertices[(i + 1) % n] as usize];
            normal += DVec3::new(
                (p.y - q.y) * (p.z + q.z),
                (p.z - q.z) * (p.x + q.x),
                (p.x - q.x) * (p.y + q.y),
            );
        }
        normal.normalize_or_zero()
    }

    /// Signed area of a face in the crease pattern (positive when CCW).
    pub fn face_cp_area(&self, f: FaceId) -> f64 {
        let face = &self.faces[f as usize];
        let n = face.vertices.len();
        let mut twice = 0.0;
        for i in 0..n {
            let p = self.cp[face.vertices[i] as usize];
            let q = self.cp[face.vertices[(i + 1) % n] as usize];
            twice += p.perp_dot(q);
        }
        0.5 * twice
    }

    /// Does the crease-pattern point lie inside (or on the border of) face `f`?
    pub fn face_contains_cp(&self, f: FaceId, point: DVec2, tolerance: f64) -> bool {
        let face = &self.faces[f as usize];
        let n = face.vertices.len();
        (0..n).all(|i| {
            let p = self.cp[face.vertices[i] as usize];
            let q = self.cp[face.vertices[(i + 1) % n] as usize];
            let edge = q - p;
            edge.perp_dot(point - p) >= -tolerance * edge.length()
        })
    }

    /// The face whose crease-pattern region contains `point`: every point of
    /// the sheet has one crease-pattern position, so this is unambiguous
    /// (on a shared border, the lowest handle wins).
    pub fn face_at_cp(&self, point: DVec2) -> Option<FaceId> {
        (0..self.faces.len() as FaceId).find(|&f| self.face_contains_cp(f, point, LENGTH_TOLERANCE))
    }

    /// The face at a crease-pattern point, which may be anything (None when not finite).
    pub fn face_at_point(&self, u: f64, v: f64) -> Option<FaceId> {
        (u.is_finite() && v.is_finite()).then(|| self.face_at_cp(DVec2::new(u, v))).flatten()
    }

    /// The edge of face `f` nearest to `point` in the crease pattern, if the
    /// point is on it ([`on_segment`]).
    pub fn edge_of_face_at_cp(&self, f: FaceId, point: DVec2) -> Option<EdgeId> {
        let face = self.faces.get(f as usize)?;
        let n = face.vertices.len();
        (0..n)
            .map(|k| {
                let (a, b) = (self.cp[face.vertices[k] as usize], self.cp[face.vertices[(k + 1) % n] as usize]);
                (distance_to_segment(point, a, b), face.edges[k])
            })
            .filter(|&(d, _)| d <= SEGMENT_TOLERANCE)
            .min_by(|x, y| x.0.total_cmp(&y.0))
            .map(|(_, e)| e)
    }

    /// The crease-pattern point of a 3D point on face `f`, through the affine
    /// map of the face's best-shaped corner triangle (faces are rigid, so this
    /// is an isometry up to the spring error).
    pub fn cp_of_world(&self, f: FaceId, world: DVec3) -> DVec2 {
        let (a, b, c) = self.face_frame(f);
        let (pa, pb, pc) = (self.pos[a], self.pos[b], self.pos[c]);
        let (e1, e2) = (pb - pa, pc - pa);
        // Least squares for world - pa = s e1 + t e2.
        let d = world - pa;
        let (g11, g12, g22) = (e1.dot(e1), e1.dot(e2), e2.dot(e2));
        let det = g11 * g22 - g12 * g12;
        if det.abs() < 1e-300 {
            return self.cp[a];
        }
        let (r1, r2) = (d.dot(e1), d.dot(e2));
        let s = (r1 * g22 - r2 * g12) / det;
        let t = (r2 * g11 - r1 * g12) / det;
        self.cp[a] + s * (self.cp[b] - self.cp[a]) + t * (self.cp[c] - self.cp[a])
    }

    /// `cp_of_world`, None when there is no face `f`.
    pub fn checked_cp_of_world(&self, f: FaceId, world: DVec3) -> Option<DVec2> {
        ((f as usize) < self.faces.len()).then(|| self.cp_of_world(f, world))
    }

    /// Stride 4: a, b, c, face — a fan over each convex face, counter-clockwise
    /// seen from the front.
    pub fn triangles(&self) -> Vec<u32> {
        let mut out = Vec::new();
        for (f, face) in self.faces.iter().enumerate() {
            let v = &face.vertices;
            for k in 1..v.len() - 1 {
                out.extend_from_slice(&[v[0], v[k], v[k + 1], f as u32]);
            }
        }
        out
    }

    /// [n, v0 … v(n−1), n, …]: each face's loop.
    pub fn face_vertex_list(&self) -> Vec<u32> {
        let mut out = Vec::new();
        for face in &self.faces {
            out.push(face.vertices.len() as u32);
            out.extend_from_slice(&face.vertices);
        }
        out
    }

    /// The current 3D point of a crease-pattern point on face `f`.
    pub fn world_of_cp(&self, f: FaceId, point: DVec2) -> DVec3 {
        let (a, b, c) = self.face_frame(f);
        let (e1, e2) = (self.cp[b] - self.cp[a], self.cp[c] - self.cp[a]);
        let det = e1.perp_dot(e2);
        if det.abs() < 1e-300 {
            return self.pos[a];
        }
        let d = point - self.cp[a];
        let s = d.perp_dot(e2) / det;
        let t = e1.perp_dot(d) / det;
        self.pos[a] + s * (self.pos[b] - self.pos[a]) + t * (self.pos[c] - self.pos[a])
    }

    /// Three vertices of face `f` spanning the largest crease-pattern triangle
    /// among those that include the first vertex: a well-conditioned frame.
    pub(crate) fn face_frame(&self, f: FaceId) -> (usize, usize, usize) {
        let face = &self.faces[f as usize];
        let a = face.vertices[0] as usize;
        let mut best = (0.0, 1, 2);
        for i in 1..face.vertices.len() {
            for j in i + 1..face.vertices.len() {
                let (b, c) = (face.vertices[i] as usize, face.vertices[j] as usize);
                let area = (self.cp[b] - self.cp[a]).perp_dot(self.cp[c] - self.cp[a]).abs();
                if area > best.0 {
                    best = (area, i, j);
                }
            }
        }
        (a, face.vertices[best.1] as usize, face.vertices[best.2] as usize)
    }

    /// Edge `e` as it runs in face `f`'s counter-clockwise loop (from, to):
    /// the face lies on its left. The one rule every fold-angle sign follows
    /// (fold angles, a collapse's turns, recorded folds). None when `e` is not
    /// an edge of `f`.
    pub fn edge_in_loop(&self, f: FaceId, e: EdgeId) -> Option<(VertexId, VertexId)> {
        let face = self.faces.get(f as usize)?;
        let k = face.edges.iter().position(|&x| x == e)?;
        Some((face.vertices[k], face.vertices[(k + 1) % face.vertices.len()]))
    }

    /// +1 when edge `e` runs a → b in face `f`'s loop, −1 when b → a (or not
    /// in it): the factor between a turn right-handed about a → b (the
    /// rotation gesture's sense) and one about the loop's direction (a fold
    /// angle's, a recorded fold's).
    pub fn loop_sign(&self, f: FaceId, e: EdgeId) -> f64 {
        match (self.edge_in_loop(f, e), self.edges.get(e as usize)) {
            (Some((from, _)), Some(edge)) if from == edge.a => 1.0,
            _ => -1.0,
        }
    }

    /// Recomputes every crease's signed fold angle from the current 3D
    /// positions. The dihedral gives the angle modulo 2π; the value closest to
    /// the previous one is kept, so a crease folded flat stays on its side.
    pub fn update_fold_angles(&mut self) {
        // Each face's normal once (a crease has two faces; a face, several creases).
        let normals = self.face_normals_at(&self.pos);
        for e in 0..self.edges.len() {
            if self.edges[e].is_crease() {
                let [f0, f1] = self.edges[e].faces;
                self.set_fold_angle_measured(e, self.dihedral_between(e as EdgeId, normals[f0 as usize], normals[f1 as usize]));
            }
        }
    }

    /// [`Paper::update_fold_angles`] of the creases `creases` alone (the
    /// others known not to have changed).
    pub fn update_fold_angles_of(&mut self, creases: &[EdgeId]) {
        for &e in creases {
            if self.edges[e as usize].is_crease() {
                self.set_fold_angle_measured(e as usize, self.dihedral_fold_angle(e));
            }
        }
    }

    /// Crease `e`'s fold angle from its dihedral `measured`: the turn of it
    /// nearest the angle it had (a crease turns continuously), and the sense
    /// it keeps once folded past a right angle.
    fn set_fold_angle_measured(&mut self, e: usize, measured: f64) {
        let previous = self.edges[e].fold_angle;
        let tau = std::f64::consts::TAU;
        let mut best = measured;
        for candidate in [measured - tau, measured + tau] {
            if (candidate - previous).abs() < (best - previous).abs() {
                best = candidate;
            }
        }
        let pi = std::f64::consts::PI;
        let angle = best.clamp(-pi, pi);
        self.edges[e].fold_angle = angle;
        // Paper remembers a fold: folded past a right angle, the crease
        // keeps that sense when it is unfolded again (as a precrease).
        if angle.abs() >= FOLD_REMEMBERED {
            self.edges[e].sense = if angle > 0.0 { 1 } else { -1 };
        }
    }

    /// The fold angle of crease `e` from the dihedral of its two faces, in
    /// (-π, π]: positive when the front sides turn towards each other (valley).
    pub fn dihedral_fold_angle(&self, e: EdgeId) -> f64 {
        let [f0, f1] = self.edges[e as usize].faces;
        self.dihedral_between(e, self.face_normal(f0), self.face_normal(f1))
    }

    /// [`Paper::dihedral_fold_angle`] of crease `e` whose faces' normals are `n0` and `n1`.
    fn dihedral_between(&self, e: EdgeId, n0: DVec3, n1: DVec3) -> f64 {
        // faces[0] sees the edge as a→b or b→a; orient the axis as it runs
        // in faces[0]'s counter-clockwise loop, which keeps that face on the left.
        let f0 = self.edges[e as usize].faces[0];
        let (from, to) = self.edge_in_loop(f0, e).unwrap_or_else(|| {
            let face = &self.faces[f0 as usize];
            (face.vertices[0], face.vertices[1 % face.vertices.len()])
        });
        let (from, to) = (from as usize, to as usize);
        let axis = (self.pos[to] - self.pos[from]).normalize_or_zero();
        // With the left face's normal n0 and the right face's n1, a valley
        // (both halves rising towards the front) turns n0 → n1 clockwise about
        // the axis: atan2 gives a negative angle, so the sign is flipped.
        -f64::atan2(n0.cross(n1).dot(axis), n0.dot(n1))
    }

    /// The largest relative error |(|pᵢ − pⱼ| − L)| / L over every spring of
    /// the model (all vertex pairs of each face).
    pub fn max_spring_error(&self) -> f64 {
        crate::springs::SpringNetwork::build(self).max_relative_error(&self.pos)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn face_normals_at_given_positions_are_those_of_the_sheet_moved_there() {
        let paper = Paper::square();
        assert_eq!(paper.face_normals_at(&paper.pos), vec![DVec3::Z]);
        // Stood up on the x axis, (x, y, 0) → (x, 0, y): the front faces −y.
        let standing: Vec<_> = paper.pos.iter().map(|p| DVec3::new(p.x, 0.0, p.y)).collect();
        assert_eq!(paper.face_normals_at(&standing), vec![DVec3::NEG_Y]);
        assert_eq!(paper.face_normal(0), DVec3::Z);
    }
}

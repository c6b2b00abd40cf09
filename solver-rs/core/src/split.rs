//! The crease splitter of the paper's section 3.3 (Figs. 6 and 7): a fold
//! line drawn on screen becomes a crease through every layer under it.
//!
//! The drawn line and the eye span a planar wedge (two rays from the eye
//! through the line's ends); with an orthographic camera the wedge is a strip
//! swept along the view direction. Every face that the wedge crosses from one
//! of its edges to another is cut along the wedge's plane; an edge cut for one
//! face is cut once, and every face using it takes the new vertex, so the
//! mesh never has a T-junction or a crack.

use glam::{DVec2, DVec3};

use crate::model::{EdgeId, Face, FaceId, Paper, VertexId, NO_FACE};
use crate::plain::MinMax;

/// The region swept by a drawn fold line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Wedge {
    /// Perspective camera: everything `eye + s·ray_a + t·ray_b`, s, t ≥ 0.
    Perspective { eye: DVec3, ray_a: DVec3, ray_b: DVec3 },
    /// Orthographic camera: everything `a + u·(b − a) + t·view`, u ∈ [0, 1].
    Orthographic { a: DVec3, b: DVec3, view: DVec3 },
}

/// How far from the wedge's plane a vertex still counts as on it, and how far
/// outside the wedge's side rays a cut point still counts as inside (a line
/// end snapped onto an edge must reach that edge despite f32 round trips).
pub const PLANE_TOLERANCE: f64 = 1e-5;

impl Wedge {
    /// Unit normal of the wedge's plane, and a point on it; None when the
    /// wedge is degenerate (the line has no length, or runs along the view).
    fn plane(&self) -> Option<(DVec3, DVec3)> {
        let (origin, normal) = match *self {
            Wedge::Perspective { eye, ray_a, ray_b } => (eye, ray_a.normalize_or_zero().cross(ray_b.normalize_or_zero())),
            Wedge::Orthographic { a, b, view } => (a, (b - a).cross(view.normalize_or_zero())),
        };
        let length = normal.length();
        let finite = normal.is_finite() && origin.is_finite();
        (finite && length > 1e-12).then(|| (normal / length, origin))
    }

    /// Is the point (already on the wedge's plane) between its two side rays?
    fn contains(&self, point: DVec3, normal: DVec3) -> bool {
        match *self {
            Wedge::Perspective { eye, ray_a, ray_b } => {
                // Inside means on ray_b's side of ray_a and on ray_a's side of
                // ray_b, measured as distances in the plane.
                let d = point - eye;
                let side_a = normal.cross(ray_a.normalize()); // points towards ray_b
                let side_b = ray_b.normalize().cross(normal); // points towards ray_a
                let ahead = d.dot(ray_a + ray_b) >= 0.0;
                ahead && d.dot(side_a) >= -PLANE_TOLERANCE && d.dot(side_b) >= -PLANE_TOLERANCE
            }
            Wedge::Orthographic { a, b, view } => {
                // Parameter along the line after removing the view component.
                let across = b - a;
                let view = view.normalize();
                let across_flat = across - view * across.dot(view);
                let length = across_flat.length();
                let u = (point - a).dot(across_flat) / length;
                u >= -PLANE_TOLERANCE && u <= length + PLANE_TOLERANCE
            }
        }
    }
}

/// Which side of the plane a vertex is on; `On` within `PLANE_TOLERANCE`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Side {
    Below,
    On,
    Above,
}

/// A point where the cut crosses a face's border: an existing vertex, or a
/// crossing of an edge at parameter t from its vertex `a`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum CutPoint {
    Vertex(VertexId),
    Edge(EdgeId),
}

fn opposite(a: Side, b: Side) -> bool {
    matches!((a, b), (Side::Above, Side::Below) | (Side::Below, Side::Above))
}

/// Where a line cuts face `f` in two, given which side of it each vertex is
/// on: its two border points (vertices on the line, or edges it crosses).
/// None when the line misses the face, only touches it at a vertex, runs
/// along one of its edges, or (a face too warped to cut cleanly) meets its
/// border more than twice.
pub(crate) fn face_cut(paper: &Paper, f: FaceId, side: impl Fn(VertexId) -> Side) -> Option<[CutPoint; 2]> {
    let face = &paper.faces[f as usize];
    let has_above = face.vertices.iter().any(|&v| side(v) == Side::Above);
    let has_below = face.vertices.iter().any(|&v| side(v) == Side::Below);
    if !(has_above && has_below) {
        return None;
    }
    let mut points = Vec::with_capacity(2);
    for (k, &v) in face.vertices.iter().enumerate() {
        if side(v) == Side::On {
            points.push(CutPoint::Vertex(v));
        }
        let edge = &paper.edges[face.edges[k] as usize];
        if opposite(side(edge.a), side(edge.b)) {
            points.push(CutPoint::Edge(face.edges[k]));
        }
    }
    (points.len() == 2).then(|| [points[0], points[1]])
}

/// How far from a line (crease-pattern units) a vertex still counts as on
/// it when creasing along crease-pattern segments. Recorded segments are
/// quantised to a grid of 2⁻²⁰ (share links), so a segment that ended on a
/// vertex comes back within about 1e-6 of it: the tolerance covers that
/// with room, and no sliver face is ever made next to a vertex.
pub const CREASE_PATTERN_TOLERANCE: f64 = 4e-6;

/// Creases along segments given in crease-pattern coordinates, one face each:
/// the face holding a segment's midpoint is cut along the segment's line.
/// This is how a recorded crease replays, independent of the 3D state's
/// rounding: the segments are those a wedge made (see `Paper`'s
/// `lastCreaseSegments` in the bindings). Segments are applied in order, so
/// a segment that ends on an edge another one split reuses its vertex.
/// Returns the new creases.
pub fn split_faces_along_segments(paper: &mut Paper, segments: &[[DVec2; 2]]) -> Vec<EdgeId> {
    let mut creases = Vec::new();
    // The faces by their crease-pattern boxes: a segment's face is looked
    // for among those whose boxes hold its midpoint, lowest handle first (as
    // a scan of every face finds it). A face cut in two keeps its box (the
    // halves lie in it) and the new half is added with it.
    let boxes = (0..paper.faces.len() as FaceId).map(|f| cp_box(paper, f));
    let mut index = crate::spatial::BoxIndex::new(boxes);
    let mut near: Vec<FaceId> = Vec::new();
    for &[p, q] in segments {
        let direction = q - p;
        let length = direction.length();
        if length.is_nan() || length <= crate::model::LENGTH_TOLERANCE || !p.is_finite() || !q.is_finite() {
            continue;
        }
        let normal = direction.perp() / length;
        let middle = 0.5 * (p + q);
        let at = DVec3::new(middle.x, middle.y, 0.0);
        near.clear();
        near.extend(index.meeting(at, at));
        near.sort_unstable();
        near.dedup();
        let Some(f) = near.iter().copied().find(|&f| paper.face_contains_cp(f, middle, crate::model::LENGTH_TOLERANCE)) else {
            continue;
        };
        let distance = |paper: &Paper, v: VertexId| (paper.cp[v as usize] - p).dot(normal);
        let side = |v: VertexId| {
            let d = distance(paper, v);
            if d.abs() <= CREASE_PATTERN_TOLERANCE {
                Side::On
            } else if d > 0.0 {
                Side::Above
            } else {
                Side::Below
            }
        };
        let Some(points) = face_cut(paper, f, side) else {
            continue;
        };
        let [a, b] = points.map(|point| match point {
            CutPoint::Vertex(v) => v,
            CutPoint::Edge(e) => {
                let edge = &paper.edges[e as usize];
                let (da, db) = (distance(paper, edge.a), distance(paper, edge.b));
                split_edge(paper, e, da / (da - db))
            }
        });
        let faces_before = paper.faces.len() as FaceId;
        creases.push(split_face(paper, f, a, b));
        for g in faces_before..paper.faces.len() as FaceId {
            let (lo, hi) = cp_box(paper, g);
            index.insert(lo, hi, g);
        }
    }
    creases
}

/// Face f's box in the crease pattern (z = 0), larger all round by far more
/// than the face-finding tolerance reaches past a corner (it reaches
/// `LENGTH_TOLERANCE / sin(½ angle)` past a corner of that angle: 10⁻³
/// covers corners down to a tenth of a degree).
fn cp_box(paper: &Paper, f: FaceId) -> (DVec3, DVec3) {
    let grow = DVec2::splat(1e-3);
    let (lo, hi) = paper.faces[f as usize]
        .vertices
        .iter()
        .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), &v| (lo.least(paper.cp[v as usize]), hi.most(paper.cp[v as usize])));
    ((lo - grow).extend(0.0), (hi + grow).extend(0.0))
}

/// Cuts every face the wedge crosses; returns the new creases (one chord
/// per face split).
pub fn split_faces_by_wedge(paper: &mut Paper, wedge: &Wedge) -> Vec<EdgeId> {
    let Some((normal, origin)) = wedge.plane() else {
        return Vec::new();
    };
    let distance: Vec<f64> = paper.pos.iter().map(|&p| (p - origin).dot(normal)).collect();
    let side: Vec<Side> = distance
        .iter()
        .map(|&s| {
            if !s.is_finite() || s.abs() <= PLANE_TOLERANCE {
                Side::On
            } else if s > 0.0 {
                Side::Above
            } else {
                Side::Below
            }
        })
        .collect();
    let crossing_t = |paper: &Paper, e: EdgeId| -> Option<f64> {
        let edge = &paper.edges[e as usize];
        opposite(side[edge.a as usize], side[edge.b as usize]).then(|| {
            let (da, db) = (distance[edge.a as usize], distance[edge.b as usize]);
            da / (da - db)
        })
    };

    // 1. Decide which faces are cut and where, from the state before any change.
    let mut cuts: Vec<(FaceId, [CutPoint; 2])> = Vec::new();
    for f in 0..paper.faces.len() as FaceId {
        let Some(points) = face_cut(paper, f, |v| side[v as usize]) else {
            continue;
        };
        let inside = points.iter().all(|&point| {
            let p = match point {
                CutPoint::Vertex(v) => paper.pos[v as usize],
                CutPoint::Edge(e) => {
                    let edge = &paper.edges[e as usize];
                    let t = crossing_t(paper, e).expect("edge was crossing");
                    paper.pos[edge.a as usize].lerp(paper.pos[edge.b as usize], t)
                }
            };
            wedge.contains(p, normal)
        });
        if inside {
            cuts.push((f, points));
        }
    }
    if cuts.is_empty() {
        return Vec::new();
    }

    // 2. Split each crossed edge once; every face using it takes the vertex.
    let mut new_vertex_of_edge: std::collections::BTreeMap<EdgeId, VertexId> = Default::default();
    for &(_, points) in &cuts {
        for point in points {
            if let CutPoint::Edge(e) = point {
                if let std::collections::btree_map::Entry::Vacant(slot) = new_vertex_of_edge.entry(e) {
                    let t = crossing_t(paper, e).expect("edge was crossing");
                    slot.insert(split_edge(paper, e, t));
                }
            }
        }
    }

    // 3. Split the faces along the chord between their two cut points.
    cuts.iter()
        .map(|&(f, points)| {
            let [p, q] = points.map(|point| match point {
                CutPoint::Vertex(v) => v,
                CutPoint::Edge(e) => new_vertex_of_edge[&e],
            });
            split_face(paper, f, p, q)
        })
        .collect()
}

/// Splits edge `e` at parameter t ∈ (0, 1) from its vertex `a`; the new
/// vertex gets the interpolated 3D and crease-pattern positions. The edge
/// keeps its handle for the part a → new, and both faces using it take the
/// new vertex into their loops.
pub(crate) fn split_edge(paper: &mut Paper, e: EdgeId, t: f64) -> VertexId {
    let edge = paper.edges[e as usize].clone();
    let (a, b) = (edge.a as usize, edge.b as usize);
    let v = paper.push_vertex(paper.pos[a].lerp(paper.pos[b], t), paper.cp[a].lerp(paper.cp[b], t));
    let tail = paper.push_edge(v, edge.b, edge.faces[0]);
    paper.edges[tail as usize].faces = edge.faces;
    paper.edges[tail as usize].fold_angle = edge.fold_angle;
    paper.edges[tail as usize].sense = edge.sense;
    paper.edges[e as usize].b = v;
    paper.edges[e as usize].rest = paper.cp[a].distance(paper.cp[v as usize]);
    for f in edge.faces {
        if f == NO_FACE {
            continue;
        }
        let face = &mut paper.faces[f as usize];
        let k = face.edges.iter().position(|&x| x == e).expect("face uses its edge");
        let n = face.vertices.len();
        // The loop runs either a → b or b → a along this edge.
        let (first, second) = if face.vertices[k] == edge.a { (e, tail) } else { (tail, e) };
        face.vertices.insert(k + 1, v);
        face.edges[k] = first;
        face.edges.insert(k + 1, second);
        debug_assert_eq!(face.vertices.len(), n + 1);
    }
    v
}

/// Splits face `f` along the chord between two of its vertices `p`, `q`
/// (not adjacent). The face keeps its handle for the part from p to q
/// (counter-clockwise); the other part is appended. Returns the new crease.
pub(crate) fn split_face(paper: &mut Paper, f: FaceId, p: VertexId, q: VertexId) -> EdgeId {
    let face = paper.faces[f as usize].clone();
    let n = face.vertices.len();
    let i = face.vertices.iter().position(|&v| v == p).expect("cut vertex in face");
    let j = face.vertices.iter().position(|&v| v == q).expect("cut vertex in face");
    let new_face = paper.faces.len() as FaceId;
    let chord = paper.push_edge(p, q, f);
    paper.edges[chord as usize].faces = [f, new_face];

    // Walk the loop from `from` to `to` (inclusive), then close with the chord.
    let walk = |from: usize, to: usize| -> (Vec<VertexId>, Vec<EdgeId>) {
        let mut vertices = Vec::new();
        let mut edges = Vec::new();
        let mut k = from;
        loop {
            vertices.push(face.vertices[k]);
            if k == to {
                break;
            }
            edges.push(face.edges[k]);
            k = (k + 1) % n;
        }
        edges.push(chord);
        (vertices, edges)
    };
    let (kept_vertices, kept_edges) = walk(i, j);
    let (new_vertices, new_edges) = walk(j, i);
    for &e in &new_edges[..new_edges.len() - 1] {
        let faces = &mut paper.edges[e as usize].faces;
        for slot in faces.iter_mut() {
            if *slot == f {
                *slot = new_face;
            }
        }
    }
    paper.faces[f as usize] = Face {
        vertices: kept_vertices,
        edges: kept_edges,
        layer: face.layer,
    };
    paper.faces.push(Face {
        vertices: new_vertices,
        edges: new_edges,
        layer: face.layer,
    });
    chord
}

/// The crease-pattern segments a wedge would crease, without creasing them
/// (the UI previews the fold line on every layer it will cut).
pub fn preview_cuts(paper: &Paper, wedge: &Wedge) -> Vec<[DVec2; 2]> {
    let mut copy = paper.clone();
    split_faces_by_wedge(&mut copy, wedge)
        .into_iter()
        .map(|e| {
            let edge = &copy.edges[e as usize];
            [copy.cp[edge.a as usize], copy.cp[edge.b as usize]]
        })
        .collect()
}

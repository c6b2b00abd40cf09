//! Folding several creases at once (a collapse): positions from fold angles.
//!
//! The paper's own operation turns one face and lets the springs carry the
//! rest. A collapse — a waterbomb or square base, a petal fold, a reverse
//! fold — moves many faces about many creases together, and the springs
//! alone do not know which way each crease should go. Faces are rigid, so
//! given every crease's fold angle and one face that stays where it is, the
//! motion of every other face follows by walking the faces across creases:
//! crossing crease e from face g to face h turns h about e by the change of
//! its fold angle. This is forward kinematics on the face graph. When the
//! new angles are those of a real folded state (round every vertex the
//! turns close up, as they do in any flat fold that satisfies Kawasaki's
//! theorem), every walk gives the same motion, and the positions are exact
//! up to rounding.

use glam::{DAffine3, DVec2, DVec3};

use crate::model::{on_segment, EdgeId, FaceId, Paper};

/// Fold angles are read to this step (radians, a hundredth of a degree —
/// the step recorded operations keep angles in): a settled model's angles
/// carry spring noise (~1e-5 rad), and a collapse must not build on it. A
/// face folded flat reads exactly ±π, one folded by 90° exactly π/2.
pub const ANGLE_STEP: f64 = std::f64::consts::PI / (180.0 * crate::operation::ANGLE_STEPS_PER_DEGREE);

/// The angle with spring noise removed: the nearest hundredth of a degree.
pub fn snapped(angle: f64) -> f64 {
    let pi = std::f64::consts::PI;
    ((angle / ANGLE_STEP).round() * ANGLE_STEP).clamp(-pi, pi)
}

pub use crate::model::SEGMENT_TOLERANCE;

/// The creases whose crease-pattern segment lies on the segment a–b (both
/// ends [`on_segment`]), in handle order.
pub fn creases_on_segment(paper: &Paper, a: DVec2, b: DVec2) -> Vec<EdgeId> {
    (0..paper.edges.len() as EdgeId)
        .filter(|&e| {
            let edge = &paper.edges[e as usize];
            edge.is_crease() && on_segment(paper.cp[edge.a as usize], a, b) && on_segment(paper.cp[edge.b as usize], a, b)
        })
        .collect()
}

/// The fold angle, ±π, that turns face `moving` across crease `e` by a
/// half turn (a collapse's target for that crease, see [`face_motions`])
/// so that the face first moves towards `towards` (its centre's velocity
/// at the start of the turn, seen along that direction). None when `e` is
/// not a crease of `moving`.
pub fn half_turn_towards(paper: &Paper, e: EdgeId, moving: FaceId, towards: DVec3) -> Option<f64> {
    let edge = paper.edges.get(e as usize)?;
    if !edge.is_crease() || !edge.faces.contains(&moving) {
        return None;
    }
    let still = if edge.faces[0] == moving { edge.faces[1] } else { edge.faces[0] };
    let (from, to) = paper.edge_in_loop(still, e)?;
    let (from, to) = (paper.pos[from as usize], paper.pos[to as usize]);
    // The face across turns by −angle about from → to: a turn +φ moves its
    // centre along (to − from) × r.
    let lift = (to - from).cross(paper.face_centroid(moving) - from).dot(towards);
    Some(if lift == 0.0 { 0.0 } else { -lift.signum() * std::f64::consts::PI })
}

/// The motion of every face (a rigid motion of the world) when each
/// crease e turns by `change(e)` radians from where it is now (positive
/// towards valley), face `fixed` staying still: walking breadth-first from
/// `fixed` across creases, the face across crease e moves as the face it is
/// reached from, then turns about e's current world line by the change.
/// `lift(g, h)` shifts the crease between faces g and h off the sheet
/// before turning about it (zero for the paper as it is; the layer offsets
/// of thick paper to see how the layers approach). Faces are visited in a
/// fixed order: the result is deterministic.
pub fn face_motions(
    paper: &Paper,
    fixed: FaceId,
    change: impl Fn(EdgeId) -> f64,
    lift: impl Fn(FaceId, FaceId) -> DVec3,
) -> Vec<DAffine3> {
    let mut motions: Vec<Option<DAffine3>> = vec![None; paper.faces.len()];
    motions[fixed as usize] = Some(DAffine3::IDENTITY);
    let mut queue = std::collections::VecDeque::from([fixed]);
    while let Some(g) = queue.pop_front() {
        let motion = motions[g as usize].expect("queued faces have motions");
        let face = &paper.faces[g as usize];
        let n = face.vertices.len();
        for k in 0..n {
            let e = face.edges[k];
            let edge = &paper.edges[e as usize];
            if !edge.is_crease() {
                continue;
            }
            let h = if edge.faces[0] == g { edge.faces[1] } else { edge.faces[0] };
            if motions[h as usize].is_some() {
                continue;
            }
            let turn = change(e);
            let next = if turn == 0.0 {
                motion
            } else {
                // The crease runs from → to in g's counter-clockwise loop,
                // so g lies on its left and h on its right; a valley lifts h
                // towards g's front: a turn of −angle about from → to.
                let shift = lift(g, h);
                let (from, to) = paper.edge_in_loop(g, e).expect("a face's own edge");
                let from = paper.pos[from as usize] + shift;
                let to = paper.pos[to as usize] + shift;
                let axis = (to - from).normalize_or_zero();
                if axis == DVec3::ZERO {
                    motion
                } else {
                    motion
                        * DAffine3::from_translation(from)
                        * DAffine3::from_axis_angle(axis, -turn)
                        * DAffine3::from_translation(-from)
                }
            };
            motions[h as usize] = Some(next);
            queue.push_back(h);
        }
    }
    motions
        .into_iter()
        .map(|m| m.expect("a sheet is connected across its creases"))
        .collect()
}

/// Vertex positions after the faces move: each vertex goes to the mean of
/// where the faces around it carry it (all the same when the turns close
/// up round every vertex). A face that does not move leaves its vertices
/// exactly where they were, spring noise and all: a collapse moves only
/// what it folds.
pub fn moved_positions(paper: &Paper, motions: &[DAffine3]) -> Vec<DVec3> {
    let mut sum = vec![DVec3::ZERO; paper.vertex_count()];
    let mut count = vec![0u32; paper.vertex_count()];
    for (face, motion) in paper.faces.iter().zip(motions) {
        for &v in &face.vertices {
            sum[v as usize] += motion.transform_point3(paper.pos[v as usize]);
            count[v as usize] += 1;
        }
    }
    sum.iter()
        .zip(&count)
        .map(|(&s, &c)| if c == 0 { s } else { s / f64::from(c) })
        .collect()
}

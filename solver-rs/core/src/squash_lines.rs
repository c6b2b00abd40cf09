//! The creases of a squash fold on a flap that has none yet.
//!
//! A squash fold opens a flap of two layers (the triangle folded in half
//! again, the sides of the house folded to its middle) and presses its spine
//! (the folded edge joining the two layers) down onto its hinge (the line
//! it lies folded about): lifted upright, the flap's spine stands right
//! over its hinge, and pressed down it lands there, the two layers spread
//! either side. Each layer then folds along the line that halves the angle
//! between the spine and the hinge at the point where they meet: the
//! squash lines, fixed by the flap itself. A person who knows the fold
//! presses the flap and the paper takes them; here a squash fold pressed on
//! a flap without them creases them first, through the flap's own layers
//! only (the paper under it is not touched, as the finger inside it does
//! not touch it).

use glam::{DVec2, DVec3};

use crate::hinges::{flap_about, line_of};
use crate::model::{EdgeId, FaceId, Paper, FLAT_ANGLE};

/// Vertices this close to the table's plane (world units) count as on it.
const FLAT: f64 = 1e-6;
/// Points this close to a line (world units) count as on it: the creases
/// drawn by hand end on the 2⁻²⁰ grid (see `hinges::LINE_TOLERANCE`).
const ON_LINE: f64 = crate::hinges::LINE_TOLERANCE;

/// The crease-pattern segments to crease (one per face of the flap the
/// line crosses) before a squash fold of the flap of face `f` over the line
/// of its crease `e`, pressed at the world point `press`. None when the
/// model is not flat, when the flap has no spine meeting the hinge (a
/// folded crease between two of its faces ending on the line), or when the
/// squash lines are creased already.
pub fn squash_lines(paper: &Paper, f: FaceId, e: EdgeId, press: DVec2) -> Option<Vec<[DVec2; 2]>> {
    if (f as usize) >= paper.faces.len() || paper.pos.iter().any(|p| p.z.abs() > FLAT) {
        return None;
    }
    let at = |v: u32| paper.pos[v as usize].truncate();
    let line = line_of(paper, e)?;
    let flap = flap_about(paper, f, &line)?;
    let in_flap = |g: FaceId| flap.binary_search(&g).is_ok();
    let (origin, along) = (line.point.truncate(), line.direction.truncate().normalize());
    let on_hinge = |p: DVec2| (p - origin).perp_dot(along).abs() < ON_LINE;
    // The spine: a folded crease between two faces of the flap, one end on the hinge, the other off it;
    // the one nearest the press.
    let spine = paper
        .edges
        .iter()
        .filter(|edge| edge.is_crease() && edge.fold_angle.abs() >= FLAT_ANGLE && edge.faces.iter().all(|&g| in_flap(g)))
        .filter_map(|edge| match (on_hinge(at(edge.a)), on_hinge(at(edge.b))) {
            (true, false) => Some((at(edge.a), at(edge.b))),
            (false, true) => Some((at(edge.b), at(edge.a))),
            _ => None,
        })
        .min_by(|p, q| distance_to_segment(press, *p).total_cmp(&distance_to_segment(press, *q)))?;
    let (meet, spine_end) = spine;
    // The hinge runs from where they meet along the flap's creases on the line.
    let hinge_mid = line
        .creases
        .iter()
        .map(|&k| &paper.edges[k as usize])
        .filter(|edge| edge.faces.iter().any(|&g| in_flap(g)))
        .map(|edge| 0.5 * (at(edge.a) + at(edge.b)))
        .fold(DVec2::ZERO, |sum, p| sum + (p - meet).dot(along) * along);
    let hinge = if hinge_mid.length() > ON_LINE { hinge_mid.normalize() } else { along * (press - meet).dot(along).signum() };
    let halving = ((spine_end - meet).normalize() + hinge).normalize();
    if !halving.is_finite() {
        return None;
    }
    // The ray from the meeting point through each face of the flap.
    let segments: Vec<[DVec2; 2]> = flap
        .iter()
        .filter_map(|&g| {
            let outline: Vec<DVec2> = paper.faces[g as usize].vertices.iter().map(|&v| at(v)).collect();
            let (p, q) = chord(&outline, meet, halving)?;
            // A chord along the face's edge is a crease the face has already.
            let mid = 0.5 * (p + q);
            let n = outline.len();
            let on_edge = (0..n).any(|k| distance_to_segment(mid, (outline[k], outline[(k + 1) % n])) < ON_LINE);
            let z = paper.pos[paper.faces[g as usize].vertices[0] as usize].z;
            (!on_edge && p.distance(q) > ON_LINE).then(|| [p, q].map(|w| paper.cp_of_world(g, DVec3::new(w.x, w.y, z))))
        })
        .collect();
    (!segments.is_empty()).then_some(segments)
}

/// The face and crease a squash fold of face `f`'s flap over the line of
/// the crease `e` turns over: the face of the pressed layer (reached from
/// `f` across flat creases, its squash line among them) with a crease on
/// the line, and that crease. A press anywhere on the flap's top layer, on
/// either side of its squash line, opens it the same way. None when the
/// layer does not reach the line.
pub fn squash_press(paper: &Paper, f: FaceId, e: EdgeId) -> Option<(FaceId, EdgeId)> {
    if (f as usize) >= paper.faces.len() {
        return None;
    }
    let line = line_of(paper, e)?;
    crate::hinges::flat_region(paper, f)
        .into_iter()
        .find_map(|g| paper.faces[g as usize].edges.iter().find(|k| line.creases.contains(k)).map(|&k| (g, k)))
}

/// The part of the ray from `from` along `d` (unit) inside the convex `outline`.
fn chord(outline: &[DVec2], from: DVec2, d: DVec2) -> Option<(DVec2, DVec2)> {
    let (mut lo, mut hi) = (0.0f64, f64::INFINITY);
    let n = outline.len();
    let turn: f64 = (0..n).map(|k| outline[k].perp_dot(outline[(k + 1) % n])).sum::<f64>().signum();
    for k in 0..n {
        let (a, b) = (outline[k], outline[(k + 1) % n]);
        // Inside: to the left of each edge of a counter-clockwise outline.
        let (inward, rate) = (turn * (b - a).perp_dot(from - a), turn * (b - a).perp_dot(d));
        if rate.abs() < 1e-15 {
            if inward < -ON_LINE {
                return None;
            }
            continue;
        }
        let t = -inward / rate;
        if rate > 0.0 {
            lo = lo.max(t);
        } else {
            hi = hi.min(t);
        }
    }
    (hi.is_finite() && hi - lo > ON_LINE).then(|| (from + d * lo, from + d * hi))
}

fn distance_to_segment(p: DVec2, (a, b): (DVec2, DVec2)) -> f64 {
    let d = b - a;
    let t = if d.length_squared() > 0.0 { ((p - a).dot(d) / d.length_squared()).clamp(0.0, 1.0) } else { 0.0 };
    p.distance(a + d * t)
}

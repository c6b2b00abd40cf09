//! The creases of a petal fold on a flap that has none yet.
//!
//! Diagrams prepare a petal fold by folding and unfolding three times (the
//! crane's step 4: the kite folds and the top triangle). Those creases are
//! fixed by the flap itself: at the flap's point, the lines halving the
//! angles between its centre line and its two edges (the kite lines), as
//! far as the flap's far edges, and the line between where they end (the
//! hinge the flap lifts about). A person who knows the fold lifts the point
//! and the paper takes them; here a petal fold pressed on a flap with no
//! creases but its centre line creases them first, through every layer
//! under them, as fold lines drawn with the Crease tool would.
//!
//! The flap is the layer under the press: the faces joined to the pressed
//! one across flat creases, lying flat on the table. Its point is the
//! corner of that outline nearest the press.

use glam::DVec2;

use crate::model::{FaceId, Paper};

/// Vertices this close to the table's plane (world units) count as on it.
const FLAT: f64 = 1e-6;
/// Points this close to a line (world units) count as on it: the creases
/// drawn by hand end on the 2⁻²⁰ grid (see `hinges::LINE_TOLERANCE`).
const ON_LINE: f64 = crate::hinges::LINE_TOLERANCE;
/// Each line runs on this far (a share of its length) past both its ends,
/// so that the layers under its ends are crossed from edge to edge.
const PAST_ENDS: f64 = 1e-3;

/// The world segments (on the table) to crease before a petal fold of the
/// flap of face `f` pressed at `press` (world xy): the two kite lines from
/// the flap's point and the line across their ends. None when the model is
/// not flat, when the flap already has creases of its own besides its
/// centre line (the person prepared the fold: those are the ones to use),
/// or when its outline has no point a petal fold could lift.
pub fn petal_lines(paper: &Paper, f: FaceId, press: DVec2) -> Option<[[DVec2; 2]; 3]> {
    if (f as usize) >= paper.faces.len() || paper.pos.iter().any(|p| p.z.abs() > FLAT) {
        return None;
    }
    let at = |v: u32| paper.pos[v as usize].truncate();
    // The flap: faces joined to `f` across flat creases.
    let mut inside = vec![false; paper.faces.len()];
    for g in crate::hinges::flat_region(paper, f) {
        inside[g as usize] = true;
    }
    // Its outline (edges with the flap on one side only), and the creases inside it.
    let mut outline: Vec<(u32, u32)> = Vec::new();
    let mut creases: Vec<[DVec2; 2]> = Vec::new();
    for (g, face) in paper.faces.iter().enumerate().filter(|(g, _)| inside[*g]) {
        for &k in &face.edges {
            let edge = &paper.edges[k as usize];
            let both = edge.is_crease() && inside[edge.faces[0] as usize] && inside[edge.faces[1] as usize];
            if !both {
                outline.push((edge.a, edge.b));
            } else if edge.faces[0] as usize == g {
                creases.push([at(edge.a), at(edge.b)]);
            }
        }
    }
    // The corners of the outline (where it turns), and the one nearest the press: the flap's point.
    let sides_at = |v: u32| -> Vec<DVec2> {
        outline.iter().filter_map(|&(a, b)| if a == v { Some(at(b) - at(a)) } else if b == v { Some(at(a) - at(b)) } else { None }).collect()
    };
    let point = outline
        .iter()
        .flat_map(|&(a, b)| [a, b])
        .filter(|&v| {
            let sides = sides_at(v);
            sides.len() == 2 && sides[0].normalize().perp_dot(sides[1].normalize()).abs() > 1e-3
        })
        .min_by(|&v, &w| at(v).distance(press).total_cmp(&at(w).distance(press)))?;
    let tip = at(point);
    let sides = sides_at(point);
    let (d1, d2) = (sides[0].normalize(), sides[1].normalize());
    let centre = (d1 + d2).normalize();
    // A point with the flap between its edges (a corner less than a half turn, pointing into the flap;
    // tried beside the centre line, which may be a crease between two of its faces).
    if !centre.is_finite() || !flap_holds(paper, &inside, tip + (d1 + centre).normalize() * 1e-4) {
        return None;
    }
    // Only its centre line creased so far.
    let on_centre = |p: DVec2| (p - tip).perp_dot(centre).abs() < ON_LINE;
    if creases.is_empty() || !creases.iter().all(|&[p, q]| on_centre(p) && on_centre(q)) {
        return None;
    }
    // Each kite line, from the point to where it meets the outline first.
    let end = |d: DVec2| -> Option<DVec2> {
        let ray = (d + centre).normalize();
        outline
            .iter()
            .filter(|&&(a, b)| a != point && b != point)
            .filter_map(|&(a, b)| {
                let (p, e) = (at(a), at(b) - at(a));
                let det = ray.perp_dot(e);
                if det.abs() < 1e-12 {
                    return None;
                }
                let w = p - tip;
                let (t, s) = (w.perp_dot(e) / det, w.perp_dot(ray) / det);
                (t > ON_LINE && (-1e-9..=1.0 + 1e-9).contains(&s)).then_some(t)
            })
            .min_by(f64::total_cmp)
            .map(|t| tip + ray * t)
    };
    let (k1, k2) = (end(d1)?, end(d2)?);
    if k1.distance(k2) < ON_LINE {
        return None;
    }
    let past = |p: DVec2, q: DVec2| {
        let d = (q - p) * PAST_ENDS;
        [p - d, q + d]
    };
    Some([past(tip, k1), past(tip, k2), past(k1, k2)])
}

/// Whether the world point `p` lies inside one of the flap's faces (as it lies on the table).
fn flap_holds(paper: &Paper, inside: &[bool], p: DVec2) -> bool {
    paper.faces.iter().enumerate().filter(|(g, _)| inside[*g]).any(|(_, face)| {
        let outline: Vec<DVec2> = face.vertices.iter().map(|&v| paper.pos[v as usize].truncate()).collect();
        let n = outline.len();
        let sides: Vec<f64> = (0..n).map(|k| (outline[(k + 1) % n] - outline[k]).perp_dot(p - outline[k])).collect();
        sides.iter().all(|&s| s > 0.0) || sides.iter().all(|&s| s < 0.0)
    })
}

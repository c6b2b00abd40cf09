//! The creases of a rabbit-ear fold on a triangle that has none yet.
//!
//! A rabbit ear folds two sides of a triangle down onto its third (the
//! base) at once: the lines halving the triangle's angles at the base's
//! ends meet at its incentre, the paper between them stands up as a point
//! (the ear) and is laid flat to one side. Flat, four creases meet at the
//! incentre: the two halving lines, the ear's spine (to the corner opposite
//! the base) and the line from the incentre square to the base, which the
//! triangle folds over too (a vertex of three folded creases cannot lie
//! flat). A person who knows the fold pinches the ear and the paper takes
//! them; here a rabbit ear pressed on a triangle without them creases them
//! first, through every layer under them, as fold lines drawn with the
//! Crease tool would.
//!
//! Creases run from edge to edge of a face (`crate::split`), so the four
//! can be made exactly when the spine and the line square to the base are
//! one line: when the triangle's sides beside the ear are equal (the
//! diagrams' rabbit ears: a square's half, a flap folded in half). The
//! spine's line is creased first, then each halving line ends on it.

use glam::DVec2;

use crate::model::{FaceId, Paper, FLAT_ANGLE};

/// Vertices this close to the table's plane (world units) count as on it.
const FLAT: f64 = 1e-6;
/// Points this close to a line (world units) count as on it: the creases
/// drawn by hand end on the 2⁻²⁰ grid (see `hinges::LINE_TOLERANCE`).
const ON_LINE: f64 = crate::hinges::LINE_TOLERANCE;
/// The sides beside the ear count as equal to this share of their length
/// (the grid the creases end on leaves them some 1e-6 apart).
const EQUAL: f64 = 1e-4;
/// Each line runs on this far (a share of its length) past both its ends,
/// so that the layers under its ends are crossed from edge to edge.
const PAST_ENDS: f64 = 1e-3;

/// Why no rabbit-ear lines were found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RabbitEarLines {
    /// The triangle has its lines already (or the press is not on a
    /// triangle of its own): the fold is made on the creases there are.
    NoneNeeded,
    /// The sides beside the ear differ: its four creases cannot all end on
    /// edges (see the module's note).
    Unequal,
}

/// The world segments (on the table) to crease before a rabbit ear of the
/// triangle of face `f`, pressed at `press` beside one of its sides and
/// dragged towards `towards` (world xy, the way the side goes): the ear's
/// spine and the line on from it square to the base, then the two halving
/// lines. The base is the side the drag heads for; the ear is the corner
/// across from it.
pub fn rabbit_ear_lines(paper: &Paper, f: FaceId, press: DVec2, towards: DVec2) -> Result<[[DVec2; 2]; 3], RabbitEarLines> {
    let none = RabbitEarLines::NoneNeeded;
    if (f as usize) >= paper.faces.len() || paper.pos.iter().any(|p| p.z.abs() > FLAT) {
        return Err(none);
    }
    let face = &paper.faces[f as usize];
    // A triangle of its own: its outline turns at three corners, and at most one of its sides is a flat
    // crease (the base a square's diagonal leaves; a face with two is a piece of a rabbit ear made already).
    let flat_sides = face
        .edges
        .iter()
        .filter(|&&k| paper.edges[k as usize].is_crease() && paper.edges[k as usize].fold_angle.abs() < FLAT_ANGLE)
        .count();
    let outline: Vec<DVec2> = face.vertices.iter().map(|&v| paper.pos[v as usize].truncate()).collect();
    let n = outline.len();
    let corners: Vec<DVec2> = (0..n)
        .filter(|&k| {
            let (a, b, c) = (outline[(k + n - 1) % n], outline[k], outline[(k + 1) % n]);
            (b - a).normalize().perp_dot((c - b).normalize()).abs() > 1e-6
        })
        .map(|k| outline[k])
        .collect();
    if corners.len() != 3 || flat_sides > 1 {
        return Err(none);
    }
    let side = |k: usize| (corners[k], corners[(k + 1) % 3]);
    let pressed = (0..3).min_by(|&i, &j| distance_to_line(press, side(i)).total_cmp(&distance_to_line(press, side(j)))).ok_or(none)?;
    // The base: the other side the drag's ray meets first.
    let way = towards - press;
    let base = (0..3)
        .filter(|&k| k != pressed)
        .filter_map(|k| ray_hits(press, way, side(k)).map(|t| (k, t)))
        .min_by(|p, q| p.1.total_cmp(&q.1))
        .map(|(k, _)| k)
        .ok_or(none)?;
    let (a, c) = side(base);
    let ear = corners[(base + 2) % 3];
    let (ab, cb) = (ear.distance(a), ear.distance(c));
    if (ab - cb).abs() > EQUAL * ab.max(cb) {
        return Err(RabbitEarLines::Unequal);
    }
    // The incentre, and the foot of the spine on the base (its middle).
    let ac = a.distance(c);
    let centre = (a * cb + c * ab + ear * ac) / (ab + cb + ac);
    let foot = 0.5 * (a + c);
    if centre.distance(ear) < ON_LINE || centre.distance(foot) < ON_LINE {
        return Err(none);
    }
    let past = |p: DVec2, q: DVec2| {
        let d = (q - p) * PAST_ENDS;
        [p - d, q + d]
    };
    // Each halving line ends on the spine: a face is creased only where the line crosses it from edge to
    // edge, so the face across the spine (the line would go on through it to a side) is not.
    Ok([past(ear, foot), past(a, centre), past(c, centre)])
}

/// The layers a rabbit ear pressed on face `f` takes as one: for each piece
/// of the pressed triangle (the faces joined to `f` across flat creases),
/// it and the faces lying exactly on it (the same outline on the table).
pub fn stacked_pieces(paper: &Paper, f: FaceId) -> Vec<Vec<FaceId>> {
    if (f as usize) >= paper.faces.len() {
        return Vec::new();
    }
    let outline = |g: usize| -> Vec<DVec2> { paper.faces[g].vertices.iter().map(|&v| paper.pos[v as usize].truncate()).collect() };
    let same_outline = |p: &[DVec2], q: &[DVec2]| p.len() == q.len() && p.iter().all(|a| q.iter().any(|b| a.distance(*b) < ON_LINE));
    let pieces = crate::hinges::flat_region(paper, f);
    pieces
        .iter()
        .map(|&g| {
            let shape = outline(g as usize);
            (0..paper.faces.len()).filter(|&h| same_outline(&shape, &outline(h))).map(|h| h as FaceId).collect::<Vec<_>>()
        })
        .filter(|group| group.len() > 1)
        .collect()
}

fn distance_to_line(p: DVec2, (a, b): (DVec2, DVec2)) -> f64 {
    let d = b - a;
    let t = ((p - a).dot(d) / d.length_squared()).clamp(0.0, 1.0);
    p.distance(a + d * t)
}

/// Where along the ray from `from` along `way` it meets the segment (a parameter > 0), if it does.
fn ray_hits(from: DVec2, way: DVec2, (a, b): (DVec2, DVec2)) -> Option<f64> {
    let e = b - a;
    let det = way.perp_dot(e);
    if det.abs() < 1e-15 {
        return None;
    }
    let w = a - from;
    let (t, s) = (w.perp_dot(e) / det, w.perp_dot(way) / det);
    (t > 0.0 && (-1e-9..=1.0 + 1e-9).contains(&s)).then_some(t)
}

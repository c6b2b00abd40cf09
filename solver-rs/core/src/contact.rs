//! Contact while a flap turns: the faces that turn must not pass through
//! the faces that stay. Paper has no thickness here, so two faces meet when
//! they cross: each reaches through the other's plane where the other is.
//! Faces lying in one plane (stacked flat, or landing on a stack) do not
//! cross — their order is the layer solver's business — and faces that meet
//! only along the line the flap turns about (the hinge, where layers fold
//! round one another) do not either. (A face lying flat on a turning face
//! where the turn starts, on the side it turns to, is met at once: the
//! layers say so, not this geometry; see `Sheet::set_rotation`.)

use glam::DVec3;

use crate::model::{FaceId, Paper};

/// Distances below this (world units) count as touching, not crossing:
/// above the springs' noise on a rigid turn (some 1e-9), far below a layer.
const TOUCH: f64 = 1e-6;

/// The faces that stay while a flap turns, indexed by their boxes (an
/// R-tree, `crate::spatial`): made once for a step of the turn, during
/// which they do not move, and asked about every turning face.
pub struct StillFaces {
    faces: Vec<FaceId>,
    boxes: Vec<(DVec3, DVec3)>,
    index: crate::spatial::BoxIndex,
}

impl StillFaces {
    pub fn new(paper: &Paper, faces: &[FaceId]) -> Self {
        let boxes = boxes_of(paper, faces);
        let index = crate::spatial::BoxIndex::new(boxes.iter().copied());
        StillFaces { faces: faces.to_vec(), boxes, index }
    }
}

/// Each face's box, `TOUCH` larger all round.
fn boxes_of(paper: &Paper, faces: &[FaceId]) -> Vec<(DVec3, DVec3)> {
    faces
        .iter()
        .map(|&f| {
            let vertices = &paper.faces[f as usize].vertices;
            vertices.iter().fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), &v| {
                let p = paper.pos[v as usize];
                (lo.min(p - TOUCH), hi.max(p + TOUCH))
            })
        })
        .collect()
}

/// A pair of faces, one turning and one still, that cross each other in the
/// paper as it lies now; none when the turning faces pass clear. Pairs that
/// share a vertex (joined at the hinge) are not looked at, nor crossings
/// that lie on the line through `origin` along the unit `axis`. The still
/// faces near each turning face are looked at by their boxes' lowest x
/// (then their place in the list): the order a sweep along x gives.
pub fn crossing(paper: &Paper, turning: &[FaceId], still: &StillFaces, origin: DVec3, axis: DVec3) -> Option<(FaceId, FaceId)> {
    let turning_boxes = boxes_of(paper, turning);
    let mut near: Vec<usize> = Vec::new();
    for (k, &m) in turning.iter().enumerate() {
        let (lo, hi) = turning_boxes[k];
        near.clear();
        near.extend(still.index.meeting(lo, hi).map(|i| i as usize));
        near.sort_unstable_by(|&i, &j| still.boxes[i].0.x.total_cmp(&still.boxes[j].0.x).then(i.cmp(&j)));
        for &i in &near {
            let s = still.faces[i];
            let shares = paper.faces[m as usize].vertices.iter().any(|v| paper.faces[s as usize].vertices.contains(v));
            if !shares && faces_cross(paper, m, s, origin, axis) {
                return Some((m, s));
            }
        }
    }
    None
}

/// Whether faces `f` and `g` (convex, planar) cross: the parts of the line
/// where their planes meet that lie inside each overlap by more than
/// `TOUCH`, away from the turning axis.
fn faces_cross(paper: &Paper, f: FaceId, g: FaceId, origin: DVec3, axis: DVec3) -> bool {
    let points = |h: FaceId| -> Vec<DVec3> { paper.faces[h as usize].vertices.iter().map(|&v| paper.pos[v as usize]).collect() };
    let (p, q) = (points(f), points(g));
    let plane = |pts: &[DVec3]| -> Option<(DVec3, f64)> {
        let n = (1..pts.len() - 1).map(|k| (pts[k] - pts[0]).cross(pts[k + 1] - pts[0])).sum::<DVec3>().normalize_or_zero();
        (n != DVec3::ZERO).then(|| (n, n.dot(pts[0])))
    };
    let (Some((nf, df)), Some((ng, dg))) = (plane(&p), plane(&q)) else { return false };
    let direction = nf.cross(ng);
    if direction.length() < 1e-9 {
        return false; // parallel planes: stacked, or apart
    }
    let direction = direction.normalize();
    // The part of each face's outline on the other's plane, as an interval along the planes' line.
    let span = |pts: &[DVec3], n: DVec3, d: f64| -> Option<(f64, f64)> {
        let side: Vec<f64> = pts.iter().map(|x| n.dot(*x) - d).collect();
        if side.iter().all(|&s| s > -TOUCH) || side.iter().all(|&s| s < TOUCH) {
            return None; // on one side of the plane, or touching it
        }
        let mut range = (f64::INFINITY, f64::NEG_INFINITY);
        for k in 0..pts.len() {
            let (a, b) = (pts[k], pts[(k + 1) % pts.len()]);
            let (sa, sb) = (side[k], side[(k + 1) % pts.len()]);
            let mut take = |x: DVec3| {
                let t = direction.dot(x);
                range = (range.0.min(t), range.1.max(t));
            };
            if sa.abs() <= TOUCH {
                take(a);
            }
            if (sa > TOUCH && sb < -TOUCH) || (sa < -TOUCH && sb > TOUCH) {
                take(a.lerp(b, sa / (sa - sb)));
            }
        }
        (range.0 <= range.1).then_some(range)
    };
    let (Some(a), Some(b)) = (span(&p, ng, dg), span(&q, nf, df)) else { return false };
    let (from, to) = (a.0.max(b.0), a.1.min(b.1));
    if to - from <= TOUCH {
        return false;
    }
    // Where they cross: a point of the planes' line in the overlap. On the axis, it is where the layers fold round.
    let on_line = {
        // A point on both planes: solve along nf × ng.
        let (n1, n2) = (nf, ng);
        let c = n1.dot(n2);
        let det = 1.0 - c * c;
        let (c1, c2) = ((df - dg * c) / det, (dg - df * c) / det);
        c1 * n1 + c2 * n2
    };
    let at = |t: f64| on_line + direction * (t - direction.dot(on_line));
    let off_axis = |x: DVec3| (x - origin).reject_from_normalized(axis).length() > 10.0 * TOUCH;
    off_axis(at(from)) || off_axis(at(to)) || off_axis(at(0.5 * (from + to)))
}

/// Where a planned fold's path first passes one face through another, as
/// thick paper folds it: every face off its plane by its layer (`layer`
/// world units a layer, counted from the middle of its stack), going from
/// its layer before the fold to its layer in `after` (the paper once
/// folded, the same faces; None: the layers stay), each crease turning
/// midway between the layers of its two faces by `change(e, t)` at `t`
/// of the way. Sampled at `samples` steps strictly between the ends;
/// pairs of faces joined at a vertex, or moving as one, are not looked at.
/// None: the path passes clear at every sample. All pairs at every sample:
/// a measurement (`examples/path_contact.rs`), not for a frame's budget.
pub fn path_crossing(
    paper: &Paper,
    fixed: FaceId,
    change: impl Fn(crate::model::EdgeId, f64) -> f64,
    samples: usize,
    layer: f64,
    after: Option<&Paper>,
) -> Option<(f64, FaceId, FaceId)> {
    use crate::kinematics::face_motions;
    let start: Vec<DVec3> = crate::layers::centred_offsets(paper).into_iter().map(|o| o * layer).collect();
    let faces = paper.faces.len();
    let joined = |f: usize, g: usize| paper.faces[f].vertices.iter().any(|v| paper.faces[g].vertices.contains(v));
    let end = face_motions(paper, fixed, |e| change(e, 1.0), |g, h| 0.5 * (start[g as usize] + start[h as usize]));
    // The layers' offsets where the fold ends, in each face's frame before it.
    let finish: Vec<DVec3> = match after {
        Some(after) => crate::layers::centred_offsets(after)
            .into_iter()
            .enumerate()
            .map(|(f, o)| end[f].matrix3.inverse() * (o * layer))
            .collect(),
        None => start.clone(),
    };
    for k in 1..samples {
        let t = k as f64 / samples as f64;
        let thickness: Vec<DVec3> = start.iter().zip(&finish).map(|(a, b)| a.lerp(*b, t)).collect();
        let lift = |g: FaceId, h: FaceId| 0.5 * (thickness[g as usize] + thickness[h as usize]);
        let motions = face_motions(paper, fixed, |e| change(e, t), lift);
        let polygons: Vec<Vec<DVec3>> = (0..faces)
            .map(|f| paper.faces[f].vertices.iter().map(|&v| motions[f].transform_point3(paper.pos[v as usize] + thickness[f])).collect())
            .collect();
        for f in 0..faces {
            for g in f + 1..faces {
                let together = motions[f].abs_diff_eq(motions[g], 1e-9);
                if together || joined(f, g) {
                    continue;
                }
                if polygons_cross(&polygons[f], &polygons[g]) {
                    return Some((t, f as FaceId, g as FaceId));
                }
            }
        }
    }
    None
}

/// Whether two convex planar polygons cross: each reaches through the
/// other's plane, and the parts of the planes' line inside each overlap by
/// more than `TOUCH`.
pub fn polygons_cross(p: &[DVec3], q: &[DVec3]) -> bool {
    polygons_cross_within(p, q, TOUCH)
}

/// [`polygons_cross`], distances below `touch` counting as touching.
pub fn polygons_cross_within(p: &[DVec3], q: &[DVec3], touch: f64) -> bool {
    let plane = |pts: &[DVec3]| -> Option<(DVec3, f64)> {
        let n = (1..pts.len() - 1).map(|k| (pts[k] - pts[0]).cross(pts[k + 1] - pts[0])).sum::<DVec3>().normalize_or_zero();
        (n != DVec3::ZERO).then(|| (n, n.dot(pts[0])))
    };
    let (Some((nf, df)), Some((ng, dg))) = (plane(p), plane(q)) else { return false };
    let direction = nf.cross(ng);
    if direction.length() < 1e-9 {
        return false;
    }
    let direction = direction.normalize();
    let span = |pts: &[DVec3], n: DVec3, d: f64| -> Option<(f64, f64)> {
        let side: Vec<f64> = pts.iter().map(|x| n.dot(*x) - d).collect();
        if side.iter().all(|&s| s > -touch) || side.iter().all(|&s| s < touch) {
            return None;
        }
        let mut range = (f64::INFINITY, f64::NEG_INFINITY);
        for k in 0..pts.len() {
            let (a, b) = (pts[k], pts[(k + 1) % pts.len()]);
            let (sa, sb) = (side[k], side[(k + 1) % pts.len()]);
            let mut take = |x: DVec3| {
                let t = direction.dot(x);
                range = (range.0.min(t), range.1.max(t));
            };
            if sa.abs() <= touch {
                take(a);
            }
            if (sa > touch && sb < -touch) || (sa < -touch && sb > touch) {
                take(a.lerp(b, sa / (sa - sb)));
            }
        }
        (range.0 <= range.1).then_some(range)
    };
    let (Some(a), Some(b)) = (span(p, ng, dg), span(q, nf, df)) else { return false };
    a.1.min(b.1) - a.0.max(b.0) > touch
}

//! Layer order: which of several faces lying in one plane is on top.
//!
//! Each face keeps an integer `layer`, an offset in layer units along its own
//! front normal. The world offset of a face is `layer · front_normal`, so a
//! face that turns over (its normal flips) keeps its place in its own stack
//! while the stack as a whole reverses — exactly what paper does. Folds and
//! squashes update the layers of the faces they bring into contact.

use glam::{DVec2, DVec3};

use crate::model::{FaceId, Paper};
use crate::spatial::BoxIndex;
use crate::plain::MinMax;

/// Two faces are coplanar when their normals agree this closely and their
/// planes are this close (world units): loose enough for a settled model.
const PARALLEL_COSINE: f64 = 1.0 - 1e-5;
const PLANE_DISTANCE: f64 = 1e-3;
/// Overlaps thinner than this (world units) are contact along a border.
const OVERLAP_TOLERANCE: f64 = 1e-6;

/// Which way a face's normal points along `direction`: +1, −1, or 0 when
/// the face is closer to edge-on than 60°.
fn facing(normal: DVec3, direction: DVec3) -> i32 {
    let d = normal.dot(direction);
    if d > 0.5 {
        1
    } else if d < -0.5 {
        -1
    } else {
        0
    }
}

/// A face's loop in 2D coordinates of the plane perpendicular to `normal`.
fn project(paper: &Paper, f: FaceId, u: DVec3, v: DVec3) -> Vec<DVec2> {
    paper.faces[f as usize]
        .vertices
        .iter()
        .map(|&k| {
            let p = paper.pos[k as usize];
            DVec2::new(p.dot(u), p.dot(v))
        })
        .collect()
}

fn plane_basis(normal: DVec3) -> (DVec3, DVec3) {
    let u = normal.any_orthonormal_vector();
    (u, normal.cross(u))
}

/// Do two convex polygons overlap in more than a border (separating axes)?
fn convex_overlap(a: &[DVec2], b: &[DVec2]) -> bool {
    convex_overlap_by(a, b, OVERLAP_TOLERANCE)
}

/// Whether two convex outlines overlap by more than `tolerance` across every separating axis.
fn convex_overlap_by(a: &[DVec2], b: &[DVec2], tolerance: f64) -> bool {
    for polygon in [a, b] {
        let n = polygon.len();
        for i in 0..n {
            let edge = polygon[(i + 1) % n] - polygon[i];
            let axis = edge.perp().normalize_or_zero();
            if axis == DVec2::ZERO {
                continue;
            }
            let range = |poly: &[DVec2]| {
                poly.iter()
                    .map(|p| p.dot(axis))
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| (lo.least(x), hi.most(x)))
            };
            let (a_lo, a_hi) = range(a);
            let (b_lo, b_hi) = range(b);
            if a_hi.least(b_hi) - a_lo.most(b_lo) <= tolerance {
                return false;
            }
        }
    }
    true
}

/// Each face's axis-aligned box in the world, grown by `margin` on every side.
pub(crate) fn face_boxes(paper: &Paper, margin: f64) -> Vec<(DVec3, DVec3)> {
    paper
        .faces
        .iter()
        .map(|face| {
            face.vertices.iter().fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), &v| {
                let p = paper.pos[v as usize];
                (lo.least(p - margin), hi.most(p + margin))
            })
        })
        .collect()
}

/// Faces f and g lie in one plane and overlap there.
pub fn stacked(paper: &Paper, f: FaceId, g: FaceId) -> bool {
    stacked_within(paper, f, g, OVERLAP_TOLERANCE)
}

/// [`stacked`], the overlap counted only beyond `tolerance` (world units):
/// faces that meet along a line, the springs leaving them a hair over each
/// other there, are not stacked.
pub fn stacked_within(paper: &Paper, f: FaceId, g: FaceId, tolerance: f64) -> bool {
    let (nf, ng) = (paper.face_normal(f), paper.face_normal(g));
    if nf.dot(ng).abs() < PARALLEL_COSINE {
        return false;
    }
    if (paper.face_centroid(g) - paper.face_centroid(f)).dot(nf).abs() > PLANE_DISTANCE {
        return false;
    }
    let (u, v) = plane_basis(nf);
    convex_overlap_by(&project(paper, f, u, v), &project(paper, g, u, v), tolerance)
}

/// After a rotation: the faces that moved and now lie in one plane with faces
/// that did not are stacked onto them, on the side they came from. The moved
/// faces turned over as a group, so their own order is already reversed; the
/// group is shifted past the stationary stack. `landing` maps a point of the
/// rotated face as it was before to the direction it travelled at mid-fold.
pub fn stack_moved_faces(paper: &mut Paper, before: &[DVec3], rotated: FaceId, landing: impl Fn(DVec3) -> DVec3) {
    // A vertex of the fold line turns in place, off by no more than twice
    // its distance from the axis (a line of creases holds vertices within
    // LINE_TOLERANCE of it; the springs leave them about 1e-6 off): a still
    // face that shares it has not moved.
    let moved_vertex: Vec<bool> = paper
        .pos
        .iter()
        .zip(before)
        .map(|(p, q)| p.distance(*q) > 2.0 * crate::hinges::LINE_TOLERANCE)
        .collect();
    let face_count = paper.faces.len() as FaceId;
    let moved: Vec<bool> = (0..face_count)
        .map(|f| paper.faces[f as usize].vertices.iter().any(|&v| moved_vertex[v as usize]))
        .collect();
    let moved_faces: Vec<FaceId> = (0..face_count).filter(|&f| moved[f as usize]).collect();
    let still_faces: Vec<FaceId> = (0..face_count).filter(|&f| !moved[f as usize]).collect();

    // The first contact decides the plane; the rotated face's contacts first,
    // each face's in handle order. Faces stacked on one another have boxes
    // that meet (the boxes a plane's distance larger): only those are looked at.
    let boxes = face_boxes(paper, 2.0 * PLANE_DISTANCE);
    let still_index = BoxIndex::new(still_faces.iter().map(|&g| boxes[g as usize]));
    let mut near: Vec<u32> = Vec::new();
    let mut contact = None;
    'search: for &f in std::iter::once(&rotated).chain(&moved_faces) {
        if !moved[f as usize] {
            continue;
        }
        let (lo, hi) = boxes[f as usize];
        near.clear();
        near.extend(still_index.meeting(lo, hi));
        near.sort_unstable();
        for &k in &near {
            let g = still_faces[k as usize];
            if stacked(paper, f, g) {
                contact = Some(g);
                break 'search;
            }
        }
    }
    let Some(reference) = contact else { return };
    let up = paper.face_normal(reference);
    let plane_point = paper.face_centroid(reference);
    let in_plane = |paper: &Paper, f: FaceId| {
        paper.face_normal(f).dot(up).abs() >= PARALLEL_COSINE
            && (paper.face_centroid(f) - plane_point).dot(up).abs() <= PLANE_DISTANCE
    };
    let group: Vec<FaceId> = moved_faces.iter().copied().filter(|&f| in_plane(paper, f)).collect();
    let group_index = BoxIndex::new(group.iter().map(|&f| boxes[f as usize]));
    let below: Vec<FaceId> = still_faces
        .iter()
        .copied()
        .filter(|&g| {
            let (lo, hi) = boxes[g as usize];
            in_plane(paper, g) && group_index.meeting(lo, hi).any(|k| stacked(paper, group[k as usize], g))
        })
        .collect();
    let offset = |paper: &Paper, f: FaceId| paper.faces[f as usize].layer * facing(paper.face_normal(f), up);

    let start: DVec3 = {
        let face = &paper.faces[rotated as usize];
        face.vertices.iter().map(|&v| before[v as usize]).sum::<DVec3>() / face.vertices.len() as f64
    };
    let side = landing(start).dot(up);
    let group_offsets: Vec<i32> = group.iter().map(|&f| offset(paper, f)).collect();
    let still_offsets: Vec<i32> = below.iter().map(|&g| offset(paper, g)).collect();
    let shift = if side >= 0.0 {
        let top = still_offsets.iter().max().copied().unwrap_or(0);
        let lowest = group_offsets.iter().min().copied().unwrap_or(0);
        (top + 1 - lowest).max(0)
    } else {
        let bottom = still_offsets.iter().min().copied().unwrap_or(0);
        let highest = group_offsets.iter().max().copied().unwrap_or(0);
        (bottom - 1 - highest).min(0)
    };
    for (&f, &o) in group.iter().zip(&group_offsets) {
        let sign = facing(paper.face_normal(f), up);
        paper.faces[f as usize].layer = (o + shift) * sign;
    }
}

/// Before a squash along `view`: every face's layer is set from its depth,
/// so that faces squashed into one plane keep the order they had in depth
/// (nearer the eye = on top). Faces at one depth keep their current order.
pub fn order_by_depth(paper: &mut Paper, view: DVec3) {
    let face_count = paper.faces.len() as FaceId;
    let towards_eye = -view;
    let (u, v) = plane_basis(view);
    let outlines: Vec<Vec<DVec2>> = (0..face_count).map(|f| project(paper, f, u, v)).collect();
    let facings: Vec<i32> = (0..face_count).map(|f| facing(paper.face_normal(f), towards_eye)).collect();
    let depth_bins: Vec<i64> = (0..face_count)
        .map(|f| (paper.face_centroid(f).dot(view) / 1e-4).round() as i64)
        .collect();
    let current: Vec<i32> = (0..face_count)
        .map(|f| paper.faces[f as usize].layer * facings[f as usize])
        .collect();
    // Farthest first; within a depth, lowest layer first.
    let mut order: Vec<FaceId> = (0..face_count).collect();
    order.sort_by_key(|&f| (std::cmp::Reverse(depth_bins[f as usize]), current[f as usize], f));
    let boxes: Vec<(DVec2, DVec2)> = outlines
        .iter()
        .map(|o| o.iter().fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), p| (lo.least(*p), hi.most(*p))))
        .collect();
    // Each face above every face before it in that order whose outline it
    // overlaps: those are looked for among the faces whose boxes meet its own.
    let flat = |(lo, hi): (DVec2, DVec2)| (lo.extend(0.0), hi.extend(0.0));
    let index = BoxIndex::new(boxes.iter().map(|&b| flat(b)));
    let mut rank = vec![0usize; face_count as usize];
    for (k, &f) in order.iter().enumerate() {
        rank[f as usize] = k;
    }
    let mut height = vec![0i32; face_count as usize];
    for (k, &f) in order.iter().enumerate() {
        let (lo, hi) = flat(boxes[f as usize]);
        let mut h = 0;
        for g in index.meeting(lo, hi) {
            if rank[g as usize] < k && convex_overlap(&outlines[f as usize], &outlines[g as usize]) {
                h = h.max(height[g as usize] + 1);
            }
        }
        height[f as usize] = h;
    }
    for f in 0..face_count as usize {
        if facings[f] != 0 {
            paper.faces[f].layer = height[f] * facings[f];
        }
    }
}

/// FOLD `faceOrders`: `[f, g, s]` for every pair of stacked faces, s = +1 when
/// f lies above g on the side g's normal points to, −1 below. Candidates come from a sweep over the faces' boxes (sorted by their
/// lowest x), so the work grows with the pairs that come near each other,
/// not with the square of the faces; the pairs are listed in handle order.
pub fn face_orders(paper: &Paper) -> Vec<[i32; 3]> {
    let boxes = face_boxes(paper, PLANE_DISTANCE);
    let mut by_x: Vec<FaceId> = (0..paper.faces.len() as FaceId).collect();
    by_x.sort_by(|&f, &g| boxes[f as usize].0.x.total_cmp(&boxes[g as usize].0.x));
    let mut pairs = Vec::new();
    for (k, &f) in by_x.iter().enumerate() {
        let (lo, hi) = boxes[f as usize];
        for &g in &by_x[k + 1..] {
            let (glo, ghi) = boxes[g as usize];
            if glo.x > hi.x {
                break;
            }
            if glo.y <= hi.y && lo.y <= ghi.y && glo.z <= hi.z && lo.z <= ghi.z {
                pairs.push((f.min(g), f.max(g)));
            }
        }
    }
    pairs.sort_unstable();
    let mut orders = Vec::new();
    for (f, g) in pairs {
        if !stacked(paper, f, g) {
            continue;
        }
        let ng = paper.face_normal(g);
        let f_offset = paper.faces[f as usize].layer * facing(paper.face_normal(f), ng);
        let g_offset = paper.faces[g as usize].layer;
        if f_offset != g_offset {
            orders.push([f as i32, g as i32, if f_offset > g_offset { 1 } else { -1 }]);
        }
    }
    orders
}

/// The part of convex polygon `subject` inside convex polygon `clip` (both
/// counter-clockwise or both clockwise), by Sutherland–Hodgman.
fn clip_convex(subject: &[DVec2], clip: &[DVec2]) -> Vec<DVec2> {
    let orientation: f64 = (0..clip.len())
        .map(|i| clip[i].perp_dot(clip[(i + 1) % clip.len()]))
        .sum();
    let sign = if orientation >= 0.0 { 1.0 } else { -1.0 };
    let mut out = subject.to_vec();
    for i in 0..clip.len() {
        let (p, q) = (clip[i], clip[(i + 1) % clip.len()]);
        let inside = |x: DVec2| sign * (q - p).perp_dot(x - p) >= 0.0;
        let input = std::mem::take(&mut out);
        for k in 0..input.len() {
            let (a, b) = (input[k], input[(k + 1) % input.len()]);
            let (ia, ib) = (inside(a), inside(b));
            if ia {
                out.push(a);
            }
            if ia != ib {
                let (da, db) = ((q - p).perp_dot(a - p), (q - p).perp_dot(b - p));
                out.push(a + (b - a) * (da / (da - db)));
            }
        }
        if out.is_empty() {
            break;
        }
    }
    out
}

/// The pairs of stacked faces (f < g) and, per face, the lowest handle of
/// its stack (faces joined by overlaps in one plane; a face alone is its
/// own stack).
pub fn stacks(paper: &Paper) -> (Vec<(FaceId, FaceId)>, Vec<usize>) {
    let face_count = paper.faces.len();
    // Candidates by a sweep over bounding boxes (sorted by their low x):
    // only faces whose boxes meet can be stacked.
    let boxes = face_boxes(paper, PLANE_DISTANCE);
    let mut by_low_x: Vec<FaceId> = (0..face_count as FaceId).collect();
    by_low_x.sort_by(|&a, &b| boxes[a as usize].0.x.total_cmp(&boxes[b as usize].0.x).then(a.cmp(&b)));
    let mut pairs = Vec::new();
    for (k, &f) in by_low_x.iter().enumerate() {
        let (lo, hi) = boxes[f as usize];
        for &g in &by_low_x[k + 1..] {
            let (glo, ghi) = boxes[g as usize];
            if glo.x > hi.x {
                break;
            }
            let meet = lo.y <= ghi.y && glo.y <= hi.y && lo.z <= ghi.z && glo.z <= hi.z;
            if meet && stacked(paper, f.min(g), f.max(g)) {
                pairs.push((f.min(g), f.max(g)));
            }
        }
    }
    pairs.sort_unstable();
    let mut root: Vec<usize> = (0..face_count).collect();
    for &(f, g) in &pairs {
        let (a, b) = (find(&mut root, f as usize), find(&mut root, g as usize));
        root[a.max(b)] = a.min(b);
    }
    for f in 0..face_count {
        root[f] = find(&mut root, f);
    }
    (pairs, root)
}

fn find(root: &mut [usize], mut x: usize) -> usize {
    while root[x] != x {
        root[x] = root[root[x]];
        x = root[x];
    }
    x
}

/// Each face's offset from its plane as drawn (`layer` along its normal, in
/// layer units), measured from the middle of its stack: stacks of different
/// depth then share one middle, as the layers of a flap folded into another
/// stack sit round its middle.
pub fn centred_offsets(paper: &Paper) -> Vec<DVec3> {
    let (_, root) = stacks(paper);
    let offsets: Vec<DVec3> = (0..paper.faces.len() as FaceId)
        .map(|f| paper.face_normal(f) * f64::from(paper.faces[f as usize].layer))
        .collect();
    let mut sum = vec![DVec3::ZERO; offsets.len()];
    let mut count = vec![0u32; offsets.len()];
    for (f, &o) in offsets.iter().enumerate() {
        sum[root[f]] += o;
        count[root[f]] += 1;
    }
    offsets
        .iter()
        .enumerate()
        .map(|(f, &o)| o - sum[root[f]] / f64::from(count[root[f]]))
        .collect()
}

/// After a collapse: the layers of every stack of faces, from the way the
/// faces approached their places. `near(f, p)` is where crease-pattern point
/// p of face f was shortly before the end of the motion. For two stacked
/// faces, the one that was higher there (at a point of their overlap, along
/// the stack's normal) is on top; two faces that arrive already lying
/// together (moved as one) keep the order they had (`previous` layers with
/// `previous_normals`). Layers are the heights in the stack, from the
/// bottom, as a longest path over these relations; a cycle (faces that
/// would have to pass through each other) is broken at the lowest handle.
pub fn stack_by_approach(
    paper: &mut Paper,
    near: impl Fn(FaceId, DVec2) -> DVec3,
    previous: &[i32],
    previous_normals: &[DVec3],
) {
    let face_count = paper.faces.len();
    let normals: Vec<DVec3> = (0..face_count as FaceId)
        .map(|f| paper.face_normal(f))
        .collect();
    let (pairs, root) = stacks(paper);
    let mut up_of: Vec<Option<DVec3>> = vec![None; face_count];
    for &(f, g) in &pairs {
        let r = root[f as usize];
        up_of[f as usize] = Some(normals[r]);
        up_of[g as usize] = Some(normals[r]);
    }
    // below[g] lists the faces directly under g, in the stack's "up" sense.
    let mut below: Vec<Vec<FaceId>> = vec![Vec::new(); face_count];
    for &(f, g) in &pairs {
        {
            let up = up_of[f as usize].expect("stacked faces have an up");
            let (u, v) = plane_basis(up);
            let (pf, pg) = (project(paper, f, u, v), project(paper, g, u, v));
            let overlap = clip_convex(&pf, &pg);
            if overlap.is_empty() {
                continue;
            }
            let middle = overlap.iter().sum::<DVec2>() / overlap.len() as f64;
            let height = paper.face_centroid(f).dot(up);
            let point = u * middle.x + v * middle.y + up * height;
            let (cf, cg) = (paper.cp_of_world(f, point), paper.cp_of_world(g, point));
            let depth = (near(g, cg) - near(f, cf)).dot(up);
            let g_above = if depth.abs() > 1e-9 {
                depth > 0.0
            } else {
                // Arrived together: the old order along f's old normal,
                // which is f's normal now, read along `up`.
                let reference = previous_normals[f as usize];
                let old_g = previous[g as usize] * facing(previous_normals[g as usize], reference);
                let old_f = previous[f as usize];
                if old_g == old_f {
                    continue;
                }
                (old_g > old_f) == (normals[f as usize].dot(up) > 0.0)
            };
            if g_above {
                below[g as usize].push(f);
            } else {
                below[f as usize].push(g);
            }
        }
    }
    // Longest path from the bottom, Kahn's order; ties and cycles by handle.
    let mut above: Vec<Vec<FaceId>> = vec![Vec::new(); face_count];
    let mut waiting: Vec<usize> = below.iter().map(Vec::len).collect();
    for (g, list) in below.iter().enumerate() {
        for &f in list {
            above[f as usize].push(g as FaceId);
        }
    }
    let mut height = vec![0i32; face_count];
    let mut done = vec![false; face_count];
    let mut ready: std::collections::BTreeSet<FaceId> = (0..face_count as FaceId)
        .filter(|&f| waiting[f as usize] == 0)
        .collect();
    for _ in 0..face_count {
        let f = match ready.pop_first() {
            Some(f) => f,
            // A cycle: take the lowest handle still waiting.
            None => (0..face_count as FaceId)
                .find(|&f| !done[f as usize])
                .expect("faces remain"),
        };
        done[f as usize] = true;
        for &g in &above[f as usize] {
            height[g as usize] = height[g as usize].max(height[f as usize] + 1);
            if !done[g as usize] {
                waiting[g as usize] = waiting[g as usize].saturating_sub(1);
                if waiting[g as usize] == 0 {
                    ready.insert(g);
                }
            }
        }
    }
    for f in 0..face_count {
        paper.faces[f].layer = match up_of[f] {
            Some(up) => height[f] * if normals[f].dot(up) >= 0.0 { 1 } else { -1 },
            None => 0,
        };
    }
}

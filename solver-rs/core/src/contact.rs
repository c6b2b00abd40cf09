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
use crate::plain::MinMax;

/// Distances below this (world units) count as touching, not crossing:
/// above the springs' noise on a rigid turn (some 1e-9), far below a layer.
const TOUCH: f64 = 1e-6;

/// The faces that stay while a flap turns, indexed by their boxes (an
/// R-tree, `crate::spatial`): made once for a turn, during which they do
/// not move (`Sheet::set_rotation` keeps it), and asked about every turning
/// face at every step.
#[derive(Clone, Debug)]
pub struct StillFaces {
    faces: Vec<FaceId>,
    boxes: Vec<(DVec3, DVec3)>,
    index: crate::spatial::BoxIndex,
    /// Each face's outline and plane (unit normal, offset; none: degenerate), as it lies.
    outlines: Vec<Vec<DVec3>>,
    planes: Vec<Option<(DVec3, f64)>>,
    /// Many faces in one plane (a flat stack), each such plane's faces in an
    /// index of their own: a turning face that does not reach through the
    /// plane cannot cross any of them, and none is looked at.
    groups: Vec<PlaneGroup>,
    /// The faces in no group, in an index of their own (ids: their place in `faces`).
    loose: Vec<u32>,
    loose_index: crate::spatial::BoxIndex,
}

/// Still faces lying in one plane ([`StillFaces`]).
#[derive(Clone, Debug)]
struct PlaneGroup {
    /// The plane (unit normal, offset), one member's.
    plane: (DVec3, f64),
    /// How far the members' planes are from it: the most |Δnormal| and |Δoffset|.
    normal_spread: f64,
    offset_spread: f64,
    /// Their places in `StillFaces::faces`.
    members: Vec<u32>,
    index: crate::spatial::BoxIndex,
}

/// The fewest faces in one plane that get a [`PlaneGroup`].
const GROUP_FACES: usize = 8;

impl StillFaces {
    pub fn new(paper: &Paper, faces: &[FaceId]) -> Self {
        Self::new_at(paper, &paper.pos, faces)
    }

    /// [`StillFaces::new`] with the vertices at `pos` (where they lay when a turn began).
    pub fn new_at(paper: &Paper, pos: &[DVec3], faces: &[FaceId]) -> Self {
        let boxes = boxes_of(paper, pos, faces);
        let index = crate::spatial::BoxIndex::new(boxes.iter().copied());
        let outlines: Vec<Vec<DVec3>> = faces
            .iter()
            .map(|&f| paper.faces[f as usize].vertices.iter().map(|&v| pos[v as usize]).collect())
            .collect();
        let planes: Vec<Option<(DVec3, f64)>> = outlines.iter().map(|o| plane_of(o)).collect();
        // Planes one way round (the larger part of the normal positive), to 10⁻⁹.
        let canonical = |(n, d): (DVec3, f64)| {
            let a = n.abs();
            let k = if a.x >= a.y && a.x >= a.z { 0 } else if a.y >= a.z { 1 } else { 2 };
            if n[k] < 0.0 {
                (-n, -d)
            } else {
                (n, d)
            }
        };
        let key = |(n, d): (DVec3, f64)| [n.x, n.y, n.z, d].map(|x| (x * 1e9).round() as i64);
        let mut by_plane: crate::fast_hash::FastMap<[i64; 4], Vec<u32>> = Default::default();
        for (i, plane) in planes.iter().enumerate() {
            if let Some(plane) = plane {
                by_plane.entry(key(canonical(*plane))).or_default().push(i as u32);
            }
        }
        let mut in_group = vec![false; faces.len()];
        let mut groups: Vec<PlaneGroup> = by_plane
            .into_values()
            .filter(|members| members.len() >= GROUP_FACES)
            .map(|members| {
                let plane = canonical(planes[members[0] as usize].expect("grouped by its plane"));
                let (mut normal_spread, mut offset_spread) = (0.0f64, 0.0f64);
                for &i in &members {
                    in_group[i as usize] = true;
                    let (n, d) = canonical(planes[i as usize].expect("grouped by its plane"));
                    normal_spread = normal_spread.most((n - plane.0).length());
                    offset_spread = offset_spread.most((d - plane.1).abs());
                }
                let index = crate::spatial::BoxIndex::new(members.iter().map(|&i| boxes[i as usize]));
                PlaneGroup { plane, normal_spread, offset_spread, members, index }
            })
            .collect();
        // In a fixed order (the hash map's is not).
        groups.sort_unstable_by_key(|g| g.members[0]);
        let loose: Vec<u32> = (0..faces.len() as u32).filter(|&i| !in_group[i as usize]).collect();
        let loose_index = crate::spatial::BoxIndex::new(loose.iter().map(|&i| boxes[i as usize]));
        StillFaces { faces: faces.to_vec(), boxes, index, outlines, planes, groups, loose, loose_index }
    }
}

/// The plane of a convex planar outline: its unit normal (from its winding) and offset.
fn plane_of(points: &[DVec3]) -> Option<(DVec3, f64)> {
    let n = (1..points.len() - 1)
        .map(|k| (points[k] - points[0]).cross(points[k + 1] - points[0]))
        .sum::<DVec3>()
        .normalize_or_zero();
    (n != DVec3::ZERO).then(|| (n, n.dot(points[0])))
}

/// The least and greatest of `c + a cos θ + b sin θ` for θ between `from` and `to`.
fn sinusoid_range(c: f64, a: f64, b: f64, from: f64, to: f64) -> (f64, f64) {
    let (lo, hi) = (from.least(to), from.most(to));
    let value = |t: f64| c + a * t.cos() + b * t.sin();
    let mut range = (value(lo).least(value(hi)), value(lo).most(value(hi)));
    // Where it turns: θ = atan2(b, a) + kπ.
    let turn = b.atan2(a);
    let pi = std::f64::consts::PI;
    let mut t = turn + ((lo - turn) / pi).ceil() * pi;
    while t <= hi {
        let v = value(t);
        range = (range.0.least(v), range.1.most(v));
        t += pi;
    }
    range
}

/// Each face's box, `TOUCH` larger all round.
fn boxes_of(paper: &Paper, pos: &[DVec3], faces: &[FaceId]) -> Vec<(DVec3, DVec3)> {
    faces
        .iter()
        .map(|&f| {
            let vertices = &paper.faces[f as usize].vertices;
            vertices.iter().fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), &v| {
                let p = pos[v as usize];
                (lo.least(p - TOUCH), hi.most(p + TOUCH))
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
    let turning_boxes = boxes_of(paper, &paper.pos, turning);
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

/// Where a rigid turn first meets paper that stays.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TurnContact {
    /// The turning faces pass clear all the way.
    Clear,
    /// They cross still paper where the turn starts (as a replayed older
    /// fold may leave it): the turn is not stopped.
    AlreadyCrossing,
    /// They meet it: the last angle clear of it (to 10⁻⁵ rad) and the two faces.
    Met { clear: f64, faces: (FaceId, FaceId) },
}

/// The faces `turning` turned rigidly about the line through `origin` along
/// the unit `axis` from angle `from` to `to` (the vertices that turn,
/// `turns[v]`, at angle θ: `origin + R(θ)(before[v] − origin)`; a still
/// face may hold some, on the axis, that turn with them), checked against the still faces
/// every `step` radians at most (so that no face is passed through between
/// two checks) and bisected where they first cross, as [`crossing`] judges
/// a crossing (and names the pair it would name). Only the pairs whose
/// boxes meet somewhere on the turn are looked at: each stretch of the turn
/// of at most `SWEPT_STRETCH` is boxed from the faces at its two ends,
/// grown by how far an arc of it strays from its chord.
pub fn first_contact(
    paper: &Paper,
    turning: &[FaceId],
    still: &StillFaces,
    (origin, axis): (DVec3, DVec3),
    before: &[DVec3],
    turns: &[bool],
    (from, to): (f64, f64),
    step: f64,
) -> TurnContact {
    /// The longest stretch of a turn one box covers (radians): an arc of it
    /// strays from its chord by at most 3% of its radius.
    const SWEPT_STRETCH: f64 = 0.5;
    let outline_at = |f: FaceId, angle: f64| -> Vec<DVec3> {
        let turn = glam::DQuat::from_axis_angle(axis, angle);
        paper.faces[f as usize].vertices.iter().map(|&v| origin + turn * (before[v as usize] - origin)).collect()
    };
    let radius_of = |f: FaceId| {
        let vertices = &paper.faces[f as usize].vertices;
        vertices
            .iter()
            .filter(|&&v| turns[v as usize])
            .map(|&v| (before[v as usize] - origin).reject_from_normalized(axis).length())
            .fold(0.0, f64::most)
    };
    let radius: Vec<f64> = turning.iter().map(|&f| radius_of(f)).collect();
    // Still faces holding a vertex that turns off the axis: where they are
    // changes with the angle (a vertex on the axis stays where it is).
    let off_axis = |v: u32| (before[v as usize] - origin).reject_from_normalized(axis).length() > TOUCH;
    let moves = |f: FaceId| paper.faces[f as usize].vertices.iter().any(|&v| turns[v as usize] && off_axis(v));
    let dynamic: Vec<bool> = still.faces.iter().map(|&s| moves(s)).collect();
    let dynamic_faces: Vec<usize> = (0..still.faces.len()).filter(|&i| dynamic[i]).collect();
    let still_at = |i: usize, angle: f64| -> Vec<DVec3> {
        let turn = glam::DQuat::from_axis_angle(axis, angle);
        paper.faces[still.faces[i] as usize]
            .vertices
            .iter()
            .map(|&v| if turns[v as usize] { origin + turn * (before[v as usize] - origin) } else { paper.pos[v as usize] })
            .collect()
    };
    let swept_box = |outline: &dyn Fn(f64) -> Vec<DVec3>, a: f64, b: f64, grow: f64| -> (DVec3, DVec3) {
        let (lo, hi) = outline(a)
            .into_iter()
            .chain(outline(b))
            .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| (lo.least(p), hi.most(p)));
        (lo - grow, hi + grow)
    };
    // The first pair crossing at `angle` among `pairs` (sorted as `crossing` looks at them).
    let first_crossing = |pairs: &[(usize, usize)], angle: f64| -> Option<(FaceId, FaceId)> {
        let mut outline: Option<(usize, Vec<DVec3>)> = None;
        pairs.iter().find_map(|&(k, i)| {
            if outline.as_ref().is_none_or(|(at, _)| *at != k) {
                outline = Some((k, outline_at(turning[k], angle)));
            }
            let (m, s) = (turning[k], still.faces[i]);
            let p = &outline.as_ref().expect("set above").1;
            let crosses = if dynamic[i] { outlines_cross(p, &still_at(i, angle), origin, axis) } else { outlines_cross(p, &still.outlines[i], origin, axis) };
            crosses.then_some((m, s))
        })
    };
    // Whether turning face m, somewhere between angles a and b, reaches
    // through still face i's plane (a crossing needs it): each vertex's
    // distance to the plane is a sinusoid of the angle, whose range on the
    // stretch is known exactly.
    let vertices_reach_plane = |vertices: &[u32], (n, d): (DVec3, f64), a: f64, b: f64, touch: f64| -> bool {
        let (mut below, mut above) = (false, false);
        for &v in vertices {
            let q = before[v as usize] - origin;
            let along = axis * axis.dot(q);
            let across = q - along;
            let (lo, hi) = sinusoid_range(n.dot(origin + along) - d, n.dot(across), n.dot(axis.cross(across)), a, b);
            below |= lo < -touch;
            above |= hi > touch;
            if below && above {
                return true;
            }
        }
        false
    };
    let reaches_plane = |m: FaceId, plane: (DVec3, f64), a: f64, b: f64, touch: f64| -> bool {
        vertices_reach_plane(&paper.faces[m as usize].vertices, plane, a, b, touch)
    };
    let reaches_through = |m: FaceId, i: usize, a: f64, b: f64| -> bool {
        still.planes[i].is_some_and(|plane| reaches_plane(m, plane, a, b, TOUCH))
    };
    // How far a turning vertex can be from the world's origin: a bound on
    // how far a member's plane is from its group's where the turn goes.
    let reach = 2.0 * origin.length()
        + turning
            .iter()
            .flat_map(|&m| paper.faces[m as usize].vertices.iter())
            .map(|&v| before[v as usize].length())
            .fold(0.0, f64::most);
    // Whether turning face m reaches through a group's plane on a stretch
    // as any member's plane would see it: the test loosened by how far
    // the members' planes stray from it (a group whose members stray by
    // half the touch distance or more is looked at face by face).
    let group_touch = |group: &PlaneGroup| -> Option<f64> {
        let stray = group.normal_spread * reach + group.offset_spread;
        (stray < 0.5 * TOUCH).then_some(TOUCH - stray)
    };
    let reaches_group = |m: FaceId, group: &PlaneGroup, a: f64, b: f64| -> bool {
        group_touch(group).is_none_or(|touch| reaches_plane(m, group.plane, a, b, touch))
    };
    // Every turning vertex once (faces share them): a group none of them
    // reaches through on a stretch, no turning face does (a face reaches
    // through when one of its vertices goes below the plane and one above).
    let turning_vertices: Vec<u32> = {
        let mut seen = vec![false; before.len()];
        let mut list = Vec::new();
        for &m in turning {
            for &v in &paper.faces[m as usize].vertices {
                if !std::mem::replace(&mut seen[v as usize], true) {
                    list.push(v);
                }
            }
        }
        list
    };
    let any_reaches_group = |group: &PlaneGroup, a: f64, b: f64| -> bool {
        group_touch(group).is_none_or(|touch| vertices_reach_plane(&turning_vertices, group.plane, a, b, touch))
    };
    let steps = ((to - from).abs() / step).ceil().max(1.0) as u32;
    let at = |k: u32| from + (to - from) * f64::from(k) / f64::from(steps);
    let per_stretch = ((SWEPT_STRETCH / ((to - from).abs() / f64::from(steps)).max(1e-12)).floor() as u32).clamp(1, steps);
    let mut k0 = 0;
    while k0 < steps {
        let k1 = (k0 + per_stretch).min(steps);
        let (a, b) = (at(k0), at(k1));
        let stray = 1.0 - (0.5 * (b - a).abs()).cos();
        // The pairs whose boxes meet on this stretch, in `crossing`'s order.
        let mut pairs: Vec<(usize, usize)> = Vec::new();
        let dynamic_boxes: Vec<(DVec3, DVec3)> = dynamic_faces
            .iter()
            .map(|&i| swept_box(&|angle| still_at(i, angle), a, b, radius_of(still.faces[i]) * stray + TOUCH))
            .collect();
        let groups: Vec<&PlaneGroup> = still.groups.iter().filter(|group| any_reaches_group(group, a, b)).collect();
        if groups.is_empty() && still.loose.is_empty() && dynamic_faces.is_empty() {
            // Nothing still the turn could reach on this stretch.
            k0 = k1;
            continue;
        }
        for (k, &m) in turning.iter().enumerate() {
            let (lo, hi) = swept_box(&|angle| outline_at(m, angle), a, b, radius[k] * stray + TOUCH);
            let start = pairs.len();
            let joined = |s: FaceId| paper.faces[m as usize].vertices.iter().any(|v| paper.faces[s as usize].vertices.contains(v));
            let mut look = |i: usize| {
                if !dynamic[i] && !joined(still.faces[i]) && reaches_through(m, i, a, b) {
                    pairs.push((k, i));
                }
            };
            for i in still.loose_index.meeting(lo, hi) {
                look(still.loose[i as usize] as usize);
            }
            for group in groups.iter().filter(|group| reaches_group(m, group, a, b)) {
                for i in group.index.meeting(lo, hi) {
                    look(group.members[i as usize] as usize);
                }
            }
            for (&i, &(dlo, dhi)) in dynamic_faces.iter().zip(&dynamic_boxes) {
                let meet = dlo.cmple(hi).all() && lo.cmple(dhi).all();
                if meet && !joined(still.faces[i]) {
                    pairs.push((k, i));
                }
            }
            pairs[start..].sort_unstable_by(|x, y| still.boxes[x.1].0.x.total_cmp(&still.boxes[y.1].0.x).then(x.1.cmp(&y.1)));
        }
        if k0 == 0 && first_crossing(&pairs, from).is_some() {
            return TurnContact::AlreadyCrossing;
        }
        if !pairs.is_empty() {
            for k in k0 + 1..=k1 {
                if let Some(faces) = first_crossing(&pairs, at(k)) {
                    let (mut clear, mut crossed) = (at(k - 1), at(k));
                    while (crossed - clear).abs() > 1e-5 {
                        let middle = 0.5 * (clear + crossed);
                        if first_crossing(&pairs, middle).is_some() {
                            crossed = middle;
                        } else {
                            clear = middle;
                        }
                    }
                    return TurnContact::Met { clear, faces };
                }
            }
        }
        k0 = k1;
    }
    TurnContact::Clear
}

/// Whether faces `f` and `g` (convex, planar) cross: the parts of the line
/// where their planes meet that lie inside each overlap by more than
/// `TOUCH`, away from the turning axis.
fn faces_cross(paper: &Paper, f: FaceId, g: FaceId, origin: DVec3, axis: DVec3) -> bool {
    let points = |h: FaceId| -> Vec<DVec3> { paper.faces[h as usize].vertices.iter().map(|&v| paper.pos[v as usize]).collect() };
    outlines_cross(&points(f), &points(g), origin, axis)
}

/// [`faces_cross`] of two outlines.
fn outlines_cross(p: &[DVec3], q: &[DVec3], origin: DVec3, axis: DVec3) -> bool {
    let Some(meeting) = reach_through(p, q, TOUCH) else { return false };
    let PlanesMeet { nf, df, ng, dg, direction, from, to } = meeting;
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

/// Two convex planar outlines that reach through each other: their planes
/// (unit normals, offsets), the unit direction of the line where the planes
/// meet, and the stretch of it (`direction · x` from `from` to `to`) inside both.
struct PlanesMeet {
    nf: DVec3,
    df: f64,
    ng: DVec3,
    dg: f64,
    direction: DVec3,
    from: f64,
    to: f64,
}

/// Where outlines `p` and `q` reach through each other's plane, the parts
/// of the planes' line inside each overlapping by more than `touch`
/// (distances below it count as touching); None: they do not.
fn reach_through(p: &[DVec3], q: &[DVec3], touch: f64) -> Option<PlanesMeet> {
    let ((nf, df), (ng, dg)) = (plane_of(p)?, plane_of(q)?);
    let direction = nf.cross(ng);
    if direction.length() < 1e-9 {
        return None; // parallel planes: stacked, or apart
    }
    let direction = direction.normalize();
    // The part of each outline on the other's plane, as an interval along the planes' line.
    let span = |pts: &[DVec3], n: DVec3, d: f64| -> Option<(f64, f64)> {
        let side: Vec<f64> = pts.iter().map(|x| n.dot(*x) - d).collect();
        if side.iter().all(|&s| s > -touch) || side.iter().all(|&s| s < touch) {
            return None; // on one side of the plane, or touching it
        }
        let mut range = (f64::INFINITY, f64::NEG_INFINITY);
        for k in 0..pts.len() {
            let (a, b) = (pts[k], pts[(k + 1) % pts.len()]);
            let (sa, sb) = (side[k], side[(k + 1) % pts.len()]);
            let mut take = |x: DVec3| {
                let t = direction.dot(x);
                range = (range.0.least(t), range.1.most(t));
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
    let (a, b) = (span(p, ng, dg)?, span(q, nf, df)?);
    let (from, to) = (a.0.most(b.0), a.1.least(b.1));
    (to - from > touch).then_some(PlanesMeet { nf, df, ng, dg, direction, from, to })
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
    reach_through(p, q, touch).is_some()
}

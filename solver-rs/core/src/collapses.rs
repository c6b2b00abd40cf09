//! Collapsing by hand: a sheet precreased with senses folds flat along the
//! creases the motion needs, as a hand pushing one point of it to another
//! makes a square base or a waterbomb base.
//!
//! The precreases that can fold are the unfolded creases made with a sense
//! (`Edge::sense`), taken line by line (`hinges::crease_lines`): a line folds
//! whole, each crease of it flat in the sense it was given, or stays
//! unfolded. Every choice of lines is tried: faces are rigid, so walking the
//! faces across the folding creases (`kinematics::face_motions`) from the
//! face that stays gives every face's place, and a choice is a flat state
//! of the paper exactly when every walk agrees — when each vertex lands at
//! one place from all its faces. Each such state sends the pressed point
//! somewhere; the hand's drag chooses among them. The paper farthest from
//! the press stays where it is, as on a table.

use glam::{DAffine3, DVec3};

use crate::hinges::crease_lines;
use crate::kinematics::face_motions;
use crate::model::{EdgeId, FaceId, Paper};

/// Most lines of precreases tried together (2^this choices).
pub const MAX_LINES: usize = 12;
/// Vertices within this (world units) of each other from all their faces: the walks agree.
/// The walks compose reflections across creases as they lie, and a hand-folded model's creases carry
/// the springs' noise (relative length errors of 1e-5): reflected across eight of them, round the point
/// of the crane's narrowed leg, its tip lands 1.0e-5 apart. The tolerance of a line of creases
/// (`crate::hinges::LINE_TOLERANCE`); a wrong choice of creases lands orders of magnitude further off.
const AGREEMENT: f64 = crate::hinges::LINE_TOLERANCE;

/// A flat state the precreases can collapse into.
#[derive(Clone, Debug, PartialEq)]
pub struct Collapse {
    /// The face that stays where it is.
    pub fixed: FaceId,
    /// Each folding crease with its angle (radians, ±π by its sense).
    pub targets: Vec<(EdgeId, f64)>,
    /// Where the pressed point lands.
    pub landing: DVec3,
}

/// Every flat state the precreases of the sheet can collapse into that moves
/// the point `press` of face `f`, the one using the most creases first
/// among states that land the press at one place. Empty when the sheet has
/// no precreases to fold, more than [`MAX_LINES`] lines of them, or none of
/// their choices is a flat state that moves the press.
pub fn collapses(paper: &Paper, f: FaceId, press: DVec3) -> Vec<Collapse> {
    if f as usize >= paper.faces.len() {
        return Vec::new();
    }
    let lines: Vec<Vec<EdgeId>> = crease_lines(paper)
        .into_iter()
        .map(|line| line.creases)
        .filter(|creases| creases.iter().all(|&e| precrease(paper, e)))
        .collect();
    if lines.is_empty() || lines.len() > MAX_LINES {
        return Vec::new();
    }
    let fixed = farthest_face(paper, press);
    let boundary_vertex = boundary_vertices(paper);
    let press_cp = paper.cp_of_world(f, press);
    let mut found: Vec<Collapse> = Vec::new();
    for choice in 1u32..(1 << lines.len()) {
        let targets: Vec<(EdgeId, f64)> = lines
            .iter()
            .enumerate()
            .filter(|(k, _)| choice & (1 << k) != 0)
            .flat_map(|(_, creases)| creases.iter().map(|&e| (e, std::f64::consts::PI * f64::from(paper.edges[e as usize].sense))))
            .collect();
        let angle_of = |e: EdgeId| targets.iter().find(|t| t.0 == e).map_or(0.0, |t| t.1);
        if !maekawa(paper, &boundary_vertex, |e| paper.edges[e as usize].fold_angle + angle_of(e)) {
            continue;
        }
        let motions = face_motions(paper, fixed, angle_of, |_, _| DVec3::ZERO);
        if !walks_agree(paper, &motions) {
            continue;
        }
        let landing = motions[f as usize].transform_point3(paper.world_of_cp(f, press_cp));
        if landing.distance(press) < 1e-6 {
            continue;
        }
        found.push(Collapse { fixed, targets, landing });
    }
    // The most creases first; the same landing with fewer creases is the same motion, less of it.
    found.sort_by_key(|c| std::cmp::Reverse(c.targets.len()));
    let mut kept: Vec<Collapse> = Vec::new();
    for c in found {
        if kept.iter().all(|k| k.landing.distance(c.landing) > 1e-6) {
            kept.push(c);
        }
    }
    kept
}

/// Maekawa's theorem at every inner vertex of the flat state the angles
/// `angle(e)` give: where creases are folded flat, mountains and valleys
/// differ by two. (Kawasaki's is the walks' agreement; without Maekawa's
/// the layers would have to pass through each other.)
pub(crate) fn maekawa(paper: &Paper, boundary_vertex: &[bool], angle: impl Fn(EdgeId) -> f64) -> bool {
    let mut difference = vec![0i32; paper.vertex_count()];
    let mut folded = vec![false; paper.vertex_count()];
    for (e, edge) in paper.edges.iter().enumerate() {
        let a = angle(e as EdgeId);
        if !edge.is_crease() || a.abs() < 0.5 * std::f64::consts::PI {
            continue;
        }
        let sign = if a > 0.0 { 1 } else { -1 };
        for v in [edge.a, edge.b] {
            difference[v as usize] += sign;
            folded[v as usize] = true;
        }
    }
    (0..paper.vertex_count()).all(|v| boundary_vertex[v] || !folded[v] || difference[v].abs() == 2)
}

/// Whether each vertex lies on the paper's boundary.
pub(crate) fn boundary_vertices(paper: &Paper) -> Vec<bool> {
    let mut boundary = vec![false; paper.vertex_count()];
    for edge in paper.edges.iter().filter(|e| !e.is_crease()) {
        boundary[edge.a as usize] = true;
        boundary[edge.b as usize] = true;
    }
    boundary
}

/// Whether driving the creases `targets` (the others keeping their angles),
/// `fixed` staying still, is a rigid flat state: the walks agree and
/// Maekawa's theorem holds.
pub fn is_flat_state(paper: &Paper, fixed: FaceId, targets: &[(EdgeId, f64)]) -> bool {
    let target = |e: EdgeId| target_of(targets, e);
    let angle = |e: EdgeId| target(e).unwrap_or(paper.edges[e as usize].fold_angle);
    if !maekawa(paper, &boundary_vertices(paper), angle) {
        return false;
    }
    walks_agree(paper, &target_motions(paper, fixed, targets))
}

/// Whether the paper, its creases driven to `targets` with `fixed` still
/// (as `Sheet::fold_creases` would), has a valid order of its layers, or is
/// too hard to tell (a commit does not refuse it either).
pub(crate) fn layers_exist(paper: &Paper, fixed: FaceId, targets: &[(EdgeId, f64)]) -> bool {
    let mut moved = paper.clone();
    moved.pos = crate::kinematics::moved_positions(paper, &target_motions(paper, fixed, targets));
    for (e, edge) in moved.edges.iter_mut().enumerate() {
        if edge.is_crease() {
            edge.fold_angle = target_of(targets, e as EdgeId).unwrap_or_else(|| crate::kinematics::snapped(edge.fold_angle));
        }
    }
    moved.update_fold_angles();
    !matches!(crate::layer_order::solved_layers(&moved), Some(Err(crate::layer_order::LayerError::NoOrder { .. })))
}

/// The angle `targets` drives crease `e` to, if any.
fn target_of(targets: &[(EdgeId, f64)], e: EdgeId) -> Option<f64> {
    targets.iter().find(|t| t.0 == e).map(|t| t.1)
}

/// Every face's motion when the creases go to `targets`, `fixed` still.
fn target_motions(paper: &Paper, fixed: FaceId, targets: &[(EdgeId, f64)]) -> Vec<DAffine3> {
    let change = |e: EdgeId| target_of(targets, e).map_or(0.0, |t| t - crate::kinematics::snapped(paper.edges[e as usize].fold_angle));
    face_motions(paper, fixed, change, |_, _| DVec3::ZERO)
}

/// An unfolded crease made with a sense.
fn precrease(paper: &Paper, e: EdgeId) -> bool {
    let edge = &paper.edges[e as usize];
    edge.sense != 0 && edge.fold_angle.abs() < crate::model::FLAT_ANGLE
}

/// The face whose centroid lies farthest from `press` (the lowest handle among equals).
fn farthest_face(paper: &Paper, press: DVec3) -> FaceId {
    (0..paper.faces.len() as FaceId)
        .map(|g| (paper.face_centroid(g).distance(press), g))
        .fold((f64::NEG_INFINITY, 0), |best, (d, g)| if d > best.0 + 1e-12 { (d, g) } else { best })
        .1
}

/// Whether every vertex lands at one place from all of its faces.
pub(crate) fn walks_agree(paper: &Paper, motions: &[DAffine3]) -> bool {
    let mut landed: Vec<Option<DVec3>> = vec![None; paper.vertex_count()];
    for (face, motion) in paper.faces.iter().zip(motions) {
        for &v in &face.vertices {
            let p = motion.transform_point3(paper.pos[v as usize]);
            match landed[v as usize] {
                Some(q) if q.distance(p) > AGREEMENT => return false,
                Some(_) => {}
                None => landed[v as usize] = Some(p),
            }
        }
    }
    true
}

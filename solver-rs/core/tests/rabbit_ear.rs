//! The rabbit-ear fold by hand: two sides of a triangle folded down onto
//! its third at once, the ear between them laid flat to one side. Its
//! lines (the spine on to the base, the lines halving the angles at the
//! base's ends) are creased first when the triangle has none, as the
//! petal fold's are; the fold is then the least motion on them.

mod common;

use common::{crease_and_turn, layers_valid, top_face_at, top_line};
use glam::{DVec2, DVec3};
use tsuru_core::model::{FaceId, Paper};
use tsuru_core::operation::{decode_log, encode_log, CompoundKind, Operation};
use tsuru_core::recording::{Folding, Gesture};

/// The incentre's distance from the legs of the half square (legs 1): (2 − √2) / 2.
const R: f64 = 0.292_893_218_813_452_5;

/// The square folded in half along the diagonal from (1, 0) to (0, 1), the corner (1, 1) onto the origin:
/// a triangle of two layers, its right angle at the origin, its folded edge the diagonal; and the log.
fn half_square() -> (Folding, Vec<Operation>) {
    let mut folding = Folding::default();
    let log = crease_and_turn(&mut folding, [1.0, 0.0], [0.0, 1.0], [0.9, 0.9], std::f64::consts::PI);
    (folding, log)
}

fn world_of_cp(paper: &Paper, cp: [f64; 2]) -> DVec3 {
    let v = paper.cp.iter().position(|p| p.distance(DVec2::from(cp)) < 1e-6).unwrap_or_else(|| panic!("a vertex at {cp:?}"));
    paper.pos[v]
}

/// The pressed face's own crease on the line `on_line` picks.
fn own_crease(paper: &Paper, f: FaceId, on_line: impl Fn(DVec3) -> bool) -> u32 {
    *paper.faces[f as usize]
        .edges
        .iter()
        .find(|&&e| {
            let edge = &paper.edges[e as usize];
            edge.is_crease() && on_line(paper.pos[edge.a as usize]) && on_line(paper.pos[edge.b as usize])
        })
        .expect("the pressed face has a crease on the line")
}

#[test]
fn a_rabbit_ear_of_the_half_square_folds_its_legs_onto_its_diagonal_and_lays_the_ear_flat() {
    let (mut folding, mut log) = half_square();
    // Pressed beside the leg along y = 0, dragged towards the diagonal.
    let press = DVec2::new(0.5, 0.05);
    let f = top_face_at(&folding.sheet.paper, press);
    let lines = folding.rabbit_ear_lines(f, press.extend(0.0), DVec3::new(0.45, 0.3, 0.0)).unwrap().expect("a triangle without its lines");
    let commit = folding.commit(&lines).unwrap();
    let Some(Operation::Crease { segments }) = commit.recorded.clone() else { panic!("a crease recorded: {:?}", commit.recorded) };
    // The spine and the two halving lines, through both layers: four faces in each.
    assert_eq!(segments.len(), 6, "{segments:?}");
    log.extend(commit.recorded);
    folding.settle_finish();
    let paper = &folding.sheet.paper;
    assert_eq!(paper.faces.len(), 8);
    // The incentre is a vertex where the four lines meet (in each layer).
    let centre = DVec3::new(R, R, 0.0);
    assert_eq!(paper.pos.iter().filter(|p| p.distance(centre) < 1e-6).count(), 2);
    // Pressed again: the lines are there, none are made.
    let f = top_face_at(paper, press);
    assert!(folding.rabbit_ear_lines(f, press.extend(0.0), DVec3::new(0.45, 0.3, 0.0)).unwrap().is_none());
    // The fold: the pressed face turns over its halving line from (1, 0).
    let halving = |p: DVec3| ((p - DVec3::new(1.0, 0.0, 0.0)).truncate().perp_dot((DVec2::new(R, R) - DVec2::new(1.0, 0.0)).normalize())).abs() < 1e-4;
    let hinge = own_crease(paper, f, halving);
    let op = folding.plan_compound_fold(CompoundKind::RabbitEar, f, hinge).expect("a rabbit ear");
    assert!(matches!(op, Operation::CompoundFold { kind: CompoundKind::RabbitEar, .. }));
    log.extend(folding.commit(&Gesture::Recorded(op)).unwrap().recorded);
    folding.settle_finish();
    assert!(folding.settle_report().max_error < 1e-6, "{:?}", folding.settle_report());
    let paper = &folding.sheet.paper;
    // The leg along y = 0 lies on the diagonal from (1, 0): the ear's tip (the right angle's corner, both
    // layers) at 1 from (1, 0) along it; the other half of the triangle folded over the spine's line, the
    // corner (0, 1) onto (1, 0).
    let tip = DVec3::new(1.0 - std::f64::consts::FRAC_1_SQRT_2, std::f64::consts::FRAC_1_SQRT_2, 0.0);
    for (cp, world) in [([0.0, 0.0], tip), ([1.0, 1.0], tip), ([0.0, 1.0], DVec3::X), ([1.0, 0.0], DVec3::X)] {
        let at = world_of_cp(paper, cp);
        assert!(at.distance(world) < 1e-5, "{cp:?} at {at}, not {world}; corners {:?}", [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]].map(|c| world_of_cp(paper, c)));
    }
    // Every line of the ear folded flat, the paper's layers in a valid order.
    assert!(paper.edges.iter().filter(|e| e.is_crease()).all(|e| (e.fold_angle.abs() - std::f64::consts::PI).abs() < 1e-6));
    layers_valid(paper).unwrap();
    // The log replays, through its bytes, to the same paper.
    let mut replay = Folding::default();
    for op in decode_log(&encode_log(&log)).unwrap() {
        replay.commit(&Gesture::Recorded(op)).unwrap();
        replay.settle_finish();
    }
    assert!(replay.sheet.paper.pos.iter().zip(&paper.pos).all(|(p, q)| p.distance(*q) < 1e-9));
}

#[test]
fn a_triangle_whose_sides_beside_the_ear_differ_is_refused_and_one_layer_of_a_flat_sheet_cannot_lie_flat() {
    // A sheet creased from (0, 0) to (1, 0.6): the triangle under the crease has sides 1 and 0.6 beside (1, 0).
    let mut folding = Folding::default();
    folding.commit(&Gesture::Crease(top_line([-0.01, -0.006], [1.01, 0.606]))).unwrap();
    folding.settle_finish();
    let press = DVec2::new(0.5, 0.02);
    let f = top_face_at(&folding.sheet.paper, press);
    let refused = folding.rabbit_ear_lines(f, press.extend(0.0), DVec3::new(0.5, 0.2, 0.0)).unwrap_err();
    assert_eq!(refused.reason(), "unequal-sides");
    // The half of a flat sheet under its diagonal: the lines are made, but the rabbit ear would need the
    // line square to the base to go on through the other half (three folded creases cannot meet flat).
    let mut folding = Folding::default();
    folding.commit(&Gesture::Crease(top_line([-0.01, -0.01], [1.01, 1.01]))).unwrap();
    folding.settle_finish();
    let f = top_face_at(&folding.sheet.paper, press);
    let lines = folding.rabbit_ear_lines(f, press.extend(0.0), DVec3::new(0.45, 0.3, 0.0)).unwrap().expect("lines");
    folding.commit(&lines).unwrap();
    folding.settle_finish();
    let paper = &folding.sheet.paper;
    let f = top_face_at(paper, press);
    // The line halving the angle at (0, 0), an end of the base, to the incentre.
    let halving = |p: DVec3| p.truncate().perp_dot(DVec2::new(1.0 - R, R).normalize()).abs() < 1e-4;
    let hinge = own_crease(paper, f, halving);
    let refused = folding.plan_compound_fold(CompoundKind::RabbitEar, f, hinge).unwrap_err();
    assert_eq!(refused.reason(), "cannot-fold", "{refused:?}");
}

#[test]
fn a_rabbit_ear_s_preview_ends_where_the_fold_does() {
    let (mut folding, _) = half_square();
    let press = DVec2::new(0.5, 0.05);
    let f = top_face_at(&folding.sheet.paper, press);
    let lines = folding.rabbit_ear_lines(f, press.extend(0.0), DVec3::new(0.45, 0.3, 0.0)).unwrap().unwrap();
    folding.commit(&lines).unwrap();
    folding.settle_finish();
    let paper = &folding.sheet.paper;
    let f = top_face_at(paper, press);
    let halving = |p: DVec3| ((p - DVec3::new(1.0, 0.0, 0.0)).truncate().perp_dot((DVec2::new(R, R) - DVec2::new(1.0, 0.0)).normalize())).abs() < 1e-4;
    let hinge = own_crease(paper, f, halving);
    let op = folding.plan_compound_fold(CompoundKind::RabbitEar, f, hinge).unwrap();
    for t in [0.25, 0.5, 0.75, 1.0] {
        let frame = folding.collapse_frame(&op, t).unwrap();
        let moved = frame.iter().zip(&folding.sheet.paper.pos).map(|(p, q)| p.distance(*q)).fold(0.0, f64::max);
        eprintln!("t {t}: moved up to {moved}");
    }
    let last = folding.collapse_frame(&op, 1.0).unwrap();
    folding.commit(&Gesture::Recorded(op)).unwrap();
    folding.settle_finish();
    let worst = last.iter().zip(&folding.sheet.paper.pos).map(|(p, q)| p.distance(*q)).fold(0.0, f64::max);
    assert!(worst < 1e-4, "the preview's last frame is {worst} from the fold");
}

//! Compound folds by hand: the petal fold of the crane, planned on the
//! preliminary base from the creases a person makes (the kite folds and the
//! top triangle, creased through every layer), moves only the front flap.

mod common;

use common::{layers_valid, petal_press, stack_at, top_face_at, top_line};
use glam::{DVec2, DVec3};
use tsuru_core::compound_folds::plan;
use tsuru_core::model::{FaceId, Paper};
use tsuru_core::operation::{CompoundKind, Operation};
use tsuru_core::recording::{Folding, Gesture};

/// Where the kite lines of the preliminary base meet its sides (world units).
const K: f64 = 0.207_106_781_186_547_5; // tan(π/8) / 2

/// The preliminary base (corners at the origin, the centre at (½, ½)), then
/// the two kite lines and the top triangle's line creased through every layer.
fn base_with_petal_creases() -> Folding {
    let mut folding = common::preliminary_base();
    for (a, b) in [([-0.01, -0.01 * 0.5 / K], [K * 1.05, 0.525]), ([-0.01 * 0.5 / K, -0.01], [0.525, K * 1.05]), ([K - 0.05, 0.55], [0.55, K - 0.05])] {
        folding.commit(&Gesture::Crease(top_line(a, b))).unwrap();
    }
    folding.settle_finish();
    folding
}



fn vertex_at(paper: &Paper, cp: [f64; 2]) -> usize {
    paper.cp.iter().position(|p| p.distance(DVec2::from(cp)) < 1e-6).expect("a vertex there")
}

#[test]
fn a_petal_fold_lifts_the_front_flap_and_folds_its_sides_in() {
    let mut folding = base_with_petal_creases();
    let paper = &folding.sheet.paper;
    let pressed = top_face_at(paper, DVec2::new(0.15, 0.2));
    // The crease of the pressed face on the top triangle's line x + y = ½ + K.
    let hinge = *paper.faces[pressed as usize]
        .edges
        .iter()
        .find(|&&e| {
            let edge = &paper.edges[e as usize];
            [edge.a, edge.b].iter().all(|&v| (paper.pos[v as usize].x + paper.pos[v as usize].y - 0.5 - K).abs() < 1e-6)
        })
        .expect("the pressed face is on the line");
    let fold = plan(paper, pressed, hinge).expect("a petal fold");
    // Eight creases change: the top line of the front layer folds (two creases: the
    // centre line crosses it), its two kite creases fold, the second layer's two kite
    // creases fold, and the sides of the base between the kite lines and the base's
    // side corners unfold.
    let folding_count = fold.changes.iter().filter(|c| c.1).count();
    let unfolding_count = fold.changes.iter().filter(|c| !c.1).count();
    assert_eq!((folding_count, unfolding_count), (6, 2), "{:?}", fold.changes);
    // What moves is the front layer below the line and the second layer's two side triangles:
    // a quarter of the sheet less the top triangle, plus two triangles of the second layer.
    let moving: f64 = (0..paper.faces.len() as FaceId).filter(|&g| fold.moves(g)).map(|g| paper.face_cp_area(g)).sum();
    let top_triangle = 0.5 * (0.5 - K) * (0.5 - K);
    let side = 0.5 * 0.5 * K;
    assert!((moving - (0.25 - top_triangle + 2.0 * side)).abs() < 1e-5, "moving area {moving}");

    // The pressed face's corner of the sheet: where the front flap's bottom corner is.
    let corner = paper.faces[pressed as usize]
        .vertices
        .iter()
        .copied()
        .find(|&v| paper.pos[v as usize].length() < 1e-9)
        .expect("the pressed face holds the bottom corner");
    // Planned and committed as the page does: recorded, then made.
    let op = folding.plan_compound_fold(CompoundKind::Petal, pressed, hinge).unwrap();
    assert!(matches!(op, Operation::CompoundFold { kind: CompoundKind::Petal, .. }));
    let commit = folding.commit(&Gesture::Recorded(op.clone())).unwrap();
    assert_eq!(commit.recorded, Some(op));
    // The bottom corner goes up to the reflection of the origin across the line: a long diamond.
    let top = 0.5 + K;
    let paper = &folding.sheet.paper;
    assert!(paper.pos[corner as usize].distance(DVec3::new(top, top, 0.0)) < 1e-5, "{}", paper.pos[corner as usize]);
    // Within the settling tolerance: the creases, drawn by hand, end on the grid, so the line
    // bends by some 1e-5 radians between layers and the faces meet that closely.
    folding.settle_finish();
    assert!(folding.sheet.max_spring_error() < 1e-5, "spring error {}", folding.sheet.max_spring_error());
    let paper = &folding.sheet.paper;
    assert!(paper.pos.iter().all(|p| p.z.abs() < 1e-6));
    // The base's left and right corners (the midpoints of two edges of the sheet, on the front
    // flap) come to the middle of the line.
    let middle = DVec3::new((0.5 + K) / 2.0, (0.5 + K) / 2.0, 0.0);
    let at_middle = [[0.0, 0.5], [0.5, 0.0], [1.0, 0.5], [0.5, 1.0]]
        .iter()
        .filter(|&&cp| paper.pos[vertex_at(paper, cp)].distance(middle) < 1e-5)
        .count();
    assert_eq!(at_middle, 2);
    // The layers: a valid order, the lifted flap on top of the paper it covers.
    layers_valid(paper).unwrap();
}

#[test]
fn the_preliminary_base_has_a_valid_order_of_layers() {
    let folding = base_with_petal_creases();
    layers_valid(&folding.sheet.paper).unwrap();
}

#[test]
fn every_line_of_the_pressed_face_can_be_planned_or_is_refused_with_a_reason() {
    let folding = base_with_petal_creases();
    let paper = &folding.sheet.paper;
    let pressed = top_face_at(paper, DVec2::new(0.15, 0.2));
    let press = DVec3::new(0.15, 0.2, 0.0);
    let (lines, _) = folding.hinges(pressed, press, true);
    assert!(lines.len() >= 3, "{}", lines.len());
    for hinge in &lines {
        match folding.plan_compound_fold(CompoundKind::Petal, pressed, hinge.edge) {
            Ok(_) => {}
            Err(e) => assert_ne!(e.reason(), "not-a-hinge", "{e:?} for {:?}", hinge.line),
        }
    }
}


#[test]
fn turned_over_the_back_flap_petal_folds_too_the_bird_base() {
    let mut folding = base_with_petal_creases();
    let line = 0.5 + K;
    for side in 0..2 {
        let paper = &folding.sheet.paper;
        // The front flap's bottom corner: at the origin, or (turned over) at x = line.
        let corner_x = if side == 0 { 0.0 } else { line };
        let at = DVec2::new(if side == 0 { 0.15 } else { line - 0.15 }, 0.2);
        let on_line = |p: DVec3| {
            let x = if side == 0 { p.x } else { line - p.x };
            (x + p.y - line).abs() < 1e-4
        };
        let (pressed, hinge) = petal_press(paper, at, on_line);
        let op = folding.plan_compound_fold(CompoundKind::Petal, pressed, hinge).unwrap_or_else(|e| panic!("petal {side}: {e:?}"));
        folding.commit(&Gesture::Recorded(op)).unwrap();
        folding.settle_finish();
        layers_valid(&folding.sheet.paper).unwrap();
        let _ = corner_x;
        if side == 0 {
            folding.commit(&Gesture::TurnOver).unwrap();
            folding.settle_finish();
        }
    }
    let paper = &folding.sheet.paper;
    // Two corners up at the petals' tips, two down at the legs' (turned over: x mirrored).
    let tips = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]].iter().filter(|&&c| paper.pos[vertex_at(paper, c)].distance(DVec3::new(0.0, line, 0.0)) < 1e-4).count();
    let legs = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]].iter().filter(|&&c| paper.pos[vertex_at(paper, c)].distance(DVec3::new(line, 0.0, 0.0)) < 1e-4).count();
    assert_eq!((tips, legs), (2, 2));
}

/// The preliminary base (as `base_with_petal_creases` makes it, before the kite lines), and a line
/// across its closed top point, x + y = `at`, creased through every layer.
fn base_with_sink_line(at: f64) -> Folding {
    let mut folding = common::preliminary_base();
    folding.commit(&Gesture::Crease(top_line([at - 0.55, 0.55], [0.55, at - 0.55]))).unwrap();
    folding.settle_finish();
    folding
}


#[test]
fn an_open_sink_turns_the_top_point_of_the_square_base_inside_out_between_its_layers() {
    let at = 0.8;
    let mut folding = base_with_sink_line(at);
    let paper = &folding.sheet.paper;
    let near_tip = DVec2::new(0.46, 0.42);
    let on_line = |p: DVec3| (p.x + p.y - at).abs() < 1e-4;
    let (pressed, hinge) = petal_press(paper, near_tip, on_line);
    // What a plain fold of the point does, for comparison: the same motion, the point on top.
    let mut folded = folding.clone();
    let op = folded.plan_compound_fold(CompoundKind::Petal, pressed, hinge).unwrap();
    folded.commit(&Gesture::Recorded(op)).unwrap();
    let op = folding.plan_compound_fold(CompoundKind::OpenSink, pressed, hinge).unwrap();
    assert!(matches!(op, Operation::CompoundFold { kind: CompoundKind::OpenSink, .. }));
    folding.commit(&Gesture::Recorded(op)).unwrap();
    folding.settle_finish();
    let paper = &folding.sheet.paper;
    // The closed point (the sheet's centre) goes down to its mirror across the line; the corners stay.
    let centre = paper.pos[vertex_at(paper, [0.5, 0.5])];
    assert!(centre.distance(DVec3::new(at - 0.5, at - 0.5, 0.0)) < 1e-5, "{centre}");
    for corner in [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]] {
        assert!(paper.pos[vertex_at(paper, corner)].length() < 1e-6);
    }
    assert!(paper.pos.iter().all(|p| p.z.abs() < 1e-6));
    layers_valid(paper).unwrap();
    // Sunk: where the point now lies, the base's own layers are outermost, above and below it;
    // folded plainly, the point lies on top.
    let moved = |paper: &Paper, f: FaceId| paper.face_cp_centroid(f).distance(DVec2::new(0.5, 0.5)) < 0.25;
    let inside = DVec2::new(at - 0.5 + 0.03, at - 0.5 + 0.05);
    let sunk = stack_at(paper, inside);
    assert!(sunk.len() >= 6, "{sunk:?}");
    assert!(!moved(paper, sunk[0]) && !moved(paper, *sunk.last().unwrap()), "{:?}", sunk.iter().map(|&f| paper.face_cp_centroid(f)).collect::<Vec<_>>());
    let plain = stack_at(&folded.sheet.paper, inside);
    assert!(moved(&folded.sheet.paper, plain[0]));
}

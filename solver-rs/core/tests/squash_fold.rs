//! The squash fold by hand: a flap of two layers opened and pressed flat,
//! its spine onto its hinge. Its lines (halving the angle between spine and
//! hinge) are creased first through the flap's own layers when it has none,
//! as the petal fold's are; the fold is then the least motion on them.

mod common;

use common::{crease_and_turn, layers_valid, petal_press, top_face_at};
use glam::{DVec2, DVec3};
use std::f64::consts::PI;
use tsuru_core::model::Paper;
use tsuru_core::operation::{decode_log, encode_log, CompoundKind, Operation};
use tsuru_core::recording::{Folding, Gesture};

/// The square folded in half along the diagonal from (1, 0) to (0, 1) (the corner (1, 1) onto the
/// origin), then in half again along the other diagonal (the corner (1, 0) onto (0, 1)): a triangle of
/// four layers with its right angle at the centre, lying where x < y and x + y < 1.
fn triangle_folded_twice() -> Folding {
    triangle_folded_twice_logged().0
}

/// [`triangle_folded_twice`], and the operations it recorded.
fn triangle_folded_twice_logged() -> (Folding, Vec<Operation>) {
    let mut folding = Folding::default();
    let mut log = crease_and_turn(&mut folding, [1.0, 0.0], [0.0, 1.0], [0.9, 0.9], PI);
    log.extend(crease_and_turn(&mut folding, [-0.01, -0.01], [0.6, 0.6], [0.6, 0.2], PI));
    (folding, log)
}

fn world_of_cp(paper: &Paper, cp: [f64; 2]) -> DVec3 {
    let v = paper.cp.iter().position(|p| p.distance(DVec2::from(cp)) < 1e-6).unwrap_or_else(|| panic!("a vertex at {cp:?}"));
    paper.pos[v]
}

#[test]
fn a_squash_fold_of_the_folded_triangle_makes_half_a_preliminary_base() {
    let mut folding = triangle_folded_twice();
    // The corner (1, 0) lies on (0, 1): the top flap's spine runs from the centre there.
    assert!(world_of_cp(&folding.sheet.paper, [1.0, 0.0]).distance(DVec3::new(0.0, 1.0, 0.0)) < 1e-6);
    let press = DVec2::new(0.1, 0.3);
    let (pressed, hinge) = petal_press(&folding.sheet.paper, press, |p: DVec3| (p.x - p.y).abs() < 1e-4);
    let gesture = folding.squash_lines(pressed, hinge, press.extend(0.0)).expect("the flap has no squash lines: they are found");
    let commit = folding.commit(&gesture).unwrap();
    let Some(Operation::Crease { segments }) = commit.recorded else { panic!("a crease recorded: {:?}", commit.recorded) };
    // One line in each of the flap's two layers, none in the layers under it.
    assert_eq!(segments.len(), 2, "{segments:?}");
    folding.settle_finish();
    let paper = &folding.sheet.paper;
    assert_eq!(paper.faces.len(), 6);
    assert!(folding.squash_lines(top_face_at(paper, press), petal_press(paper, press, |p: DVec3| (p.x - p.y).abs() < 1e-4).1, press.extend(0.0)).is_none(), "made once");
    // The squash, pressed where the flap was: its top layer swings over the hinge, the spine lands on it.
    let (pressed, hinge) = petal_press(paper, press, |p: DVec3| (p.x - p.y).abs() < 1e-4);
    let op = folding.plan_compound_fold(CompoundKind::Squash, pressed, hinge).expect("a squash fold");
    assert!(matches!(op, Operation::CompoundFold { kind: CompoundKind::Squash, .. }));
    folding.commit(&Gesture::Recorded(op)).unwrap();
    folding.settle_finish();
    assert!(folding.settle_report().max_error < 1e-6, "{:?}", folding.settle_report());
    let paper = &folding.sheet.paper;
    // Half a preliminary base: both layers' corners (1, 0) at the origin with the corners (0, 0) and (1, 1),
    // the middles of the flap's edges at (½, 0) and (0, ½), the centre at (½, ½).
    for (cp, world) in [([1.0, 0.0], [0.0, 0.0]), ([0.0, 0.0], [0.0, 0.0]), ([1.0, 1.0], [0.0, 0.0]), ([0.5, 0.0], [0.5, 0.0]), ([1.0, 0.5], [0.0, 0.5]), ([0.5, 0.5], [0.5, 0.5])] {
        let at = world_of_cp(paper, cp);
        assert!(at.distance(DVec3::new(world[0], world[1], 0.0)) < 1e-5, "{cp:?} at {at}, not {world:?}");
    }
    layers_valid(paper).unwrap();
}

/// A squash fold pressed at `press`, its flap turning over the line `on_line` picks: its lines creased
/// first when it has none, then the fold; both committed as the page does, settled. What was recorded.
fn squash(folding: &mut Folding, press: DVec2, on_line: impl Fn(DVec3) -> bool + Copy) -> Vec<Operation> {
    let mut log = Vec::new();
    let (pressed, hinge) = petal_press(&folding.sheet.paper, press, on_line);
    if let Some(lines) = folding.squash_lines(pressed, hinge, press.extend(0.0)) {
        log.extend(folding.commit(&lines).unwrap().recorded);
        folding.settle_finish();
    }
    let (pressed, hinge) = petal_press(&folding.sheet.paper, press, on_line);
    let op = folding.plan_compound_fold(CompoundKind::Squash, pressed, hinge).expect("a squash fold");
    log.extend(folding.commit(&Gesture::Recorded(op)).unwrap().recorded);
    folding.settle_finish();
    log
}

#[test]
fn squashing_both_flaps_of_the_folded_triangle_makes_the_preliminary_base() {
    let (mut folding, mut log) = triangle_folded_twice_logged();
    log.extend(squash(&mut folding, DVec2::new(0.1, 0.3), |p| (p.x - p.y).abs() < 1e-4));
    log.extend(folding.commit(&Gesture::TurnOver).unwrap().recorded);
    folding.settle_finish();
    // Turned over about x = ¼ (the model spans 0 to ½): the hinge now runs on x + y = ½, the other flap on top.
    log.extend(squash(&mut folding, DVec2::new(0.4, 0.3), |p| (p.x + p.y - 0.5).abs() < 1e-4));
    // Two steps each (the lines, the fold), and the log replays (through its bytes, as a link) to the same paper.
    assert_eq!(log.len(), 4 + 2 + 1 + 2);
    let mut replay = Folding::default();
    for op in decode_log(&encode_log(&log)).unwrap() {
        replay.commit(&Gesture::Recorded(op)).unwrap();
        replay.settle_finish();
    }
    let paper = &folding.sheet.paper;
    assert_eq!(replay.sheet.paper.pos.len(), paper.pos.len());
    assert!(replay.sheet.paper.pos.iter().zip(&paper.pos).all(|(p, q)| p.distance(*q) < 1e-9));
    let paper = &folding.sheet.paper;
    assert!(folding.settle_report().max_error < 1e-6);
    // The preliminary base: the four corners of the sheet together, the centre at the opposite corner of a
    // square of side ½, the middles of the edges at its two other corners.
    let corner = world_of_cp(paper, [0.0, 0.0]);
    for cp in [[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]] {
        assert!(world_of_cp(paper, cp).distance(corner) < 1e-5, "{cp:?}");
    }
    let centre = world_of_cp(paper, [0.5, 0.5]);
    assert!((centre.distance(corner) - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-5);
    for cp in [[0.5, 0.0], [1.0, 0.5], [0.5, 1.0], [0.0, 0.5]] {
        let side = world_of_cp(paper, cp);
        assert!((side.distance(corner) - 0.5).abs() < 1e-5 && (side.distance(centre) - 0.5).abs() < 1e-5, "{cp:?} at {side}");
    }
    // As the base collapsed from its precreases: the half-midlines folded flat, and of the half-diagonals
    // the two between the side flaps' layers folded, the two down the middle of the front and the back
    // flat (the centre lines the crane's next folds take the edges to).
    let creases: Vec<_> = paper.edges.iter().filter(|e| e.is_crease()).map(|e| (paper.cp[e.a as usize], paper.cp[e.b as usize], e.fold_angle)).collect();
    assert_eq!(creases.len(), 8, "{creases:?}");
    let diagonal = |(a, b, _): &(DVec2, DVec2, f64)| (a.x - a.y).abs() < 1e-9 && (b.x - b.y).abs() < 1e-9 || (a.x + a.y - 1.0).abs() < 1e-9 && (b.x + b.y - 1.0).abs() < 1e-9;
    let folded = |c: &(DVec2, DVec2, f64)| (c.2.abs() - std::f64::consts::PI).abs() < 1e-6;
    assert!(creases.iter().filter(|c| !diagonal(c)).all(folded), "{creases:?}");
    assert_eq!(creases.iter().filter(|c| diagonal(c) && folded(c)).count(), 2, "{creases:?}");
    assert_eq!(creases.iter().filter(|c| diagonal(c) && c.2.abs() < 1e-6).count(), 2, "{creases:?}");
    layers_valid(paper).unwrap();
}

/// The house: the sheet folded in half top to bottom, creased down its middle, its sides folded to the
/// middle; then each side's top squashed into the roof.
#[test]
fn a_squash_fold_makes_the_roof_of_the_house_and_creases_nothing_under_the_flap() {
    let mut folding = Folding::default();
    crease_and_turn(&mut folding, [0.0, 0.5], [1.0, 0.5], [0.5, 0.9], PI);
    // Folded: y from 0 to ½, the spine along y = ½. The sides: creases at x = ¼ and ¾, folded in to the middle.
    for x in [0.25, 0.75] {
        crease_and_turn(&mut folding, [x, -0.01], [x, 0.51], [if x < 0.5 { 0.1 } else { 0.9 }, 0.25], PI);
    }
    let creases_before = folding.sheet.paper.edges.iter().filter(|e| e.is_crease()).count();
    // The right side's flap lies on x from ½ to ¾; its hinge is x = ¾, its spine the top edge.
    squash(&mut folding, DVec2::new(0.7, 0.2), |p| (p.x - 0.75).abs() < 1e-4);
    let paper = &folding.sheet.paper;
    // Two squash lines only, in the flap's two layers: from (¾, ½) down to (½, ¼) as it lay.
    assert_eq!(paper.edges.iter().filter(|e| e.is_crease()).count(), creases_before + 2);
    // The roof's peak: the top of the hinge stays; the spine's far end (the corner of the sheet's half-way line, at (½, ½) as it lay) lands on the hinge at (¾, ¼).
    let peak = world_of_cp(paper, [0.75, 0.5]);
    assert!(peak.distance(DVec3::new(0.75, 0.5, 0.0)) < 1e-5, "{peak}");
    assert!(world_of_cp(paper, [1.0, 0.5]).distance(DVec3::new(0.75, 0.25, 0.0)) < 1e-5);
    // The flap's top layer opened out to the right of its hinge: its outer bottom corner at (1, 0).
    let outer: Vec<DVec3> = [[1.0, 0.0], [1.0, 1.0]].map(|cp| world_of_cp(paper, cp)).into();
    assert!(outer.iter().any(|p| p.distance(DVec3::new(1.0, 0.0, 0.0)) < 1e-5), "{outer:?}");
    assert!(folding.settle_report().max_error < 1e-6);
    layers_valid(paper).unwrap();
}

#[test]
fn a_flap_of_one_layer_has_no_squash_lines_and_no_squash_fold() {
    // The sheet folded in half: its flap is one layer, with no spine to press onto the hinge.
    let mut folding = common::book_fold();
    let press = DVec2::new(0.3, 0.5);
    let (pressed, hinge) = petal_press(&folding.sheet.paper, press, |p: DVec3| (p.x - 0.5).abs() < 1e-4);
    assert!(folding.squash_lines(pressed, hinge, press.extend(0.0)).is_none());
    let refused = folding.plan_compound_fold(CompoundKind::Squash, pressed, hinge).unwrap_err();
    assert_eq!(refused.reason(), "not-a-squash", "{refused:?}");
    // The folded triangle's flap before its lines are made: it would only turn over whole.
    folding = triangle_folded_twice();
    let press = DVec2::new(0.1, 0.3);
    let (pressed, hinge) = petal_press(&folding.sheet.paper, press, |p: DVec3| (p.x - p.y).abs() < 1e-4);
    assert_eq!(folding.plan_compound_fold(CompoundKind::Squash, pressed, hinge).unwrap_err().reason(), "not-a-squash");
}

#[test]
fn a_squash_fold_pressed_past_its_line_or_given_the_inner_layer_s_crease_opens_the_flap_the_same_way() {
    let mut folding = triangle_folded_twice();
    squash_lines_made(&mut folding, DVec2::new(0.1, 0.3));
    let paper = &folding.sheet.paper;
    let on_hinge = |p: DVec3| (p.x - p.y).abs() < 1e-4;
    let (near, near_hinge) = petal_press(paper, DVec2::new(0.1, 0.3), on_hinge);
    let expected = folding.plan_compound_fold(CompoundKind::Squash, near, near_hinge).unwrap();
    // Pressed between the squash line and the spine (a face with no crease on the hinge), given the
    // crease of the hinge's line that the layer under it turns on: the same fold.
    let far = top_face_at(paper, DVec2::new(0.05, 0.8));
    assert!(far != near);
    let inner = paper.edges.iter().position(|e| e.is_crease() && on_hinge(paper.pos[e.a as usize]) && on_hinge(paper.pos[e.b as usize]) && !e.faces.contains(&near)).unwrap();
    assert_eq!(folding.plan_compound_fold(CompoundKind::Squash, far, inner as u32).unwrap(), expected);
}

fn squash_lines_made(folding: &mut Folding, press: DVec2) {
    let (pressed, hinge) = petal_press(&folding.sheet.paper, press, |p: DVec3| (p.x - p.y).abs() < 1e-4);
    let lines = folding.squash_lines(pressed, hinge, press.extend(0.0)).unwrap();
    folding.commit(&lines).unwrap();
    folding.settle_finish();
}

#[test]
fn a_squash_fold_s_preview_is_drawn_past_half_way_at_the_layers_the_fold_makes() {
    let mut folding = triangle_folded_twice();
    squash_lines_made(&mut folding, DVec2::new(0.1, 0.3));
    let (pressed, hinge) = petal_press(&folding.sheet.paper, DVec2::new(0.1, 0.3), |p: DVec3| (p.x - p.y).abs() < 1e-4);
    let op = folding.plan_compound_fold(CompoundKind::Squash, pressed, hinge).unwrap();
    let before: Vec<i32> = folding.sheet.paper.faces.iter().map(|f| f.layer).collect();
    folding.collapse_frame(&op, 0.7).unwrap();
    let previewed = folding.preview_layers(&op).expect("the squash can be made");
    // The paper itself untouched by the preview; asked again, the same.
    assert_eq!(folding.sheet.paper.faces.iter().map(|f| f.layer).collect::<Vec<_>>(), before);
    assert_eq!(folding.preview_layers(&op), Some(previewed.clone()));
    assert_ne!(previewed, before, "the fold restacks the layers");
    folding.commit(&Gesture::Recorded(op)).unwrap();
    assert_eq!(folding.sheet.paper.faces.iter().map(|f| f.layer).collect::<Vec<_>>(), previewed);
}

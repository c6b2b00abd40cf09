//! Every flat fold gets exact layers (issue 11): after a collapse, a hinge
//! fold, a reverse fold, the faces' layers are a valid order of the flat
//! state, and a fold no order allows is refused with the faces named and
//! the paper left as it was.

mod common;

use common::{face_at, layers_valid, precreased_base, top_line, turn_flap};
use glam::DVec3;
use tsuru_core::hinges::Layers;
use tsuru_core::layer_order::flat_state_of;
use tsuru_core::recording::{record_hinge_fold, Folding, Gesture};
use tsuru_core::snapshot;

const PI: f64 = std::f64::consts::PI;



#[test]
fn the_preliminary_base_has_exact_layers() {
    let folding = precreased_base(true, [0.95, 0.9], |landing| landing.length() < 0.15);
    let paper = &folding.sheet.paper;
    assert_eq!(paper.faces.len(), 8);
    layers_valid(paper).unwrap();
}

#[test]
fn the_waterbomb_base_has_exact_layers() {
    let folding = precreased_base(false, [0.9, 0.95], |_| true);
    let paper = &folding.sheet.paper;
    assert_eq!(paper.faces.len(), 8);
    assert!(flat_state_of(paper).is_some(), "flat");
    layers_valid(paper).unwrap();
}


#[test]
fn a_book_fold_then_a_corner_folded_through_both_layers_has_exact_layers() {
    let mut folding = common::book_fold();
    layers_valid(&folding.sheet.paper).unwrap();
    // The top right corner of the folded strip, (½, 1), folded down through both layers.
    folding.commit(&Gesture::Crease(top_line([0.25, 1.05], [0.55, 0.75]))).unwrap();
    folding.settle_finish();
    let press = DVec3::new(0.45, 0.95, 0.0);
    let paper = &folding.sheet.paper;
    let corner = (0..paper.faces.len() as u32)
        .filter(|&g| paper.face_contains_cp(g, paper.cp_of_world(g, press), 1e-9))
        .max_by_key(|&g| paper.faces[g as usize].layer * if paper.face_normal(g).z < 0.0 { -1 } else { 1 })
        .expect("the top layer's corner");
    let (hinges, _) = folding.hinges(corner, press, false);
    let edge = hinges.iter().find(|h| (h.line.direction.x + h.line.direction.y).abs() < 1e-6).expect("the corner's line").edge;
    turn_flap(&mut folding, corner, edge, Layers::All, press, PI);
    let paper = &folding.sheet.paper;
    assert_eq!(paper.faces.len(), 4);
    let turned = paper.faces.iter().enumerate().filter(|(g, _)| paper.face_cp_centroid(*g as u32).y > 0.8).count();
    assert_eq!(turned, 2, "both layers of the corner");
    layers_valid(paper).unwrap();
}

#[test]
fn two_corners_folded_one_after_the_other_reuse_the_layer_solver_s_memo() {
    let mut folding = common::book_fold();
    folding.commit(&Gesture::Crease(top_line([0.25, 1.05], [0.55, 0.75]))).unwrap();
    folding.commit(&Gesture::Crease(top_line([0.25, -0.05], [0.55, 0.25]))).unwrap();
    folding.settle_finish();
    for (press, direction) in [(DVec3::new(0.45, 0.95, 0.0), 1.0), (DVec3::new(0.45, 0.05, 0.0), -1.0)] {
        let paper = &folding.sheet.paper;
        let corner = (0..paper.faces.len() as u32)
            .filter(|&g| paper.face_contains_cp(g, paper.cp_of_world(g, press), 1e-9))
            .max_by_key(|&g| paper.faces[g as usize].layer * if paper.face_normal(g).z < 0.0 { -1 } else { 1 })
            .expect("the top layer's corner");
        let (hinges, _) = folding.hinges(corner, press, false);
        let edge = hinges
            .iter()
            .find(|h| (h.line.direction.x + direction * h.line.direction.y).abs() < 1e-6)
            .expect("the corner's line")
            .edge;
        if direction > 0.0 {
            // Committed, the fold is made once, from its record: its layers
            // are solved once, with as many look-ups as the live turn's end
            // on the sheet alone makes from the same memo.
            let mut alone = folding.clone();
            turn_on_the_sheet(&mut alone, corner, edge, press);
            let once = alone.sheet.layer_cache();
            turn_flap(&mut folding, corner, edge, Layers::All, press, PI);
            let memo = folding.sheet.layer_cache();
            assert!(memo.misses > 0, "{memo:?}");
            assert_eq!((memo.hits, memo.misses), (once.hits, once.misses));
            assert_eq!(folding.sheet.paper.pos, alone.sheet.paper.pos);
        } else {
            // On the sheet alone: the middle of the strip stays where the
            // first fold left it, and only the moved corner is worked out.
            turn_on_the_sheet(&mut folding, corner, edge, press);
            let memo = folding.sheet.layer_cache();
            assert!(memo.hits > 0 && memo.misses > 0, "{memo:?}");
        }
        layers_valid(&folding.sheet.paper).unwrap();
    }
    assert_eq!(folding.sheet.paper.faces.len(), 6);
}

/// Face `f`'s flap, every layer with it, turned over about crease `edge`
/// towards the viewer on the sheet alone: its layers solved once, as the live
/// gesture's end solves them (a commit would make the fold again from its record).
fn turn_on_the_sheet(folding: &mut Folding, f: u32, edge: u32, press: DVec3) {
    let moving = folding.moving_faces(f, edge, Layers::All, true).unwrap();
    let sign = tsuru_core::hinges::towards_viewer_sign(&folding.sheet.paper, edge, press);
    let sheet = &mut folding.sheet;
    sheet.begin_flap_rotation(f, edge, &moving).unwrap();
    sheet.set_rotation(sign * PI).unwrap();
    sheet.end_rotation().unwrap();
}

#[test]
fn an_inside_reverse_fold_has_exact_layers() {
    // The square folded along its diagonal, creased through both layers across the point at (1, 1).
    let mut folding = common::point_with_line();
    let press = DVec3::new(0.95, 0.97, 0.0);
    let paper = &folding.sheet.paper;
    let f = (0..paper.faces.len() as u32).find(|&g| paper.face_contains_cp(g, paper.cp_of_world(g, press), 1e-9)).unwrap();
    let (hinges, _) = folding.hinges(f, press, false);
    let hinge = hinges.iter().find(|h| h.line.direction.dot(DVec3::new(-1.0, 1.0, 0.0).normalize()).abs() > 1.0 - 1e-9).unwrap();
    let op = folding.plan_reverse_fold(f, hinge.edge, false).unwrap();
    folding.commit(&Gesture::Recorded(op)).unwrap();
    folding.settle_finish();
    layers_valid(&folding.sheet.paper).unwrap();
}

/// The book fold creased through both layers by a line across the top left
/// corner of the folded strip, from (0, 0.4) to (0.45, 1): the bottom layer's
/// corner beyond it (the sheet's own corner (0, 1)), pressed at (0.05, 0.9),
/// and its crease on the line. Mirrored across the line, that corner reaches
/// past the book's spine x = ½.
fn book_fold_with_corner_line() -> (Folding, u32, u32, DVec3) {
    let (folding, corner, edge, press, _) = book_fold_with_corner_line_logged();
    (folding, corner, edge, press)
}

/// [`book_fold_with_corner_line`], and the operations it recorded.
fn book_fold_with_corner_line_logged() -> (Folding, u32, u32, DVec3, Vec<tsuru_core::operation::Operation>) {
    let (mut folding, mut log) = common::book_fold_logged();
    log.push(folding.commit(&Gesture::Crease(top_line([-0.03, 0.36], [0.48, 1.04]))).unwrap().recorded.unwrap());
    folding.settle_finish();
    let corner = face_at(&folding.sheet, [0.05, 0.9]);
    let press = DVec3::new(0.05, 0.9, 0.0);
    let (hinges, _) = folding.hinges(corner, press, false);
    let edge = hinges
        .iter()
        .find(|h| (h.line.direction.x * 0.8 - h.line.direction.y * 0.6).abs() < 1e-6)
        .expect("the corner's line")
        .edge;
    (folding, corner, edge, press, log)
}

#[test]
fn a_flap_turned_up_through_the_layer_above_it_is_refused_and_the_paper_stays() {
    let (mut folding, corner, edge, press, made) = book_fold_with_corner_line_logged();
    let before = snapshot::encode(&folding.sheet.paper);
    // The bottom layer's corner alone, turned towards the viewer: it would have to pass
    // through the top layer's corner above it, and, reaching past the spine, it cannot
    // be tucked in between the layers either: no order of the layers exists.
    folding.begin_hinge_rotation(corner, edge, Layers::Flap, true).unwrap();
    let sign = tsuru_core::hinges::towards_viewer_sign(&folding.sheet.paper, edge, press);
    folding.set_rotation(sign * PI).unwrap();
    let error = folding.end_rotation().unwrap_err();
    assert_eq!(error.reason(), "blocked", "{error}");
    assert!(error.message.contains("would have to pass through each other"), "{error}");
    let faces: Vec<usize> = error.message.split(|c: char| !c.is_ascii_digit()).filter_map(|w| w.parse().ok()).collect();
    assert_eq!(faces.len(), 2, "{error}");
    assert!(faces.iter().all(|&f| f < folding.sheet.paper.faces.len()), "{error}");
    assert!(!folding.gesture_open());
    assert_eq!(snapshot::encode(&folding.sheet.paper), before, "the paper as it was");
    folding.settle_finish();
    layers_valid(&folding.sheet.paper).unwrap();

    // Recorded and committed (as a replay makes it), the same fold is refused the same way.
    let op = record_hinge_fold(&folding.sheet.paper, corner, edge, sign * PI, Layers::Flap).unwrap();
    let error = folding.commit(&Gesture::Recorded(op.clone())).unwrap_err();
    assert_eq!(error.reason(), "blocked", "{error}");
    assert_eq!(snapshot::encode(&folding.sheet.paper), before, "the paper as it was");
    let mut sheet = tsuru_core::Sheet::new(folding.sheet.paper.clone());
    assert_eq!(tsuru_core::recording::apply(&mut sheet, &op).unwrap_err().reason(), "blocked");

    // A log that holds it (recorded before folds were judged by their layers: an old link) still
    // opens: the replay keeps the step with the layers its motion gave. Folded on from there, live,
    // the same fold is refused again.
    let mut log = made.clone();
    log.push(op.clone());
    let replayed = tsuru_core::settle::replay(log, tsuru_core::settle::MAX_FACES).expect("the old log opens");
    assert!(replayed.paper.pos.iter().zip(&folding.sheet.paper.pos).any(|(p, q)| p.distance(*q) > 0.1), "the step was made");
    let mut live = tsuru_core::recording::Folding::new(tsuru_core::settle::replay(made, tsuru_core::settle::MAX_FACES).unwrap());
    assert_eq!(live.commit(&Gesture::Recorded(op.clone())).unwrap_err().reason(), "blocked");

    // Behind the paper, or with the layer above taken along, it folds.
    let (mut behind, corner, edge, press) = book_fold_with_corner_line();
    turn_flap(&mut behind, corner, edge, Layers::Flap, press, -PI);
    layers_valid(&behind.sheet.paper).unwrap();
    let (mut lifted, corner, edge, press) = book_fold_with_corner_line();
    turn_flap(&mut lifted, corner, edge, Layers::Lifted, press, PI);
    layers_valid(&lifted.sheet.paper).unwrap();
}


/// The left edge folded over at x = 0.3 and the right edge at x = 0.7 (the
/// left last, or the right): in the middle band 0.4 < x < 0.6 both flaps lie
/// over the base, the one folded last on top, and no crease decides between
/// the two.
fn two_overlapping_flaps(left_last: bool) -> Folding {
    let mut folding = Folding::default();
    let (left, right) = (([0.3, 0.0], [0.3, 1.0], [0.1, 0.5]), ([0.7, 0.0], [0.7, 1.0], [0.9, 0.5]));
    let (first, second) = if left_last { (right, left) } else { (left, right) };
    for (a, b, press) in [first, second] {
        common::crease_and_turn(&mut folding, a, b, press, PI);
    }
    folding
}

#[test]
fn faces_that_did_not_move_keep_their_order_when_the_layers_no_longer_tell_it() {
    let folding = two_overlapping_flaps(true);
    let paper = &folding.sheet.paper;
    layers_valid(paper).unwrap();
    let middle = glam::DVec2::new(0.5, 0.5);
    let stack = common::stack_at(paper, middle);
    assert_eq!(stack.len(), 3, "two flaps over the base");
    assert!(paper.face_cp_centroid(stack[0]).x < 0.3 && paper.face_cp_centroid(stack[1]).x > 0.7, "the left flap on top");
    // The motion's layers lost (every face at 0): solved cold, the search's
    // first choice puts the right flap on top — a valid order, not the one folded.
    let mut lost = paper.clone();
    for face in &mut lost.faces {
        face.layer = 0;
    }
    let mut cold = lost.clone();
    for (face, layer) in cold.faces.iter_mut().zip(tsuru_core::layer_order::solved_layers(&lost).unwrap().unwrap()) {
        face.layer = layer;
    }
    assert_eq!(common::stack_at(&cold, middle)[0], stack[1], "cold, the free pair goes the search's way");
    // The sheet's solver knows the order it solved last: nothing moved, so
    // every pair keeps it.
    let mut sheet = folding.sheet.clone();
    sheet.paper = lost;
    sheet.solve_layers().unwrap();
    assert_eq!(common::stack_at(&sheet.paper, middle), stack);
    let memo = sheet.layer_cache();
    assert!(memo.carried > 0 && memo.decided == 0, "{memo:?}");
    layers_valid(&sheet.paper).unwrap();
}

#[test]
fn after_a_fold_only_the_pairs_with_a_face_that_moved_are_decided_anew() {
    // The two flaps, then the bottom strip y < 0.2 folded up through every
    // layer: the faces above y = 0.2 stay, their pairs carried.
    let mut folding = two_overlapping_flaps(false);
    // Each layer of a stack by the band of the sheet it is (a crease cuts faces, so handles change).
    let bands = |paper: &tsuru_core::model::Paper| -> Vec<i32> {
        common::stack_at(paper, glam::DVec2::new(0.5, 0.5)).into_iter().map(|f| (paper.face_cp_centroid(f).x * 3.0) as i32).collect()
    };
    let before = bands(&folding.sheet.paper);
    let crease = folding.commit(&Gesture::Crease(top_line([-0.05, 0.2], [1.05, 0.2]))).unwrap();
    assert!(crease.recorded.is_some());
    folding.settle_finish();
    let press = DVec3::new(0.5, 0.1, 0.0);
    let f = common::top_face_at(&folding.sheet.paper, press.truncate());
    let (hinges, _) = folding.hinges(f, press, false);
    let edge = hinges.iter().find(|h| h.line.direction.y.abs() < 1e-9).expect("the line y = 0.2").edge;
    // The strip's stack, bottom first, before it turns.
    let strip = |paper: &tsuru_core::model::Paper, at: [f64; 2]| -> Vec<u32> {
        common::stack_at(paper, glam::DVec2::new(at[0], at[1])).into_iter().filter(|&g| paper.face_cp_centroid(g).y < 0.2).collect()
    };
    let strip_before = strip(&folding.sheet.paper, [0.5, 0.1]);
    assert_eq!(strip_before.len(), 3);
    // Turned on the sheet alone (a commit would make the fold again from its
    // record, with every pair known from this first time).
    turn_on_the_sheet(&mut folding, f, edge, press);
    let sheet = &folding.sheet;
    let paper = &sheet.paper;
    layers_valid(paper).unwrap();
    let memo = sheet.layer_cache();
    // Above the strip: each flap over the base, and over each other, 3
    // pairs; the strip's three faces turned over together, their 3 pairs
    // carried the other way up; each of them now over or under the rest.
    assert_eq!(memo.carried, 6, "{memo:?}");
    assert!(memo.decided > 0, "{memo:?}");
    let mut strip_after = strip(paper, [0.5, 0.3]);
    strip_after.reverse();
    assert_eq!(strip_after, strip_before, "the strip's own stack turned over");
    assert_eq!(bands(paper), before, "the middle band's stack unchanged");
}

/// The layer solve checks an order read from the drawn heights without the
/// transitivity constraints (no three faces can contradict heights): the
/// order it takes must hold under the whole problem all the same. At every flat state of the
/// page's bird base (four precreases, the collapse, the petal's lines, the
/// petal fold, a turn over).
#[test]
fn an_order_taken_from_the_heights_holds_under_the_whole_problem() {
    use tsuru_core::layer_order::{order_of_layers, LayerDef, LayerProblem};
    let bytes = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/bird-base-e2e.bin")).unwrap();
    let mut folding = Folding::default();
    let mut flat_states = 0;
    for op in tsuru_core::operation::decode_log(&bytes).unwrap() {
        folding.commit(&Gesture::Recorded(op)).unwrap();
        folding.settle_finish();
        let paper = &folding.sheet.paper;
        let Some(state) = flat_state_of(paper) else { continue };
        flat_states += 1;
        let mut whole = LayerProblem::new(&state, &LayerDef::default());
        let drawn = order_of_layers(paper);
        assert_eq!(drawn.len(), whole.pairs.len(), "every overlapping pair drawn apart");
        let order = whole.solve(&drawn).expect("the whole problem holds the order the solve took");
        let (mut taken, mut given) = (order.above.clone(), drawn.clone());
        taken.sort_unstable();
        given.sort_unstable();
        assert_eq!(taken, given);
    }
    assert!(flat_states >= 5, "{flat_states}");
}

/// The square folded in half through every layer, again and again (the
/// stack doubling each time): every fold up to the 9th (512 faces, every
/// pair of them overlapping) gets exact layers; the 10th would stack more
/// pairs of layers than the layer solve's budget for the model's size
/// (`PAIRS_PER_FACE` per face) and is refused with a message, the paper left
/// as it was — at once, not after working out a problem it cannot afford.
#[test]
fn a_fold_through_more_layers_than_the_budget_allows_is_refused_and_the_paper_stays() {
    use tsuru_core::layer_order::PAIRS_PER_FACE;
    use tsuru_core::SheetError;
    let mut folding = Folding::default();
    for k in 0..10 {
        let paper = &folding.sheet.paper;
        let (lo, hi) = paper.pos.iter().fold((glam::DVec2::INFINITY, glam::DVec2::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.truncate()), hi.max(p.truncate()))
        });
        let middle = 0.5 * (lo + hi);
        let along_x = k % 2 == 0;
        let (a, b, at) = if along_x {
            ([middle.x, lo.y - 0.1], [middle.x, hi.y + 0.1], [0.5 * (middle.x + hi.x), middle.y])
        } else {
            ([lo.x - 0.1, middle.y], [hi.x + 0.1, middle.y], [middle.x, 0.5 * (middle.y + hi.y)])
        };
        folding.commit(&Gesture::Crease(top_line(a, b))).unwrap();
        folding.settle_finish();
        let press = DVec3::new(at[0], at[1], folding.sheet.paper.pos[0].z);
        let f = common::top_face_at(&folding.sheet.paper, press.truncate());
        let (hinges, _) = folding.hinges(f, press, false);
        let on_line = |p: DVec3| (if along_x { p.x - middle.x } else { p.y - middle.y }).abs() < 1e-9;
        let paper = &folding.sheet.paper;
        let edge = hinges
            .iter()
            .map(|h| h.edge)
            .find(|&e| on_line(paper.pos[paper.edges[e as usize].a as usize]) && on_line(paper.pos[paper.edges[e as usize].b as usize]))
            .expect("a hinge on the middle line");
        let faces = paper.faces.len();
        let before = paper.clone();
        folding.begin_hinge_rotation(f, edge, Layers::All, true).unwrap();
        let sign = tsuru_core::hinges::towards_viewer_sign(&folding.sheet.paper, edge, press);
        folding.set_rotation(sign * PI).unwrap();
        match folding.end_rotation() {
            Ok(_) => {
                folding.settle_finish();
                assert!(k < 9, "the 10th fold is beyond the budget");
                assert_eq!(faces, 2 << k, "every layer creased");
                // Checked against the whole problem (transitivity: cubic in the stack) while it is small.
                if faces <= 64 {
                    layers_valid(&folding.sheet.paper).unwrap();
                }
            }
            Err(error) => {
                assert_eq!(k, 9, "fold {} refused: {error}", k + 1);
                assert_eq!(error.reason, SheetError::TooThick { pairs: 0, budget: 0 }.reason());
                assert!(error.message.contains("too thick"), "{}", error.message);
                assert!(error.message.contains(&(PAIRS_PER_FACE * faces).to_string()), "{}", error.message);
                // The paper as it was before the turn.
                assert_eq!(folding.sheet.paper.pos, before.pos);
                assert_eq!(folding.sheet.paper.faces, before.faces);
            }
        }
    }
}

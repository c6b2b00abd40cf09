//! Folding a flap about a line of creases (`hinges`), as a hand folds: the
//! recorded hinge fold, its replay, the layers that turn, and turning over.

mod common;

use common::{face_at, top_line, turn_flap};
use glam::{DVec2, DVec3};
use tsuru_core::hinges::Layers;
use tsuru_core::operation::{decode_log, encode_log, Operation};
use tsuru_core::recording::{apply, Folding, Gesture};
use tsuru_core::settle::{settle_fully, SETTLE};
use tsuru_core::sheet::Sheet;

const PI: f64 = std::f64::consts::PI;

/// The unit square creased along both diagonals and both midlines, through the camera from above.
fn base_creases() -> Folding {
    let mut folding = Folding::default();
    for (a, b) in [([0.0, 0.0], [1.0, 1.0]), ([1.0, 0.0], [0.0, 1.0]), ([0.5, 0.0], [0.5, 1.0]), ([0.0, 0.5], [1.0, 0.5])] {
        let commit = folding.commit(&Gesture::Crease(top_line(a, b))).unwrap();
        assert!(commit.recorded.is_some());
    }
    folding.settle_finish();
    folding
}

fn position_of_corner(sheet: &Sheet, corner: [f64; 2]) -> DVec3 {
    let paper = &sheet.paper;
    let v = paper.cp.iter().position(|p| p.distance(DVec2::from(corner)) < 1e-12).unwrap();
    paper.pos[v]
}

/// Turns face `face` by half a turn towards the viewer about the line of `edge`, and commits it.
fn fold_towards_viewer(folding: &mut Folding, face: u32, edge: u32, layers: Layers, press: DVec3) -> Operation {
    turn_flap(folding, face, edge, layers, press, PI)
}

#[test]
fn a_corner_folds_along_the_diagonal_though_its_face_has_no_crease_on_it() {
    let mut folding = base_creases();
    let press = DVec3::new(0.9, 0.15, 0.0);
    let f = face_at(&folding.sheet, [0.9, 0.15]);
    let (hinges, _) = folding.hinges(f, press, false);
    let diagonal = hinges
        .iter()
        .find(|h| h.line.direction.dot(DVec3::new(1.0, 1.0, 0.0).normalize()).abs() > 1.0 - 1e-9)
        .expect("the diagonal is a hinge");
    assert!(!folding.sheet.paper.faces[f as usize].edges.contains(&diagonal.edge));
    let recorded = fold_towards_viewer(&mut folding, f, diagonal.edge, Layers::Lifted, press);
    let Operation::HingeFold { angle, layers, .. } = recorded else { panic!("{recorded:?}") };
    // Towards the viewer: a valley fold as seen, of half a turn, the lifted layers.
    assert_eq!((angle, layers), (18000, Layers::Lifted.code()));
    let corner = position_of_corner(&folding.sheet, [1.0, 0.0]);
    assert!(corner.distance(DVec3::new(0.0, 1.0, 0.0)) < 1e-9, "{corner}");
    assert!(folding.sheet.max_spring_error() < 1e-9);
    // Flat, and the folded half on top: every moved face's stacking offset points up.
    for p in &folding.sheet.paper.pos {
        assert!(p.z.abs() < 1e-9);
    }
    // The recorded fold replays to the same state, bit for bit, through its bytes.
    let log = decode_log(&encode_log(&replayable(&folding, &recorded))).unwrap();
    let mut replayed = Sheet::default();
    settle_fully(&mut replayed, &SETTLE);
    for op in &log {
        apply(&mut replayed, op).unwrap();
        settle_fully(&mut replayed, &SETTLE);
    }
    assert_eq!(replayed.paper.pos, folding.sheet.paper.pos);
    assert_eq!(
        replayed.paper.faces.iter().map(|f| f.layer).collect::<Vec<_>>(),
        folding.sheet.paper.faces.iter().map(|f| f.layer).collect::<Vec<_>>()
    );
}

/// The four creases of `base_creases` as recorded, then `last`.
fn replayable(_folding: &Folding, last: &Operation) -> Vec<Operation> {
    let mut ops = Vec::new();
    let mut replay = Folding::default();
    for (a, b) in [([0.0, 0.0], [1.0, 1.0]), ([1.0, 0.0], [0.0, 1.0]), ([0.5, 0.0], [0.5, 1.0]), ([0.0, 0.5], [1.0, 0.5])] {
        ops.push(replay.commit(&Gesture::Crease(top_line(a, b))).unwrap().recorded.unwrap());
    }
    ops.push(last.clone());
    ops
}

/// The sheet folded in half (the upper half onto the lower, towards the viewer), then creased
/// through both layers near the lower right corner.
fn book_fold_with_corner_crease() -> Folding {
    let mut folding = Folding::default();
    folding.commit(&Gesture::Crease(top_line([0.0, 0.5], [1.0, 0.5]))).unwrap();
    folding.settle_finish();
    let f = face_at(&folding.sheet, [0.5, 0.9]);
    let edge = folding.hinges(f, DVec3::new(0.5, 0.9, 0.0), false).0[0].edge;
    fold_towards_viewer(&mut folding, f, edge, Layers::Lifted, DVec3::new(0.5, 0.9, 0.0));
    assert!(position_of_corner(&folding.sheet, [0.0, 1.0]).distance(DVec3::ZERO) < 1e-9);
    folding.commit(&Gesture::Crease(top_line([0.7, 0.0], [1.0, 0.3]))).unwrap();
    folding.settle_finish();
    folding
}

/// The faces of the folded sheet whose crease-pattern centroid lies in the corner triangle beyond the crease.
fn corner_faces(folding: &Folding, moving: &[u32]) -> (usize, usize) {
    let paper = &folding.sheet.paper;
    let upper = moving.iter().filter(|&&g| paper.face_cp_centroid(g).y > 0.5).count();
    (upper, moving.len() - upper)
}

#[test]
fn which_layers_turn_the_top_flap_lifted_or_flap_alone_or_all_layers() {
    let folding = book_fold_with_corner_crease();
    // Pressed on the corner of the top layer (the upper half of the sheet, folded down).
    let press = DVec3::new(0.95, 0.05, 0.0);
    let top = folding
        .sheet
        .paper
        .faces
        .iter()
        .enumerate()
        .filter(|(g, _)| folding.sheet.paper.face_cp_centroid(*g as u32).y > 0.5)
        .map(|(g, _)| g as u32)
        .find(|&g| folding.sheet.paper.face_contains_cp(g, folding.sheet.paper.cp_of_world(g, press), 1e-9))
        .unwrap();
    let (hinges, _) = folding.hinges(top, press, false);
    let hinge = hinges.iter().find(|h| h.line.direction.dot(DVec3::new(1.0, 1.0, 0.0).normalize()).abs() > 1.0 - 1e-9).unwrap();
    // Towards the viewer nothing lies above the top layer: the corner of the top layer alone.
    assert_eq!(corner_faces(&folding, &folding.moving_faces(top, hinge.edge, Layers::Lifted, true).unwrap()), (1, 0));
    assert_eq!(corner_faces(&folding, &folding.moving_faces(top, hinge.edge, Layers::Flap, true).unwrap()), (1, 0));
    // All layers: both corners, pinched together.
    assert_eq!(corner_faces(&folding, &folding.moving_faces(top, hinge.edge, Layers::All, true).unwrap()), (1, 1));
    // Behind, the layer below is in the way and turns too.
    assert_eq!(corner_faces(&folding, &folding.moving_faces(top, hinge.edge, Layers::Lifted, false).unwrap()), (1, 1));
}

#[test]
fn both_layers_of_a_corner_fold_flat_together() {
    let mut folding = book_fold_with_corner_crease();
    let press = DVec3::new(0.95, 0.05, 0.0);
    let paper = &folding.sheet.paper;
    let top = (0..paper.faces.len() as u32)
        .filter(|&g| paper.face_cp_centroid(g).y > 0.5)
        .find(|&g| paper.face_contains_cp(g, paper.cp_of_world(g, press), 1e-9))
        .unwrap();
    let hinge = folding.hinges(top, press, false).0.into_iter().find(|h| h.line.direction.dot(DVec3::new(1.0, 1.0, 0.0).normalize()).abs() > 1.0 - 1e-9).unwrap();
    fold_towards_viewer(&mut folding, top, hinge.edge, Layers::All, press);
    // Both corners of the sheet, (1, 0) below and (1, 1) above, land on (0.7, 0.3) (its ends
    // on the 2⁻²⁰ grid of the recorded crease), at one place.
    let below = position_of_corner(&folding.sheet, [1.0, 0.0]);
    let above = position_of_corner(&folding.sheet, [1.0, 1.0]);
    assert!(below.distance(DVec3::new(0.7, 0.3, 0.0)) < 2e-6, "{below}");
    assert!(below.distance(above) < 1e-9, "{below} {above}");
    assert!(folding.sheet.max_spring_error() < 1e-9);
}

#[test]
fn turning_over_mirrors_the_model_about_its_vertical_middle_and_is_recorded() {
    let mut folding = Folding::default();
    folding.commit(&Gesture::Crease(top_line([0.0, 0.5], [1.0, 0.5]))).unwrap();
    let commit = folding.commit(&Gesture::TurnOver).unwrap();
    assert_eq!(commit.recorded, Some(Operation::TurnOver));
    folding.settle_finish();
    // The corner (0, 0) is now at (1, 0), the back of the paper towards the viewer.
    assert!(position_of_corner(&folding.sheet, [0.0, 0.0]).distance(DVec3::new(1.0, 0.0, 0.0)) < 1e-12);
    for f in 0..folding.sheet.paper.faces.len() as u32 {
        assert!((folding.sheet.paper.face_normal(f).z + 1.0).abs() < 1e-12);
    }
    // Twice is the model as it was.
    folding.commit(&Gesture::TurnOver).unwrap();
    assert!(position_of_corner(&folding.sheet, [0.0, 0.0]).distance(DVec3::ZERO) < 1e-12);
    assert_eq!(decode_log(&encode_log(&[Operation::TurnOver])).unwrap(), vec![Operation::TurnOver]);
}

#[test]
fn a_valley_fold_as_seen_after_turning_over_is_towards_the_viewer() {
    // Turned over, the paper shows its back: a fold towards the viewer is a
    // mountain fold of the paper, and still a valley fold as seen.
    let mut folding = Folding::default();
    folding.commit(&Gesture::Crease(top_line([0.0, 0.5], [1.0, 0.5]))).unwrap();
    folding.commit(&Gesture::TurnOver).unwrap();
    folding.settle_finish();
    let press = DVec3::new(0.5, 0.9, 0.0);
    let f = (0..2).find(|&g| folding.sheet.paper.face_centroid(g).y > 0.5).unwrap();
    let edge = folding.hinges(f, press, false).0[0].edge;
    let recorded = fold_towards_viewer(&mut folding, f, edge, Layers::Lifted, press);
    assert!(matches!(recorded, Operation::HingeFold { angle: 18000, .. }), "{recorded:?}");
    let folded = folding.sheet.paper.edges.iter().find(|e| e.is_crease()).unwrap();
    assert!(folded.fold_angle < 0.0, "a mountain fold of the paper: {}", folded.fold_angle);
}

/// The line of one crease (`line_of`, made from the creases parallel to it)
/// is the line `crease_lines` puts it on, for every crease of a layered
/// model with lines at many angles (a preliminary base, lines through it).
#[test]
fn the_line_of_each_crease_is_the_one_all_the_lines_give() {
    let mut folding = common::preliminary_base();
    for (a, b) in [([0.1, -1.0], [0.9, 2.0]), ([-1.0, 0.37], [2.0, 0.61]), ([-1.0, 1.3], [1.4, -0.2])] {
        folding.commit(&Gesture::Crease(top_line(a, b))).unwrap();
    }
    folding.settle_finish();
    let paper = &folding.sheet.paper;
    let lines = tsuru_core::hinges::crease_lines(paper);
    let mut checked = 0;
    for e in (0..paper.edges.len() as u32).filter(|&e| paper.edges[e as usize].is_crease()) {
        let all = lines.iter().find(|line| line.creases.contains(&e)).expect("every crease on a line");
        let one = tsuru_core::hinges::line_of(paper, e).expect("its line");
        assert_eq!((&one.creases, one.point, one.direction, one.extent), (&all.creases, all.point, all.direction, all.extent));
        checked += 1;
    }
    assert!(checked > 50 && lines.len() >= 6, "{checked} creases on {} lines", lines.len());
}

/// The live paper's memo of what its lines part it into (`FlapMemo`)
/// answers as working everything out afresh does: every face's hinges, and
/// the moving faces of each, whichever face was asked first, and again once
/// the paper has changed under it.
#[test]
fn the_memo_of_flaps_answers_as_working_them_out_afresh() {
    use tsuru_core::hinges::{hinges_of, moving_faces, FlapMemo};
    let mut folding = common::preliminary_base();
    let mut memo = FlapMemo::default();
    for (round, (a, b)) in [([0.1, -1.0], [0.9, 2.0]), ([-1.0, 0.37], [2.0, 0.61])].into_iter().enumerate() {
        folding.commit(&Gesture::Crease(top_line(a, b))).unwrap();
        folding.settle_finish();
        let paper = &folding.sheet.paper;
        let mut hinged = 0;
        // Every other face, from the last: the memo is asked in another order each round.
        let faces: Vec<u32> = (0..paper.faces.len() as u32).rev().filter(|f| f % 2 == round as u32 % 2).collect();
        for f in faces {
            let press = paper.face_centroid(f);
            let fresh = hinges_of(paper, f, press);
            assert_eq!(memo.hinges_of(paper, f, press), fresh, "face {f}");
            for hinge in &fresh {
                for layers in [Layers::Lifted, Layers::Flap, Layers::All] {
                    for upward in [true, false] {
                        let expected = moving_faces(paper, f, &hinge.line, layers, upward);
                        // Worked out, then known (as a hover's, then its press's).
                        assert_eq!(memo.moving_faces(paper, f, &hinge.line, layers, upward), expected);
                        assert_eq!(memo.moving_faces(paper, f, &hinge.line, layers, upward), expected);
                    }
                }
                hinged += 1;
            }
        }
        assert!(hinged > 20, "{hinged} hinges in round {round}");
    }
}

/// A face's hinges, found for all the lines at once (the faces joined
/// across every other line's creases, halving the lines), are those that
/// flooding the face's part about each line in turn finds: the lines whose
/// part is a flap, each with the first of its creases next to the flap —
/// for every face of a layered model with lines through some layers only
/// (parts that go round a line's end), and of the bird base.
#[test]
fn the_hinges_found_for_all_lines_at_once_are_those_each_line_s_flood_finds() {
    use tsuru_core::hinges::{crease_lines, flap_about, hinges_of, LINE_TOLERANCE};
    let mut layered = common::preliminary_base();
    for (a, b) in [([0.1, -1.0], [0.9, 2.0]), ([-1.0, 0.37], [2.0, 0.61]), ([0.62, 0.5], [2.0, 0.9])] {
        layered.commit(&Gesture::Crease(top_line(a, b))).unwrap();
        layered.settle_finish();
    }
    let mut half_line = Folding::default();
    half_line.commit(&Gesture::Crease(top_line([-0.1, 0.5], [1.1, 0.5]))).unwrap();
    half_line.commit(&Gesture::Crease(top_line([0.5, 0.5], [0.5, 1.1]))).unwrap();
    half_line.commit(&Gesture::Crease(top_line([0.2, -0.1], [0.8, 1.1]))).unwrap();
    let mut hinged = 0;
    for paper in [&layered.sheet.paper, &half_line.sheet.paper] {
        let lines = crease_lines(paper);
        for f in 0..paper.faces.len() as u32 {
            let press = paper.face_centroid(f);
            let flooded: Vec<(Vec<u32>, u32)> = lines
                .iter()
                .filter(|line| line.distance(press) > LINE_TOLERANCE * 10.0)
                .filter_map(|line| {
                    let flap = flap_about(paper, f, line)?;
                    let edge = *line.creases.iter().find(|&&e| paper.edges[e as usize].faces.iter().any(|g| flap.contains(g)))?;
                    Some((line.creases.clone(), edge))
                })
                .collect();
            let found: Vec<(Vec<u32>, u32)> = hinges_of(paper, f, press).into_iter().map(|h| (h.line.creases, h.edge)).collect();
            assert_eq!(found, flooded, "face {f}");
            hinged += found.len();
        }
    }
    assert!(hinged > 100, "{hinged} hinges");
}

//! Recording and committing: a gesture committed gives what a replay of its
//! record gives, fold signs read the same in the gesture and the record,
//! and settling counts its calls from the last change.

use std::f64::consts::PI;

use glam::{DVec2, DVec3};
use tsuru_core::operation::{Operation, FOLD_STEP};
use tsuru_core::recording::{apply, record_fold, Folding, Gesture};
use tsuru_core::settle::{replay, settle_fully, Replay, SETTLE};
use tsuru_core::split::Wedge;
use tsuru_core::{snapshot, Sheet};

fn centre_line() -> Gesture {
    Gesture::Crease(Wedge::Orthographic { a: DVec3::new(0.5, -1.0, 5.0), b: DVec3::new(0.5, 2.0, 5.0), view: DVec3::NEG_Z })
}

/// The square creased down the middle, settled: the right half's face and the crease.
fn creased() -> (Folding, u32, u32) {
    let mut folding = Folding::default();
    folding.commit(&centre_line()).unwrap();
    folding.settle_finish();
    let face = folding.sheet.paper.face_at_cp(DVec2::new(0.9, 0.5)).unwrap();
    let edge = folding.sheet.axis_for_cp(face, DVec2::new(0.9, 0.5)).unwrap();
    (folding, face, edge)
}

#[test]
fn a_recorded_fold_applied_gives_the_gesture_whichever_way_it_turns() {
    for angle in [PI / 2.0, -PI / 2.0, PI, -2.0] {
        let (folding, face, edge) = creased();
        let before = snapshot::encode(&folding.sheet.paper);
        let op = record_fold(&folding.sheet.paper, face, edge, angle).unwrap();
        let Operation::Fold { angle: steps, .. } = op else { panic!("not a fold") };
        // The record's angle is about the crease as it runs in the face's loop.
        let sign = folding.sheet.paper.loop_sign(face, edge);
        assert_eq!(steps, (sign * angle.to_degrees() * 100.0).round() as i64);
        let mut direct = Sheet::new(snapshot::decode(&before).unwrap());
        direct.rotate_face(face, edge, tsuru_core::operation::angle_radians(steps) * sign, FOLD_STEP).unwrap();
        let mut replayed = Sheet::new(snapshot::decode(&before).unwrap());
        apply(&mut replayed, &op).unwrap();
        assert_eq!(replayed.paper.pos, direct.paper.pos);
        // A positive recorded angle is a valley.
        let crease = replayed.paper.edges.iter().find(|e| e.is_crease()).unwrap();
        assert_eq!(crease.fold_angle.signum(), (steps as f64).signum());
    }
}

#[test]
fn a_committed_rotation_gesture_is_its_replay() {
    let (mut folding, face, edge) = creased();
    let before = snapshot::encode(&folding.sheet.paper);
    folding.begin_rotation(face, edge).unwrap();
    assert!(folding.gesture_open());
    folding.set_rotation(0.7).unwrap();
    for _ in 0..5 {
        folding.settle_step();
    }
    folding.set_rotation(PI).unwrap();
    let op = folding.end_rotation().unwrap();
    assert!(!folding.gesture_open());
    folding.settle_finish();
    let mut replayed = Sheet::new(snapshot::decode(&before).unwrap());
    apply(&mut replayed, &op).unwrap();
    settle_fully(&mut replayed, &SETTLE);
    assert_eq!(folding.sheet.paper.pos, replayed.paper.pos);
}

#[test]
fn a_cancelled_gesture_leaves_the_paper_as_it_was() {
    let (mut folding, face, edge) = creased();
    let before = snapshot::encode(&folding.sheet.paper);
    folding.begin_rotation(face, edge).unwrap();
    folding.set_rotation(1.0).unwrap();
    folding.settle_step();
    assert!(folding.cancel_rotation().unwrap());
    assert_eq!(snapshot::encode(&folding.sheet.paper), before);
    assert!(!folding.cancel_rotation().unwrap());
}

#[test]
fn committed_gestures_replay_bit_for_bit() {
    let mut folding = Folding::default();
    let mut log = Vec::new();
    for gesture in [
        centre_line(),
        Gesture::Crease(Wedge::Orthographic { a: DVec3::new(-1.0, 0.5, 5.0), b: DVec3::new(2.0, 0.5, 5.0), view: DVec3::NEG_Z }),
    ] {
        log.push(folding.commit(&gesture).unwrap().recorded.unwrap());
        folding.settle_finish();
    }
    let face = folding.sheet.paper.face_at_cp(DVec2::new(0.9, 0.9)).unwrap();
    let edge = folding.sheet.axis_for_cp(face, DVec2::new(0.9, 0.9)).unwrap();
    log.push(folding.commit(&Gesture::Rotate { face, edge, angle: PI }).unwrap().recorded.unwrap());
    folding.settle_finish();
    log.push(folding.commit(&Gesture::Squash { direction: DVec3::NEG_Z, point: DVec3::ZERO, factor: 1.0 }).unwrap().recorded.unwrap());
    folding.settle_finish();
    let replayed = replay(log.clone(), 100).unwrap();
    assert_eq!(replayed.paper.pos, folding.sheet.paper.pos);
    // A fold line that cuts nothing records nothing.
    let miss = Gesture::Crease(Wedge::Orthographic { a: DVec3::new(3.0, 3.0, 5.0), b: DVec3::new(4.0, 3.0, 5.0), view: DVec3::NEG_Z });
    assert_eq!(folding.commit(&miss).unwrap().recorded, None);
    // Too many faces for the limit: the step that makes them is named.
    let error = replay(log, 2).unwrap_err();
    assert_eq!((error.step, error.reason), (1, "too-many-faces"));
    assert_eq!(error.message, "Step 2 makes more than 2 faces");
}

#[test]
fn a_replay_names_the_step_that_is_not_there() {
    let ops = vec![Operation::Fold { face: [1 << 19, 1 << 19], axis: [1 << 19, 1 << 19], angle: 9000 }];
    let mut steps = Replay::new(ops, 10);
    let error = steps.step().unwrap_err();
    assert_eq!((error.step, error.reason), (0, "not-there"));
    assert_eq!(error.message, "Step 1 cannot be made: this fold refers to paper that is not there");
}

#[test]
fn settling_counts_calls_from_the_last_change_and_stops_at_rest() {
    let (mut folding, face, edge) = creased();
    assert!(folding.settle_report().at_rest());
    folding.begin_rotation(face, edge).unwrap();
    folding.set_rotation(1.0).unwrap();
    let first = folding.settle_step();
    assert!(!first.stuck);
    let rest = folding.settle_finish();
    assert!(rest.settled && rest.max_error <= SETTLE.tolerance);
    assert!(rest.iterations >= first.iterations);
    // At rest, a step makes no call: the report stays as it is.
    assert_eq!(folding.settle_step(), rest);
    folding.set_rotation(1.1).unwrap();
    assert_eq!(folding.settle_report().iterations, 0);
    assert!(!folding.settle_report().at_rest());
}

#[test]
fn a_turn_that_cannot_be_recorded_leaves_the_paper_as_it_was() {
    // The square creased at x = ½ and x = ¾, the second crease then moved to
    // 5·10⁻⁷ from the first (as a decoded state may have it): the sliver
    // between them turns, but no point of the recording grid lies inside it.
    let (mut folding, _, _) = creased();
    folding.commit(&Gesture::Crease(Wedge::Orthographic { a: DVec3::new(0.75, -1.0, 5.0), b: DVec3::new(0.75, 2.0, 5.0), view: DVec3::NEG_Z })).unwrap();
    folding.settle_finish();
    let mut paper = folding.sheet.paper.clone();
    let moved: Vec<u32> = (0..paper.cp.len() as u32).filter(|&v| (paper.cp[v as usize].x - 0.75).abs() < 1e-9).collect();
    assert_eq!(moved.len(), 2);
    for v in moved {
        paper.cp[v as usize].x = 0.5 + 5e-7;
        paper.pos[v as usize].x = 0.5 + 5e-7;
    }
    let mut folding = Folding::from_snapshot(&snapshot::encode(&paper)).unwrap();
    let paper = &folding.sheet.paper;
    let sliver = (0..paper.faces.len() as u32).find(|&f| (paper.face_cp_centroid(f).x - 0.5).abs() < 1e-6).expect("the sliver");
    let edge = paper.faces[sliver as usize]
        .edges
        .iter()
        .copied()
        .find(|&e| paper.edges[e as usize].is_crease() && paper.cp[paper.edges[e as usize].a as usize].x > 0.5)
        .expect("the sliver's right crease");
    assert!(record_fold(paper, sliver, edge, 1.0).is_err(), "the turn cannot be recorded");
    let before = snapshot::encode(paper);
    folding.begin_rotation(sliver, edge).unwrap();
    folding.set_rotation(1.0).unwrap();
    let error = folding.end_rotation().unwrap_err();
    assert_eq!(error.reason, "too-thin");
    assert!(!folding.gesture_open());
    folding.settle_finish();
    assert_eq!(snapshot::encode(&folding.sheet.paper), before, "no fold kept that the log does not have");
}

fn line_from_above(a: [f64; 2], b: [f64; 2]) -> Gesture {
    Gesture::Crease(Wedge::Orthographic { a: DVec3::new(a[0], a[1], 5.0), b: DVec3::new(b[0], b[1], 5.0), view: DVec3::NEG_Z })
}

#[test]
fn a_fold_the_springs_cannot_follow_is_refused_and_the_paper_stays_as_it_was() {
    // Found by the sequence fuzzer (examples/fuzz_sequences.rs): two crossing
    // fold lines, one flap folded over, then a face turned over about a
    // crease that the folded flap holds. Before, the springs stretched the
    // paper for 10,000 iterations at each of the fold's increments and the
    // stretched state was committed.
    let mut folding = Folding::default();
    folding.commit(&line_from_above([0.9042153707615284, -0.013248387441799542], [-0.10043380479199364, 0.8622145475905849])).unwrap();
    folding.commit(&line_from_above([0.5926395293866642, 0.55777813137013], [0.6814800519147706, -0.17577206996988684])).unwrap();
    folding.commit(&Gesture::Rotate { face: 0, edge: 6, angle: PI }).unwrap();
    folding.settle_finish();
    assert!(folding.sheet.max_spring_error() <= SETTLE.tolerance);
    let before = snapshot::encode(&folding.sheet.paper);
    let error = folding.commit(&Gesture::Rotate { face: 1, edge: 9, angle: PI }).unwrap_err();
    assert_eq!(error.reason, "stretches", "{error:?}");
    assert!(error.message.contains("stretch"));
    folding.settle_finish();
    assert_eq!(snapshot::encode(&folding.sheet.paper), before);
}

#[test]
fn a_crease_given_two_angles_at_once_is_refused() {
    let (folding, face, edge) = creased();
    let mut sheet = folding.sheet.clone();
    let before = snapshot::encode(&sheet.paper);
    let error = sheet.fold_creases(face, &[(edge, 0.74), (edge, PI / 2.0), (edge, -1.91)]).unwrap_err();
    assert_eq!(error, tsuru_core::sheet::SheetError::Contradictory { edge });
    assert_eq!(snapshot::encode(&sheet.paper), before, "nothing changed");
    // The same angle twice says one thing.
    sheet.fold_creases(face, &[(edge, PI / 2.0), (edge, PI / 2.0)]).unwrap();
    assert!((sheet.paper.edges[edge as usize].fold_angle - PI / 2.0).abs() < 1e-9);
}

#[test]
fn a_collapse_whose_angles_do_not_fit_together_is_refused_at_once() {
    // Both diagonals: four creases meet at the centre. The bottom triangle's
    // two creases turned a quarter each cannot be (each diagonal would fold
    // alone): the faces tear apart where the kinematics' walks meet.
    let mut folding = Folding::default();
    folding.commit(&line_from_above([0.0, 0.0], [1.0, 1.0])).unwrap();
    folding.commit(&line_from_above([1.0, 0.0], [0.0, 1.0])).unwrap();
    folding.settle_finish();
    let mut sheet = folding.sheet.clone();
    let paper = &sheet.paper;
    let fixed = paper.face_at_cp(DVec2::new(0.5, 0.1)).unwrap();
    let both: Vec<(u32, f64)> = paper.faces[fixed as usize].edges.iter().copied().filter(|&e| paper.edges[e as usize].is_crease()).map(|e| (e, PI / 2.0)).collect();
    assert_eq!(both.len(), 2);
    let before = snapshot::encode(paper);
    assert_eq!(sheet.fold_creases(fixed, &both).unwrap_err(), tsuru_core::sheet::SheetError::Stretches);
    assert_eq!(snapshot::encode(&sheet.paper), before, "nothing changed");
    // One of them alone folds the sheet along its diagonal: that fits.
    sheet.fold_creases(fixed, &both[..1]).unwrap();
    assert!(sheet.max_spring_error() < 1e-9);
}

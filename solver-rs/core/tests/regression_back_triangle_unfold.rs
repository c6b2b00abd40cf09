//! The crane's step 4 behind, as the page recorded it by mouse
//! (tests/fixtures/crane-step4-back.bin: the preliminary base, the front's
//! kite folds and petal fold, turned over, the back's kite folds, the top
//! triangle folded down and unfolded again). Folded down, the triangle's
//! layers meet the kite flaps' tops along its line, the springs leaving
//! them a hair over each other there: that is no layer in the way. The
//! unfold turned the whole model about the line instead of the triangle.

mod common;

use glam::DVec2;
use tsuru_core::operation::{decode_log, Operation};
use tsuru_core::recording::{locate_hinge_fold, Folding, Gesture};

#[test]
fn the_back_s_top_triangle_unfolds_alone() {
    let bytes = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/crane-step4-back.bin")).unwrap();
    let ops = decode_log(&bytes).unwrap();
    let mut folding = Folding::default();
    let last = ops.len() - 1;
    for (i, op) in ops.into_iter().enumerate() {
        if i >= last - 1 {
            // The fold down and its unfolding each turn the eight faces round the sheet's centre.
            let Operation::HingeFold { face, axis, angle, layers } = op else { panic!("a hinge fold") };
            let hinge = locate_hinge_fold(&folding.sheet.paper, face, axis, angle, layers).unwrap();
            assert_eq!(hinge.moving.len(), 8, "operation {i}");
        }
        folding.commit(&Gesture::Recorded(op)).unwrap();
        folding.settle_finish();
    }
    // The base lies where it was: the quarter [0, ½]².
    let paper = &folding.sheet.paper;
    let lo = paper.pos.iter().fold(DVec2::splat(9.0), |m, p| m.min(p.truncate()));
    let hi = paper.pos.iter().fold(DVec2::splat(-9.0), |m, p| m.max(p.truncate()));
    assert!(lo.distance(DVec2::ZERO) < 1e-5 && hi.distance(DVec2::splat(0.5)) < 1e-5, "{lo} {hi}");
    common::layers_valid(paper).unwrap();
}

//! A fold line drawn across a flap that was folded and unfolded again must
//! crease it like any other layer.

mod common;

use common::{top_line, turn_flap};
use tsuru_core::hinges::Layers;
use tsuru_core::recording::{Folding, Gesture};

#[test]
fn a_line_across_a_folded_and_unfolded_flap_creases_it() {
    let mut folding = Folding::default();
    folding.commit(&Gesture::Crease(top_line([0.0, 0.0], [1.0, 1.0]))).unwrap();
    folding.settle_finish();
    // Folded over, then folded back (each a half turn towards the viewer).
    for _ in 0..2 {
        let paper = &folding.sheet.paper;
        let f = (0..2u32).find(|&g| paper.face_cp_centroid(g).x > paper.face_cp_centroid(g).y).unwrap();
        let world = paper.world_of_cp(f, glam::DVec2::new(0.95, 0.05));
        let edge = folding.hinges(f, world, false).0[0].edge;
        turn_flap(&mut folding, f, edge, Layers::Lifted, world, std::f64::consts::PI);
    }
    let commit = folding.commit(&Gesture::Crease(top_line([1.0, 0.0], [0.0, 1.0]))).unwrap();
    assert_eq!(commit.faces_split, 2, "{:?}", commit.recorded);
    assert_eq!(folding.sheet.paper.faces.len(), 4);
}

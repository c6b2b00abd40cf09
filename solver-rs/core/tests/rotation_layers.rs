//! On the way to a flat fold the turning faces are drawn at the layers they
//! land on once past a quarter turn, so that near the half turn they never
//! lie in one plane with the layer beneath at the same height (z-fighting);
//! the fold's end layers are the solver's, as before.

mod common;

use common::{face_at, top_line};
use glam::DVec3;
use std::f64::consts::PI;
use tsuru_core::hinges::{towards_viewer_sign, Layers};
use tsuru_core::recording::{Folding, Gesture};

/// A face's height in the stack along +z: its layer counted along its own front normal.
fn height(folding: &Folding, f: u32) -> i32 {
    let paper = &folding.sheet.paper;
    paper.faces[f as usize].layer * if paper.face_normal(f).z < 0.0 { -1 } else { 1 }
}

#[test]
fn past_a_quarter_turn_the_flap_is_drawn_over_the_layer_it_lands_on_and_its_end_is_the_solver_s() {
    for towards_viewer in [true, false] {
        let mut folding = Folding::default();
        folding.commit(&Gesture::Crease(top_line([0.5, -0.01], [0.5, 1.01]))).unwrap();
        folding.settle_finish();
        let press = DVec3::new(0.9, 0.5, 0.0);
        let (flap, still) = (face_at(&folding.sheet, [0.9, 0.5]), face_at(&folding.sheet, [0.1, 0.5]));
        let edge = folding.hinges(flap, press, false).0[0].edge;
        folding.begin_hinge_rotation(flap, edge, Layers::Lifted, towards_viewer).unwrap();
        let sign = towards_viewer_sign(&folding.sheet.paper, edge, press) * if towards_viewer { 1.0 } else { -1.0 };
        assert_eq!((height(&folding, flap), height(&folding, still)), (0, 0), "one sheet, one height");
        // A third of the way: as it was.
        assert!(!folding.set_rotation(sign * PI / 3.0).unwrap());
        assert_eq!(height(&folding, flap), 0);
        // Past a quarter turn: over the still half towards the viewer, under it behind; said once.
        assert!(folding.set_rotation(sign * 0.6 * PI).unwrap());
        assert!(!folding.set_rotation(sign * 0.99 * PI).unwrap());
        let (h, s) = (height(&folding, flap), height(&folding, still));
        assert!(if towards_viewer { h > s } else { h < s }, "towards the viewer {towards_viewer}: flap {h}, still {s}");
        // Flat, before the release: still drawn apart.
        folding.set_rotation(sign * PI).unwrap();
        assert_ne!(height(&folding, flap), height(&folding, still));
        // Back below a quarter turn: the layers as they began.
        assert!(folding.set_rotation(sign * 0.4 * PI).unwrap());
        assert_eq!(height(&folding, flap), 0);
        // Ended flat: the solver's layers, on the side the flap went.
        folding.set_rotation(sign * PI).unwrap();
        folding.end_rotation().unwrap();
        folding.settle_finish();
        let (h, s) = (height(&folding, flap), height(&folding, still));
        assert!(if towards_viewer { h > s } else { h < s }, "ended: flap {h}, still {s}");
    }
}

//! A flap turned by hand stops where it meets paper that stays (it has no
//! thickness, so "meets" is "would cross"), and the turn records that angle.

mod common;

use common::{crease_and_turn, face_at, top_line};
use glam::DVec3;
use std::f64::consts::PI;
use tsuru_core::hinges::{towards_viewer_sign, Layers};
use tsuru_core::operation::Operation;
use tsuru_core::recording::{Folding, Gesture};

/// The right quarter of the sheet (x > ¾) stood up square towards the viewer, and the line x = ½ creased.
fn standing_quarter() -> Folding {
    let mut folding = Folding::default();
    crease_and_turn(&mut folding, [0.75, -0.01], [0.75, 1.01], [0.9, 0.5], PI / 2.0);
    folding.commit(&Gesture::Crease(top_line([0.5, -0.01], [0.5, 1.01]))).unwrap();
    folding.settle_finish();
    folding
}

#[test]
fn the_left_half_turned_over_stops_on_the_standing_quarter_and_is_recorded_there() {
    let mut folding = standing_quarter();
    let press = DVec3::new(0.1, 0.5, 0.0);
    let f = face_at(&folding.sheet, [0.1, 0.5]);
    let (hinges, _) = folding.hinges(f, press, false);
    let edge = hinges.iter().find(|h| (h.line.point.x - 0.5).abs() < 1e-9).expect("the line x = ½").edge;
    folding.begin_hinge_rotation(f, edge, Layers::Lifted, true).unwrap();
    let sign = towards_viewer_sign(&folding.sheet.paper, edge, press);
    // Up to a right angle and on: clear of the quarter until the half's far edge reaches its top, at 135°.
    for degrees in (10..=170).step_by(10) {
        folding.set_rotation(sign * f64::from(degrees).to_radians()).unwrap();
    }
    let (_, _, angle) = folding.sheet.rotation_axis().unwrap();
    assert!((angle.abs().to_degrees() - 135.0).abs() < 0.01, "stopped at {}°", angle.abs().to_degrees());
    assert!(folding.sheet.rotation_contact().is_some());
    // The far edge rests on the quarter's top edge: (¾, ·, ¼).
    let edge_point = folding.sheet.paper.pos.iter().copied().filter(|p| (p.x - 0.75).abs() < 1e-3).map(|p| p.z).fold(0.0f64, f64::max);
    assert!((edge_point - 0.25).abs() < 1e-3, "{edge_point}");
    // Back away from it, it turns freely again.
    folding.set_rotation(sign * 100f64.to_radians()).unwrap();
    assert!(folding.sheet.rotation_contact().is_none());
    // Asked in one step for the half turn, where it would lie flat across the quarter's foot: the turn there
    // goes through the quarter, and stops on it as before.
    folding.set_rotation(sign * PI).unwrap();
    assert!((folding.sheet.rotation_axis().unwrap().2.abs().to_degrees() - 135.0).abs() < 0.01);
    // Released: recorded at the angle it stopped at.
    let recorded = folding.end_rotation().unwrap();
    let Operation::HingeFold { angle, .. } = recorded else { panic!("{recorded:?}") };
    assert!((angle.abs() as f64 / 100.0 - 135.0).abs() < 0.02, "recorded {angle}");
}

#[test]
fn a_flap_turned_over_flat_onto_the_sheet_is_not_stopped() {
    let mut folding = Folding::default();
    folding.commit(&Gesture::Crease(top_line([0.5, -0.01], [0.5, 1.01]))).unwrap();
    folding.settle_finish();
    let press = DVec3::new(0.9, 0.5, 0.0);
    let f = face_at(&folding.sheet, [0.9, 0.5]);
    let edge = folding.hinges(f, press, false).0[0].edge;
    folding.begin_hinge_rotation(f, edge, Layers::Lifted, true).unwrap();
    let sign = towards_viewer_sign(&folding.sheet.paper, edge, press);
    for degrees in (5..=180).step_by(5) {
        folding.set_rotation(sign * f64::from(degrees).to_radians()).unwrap();
        assert!(folding.sheet.rotation_contact().is_none(), "{degrees}°");
    }
    assert!((folding.sheet.rotation_axis().unwrap().2.abs() - PI).abs() < 1e-12);
}

#[test]
fn a_corner_turned_alone_towards_a_layer_lying_on_it_is_met_at_once_and_refused_naming_the_two() {
    // The book fold (the right half over the left), creased across the corner at the origin through both layers.
    let mut folding = common::book_fold();
    folding.commit(&Gesture::Crease(top_line([-0.01, 0.26], [0.26, -0.01]))).unwrap();
    folding.settle_finish();
    let before = tsuru_core::snapshot::encode(&folding.sheet.paper);
    // The top layer's corner alone, turned behind: the bottom layer lies under it, on across the line.
    let press = DVec3::new(0.05, 0.05, 0.0);
    let f = common::top_face_at(&folding.sheet.paper, press.truncate());
    let (hinges, _) = folding.hinges(f, press, false);
    let edge = hinges.iter().find(|h| (h.line.direction.x + h.line.direction.y).abs() < 1e-6).expect("the corner's line").edge;
    folding.begin_hinge_rotation(f, edge, Layers::Flap, false).unwrap();
    let sign = -towards_viewer_sign(&folding.sheet.paper, edge, press);
    folding.set_rotation(sign * PI / 2.0).unwrap();
    assert_eq!(folding.sheet.rotation_axis().unwrap().2, 0.0, "met where it starts");
    let (m, s) = folding.sheet.rotation_contact().expect("met");
    assert_ne!(m, s);
    let error = folding.end_rotation().unwrap_err();
    assert_eq!(error.reason(), "blocked");
    assert!(error.message.contains("would have to pass through each other"), "{error}");
    assert_eq!(tsuru_core::snapshot::encode(&folding.sheet.paper), before, "the paper as it was");
    // With the layer under it (all layers), it turns freely.
    folding.begin_hinge_rotation(f, edge, Layers::All, false).unwrap();
    folding.set_rotation(sign * PI / 2.0).unwrap();
    assert!(folding.sheet.rotation_contact().is_none());
    assert!((folding.sheet.rotation_axis().unwrap().2.abs() - PI / 2.0).abs() < 1e-12);
}

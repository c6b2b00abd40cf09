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

/// Where a turn from `from` to `to` stops, found the plain way: every turning
/// face against every still one (`contact::crossing`), at every step of
/// `CONTACT_STEP` (0.02 rad), then bisected to 1e-5 rad; None when it goes
/// the whole way (or starts crossing).
fn plain_stop(
    paper: &tsuru_core::Paper,
    moving: &[u32],
    before: &[DVec3],
    (origin, axis): (DVec3, DVec3),
    (from, to): (f64, f64),
) -> Option<(f64, (u32, u32))> {
    use tsuru_core::contact::{crossing, StillFaces};
    let still: Vec<u32> = (0..paper.faces.len() as u32).filter(|f| !moving.contains(f)).collect();
    let index = StillFaces::new(paper, &still);
    let mut placed = paper.clone();
    let mut place = |angle: f64| {
        let turn = glam::DQuat::from_axis_angle(axis, angle);
        for &f in moving {
            for &v in &paper.faces[f as usize].vertices {
                placed.pos[v as usize] = origin + turn * (before[v as usize] - origin);
            }
        }
        crossing(&placed, moving, &index, origin, axis)
    };
    if place(from).is_some() {
        return None;
    }
    let steps = ((to - from).abs() / 0.02).ceil().max(1.0) as u32;
    let at = |k: u32| from + (to - from) * f64::from(k) / f64::from(steps);
    let (k, pair) = (1..=steps).find_map(|k| place(at(k)).map(|pair| (k, pair)))?;
    let (mut clear, mut crossed) = (at(k - 1), at(k));
    while (crossed - clear).abs() > 1e-5 {
        let middle = 0.5 * (clear + crossed);
        if place(middle).is_some() {
            crossed = middle;
        } else {
            clear = middle;
        }
    }
    Some((clear, pair))
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig {
        cases: common::fuzz_cases(64),
        rng_seed: proptest::test_runner::RngSeed::Fixed(11),
        ..proptest::prelude::ProptestConfig::default()
    })]

    /// The turn's contact search looks only at the pairs of faces whose boxes
    /// meet on the way and that reach through each other's plane (a plane
    /// many still faces share asked once for them all): it stops where, and
    /// names the pair that, checking every pair at every step does — turned
    /// past the half turn, through the flat part of the sheet cut into
    /// strips (one plane), as well.
    #[test]
    fn a_turn_stops_where_checking_every_pair_at_every_step_stops_it(
        hinge in 0.3f64..0.5,
        reach in 0.0f64..1.2,
        standing in 30f64..150.0,
        cuts in proptest::collection::vec((0.05f64..0.95, -0.5f64..0.5), 0..4),
        stride in 7f64..61.0,
        strips in proptest::collection::vec((0.0f64..1.0, -0.05f64..0.05), 0..12),
        past in 0f64..30.0,
    ) {
        // The wall stands within the flap's reach (reach < 1), or beyond it.
        let wall = (hinge + 0.03 + reach * (hinge - 0.03)).min(0.95);
        let mut folding = Folding::default();
        // A wall: the strip beyond x = wall stood up towards the viewer; lines across the sheet for more faces.
        crease_and_turn(&mut folding, [wall, -0.01], [wall, 1.01], [0.97, 0.5], standing.to_radians());
        for &(y, slope) in &cuts {
            folding.commit(&Gesture::Crease(top_line([-0.01, y - slope * 0.5], [hinge - 0.02, y + slope * 0.5]))).unwrap();
        }
        // The flat part between the hinge and the wall in strips.
        let (left, right) = (hinge + 0.08, wall - 0.08);
        if right > left {
            for &(t, slope) in &strips {
                let x = left + t * (right - left);
                folding.commit(&Gesture::Crease(top_line([x - slope, -0.01], [x + slope, 1.01]))).unwrap();
            }
        }
        folding.commit(&Gesture::Crease(top_line([hinge, -0.01], [hinge, 1.01]))).unwrap();
        folding.settle_finish();
        let press = DVec3::new(0.02, 0.5, 0.0);
        let f = face_at(&folding.sheet, [0.02, 0.5]);
        let (hinges, _) = folding.hinges(f, press, false);
        let Some(line) = hinges.iter().find(|h| (h.line.point.x - hinge).abs() < 1e-6 && h.line.direction.x.abs() < 1e-6) else { return Ok(()) };
        let edge = line.edge;
        let moving = folding.moving_faces(f, edge, Layers::Lifted, true).unwrap();
        let before = folding.sheet.paper.pos.clone();
        let paper = folding.sheet.paper.clone();
        folding.begin_hinge_rotation(f, edge, Layers::Lifted, true).unwrap();
        let (origin, axis, _) = folding.sheet.rotation_axis().unwrap();
        let sign = towards_viewer_sign(&folding.sheet.paper, edge, press);
        let mut previous = 0.0;
        let mut degrees = 0.0;
        let end = 180.0 + past;
        while degrees < end {
            degrees = (degrees + stride).min(end);
            let angle = sign * f64::from(degrees).to_radians();
            let want = plain_stop(&paper, &moving, &before, (origin, axis), (previous, angle));
            folding.set_rotation(angle).unwrap();
            let (_, _, got) = folding.sheet.rotation_axis().unwrap();
            match want {
                Some((clear, pair)) => {
                    proptest::prop_assert_eq!(got, clear);
                    proptest::prop_assert_eq!(folding.sheet.rotation_contact(), Some(pair));
                }
                None => {
                    proptest::prop_assert_eq!(got, angle);
                    proptest::prop_assert_eq!(folding.sheet.rotation_contact(), None);
                }
            }
            previous = got;
            if want.is_some() {
                break;
            }
        }
    }
}

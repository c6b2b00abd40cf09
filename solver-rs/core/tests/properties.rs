//! Property tests: random sequences of fold lines through every layer and
//! flat folds about the newest crease keep the model a valid sheet.

mod common;

use std::f64::consts::PI;

use common::*;
use glam::{DVec2, DVec3};
use proptest::prelude::*;
use tsuru_core::{Sheet, Wedge};

#[derive(Clone, Debug)]
enum Op {
    /// A straight line through (x, y) at `angle`, long enough to cross the
    /// whole model, seen from above.
    Crease { x: f64, y: f64, angle: f64 },
    /// Fold the face at crease-pattern point (u, v) over the newest crease.
    FoldNewest { pick: usize, over: bool },
    /// Squash seen from above.
    Squash { factor: f64 },
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        3 => (0.05..0.95f64, 0.05..0.95f64, 0.0..PI).prop_map(|(x, y, angle)| Op::Crease { x, y, angle }),
        2 => (0..64usize, any::<bool>()).prop_map(|(pick, over)| Op::FoldNewest { pick, over }),
        1 => (0.0..1.0f64).prop_map(|factor| Op::Squash { factor }),
    ]
}

/// Where the current model is, in world xy, so lines can be aimed at it.
fn bounds(sheet: &Sheet) -> (DVec2, DVec2) {
    sheet.paper.pos.iter().fold((DVec2::splat(f64::MAX), DVec2::splat(f64::MIN)), |(lo, hi), p| {
        (lo.min(p.truncate()), hi.max(p.truncate()))
    })
}

fn apply(sheet: &mut Sheet, newest: &mut Vec<u32>, op: &Op) {
    match *op {
        Op::Crease { x, y, angle } => {
            let (lo, hi) = bounds(sheet);
            let centre = lo + (hi - lo) * DVec2::new(x, y);
            let d = DVec2::new(angle.cos(), angle.sin()) * 4.0;
            let wedge = Wedge::Orthographic {
                a: (centre - d).extend(5.0),
                b: (centre + d).extend(5.0),
                view: DVec3::NEG_Z,
            };
            let mut replay = sheet.clone();
            *newest = sheet.crease(&wedge).unwrap();
            // The recorded crease-pattern segments make the same creases.
            let again = replay.crease_along(&segments_of(&sheet.paper, newest)).unwrap();
            assert_eq!(again.len(), newest.len());
            assert_eq!(structure(&replay.paper), structure(&sheet.paper));
        }
        Op::FoldNewest { pick, over } => {
            if newest.is_empty() {
                return;
            }
            let e = newest[pick % newest.len()];
            let edge = &sheet.paper.edges[e as usize];
            let f = edge.faces[pick / newest.len() % 2];
            let angle = if over { PI } else { -PI };
            let report = sheet.rotate_face(f, e, angle, 10f64.to_radians()).unwrap();
            assert!(report.max_error.is_finite());
            // The crease ran through every layer: the fold is rigid and exact.
            assert!(sheet.max_spring_error() <= 1e-4, "spring error {} after a flat fold", sheet.max_spring_error());
            newest.clear();
        }
        Op::Squash { factor } => {
            sheet.squash(DVec3::NEG_Z, DVec3::ZERO, factor).unwrap();
            let report = sheet.relax(5_000, 1e-4);
            assert!(report.max_error.is_finite());
            newest.clear();
        }
    }
}

proptest! {
    // Seeded: `npm test` runs the same 48 cases every time (`npm run fuzz`, more: TSURU_FUZZ_CASES).
    #![proptest_config(ProptestConfig { cases: common::fuzz_cases(48), rng_seed: proptest::test_runner::RngSeed::Fixed(7), ..ProptestConfig::default() })]

    #[test]
    fn every_sequence_keeps_a_valid_sheet(ops in prop::collection::vec(op(), 1..12)) {
        let mut sheet = Sheet::default();
        let mut newest = Vec::new();
        for op in &ops {
            apply(&mut sheet, &mut newest, op);
            check_invariants(&sheet.paper);
            prop_assert!(sheet.paper.pos.iter().all(|p| p.is_finite()));
        }
    }

    #[test]
    fn a_partial_fold_relaxes_within_tolerance(
        ops in prop::collection::vec(op(), 1..8),
        angle in -PI..PI,
    ) {
        let mut sheet = Sheet::default();
        let mut newest = Vec::new();
        for op in &ops {
            apply(&mut sheet, &mut newest, op);
        }
        apply(&mut sheet, &mut newest, &Op::Crease { x: 0.5, y: 0.37, angle: 1.1 });
        prop_assume!(!newest.is_empty());
        let e = newest[0];
        let f = sheet.paper.edges[e as usize].faces[0];
        let report = sheet.rotate_face(f, e, angle, 10f64.to_radians()).unwrap();
        prop_assert!(report.settled, "{:?}", report);
        prop_assert!(sheet.max_spring_error() <= 1e-4);
        check_invariants(&sheet.paper);
    }

    #[test]
    fn any_rotation_stays_finite(angle in -1e6..1e6f64, x in 0.0..1.0f64, y in 0.0..1.0f64) {
        let mut sheet = Sheet::default();
        sheet.crease(&top_line([0.0, 0.3], [1.0, 0.8])).unwrap();
        sheet.crease(&top_line([0.2, 0.0], [0.7, 1.0])).unwrap();
        let f = face_at(&sheet, [x.clamp(0.01, 0.99), y.clamp(0.01, 0.99)]);
        if let Some(e) = sheet.axis_for_cp(f, DVec2::new(x, y)) {
            sheet.begin_rotation(f, e).unwrap();
            sheet.set_rotation(angle).unwrap();
            sheet.relax(200, 1e-4);
            sheet.end_rotation().unwrap();
        }
        prop_assert!(sheet.paper.pos.iter().all(|p| p.is_finite()));
        check_invariants(&sheet.paper);
    }
}

//! Crease patterns from files: made into a creased, unfolded sheet, or
//! refused with a reason.

mod common;

use common::*;
use glam::{DVec2, DVec3};
use proptest::prelude::*;
use tsuru_core::import::{paper_from_crease_pattern, ImportError};
use tsuru_core::{Sheet, Wedge};

fn seg(a: [f64; 2], b: [f64; 2]) -> [DVec2; 2] {
    [DVec2::new(a[0], a[1]), DVec2::new(b[0], b[1])]
}

#[test]
fn the_waterbomb_pattern_has_eight_faces_around_its_centre() {
    let c = [0.5, 0.5];
    let spokes = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.5, 0.0], [1.0, 0.5], [0.5, 1.0], [0.0, 0.5]];
    let segments: Vec<_> = spokes.iter().map(|&s| seg(c, s)).collect();
    let paper = paper_from_crease_pattern(&segments).unwrap();
    check_invariants(&paper);
    assert_eq!((paper.faces.len(), paper.crease_count(), paper.pos.len()), (8, 8, 9));
    assert!(paper.pos.iter().all(|p| p.z == 0.0));
    // And it folds: the sheet is ready to fold by hand.
    let mut sheet = Sheet::new(paper);
    let f = face_at(&sheet, [0.45, 0.9]);
    let e = sheet.paper.edge_of_face_at_cp(f, DVec2::new(0.5, 0.8)).unwrap();
    assert!(sheet.rotate_face(f, e, 1.0, 0.1).unwrap().settled);
}

#[test]
fn crossings_duplicates_and_overlaps_are_cleaned_up() {
    let segments = vec![
        seg([0.0, 0.0], [1.0, 1.0]),
        seg([0.0, 1.0], [1.0, 0.0]), // crosses the first with no vertex given
        seg([0.2, 0.2], [0.7, 0.7]), // overlaps the first
        seg([1.0, 1.0], [0.0, 0.0]), // the first again, reversed
        seg([0.0, 0.0], [1.0, 0.0]), // along the boundary
    ];
    let paper = paper_from_crease_pattern(&segments).unwrap();
    check_invariants(&paper);
    // Four faces; the overlapping piece's ends stay as vertices on the
    // diagonal (4 pieces on it, 2 on the other).
    assert_eq!((paper.faces.len(), paper.crease_count(), paper.pos.len()), (4, 6, 7));
}

#[test]
fn bad_patterns_are_refused_with_a_reason() {
    assert_eq!(paper_from_crease_pattern(&[seg([0.0, 0.0], [2.0, 1.0])]), Err(ImportError::OutsideSheet));
    assert_eq!(paper_from_crease_pattern(&[seg([0.0, 0.0], [f64::NAN, 1.0])]), Err(ImportError::OutsideSheet));
    assert_eq!(paper_from_crease_pattern(&[seg([0.0, 0.5], [0.5, 0.5])]), Err(ImportError::LooseEnd));
    // An L of two creases makes a face that is not convex.
    let l = [seg([0.5, 0.0], [0.5, 0.5]), seg([0.5, 0.5], [1.0, 0.5])];
    assert_eq!(paper_from_crease_pattern(&l), Err(ImportError::NotConvex));
    let many = vec![seg([0.0, 0.0], [1.0, 1.0]); tsuru_core::import::MAX_SEGMENTS + 1];
    assert_eq!(paper_from_crease_pattern(&many), Err(ImportError::TooLarge));
}

/// Whether lines (as clipped segments) put two of their points — ends on
/// the border, crossings — within `band` of each other or a crossing within
/// `band` of the border: where the splitter (which takes a vertex within
/// 10⁻⁵ of a fold line to be on it) and the importer (which merges points
/// within 10⁻⁶ and keeps a crossing 10⁻⁵ inside the sheet, with the sliver it
/// makes) may disagree by design. Seen: two lines meeting 1.4·10⁻⁵ above
/// the bottom edge made a sliver of a face on import and none when drawn.
fn near_coincident(segments: &[[DVec2; 2]], band: f64) -> bool {
    let mut points: Vec<DVec2> = segments.iter().flatten().copied().collect();
    for (i, &[p, q]) in segments.iter().enumerate() {
        for &[r, s] in &segments[i + 1..] {
            let (d, e) = (q - p, s - r);
            let denominator = d.perp_dot(e);
            if denominator.abs() < 1e-12 {
                continue;
            }
            let x = p + d * ((r - p).perp_dot(e) / denominator);
            if x.x > -band && x.x < 1.0 + band && x.y > -band && x.y < 1.0 + band {
                let to_border = x.x.min(x.y).min(1.0 - x.x).min(1.0 - x.y).abs();
                if to_border < band {
                    return true;
                }
                points.push(x);
            }
        }
    }
    points.iter().enumerate().any(|(i, a)| points[i + 1..].iter().any(|b| a.distance(*b) < band))
}

proptest! {
    // Seeded: `npm test` runs the same 32 cases every time (`npm run fuzz`, more: TSURU_FUZZ_CASES).
    #![proptest_config(ProptestConfig { cases: common::fuzz_cases(32), rng_seed: proptest::test_runner::RngSeed::Fixed(11), ..ProptestConfig::default() })]

    /// Lines across the sheet give the same crease pattern whether they are
    /// drawn one by one (the splitter) or read from a file (the importer),
    /// away from the tolerance band where the two round differently (see
    /// `near_coincident`).
    #[test]
    fn importing_lines_matches_drawing_them(lines in prop::collection::vec((0.0..1.0f64, 0.0..1.0f64, 0.0..std::f64::consts::PI), 1..10)) {
        let mut drawn = Sheet::default();
        let mut segments = Vec::new();
        for &(x, y, a) in &lines {
            let d = DVec2::new(a.cos(), a.sin()) * 3.0;
            let c = DVec2::new(x, y);
            drawn.crease(&Wedge::Orthographic { a: (c - d).extend(5.0), b: (c + d).extend(5.0), view: DVec3::NEG_Z }).unwrap();
            // The line clipped to the sheet, as a file would hold it.
            let (mut t0, mut t1) = (0.0f64, 1.0f64);
            let (p, q) = (c - d, c + d);
            for k in 0..2 {
                let (lo, hi) = (0.0, 1.0);
                let (pk, dk) = (p[k], q[k] - p[k]);
                if dk.abs() < 1e-15 { continue; }
                let (a0, a1) = ((lo - pk) / dk, (hi - pk) / dk);
                t0 = t0.max(a0.min(a1));
                t1 = t1.min(a0.max(a1));
            }
            prop_assume!(t1 > t0 + 1e-6);
            segments.push([p.lerp(q, t0), p.lerp(q, t1)]);
        }
        prop_assume!(!near_coincident(&segments, 1e-4));
        let imported = paper_from_crease_pattern(&segments).unwrap();
        check_invariants(&imported);
        prop_assert_eq!(imported.faces.len(), drawn.paper.faces.len());
        prop_assert_eq!(imported.crease_count(), drawn.paper.crease_count());
    }
}

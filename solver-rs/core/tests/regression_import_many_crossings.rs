//! A crease pattern of a few thousand random long segments (1,454–3,279 in
//! the fuzzing that found it) took up to 16 s in the worker before it was
//! refused: under the 4,000-segment cap, its segments cross about a million
//! times, and every crossing became a vertex, every piece an edge, every
//! face was traced, before a loose end or a bent face refused it. The cuts
//! are now counted as the crossing search finds them, and a pattern with
//! more than `MAX_CUTS` is refused there (it would have more faces than the
//! model takes).

use glam::DVec2;
use tsuru_core::import::{paper_from_crease_pattern, ImportError, MAX_CUTS, MAX_SEGMENTS};

/// Segments between random points of the sheet (a fixed linear congruential sequence).
fn random_segments(n: usize) -> Vec<[DVec2; 2]> {
    let mut state: u64 = 7;
    let mut next = move || {
        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n).map(|_| [DVec2::new(next(), next()), DVec2::new(next(), next())]).collect()
}

#[test]
fn random_long_segments_are_refused_for_their_crossings() {
    for n in [1_500, 3_000, MAX_SEGMENTS] {
        assert_eq!(paper_from_crease_pattern(&random_segments(n)), Err(ImportError::TooLarge), "{n} segments");
    }
}

#[test]
fn a_dense_grid_still_opens() {
    // 63 + 63 lines across the sheet: 3,969 crossings, 7,938 cuts, 4,096 faces.
    let k = 64;
    let lines: Vec<[DVec2; 2]> = (1..k)
        .flat_map(|i| {
            let x = i as f64 / k as f64;
            [[DVec2::new(x, 0.0), DVec2::new(x, 1.0)], [DVec2::new(0.0, x), DVec2::new(1.0, x)]]
        })
        .collect();
    assert!(2 * (k - 1) * (k - 1) < MAX_CUTS);
    let paper = paper_from_crease_pattern(&lines).unwrap();
    assert_eq!(paper.faces.len(), k * k);
}

//! The exact layer-order solver (`layer_order`): small states worked by
//! hand, Tsuru's own flat folds through the adapters, and Flat-Folder's
//! corpus against the counts it published.

mod common;
#[path = "common/flat_folder_corpus.rs"]
mod corpus;

use std::time::Instant;

use glam::DVec2;
use tsuru_core::layer_order::{
    count_orders, flat_state_of, order_of_layers, solve, FlatState, Hinge, LayerDef, LayerError, LayerOrder, LayerProblem,
};

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<DVec2> {
    vec![DVec2::new(x0, y0), DVec2::new(x1, y0), DVec2::new(x1, y1), DVec2::new(x0, y1)]
}

fn hinge(f: usize, g: usize, a: [f64; 2], b: [f64; 2], sense: i8) -> Hinge {
    Hinge { f, g, a: DVec2::from(a), b: DVec2::from(b), folded: true, sense }
}

/// The unit square folded in half along x = 1/2, the right half over onto
/// the left: face 0 stays, face 1 is turned over onto it.
fn folded_in_half(sense: i8) -> FlatState {
    FlatState {
        polygons: vec![rect(0.0, 0.0, 0.5, 1.0), rect(0.0, 0.0, 0.5, 1.0)],
        flipped: vec![false, true],
        hinges: vec![hinge(0, 1, [0.5, 0.0], [0.5, 1.0], sense)],
    }
}

/// A strip [0, 3] × [0, 1] folded in thirds onto [0, 1]²: face 1 turned over
/// about x = 1, face 2 back about x = 0 (the strip's x = 2).
fn thirds(first: i8, second: i8) -> FlatState {
    FlatState {
        polygons: vec![rect(0.0, 0.0, 1.0, 1.0), rect(0.0, 0.0, 1.0, 1.0), rect(0.0, 0.0, 1.0, 1.0)],
        flipped: vec![false, true, false],
        hinges: vec![hinge(0, 1, [1.0, 0.0], [1.0, 1.0], first), hinge(1, 2, [0.0, 0.0], [0.0, 1.0], second)],
    }
}

fn assert_heights_consistent(order: &LayerOrder, face_count: usize) {
    let heights = order.heights(face_count);
    for &(upper, lower) in &order.above {
        assert!(heights[upper] > heights[lower], "{upper} over {lower}: heights {heights:?}");
    }
}

#[test]
fn a_square_folded_in_half_has_one_order_the_valley_s() {
    let valley = folded_in_half(1);
    let order = solve(&valley, &[]).unwrap();
    // A valley brings the fronts together: the turned half lies on top.
    assert_eq!(order.above, vec![(1, 0)]);
    assert_eq!(order.sense_of(&valley, 0), 1);
    assert_eq!(count_orders(&valley, 100).unwrap(), 1);
    let mountain = folded_in_half(-1);
    assert_eq!(solve(&mountain, &[]).unwrap().above, vec![(0, 1)]);
    assert_eq!(solve(&mountain, &[]).unwrap().sense_of(&mountain, 0), -1);
    assert_heights_consistent(&order, 2);
    assert_eq!(order.heights(2), vec![0, 1]);
}

#[test]
fn a_strip_in_thirds_zig_zag_has_one_order_and_rolled_two() {
    // Valley then mountain: a zig-zag, 0 under 1 under 2.
    let zigzag = thirds(1, -1);
    assert_eq!(count_orders(&zigzag, 100).unwrap(), 1);
    let order = solve(&zigzag, &[]).unwrap();
    assert_eq!(order.heights(3), vec![0, 1, 2]);
    // Two valleys: a roll; face 1 on top, and either end tucked inside.
    let rolled = thirds(1, 1);
    assert_eq!(count_orders(&rolled, 100).unwrap(), 2);
    let order = solve(&rolled, &[]).unwrap();
    assert_eq!(order.upper_of(0, 1), Some(1));
    assert_eq!(order.upper_of(1, 2), Some(1));
    assert_heights_consistent(&order, 3);
    for (known, expected) in [((0, 2), 0), ((2, 0), 2)] {
        assert_eq!(solve(&rolled, &[known]).unwrap().upper_of(0, 2), Some(expected));
    }
    // Senses left free: any of the 3! stackings.
    assert_eq!(count_orders(&thirds(0, 0), 100).unwrap(), 6);
    assert_eq!(count_orders(&thirds(0, 0), 4).unwrap(), 4, "counted up to the limit");
}

/// Faces 0 and 1 folded along x = 1 (a valley: 1 on top) and face 2, a
/// sheet across that line, overlapping both.
fn taco_and_tortilla() -> FlatState {
    FlatState {
        polygons: vec![rect(0.0, 0.0, 1.0, 1.0), rect(0.0, 0.0, 1.0, 1.0), rect(0.5, 0.2, 1.5, 0.8)],
        flipped: vec![false, true, false],
        hinges: vec![hinge(0, 1, [1.0, 0.0], [1.0, 1.0], 1)],
    }
}

#[test]
fn a_sheet_across_a_fold_is_never_inside_it() {
    let state = taco_and_tortilla();
    let problem = LayerProblem::new(&state, &LayerDef::default());
    assert_eq!(problem.pairs, vec![(0, 1), (0, 2), (1, 2)]);
    assert_eq!(problem.stats.taco_tortilla, 1);
    // Face 2 above both or below both.
    assert_eq!(count_orders(&state, 100).unwrap(), 2);
    // Put between the two halves of the fold: no order, and the clash named.
    let err = solve(&state, &[(1, 2), (2, 0)]).unwrap_err();
    let LayerError::NoOrder { faces } = err else { panic!("{err:?}") };
    assert!([(0, 1), (0, 2), (1, 2)].contains(&faces), "{faces:?}");
}

#[test]
fn a_known_pair_against_a_crease_s_sense_is_refused() {
    let valley = folded_in_half(1);
    assert_eq!(solve(&valley, &[(0, 1)]), Err(LayerError::NoOrder { faces: (0, 1) }));
    // The pair it agrees with, and pairs of faces that do not overlap, are fine.
    assert!(solve(&valley, &[(1, 0), (0, 7)]).is_ok());
}

#[test]
fn a_free_hinge_gets_the_sense_of_the_order_chosen() {
    let free = folded_in_half(0);
    assert_eq!(count_orders(&free, 100).unwrap(), 2);
    let order = solve(&free, &[]).unwrap();
    assert_ne!(order.sense_of(&free, 0), 0);
    assert_eq!(solve(&free, &[(1, 0)]).unwrap().sense_of(&free, 0), 1, "turned half on top: valley");
    assert_eq!(solve(&free, &[(0, 1)]).unwrap().sense_of(&free, 0), -1, "mountain");
}

#[test]
fn faces_that_touch_only_along_a_border_do_not_overlap_and_sit_at_height_zero() {
    // Two squares side by side, joined flat, and a third far away.
    let state = FlatState {
        polygons: vec![rect(0.0, 0.0, 1.0, 1.0), rect(1.0, 0.0, 2.0, 1.0), rect(5.0, 5.0, 6.0, 6.0)],
        flipped: vec![false, false, false],
        hinges: vec![Hinge { folded: false, ..hinge(0, 1, [1.0, 0.0], [1.0, 1.0], 0) }],
    };
    let order = solve(&state, &[]).unwrap();
    assert!(order.above.is_empty());
    assert_eq!(order.heights(3), vec![0, 0, 0]);
    assert_eq!(order.sense_of(&state, 0), 0);
}

#[test]
fn a_non_convex_face_overlaps_only_where_it_is() {
    // An L and a square in its notch: they touch along borders only; a
    // square over the L's corner overlaps it.
    let l_shape = vec![
        DVec2::new(0.0, 0.0),
        DVec2::new(2.0, 0.0),
        DVec2::new(2.0, 1.0),
        DVec2::new(1.0, 1.0),
        DVec2::new(1.0, 2.0),
        DVec2::new(0.0, 2.0),
    ];
    let state = FlatState {
        polygons: vec![l_shape, rect(1.0, 1.0, 2.0, 2.0), rect(0.2, 0.2, 0.8, 0.8)],
        flipped: vec![false; 3],
        hinges: vec![],
    };
    let problem = LayerProblem::new(&state, &LayerDef::default());
    assert_eq!(problem.pairs, vec![(0, 2)]);
}


#[test]
fn tsuru_s_book_fold_solves_to_the_order_its_layers_give() {
    let folding = common::book_fold();
    let paper = &folding.sheet.paper;
    let state = flat_state_of(paper).expect("flat");
    assert_eq!(state.polygons.len(), 2);
    assert_eq!(state.hinges.len(), 1);
    assert!(state.hinges[0].folded);
    assert_eq!(count_orders(&state, 10).unwrap(), 1);
    let order = solve(&state, &[]).unwrap();
    assert_eq!(order.sense_of(&state, 0), state.hinges[0].sense, "the solved order keeps the crease's sense");
    assert_eq!(order_of_layers(paper), order.above, "Tsuru's layers agree with the only order");
    // Unfolded, the paper is flat with a flat hinge and nothing overlaps.
    let unfolded = flat_state_of(&tsuru_core::Paper::square()).unwrap();
    assert!(solve(&unfolded, &[]).unwrap().above.is_empty());
}

/// Patterns of Flat-Folder's corpus that build and count fast enough for
/// every `cargo test`: 53 of the 156, each built and counted in under
/// 12 ms in release, 0.2 s in debug (the whole corpus: `corpus_layers`).
const FAST_PATTERNS: &[&str] = &[
    "001", "007", "009", "013", "015", "043", "045", "049", "051", "067", "069", "071", "093", "103",
    "107", "113", "121", "133", "135", "141", "151", "153", "163", "167", "171", "179", "183", "187",
    "191", "197", "213", "223", "225", "227", "241", "249", "253", "257", "259", "267", "275", "281",
    "293", "295", "297", "301", "303", "315", "317", "327", "337", "341", "359",
];

#[test]
fn flat_folder_s_corpus_has_the_published_number_of_orders() {
    let Some(dir) = corpus::corpus_dir() else {
        // Data that is not the project's: a machine without it cannot check this (set TSURU_CORPUS).
        eprintln!("SKIPPED: Flat-Folder's corpus (shared/corpus/flat-folder, or TSURU_CORPUS) is not on this machine");
        return;
    };
    let published = corpus::published(&dir);
    let files = corpus::fold_files(&dir);
    let mut checked = 0;
    for number in FAST_PATTERNS {
        let path = files.iter().find(|p| corpus::number_of(p) == *number).expect("a FOLD file");
        let row = published.iter().find(|r| r.number == *number).expect("a published row");
        let start = Instant::now();
        let state = corpus::flat_state_of_fold(path);
        let mut problem = LayerProblem::new(&state, &LayerDef::default());
        let counts = problem.component_counts(row.limited.unwrap_or(u64::MAX)).unwrap();
        let states: u128 = counts.iter().map(|&c| u128::from(c)).product();
        assert_eq!(states, row.states, "{}: orders", path.display());
        assert_eq!(problem.stats.variables, row.variables, "{}: variables", path.display());
        // Through a cache, cold and again: the same problem, the second all from the memo.
        let mut cache = tsuru_core::layer_order::LayerCache::default();
        for warm in [false, true] {
            let cached = LayerProblem::new_cached(&state, &LayerDef::default(), &mut cache);
            assert_eq!((&cached.pairs, cached.stats.transitivity), (&problem.pairs, problem.stats.transitivity), "{}", path.display());
            assert_eq!(cache.misses == 0, warm, "{}: {cache:?}", path.display());
        }
        eprintln!("{} {} faces: {states} orders in {:?}", number, state.polygons.len(), start.elapsed());
        checked += 1;
    }
    assert_eq!(checked, FAST_PATTERNS.len());
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 64, ..Default::default() })]
    /// Faces lying exactly over one another (the layers of a flap folded
    /// together) are tested once for them all (one shape): the overlapping
    /// pairs of a state are still exactly those of each two faces alone.
    #[test]
    fn the_pairs_of_a_stack_are_those_of_each_two_faces_alone(
        shapes in proptest::collection::vec((0u8..8, 0u8..8, 1u8..5, 1u8..5, 1usize..4, proptest::bool::ANY, proptest::bool::ANY), 1..10)
    ) {
        let mut polygons: Vec<Vec<DVec2>> = Vec::new();
        for (x, y, w, h, copies, triangle, reversed) in shapes {
            let (x0, y0) = (f64::from(x) / 8.0, f64::from(y) / 8.0);
            let (x1, y1) = (x0 + f64::from(w) / 8.0, y0 + f64::from(h) / 8.0);
            let mut polygon = rect(x0, y0, x1, y1);
            if triangle {
                polygon.remove(2);
            }
            for copy in 0..copies {
                let mut p = polygon.clone();
                if reversed && copy % 2 == 1 {
                    p.reverse();
                }
                polygons.push(p);
            }
        }
        let def = LayerDef { scale: Some(1.0), ..LayerDef::default() };
        let faces = polygons.len();
        let state = FlatState { flipped: vec![false; faces], polygons, hinges: Vec::new() };
        let problem = LayerProblem::new(&state, &def);
        let mut alone = Vec::new();
        for f in 0..faces {
            for g in f + 1..faces {
                // The second loop started at its next corner: never one shape with the first.
                let mut other = state.polygons[g].clone();
                other.rotate_left(1);
                let two = FlatState { polygons: vec![state.polygons[f].clone(), other], flipped: vec![false; 2], hinges: Vec::new() };
                if !LayerProblem::new(&two, &def).pairs.is_empty() {
                    alone.push((f as u32, g as u32));
                }
            }
        }
        proptest::prop_assert_eq!(problem.pairs, alone);
    }
}

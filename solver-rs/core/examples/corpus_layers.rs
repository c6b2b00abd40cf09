//! Tsuru's layer-order solver on Flat-Folder's corpus: every crease pattern
//! folded by reflection, its valid layer orders counted, and the count set
//! beside the one Flat-Folder published.
//!
//! `cargo run --release -p tsuru-core --example corpus_layers [NUMBER…]`
//! prints one row per pattern (file, faces, variables, states expected and
//! found, milliseconds to build the constraints and to count) and a summary.
//! Counts use Flat-Folder's per-component limit where its row has one.
//!
//! With `TSURU_INCREMENTAL=1`, each pattern's constraints are also built
//! through a `LayerCache`: cold, again with nothing moved, and again after
//! a tenth of the faces (the leftmost by centroid) moved by three times the
//! tolerance (their geometry worked out anew, as after a fold that moves them), each checked
//! to give the same problem as the build without a cache.

#[path = "../tests/common/flat_folder_corpus.rs"]
mod corpus;

use std::time::Instant;

use tsuru_core::layer_order::{FlatState, LayerCache, LayerDef, LayerError, LayerProblem};

fn main() {
    let dir = corpus::corpus_dir().expect("the corpus (set TSURU_CORPUS)");
    let published = corpus::published(&dir);
    let only: Vec<String> = std::env::args().skip(1).collect();
    // TSURU_TOLERANCE sets the geometric tolerance (a fraction of the
    // sheet); "flat-folder" takes each pattern's from Flat-Folder's `eps`.
    let setting = std::env::var("TSURU_TOLERANCE").unwrap_or_default();
    let fixed: Option<f64> = setting.parse().ok();
    let per_pattern = setting == "flat-folder";
    let default = LayerDef::default().tolerance;
    println!("tolerance: {}", if per_pattern { "Flat-Folder's per pattern".to_string() } else { format!("{}", fixed.unwrap_or(default)) });
    println!(
        "{:<45} {:>6} {:>8} {:>8} {:>30} {:>30} {:>9} {:>9} {:>9}  match",
        "file", "faces", "vars", "ff vars", "states expected", "states found", "setup ms", "count ms", "ff ms"
    );
    let (mut total_ms, mut ff_total_ms, mut matched, mut rows) = (0.0, 0.0, 0, 0);
    let mut disagreements = Vec::new();
    for path in corpus::fold_files(&dir) {
        let number = corpus::number_of(&path);
        if !only.is_empty() && !only.contains(&number) {
            continue;
        }
        let Some(row) = published.iter().find(|r| r.number == number) else { continue };
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let tolerance = if per_pattern { corpus::flat_folder_tolerance(&path, row.eps) } else { fixed.unwrap_or(default) };
        let def = LayerDef { max_guesses: 200_000_000, tolerance, scale: None, max_pairs: None };
        let t0 = Instant::now();
        let state = corpus::flat_state_of_fold(&path);
        let mut problem = LayerProblem::new(&state, &def);
        let t1 = Instant::now();
        if std::env::var("TSURU_INCREMENTAL").is_ok() {
            incremental(&name, &state, &def, &problem, (t1 - t0).as_secs_f64() * 1e3);
        }
        let counts = problem.component_counts(row.limited.unwrap_or(u64::MAX));
        let t2 = Instant::now();
        let (setup_ms, count_ms) = ((t1 - t0).as_secs_f64() * 1e3, (t2 - t1).as_secs_f64() * 1e3);
        let found = match &counts {
            Ok(c) => c.iter().fold(1u128, |t, &x| t.saturating_mul(u128::from(x))).to_string(),
            Err(LayerError::TooHard) => "too hard".to_string(),
            Err(e) => format!("{e:?}"),
        };
        let ok = found == row.states.to_string();
        let ff_ms = (row.setup_sec + row.solve_sec) * 1e3;
        rows += 1;
        matched += usize::from(ok);
        total_ms += setup_ms + count_ms;
        ff_total_ms += ff_ms;
        if !ok {
            disagreements.push(format!(
                "{name}: expected {} found {found}; vars {} vs {}; taco-taco {} vs {}, taco-tortilla {} vs {}, tortilla-tortilla {} vs {}, transitivity {} vs {}; components {:?} vs {:?}",
                row.states,
                problem.stats.variables,
                row.variables,
                problem.stats.taco_taco,
                row.taco_taco,
                problem.stats.taco_tortilla,
                row.taco_tortilla,
                problem.stats.tortilla_tortilla,
                row.tortilla_tortilla,
                problem.stats.transitivity,
                row.transitivity,
                counts.as_ref().ok(),
                row.component_assignments,
            ));
        }
        println!(
            "{:<45} {:>6} {:>8} {:>8} {:>30} {:>30} {:>9.2} {:>9.2} {:>9.1}  {}",
            name,
            problem.stats.faces,
            problem.stats.variables,
            row.variables,
            row.states,
            found,
            setup_ms,
            count_ms,
            ff_ms,
            if ok { "yes" } else { "NO" }
        );
    }
    println!("\n{matched} of {rows} match; Tsuru {total_ms:.0} ms in all, Flat-Folder's published {ff_total_ms:.0} ms");
    for d in disagreements {
        println!("  {d}");
    }
}

/// Builds through a cache: cold, warm (nothing moved), and with a tenth of
/// the faces moved; prints the times beside the uncached build's.
fn incremental(name: &str, state: &FlatState, def: &LayerDef, uncached: &LayerProblem, uncached_ms: f64) {
    // Each the least of five runs (the machine is shared), from the same cache.
    let timed = |state: &FlatState, cache: &LayerCache| {
        let mut best = (None, f64::INFINITY, cache.clone());
        for _ in 0..5 {
            let mut c = cache.clone();
            let t = Instant::now();
            let problem = LayerProblem::new_cached(state, def, &mut c);
            let ms = t.elapsed().as_secs_f64() * 1e3;
            if ms < best.1 {
                best = (Some(problem), ms, c);
            }
        }
        (best.0.expect("five runs"), best.1, best.2)
    };
    let uncached_ms = (0..5)
        .map(|_| {
            let t = Instant::now();
            let _ = LayerProblem::new(state, def);
            t.elapsed().as_secs_f64() * 1e3
        })
        .fold(uncached_ms, f64::min);
    let (cold, cold_ms, cache) = timed(state, &LayerCache::default());
    let (warm, warm_ms, cache) = timed(state, &cache);
    let warm_hits = (cache.hits, cache.misses);
    // A tenth of the faces moved: the leftmost by centroid, shifted along y
    // by three times the tolerance (past the snapping: new keys, nearly
    // the same overlaps to work out).
    let centroid = |p: &Vec<glam::DVec2>| p.iter().map(|q| q.x).sum::<f64>() / p.len() as f64;
    let mut order: Vec<usize> = (0..state.polygons.len()).collect();
    order.sort_by(|&a, &b| centroid(&state.polygons[a]).total_cmp(&centroid(&state.polygons[b])));
    let (lo, hi) = state.polygons.iter().flatten().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| (lo.min(p.x.min(p.y)), hi.max(p.x.max(p.y))));
    let size = hi - lo;
    let mut moved = state.clone();
    for &f in &order[..state.polygons.len() / 10] {
        for p in &mut moved.polygons[f] {
            p.y += 3.0 * def.tolerance * size;
        }
    }
    let (_, moved_ms, cache) = timed(&moved, &cache);
    let moved_hits = (cache.hits, cache.misses);
    let same = |p: &LayerProblem| p.pairs == uncached.pairs && p.stats == uncached.stats;
    println!(
        "  incremental {name}: uncached {uncached_ms:.2} ms, cold {cold_ms:.2}, nothing moved {warm_ms:.2} (hits/misses {warm_hits:?}), a tenth moved {moved_ms:.2} ({moved_hits:?}); same problem: {}",
        same(&cold) && same(&warm)
    );
}

//! How long the exact layer solver takes where a person waits for it: each
//! operation of a recorded log is committed as the page commits it, and at
//! every flat state after it the solve is timed again twice — cold (nothing
//! known of the faces' geometry) and as the app does it, with what the
//! solver learnt at the state before (`LayerCache`: only pairs and triples
//! with a face that moved are worked out anew). The solve only: the
//! commit's springs, snapshots and posting are not in it.
//!
//! `cargo run --release -p tsuru-core --example layer_times LOG.bin…`
//! prints one JSON object per log: {log, faces, states, cold_ms, warm_ms,
//! worst_warm_ms, last_warm_ms, pairs_carried, pairs_decided} (totals over its flat states; the median
//! of 5 runs of each solve). `TSURU_EACH=1` prints each state's times on stderr.

use std::time::Instant;

use tsuru_core::layer_order::{flat_state_of, solved_layers_cached, LayerCache};
use tsuru_core::operation::decode_log;
use tsuru_core::recording::{Folding, Gesture};

fn median_ms(mut run: impl FnMut()) -> f64 {
    let mut times: Vec<f64> = (0..5)
        .map(|_| {
            let t = Instant::now();
            run();
            t.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[2]
}

fn main() {
    for path in std::env::args().skip(1) {
        let ops = decode_log(&std::fs::read(&path).expect("a log file")).expect("a log");
        let mut folding = Folding::default();
        let (mut states, mut cold_total, mut warm_total, mut worst, mut last) = (0, 0.0, 0.0, 0.0f64, 0.0);
        let (mut carried, mut decided) = (0usize, 0usize);
        for op in ops {
            let before = folding.sheet.layer_cache().clone();
            folding.commit(&Gesture::Recorded(op)).expect("the log replays");
            folding.settle_finish();
            let paper = &folding.sheet.paper;
            if flat_state_of(paper).is_none() {
                continue;
            }
            states += 1;
            let cold = median_ms(|| {
                let _ = solved_layers_cached(paper, &mut LayerCache::default());
            });
            let warm = median_ms(|| {
                let _ = solved_layers_cached(paper, &mut before.clone());
            });
            let mut after = before.clone();
            let _ = solved_layers_cached(paper, &mut after);
            carried += after.carried;
            decided += after.decided;
            if std::env::var("TSURU_EACH").is_ok() {
                eprintln!(
                    "state {states}: {} faces, cold {cold:.3} ms, warm {warm:.3} ms, pairs carried {} decided {}",
                    paper.faces.len(),
                    after.carried,
                    after.decided
                );
            }
            cold_total += cold;
            warm_total += warm;
            worst = worst.max(warm);
            last = warm;
        }
        println!(
            "{{\"log\":{:?},\"faces\":{},\"states\":{states},\"cold_ms\":{cold_total:.3},\"warm_ms\":{warm_total:.3},\"worst_warm_ms\":{worst:.3},\"last_warm_ms\":{last:.3},\"pairs_carried\":{carried},\"pairs_decided\":{decided}}}",
            std::path::Path::new(&path).file_name().unwrap().to_string_lossy(),
            folding.sheet.paper.faces.len()
        );
    }
}

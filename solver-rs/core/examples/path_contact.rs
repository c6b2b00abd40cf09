//! A measurement (issue 11, contact on a planned fold's path): for every
//! collapse, reverse fold and compound fold of a recorded log, whether its
//! path — every crease turned `t` of its change at once, as the preview
//! shows it — passes one face through another as thick paper would fold
//! it (`contact::path_crossing`: each face off its plane by its layer, the
//! layers going from those before the fold to those after, each crease
//! turning midway between its faces' layers), sampled at 1/100 steps.
//!
//! `cargo run --release -p tsuru-core --example path_contact LOG.bin [LAYER]`
//! prints one line per planned step: its index, kind, faces, and the first
//! crossing (t, a face, the other face, their layers) or `clear`.

use tsuru_core::contact::path_crossing;
use tsuru_core::kinematics::snapped;
use tsuru_core::operation::{decode_log, Operation};
use tsuru_core::recording::{apply, locate_collapse, locate_compound_fold, locate_reverse_fold, Folding, Gesture};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let layer: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1e-2);
    let ops = decode_log(&std::fs::read(&args[1]).expect("a log file")).expect("a log");
    let mut folding = Folding::default();
    for (i, op) in ops.into_iter().enumerate() {
        let paper = &folding.sheet.paper;
        let (kind, located) = match op {
            Operation::Collapse { face, ref segments, ref angles } => ("collapse", locate_collapse(paper, face, segments, angles).ok()),
            Operation::ReverseFold { face, axis, outside } => ("reverse fold", locate_reverse_fold(paper, face, axis, outside).ok()),
            Operation::CompoundFold { kind, face, axis } => ("compound fold", locate_compound_fold(paper, kind, face, axis).ok().map(|(f, l)| (f, l.targets))),
            _ => ("", None),
        };
        if let Some((fixed, targets)) = located {
            let start: Vec<f64> = paper.edges.iter().map(|e| snapped(e.fold_angle)).collect();
            let mut end = start.clone();
            for &(e, a) in &targets {
                end[e as usize] = a;
            }
            let mut made = folding.sheet.clone();
            apply(&mut made, &op).expect("the log replays");
            let found = path_crossing(paper, fixed, |e, t| (end[e as usize] - start[e as usize]) * t, 100, layer, Some(&made.paper));
            let faces = paper.faces.len();
            match found {
                None => println!("step {i} {kind}, {faces} faces: clear"),
                Some((t, f, g)) => {
                    let (lf, lg) = (paper.faces[f as usize].layer, paper.faces[g as usize].layer);
                    println!("step {i} {kind}, {faces} faces: faces {f} (layer {lf}) and {g} (layer {lg}) cross at t = {t}");
                }
            }
        }
        folding.commit(&Gesture::Recorded(op)).expect("the log replays");
        folding.settle_finish();
    }
}

//! A measurement: crossings between faces in the frames a planned fold's preview shows.
use tsuru_core::contact::polygons_cross_within;
use tsuru_core::kinematics::{face_motions, snapped};
use tsuru_core::operation::{decode_log, Operation};
use tsuru_core::recording::{locate_collapse, locate_compound_fold, locate_reverse_fold, Folding, Gesture};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let touch: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1e-4);
    let ops = decode_log(&std::fs::read(&args[1]).expect("a log file")).expect("a log");
    let mut folding = Folding::default();
    for (i, op) in ops.into_iter().enumerate() {
        let paper = folding.sheet.paper.clone();
        let located = match op {
            Operation::Collapse { face, ref segments, ref angles } => locate_collapse(&paper, face, segments, angles).ok(),
            Operation::ReverseFold { face, axis, outside } => locate_reverse_fold(&paper, face, axis, outside).ok(),
            Operation::CompoundFold { kind, face, axis } => locate_compound_fold(&paper, kind, face, axis).ok().map(|(f, l)| (f, l.targets)),
            _ => None,
        };
        if let Some((fixed, targets)) = located {
            let start: Vec<f64> = paper.edges.iter().map(|e| snapped(e.fold_angle)).collect();
            let mut end = start.clone();
            for &(e, a) in &targets {
                end[e as usize] = a;
            }
            let motions = face_motions(&paper, fixed, |e| end[e as usize] - start[e as usize], |_, _| glam::DVec3::ZERO);
            let moving: Vec<bool> = motions.iter().map(|m| !m.abs_diff_eq(glam::DAffine3::IDENTITY, 1e-9)).collect();
            let joined = |f: usize, g: usize| paper.faces[f].vertices.iter().any(|v| paper.faces[g].vertices.contains(v));
            let mut report = Vec::new();
            for k in 1..20 {
                let t = k as f64 / 20.0;
                let pos = folding.collapse_frame(&op, t).expect("a frame");
                let poly = |f: usize| -> Vec<glam::DVec3> { paper.faces[f].vertices.iter().map(|&v| pos[v as usize]).collect() };
                let mut n = 0;
                for f in 0..paper.faces.len() {
                    for g in f + 1..paper.faces.len() {
                        if !(moving[f] || moving[g]) || joined(f, g) || motions[f].abs_diff_eq(motions[g], 1e-9) {
                            continue;
                        }
                        if polygons_cross_within(&poly(f), &poly(g), touch) {
                            n += 1;
                        }
                    }
                }
                report.push(n);
            }
            println!("step {i}: {} faces, crossing pairs at t = 0.05..0.95: {report:?}", paper.faces.len());
        }
        folding.commit(&Gesture::Recorded(op)).expect("the log replays");
        folding.settle_finish();
    }
}

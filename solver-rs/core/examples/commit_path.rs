//! A measurement: the worker's path of one flap turned by hand on a layered
//! model (the square folded in half twice, then lines through every layer
//! until it has N faces): press, frames, release. `cargo run --release -p
//! tsuru-core --example commit_path [FACES]` prints the times (ms).
use std::time::Instant;

use glam::DVec3;
use tsuru_core::hinges::Layers;
use tsuru_core::recording::{Folding, Gesture};
use tsuru_core::split::Wedge;

fn line(a: [f64; 2], b: [f64; 2]) -> Gesture {
    Gesture::Crease(Wedge::Orthographic { a: DVec3::new(a[0], a[1], 5.0), b: DVec3::new(b[0], b[1], 5.0), view: DVec3::NEG_Z })
}

fn turn(folding: &mut Folding, at: [f64; 2], layers: Layers) -> (f64, f64, f64) {
    let paper = &folding.sheet.paper;
    let face = paper.face_at_point(at[0], at[1]).expect("a face there");
    let press = paper.world_of_cp(face, glam::DVec2::new(at[0], at[1]));
    let t = Instant::now();
    let (hinges, preferred) = folding.hinges(face, press, false);
    let edge = hinges[preferred.unwrap_or(0)].edge;
    if std::env::var("TSURU_EACH").is_ok() {
        eprintln!("hinges {:.2} ms ({} hinges)", t.elapsed().as_secs_f64() * 1e3, hinges.len());
        let best = (0..15)
            .map(|_| {
                let t = Instant::now();
                let _ = folding.hinges(face, press, false);
                t.elapsed().as_secs_f64() * 1e3
            })
            .fold(f64::INFINITY, f64::min);
        eprintln!("  hinges, best of 15: {best:.2} ms");
        let t = Instant::now();
        let lines = tsuru_core::hinges::crease_lines(&folding.sheet.paper);
        eprintln!("  of which crease lines ({}) {:.2} ms", lines.len(), t.elapsed().as_secs_f64() * 1e3);
    }
    folding.begin_hinge_rotation(face, edge, layers, true).expect("begins");
    let press_ms = t.elapsed().as_secs_f64() * 1e3;
    // Towards the viewer, as the press said (`upward`).
    let sign = tsuru_core::hinges::towards_viewer_sign(&folding.sheet.paper, edge, press);
    let t = Instant::now();
    for k in 1..=18 {
        folding.set_rotation(sign * k as f64 * std::f64::consts::PI / 18.0).expect("turns");
        folding.settle_step();
    }
    let frames_ms = t.elapsed().as_secs_f64() * 1e3 / 18.0;
    let t = Instant::now();
    folding.end_rotation().expect("ends");
    let end_ms = t.elapsed().as_secs_f64() * 1e3;
    folding.settle_finish();
    (press_ms, frames_ms, end_ms)
}

fn main() {
    let faces: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(2048);
    let mut folding = Folding::default();
    folding.commit(&line([0.5, -1.0], [0.5, 2.0])).unwrap();
    turn(&mut folding, [0.9, 0.5], Layers::All);
    folding.commit(&line([-1.0, 0.5], [2.0, 0.5])).unwrap();
    turn(&mut folding, [0.25, 0.9], Layers::All);
    let mut s: u32 = 3;
    let mut next = || {
        s = s.wrapping_mul(1664525).wrapping_add(1013904223);
        f64::from(s) / 2f64.powi(32)
    };
    while folding.sheet.paper.faces.len() < faces {
        let (x, y, a) = (0.05 + 0.4 * next(), 0.05 + 0.4 * next(), std::f64::consts::PI * next());
        folding.sheet.crease(&Wedge::Orthographic { a: DVec3::new(x - 3.0 * a.cos(), y - 3.0 * a.sin(), 5.0), b: DVec3::new(x + 3.0 * a.cos(), y + 3.0 * a.sin(), 5.0), view: DVec3::NEG_Z }).unwrap();
    }
    folding.settle_finish();
    // The layers of the model as it stands solved (as the turns that made a
    // model in the app would have left them), so that the turn measured
    // finds what a user's next turn finds.
    // (TSURU_COLD: not solved since the lines were creased, as a model made by creasing alone.)
    if std::env::var("TSURU_COLD").is_err() {
        folding.sheet.solve_layers().expect("an order");
    }
    let n = folding.sheet.paper.faces.len();
    let cache_before = folding.sheet.layer_cache().clone();
    let ids_before = tsuru_core::layer_order::face_identities(&folding.sheet.paper);
    let (press_ms, frames_ms, end_ms) = turn(&mut folding, [0.4, 0.4], Layers::Lifted);
    // Of the release, the layer solve's part: the state after it solved again from the memo the turn started with.
    let t = Instant::now();
    let _ = tsuru_core::layer_order::solved_layers_cached(&folding.sheet.paper, &mut cache_before.clone());
    for _ in 0..std::env::var("TSURU_REPEAT").ok().and_then(|s| s.parse().ok()).unwrap_or(0) {
        let _ = tsuru_core::layer_order::solved_layers_cached(&folding.sheet.paper, &mut cache_before.clone());
    }
    let layers_ms = t.elapsed().as_secs_f64() * 1e3;
    if std::env::var("TSURU_EACH").is_ok() {
        let mut c = cache_before.clone();
        let _ = tsuru_core::layer_order::solved_layers_cached(&folding.sheet.paper, &mut c);
        eprintln!("{c:?}");
        eprintln!("in the turn's end: {:?}", folding.sheet.layer_cache());
        let ids_after = tsuru_core::layer_order::face_identities(&folding.sheet.paper);
        let moved = ids_before.iter().zip(&ids_after).filter(|(a, b)| a != b).count();
        eprintln!("moved {moved} of {}", ids_after.len());
    }
    // A line through every layer, across the whole model.
    let t = Instant::now();
    folding.commit(&line([-1.0, 0.13], [2.0, 0.37])).unwrap();
    let crease_ms = t.elapsed().as_secs_f64() * 1e3;
    println!("{{\"faces\":{n},\"press_ms\":{press_ms:.2},\"frame_ms\":{frames_ms:.2},\"end_ms\":{end_ms:.2},\"end_layers_ms\":{layers_ms:.2},\"crease_ms\":{crease_ms:.2}}}");
}

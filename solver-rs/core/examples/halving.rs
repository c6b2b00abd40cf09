//! A measurement: the square folded in half through every layer, again and
//! again (as `tests/bench/user-path.bench.mjs` folds it against Rabbit Ear),
//! each fold's crease, press and release timed natively, with the layer
//! solve's counts. `cargo run --release -p tsuru-core --example halving [FOLDS]`
//! prints one JSON object per fold.
use std::time::Instant;

use glam::{DVec2, DVec3};
use tsuru_core::hinges::Layers;
use tsuru_core::recording::{Folding, Gesture};
use tsuru_core::split::Wedge;

/// Whether the polygon (either winding) holds the point strictly inside.
fn contains(polygon: &[DVec2], p: DVec2) -> bool {
    let mut inside = false;
    for (k, &a) in polygon.iter().enumerate() {
        let b = polygon[(k + 1) % polygon.len()];
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            inside = !inside;
        }
    }
    inside
}

fn main() {
    let folds: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(9);
    let mut folding = Folding::default();
    for k in 0..folds {
        let paper = &folding.sheet.paper;
        let (lo, hi) = paper.pos.iter().fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), p| (lo.min(p.truncate()), hi.max(p.truncate())));
        let middle = 0.5 * (lo + hi);
        let along_x = k % 2 == 0;
        let (a, b) = if along_x {
            (DVec2::new(middle.x, lo.y - 1.0), DVec2::new(middle.x, hi.y + 1.0))
        } else {
            (DVec2::new(lo.x - 1.0, middle.y), DVec2::new(hi.x + 1.0, middle.y))
        };
        let t = Instant::now();
        folding
            .commit(&Gesture::Crease(Wedge::Orthographic { a: a.extend(5.0), b: b.extend(5.0), view: DVec3::NEG_Z }))
            .expect("creases");
        let crease_ms = t.elapsed().as_secs_f64() * 1e3;
        // Pressed a quarter of the way in from the side that turns.
        let at = if along_x { DVec2::new(0.25 * lo.x + 0.75 * hi.x, middle.y) } else { DVec2::new(middle.x, 0.25 * lo.y + 0.75 * hi.y) };
        let paper = &folding.sheet.paper;
        let faces = paper.faces.len();
        let t = Instant::now();
        let face = (0..faces as u32)
            .filter(|&f| contains(&paper.faces[f as usize].vertices.iter().map(|&v| paper.pos[v as usize].truncate()).collect::<Vec<_>>(), at))
            .max_by_key(|&f| paper.faces[f as usize].layer * if paper.face_normal(f).z < 0.0 { -1 } else { 1 })
            .expect("a face there");
        let press = at.extend(paper.pos[paper.faces[face as usize].vertices[0] as usize].z);
        let (hinges, _) = folding.hinges(face, press, false);
        let on_line = |v: u32| {
            let p = folding.sheet.paper.pos[v as usize];
            (if along_x { p.x - middle.x } else { p.y - middle.y }).abs() < 1e-6
        };
        let edge = hinges
            .iter()
            .map(|h| h.edge)
            .find(|&e| {
                let edge = &folding.sheet.paper.edges[e as usize];
                on_line(edge.a) && on_line(edge.b)
            })
            .expect("a hinge on the middle line");
        folding.begin_hinge_rotation(face, edge, Layers::All, true).expect("begins");
        let press_ms = t.elapsed().as_secs_f64() * 1e3;
        let t = Instant::now();
        for s in 1..=6 {
            folding.set_rotation(s as f64 * std::f64::consts::PI / 6.0).expect("turns");
        }
        let frame_ms = t.elapsed().as_secs_f64() * 1e3 / 6.0;
        let t = Instant::now();
        if let Err(error) = folding.end_rotation() {
            println!("{{\"fold\":{},\"refused\":\"{error}\",\"end_ms\":{:.2}}}", k + 1, t.elapsed().as_secs_f64() * 1e3);
            break;
        }
        let end_ms = t.elapsed().as_secs_f64() * 1e3;
        folding.settle_finish();
        let c = folding.sheet.layer_cache();
        println!(
            "{{\"fold\":{},\"faces\":{},\"crease_ms\":{crease_ms:.2},\"press_ms\":{press_ms:.2},\"frame_ms\":{frame_ms:.2},\"end_ms\":{end_ms:.2},\"carried\":{},\"decided\":{},\"hits\":{},\"misses\":{}}}",
            k + 1,
            folding.sheet.paper.faces.len(),
            c.carried,
            c.decided,
            c.hits,
            c.misses
        );
    }
}

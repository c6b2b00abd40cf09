//! Random fold sequences through the engine as the page drives it (issue
//! 12): each sequence starts from the square and makes `STEPS` random
//! gestures — fold lines from above, folds of a face about one of its
//! creases (the springs carrying the rest), flap turns about a line, the
//! collapses the engine plans, squashes, turn-overs, and collapses given
//! random angles (the bindings' `foldCreases`) — each committed and
//! settled as the worker does. Per operation it records whether it was
//! accepted or refused (with a message), panicked, took long, or left an
//! accepted state whose spring error is above what a commit accepts
//! (`SETTLE.accepted`; `settled_above_tolerance` counts those above the
//! settling's own tolerance, the grid's rounding).
//!
//! `cargo run --release -p tsuru-core --example fuzz_sequences [SEQUENCES] [SEED]`
//! prints one JSON object: {tried, ok, refused, panics, hangs,
//! over_tolerance, slowest_ms, slowest, settled_above_tolerance,
//! commits_over_a_frame, slowest_commit_ms, peak_mb} (hangs: operations
//! over 1 s; slowest: the slowest operation's kind and face count; a commit
//! is what holds the worker in one request — the settling after it runs in
//! slices — so `commits_over_a_frame` counts those over 1/60 s).

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::Instant;

use glam::{DVec2, DVec3};
use tsuru_core::hinges::Layers;
use tsuru_core::recording::{record_collapse, record_hinge_fold, Folding, Gesture};
use tsuru_core::settle::SETTLE;
use tsuru_core::split::Wedge;

const STEPS: usize = 12;
/// A frame at 60 Hz (ms): how long one request may hold the worker.
const FRAME_MS: f64 = 1000.0 / 60.0;

/// xorshift64*: a seeded stream, the same sequences on every machine.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.unit()
    }
}

/// One random gesture on the paper as it is now, or None when it offers none of that kind.
fn gesture(folding: &Folding, rng: &mut Rng) -> Option<(&'static str, Gesture)> {
    let paper = &folding.sheet.paper;
    let faces = paper.faces.len() as u32;
    let pi = std::f64::consts::PI;
    let face = rng.below(faces as usize) as u32;
    let creases: Vec<u32> = paper.faces[face as usize].edges.iter().copied().filter(|&e| paper.edges[e as usize].is_crease()).collect();
    let press = paper.face_centroid(face);
    Some(match rng.below(8) {
        0 | 1 => {
            let (a, b) = (DVec3::new(rng.range(-0.2, 1.2), rng.range(-0.2, 1.2), 5.0), DVec3::new(rng.range(-0.2, 1.2), rng.range(-0.2, 1.2), 5.0));
            ("crease", Gesture::Crease(Wedge::Orthographic { a, b, view: DVec3::NEG_Z }))
        }
        2 => {
            let edge = *creases.get(rng.below(creases.len()))?;
            let angles = [pi, -pi, 0.5 * pi, -0.5 * pi, rng.range(-pi, pi)];
            ("rotate", Gesture::Rotate { face, edge, angle: angles[rng.below(angles.len())] })
        }
        3 => {
            let (hinges, _) = folding.hinges(face, press, false);
            let hinge = hinges.get(rng.below(hinges.len()))?;
            let layers = [Layers::Lifted, Layers::All, Layers::Flap][rng.below(3)];
            let angle = if rng.below(2) == 0 { pi } else { -pi };
            ("hinge-fold", Gesture::Recorded(record_hinge_fold(paper, face, hinge.edge, angle, layers).ok()?))
        }
        4 => {
            let plans = folding.plan_collapses(face, press);
            let (op, _) = plans.get(rng.below(plans.len()))?;
            ("collapse", Gesture::Recorded(op.clone()))
        }
        5 => {
            let direction = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)).normalize_or_zero();
            ("squash", Gesture::Squash { direction, point: press, factor: 0.0 })
        }
        6 => ("turn-over", Gesture::TurnOver),
        _ => {
            // Random angles on random creases, a crease sometimes twice (the bindings' foldCreases).
            let all: Vec<u32> = (0..paper.edges.len() as u32).filter(|&e| paper.edges[e as usize].is_crease()).collect();
            if all.is_empty() {
                return None;
            }
            let n = 1 + rng.below(3);
            let mut segments = Vec::new();
            let mut angles = Vec::new();
            for _ in 0..n {
                let e = &paper.edges[all[rng.below(all.len())] as usize];
                segments.push([paper.cp[e.a as usize], paper.cp[e.b as usize]]);
                angles.push(rng.range(-pi, pi));
            }
            let at = paper.face_cp_centroid(face);
            ("fold-creases", Gesture::Recorded(record_collapse(DVec2::new(at.x, at.y), &segments, &angles)))
        }
    })
}

/// The process's peak resident memory (MB), from /proc where there is one.
fn peak_mb() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| s.lines().find(|l| l.starts_with("VmHWM:")).and_then(|l| l.split_whitespace().nth(1)?.parse::<f64>().ok()))
        .map_or(0.0, |kb| kb / 1024.0)
}

fn main() {
    let mut args = std::env::args().skip(1);
    let sequences: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(200);
    let seed: u64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(1);
    std::panic::set_hook(Box::new(|_| {}));
    let mut rng = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    let (mut tried, mut ok, mut refused, mut panics, mut hangs, mut over) = (0u64, 0u64, 0u64, 0u64, 0u64, 0u64);
    let (mut slowest_ms, mut slowest) = (0.0f64, String::new());
    let mut above_tolerance = 0u64;
    let (mut over_frame, mut slowest_commit_ms) = (0u64, 0.0f64);
    let mut kinds_over: std::collections::BTreeMap<&str, u64> = Default::default();
    for _ in 0..sequences {
        let mut folding = Folding::default();
        let mut log: Vec<Gesture> = Vec::new();
        for _ in 0..STEPS {
            let Some((kind, gesture)) = gesture(&folding, &mut rng) else { continue };
            tried += 1;
            let faces = folding.sheet.paper.faces.len();
            let start = Instant::now();
            let mut commit_ms = 0.0;
            let result = catch_unwind(AssertUnwindSafe(|| {
                let commit = folding.commit(&gesture);
                commit_ms = start.elapsed().as_secs_f64() * 1e3;
                folding.settle_finish();
                commit
            }));
            let ms = start.elapsed().as_secs_f64() * 1e3;
            // The commit is one request in the worker; the settling after it runs in slices.
            if commit_ms > FRAME_MS {
                over_frame += 1;
            }
            slowest_commit_ms = slowest_commit_ms.max(commit_ms);
            if ms > slowest_ms {
                slowest_ms = ms;
                slowest = format!("{kind} on {faces} faces");
            }
            if ms > 1000.0 {
                hangs += 1;
            }
            match result {
                Err(_) => {
                    panics += 1;
                    eprintln!("panic: {kind} on {faces} faces: {gesture:?}");
                    break;
                }
                Ok(Err(error)) => {
                    refused += 1;
                    if std::env::var("TSURU_FUZZ_REFUSED").is_ok_and(|r| r == error.reason) {
                        eprintln!("refused {}: {gesture:?} after {log:?}", error.reason);
                    }
                    assert!(!error.message.is_empty(), "a refusal without a message");
                }
                Ok(Ok(_)) => {
                    ok += 1;
                    log.push(gesture.clone());
                    let error = folding.sheet.max_spring_error();
                    if error > SETTLE.tolerance {
                        above_tolerance += 1;
                    }
                    if !(error <= SETTLE.accepted) {
                        over += 1;
                        *kinds_over.entry(kind).or_default() += 1;
                    }
                }
            }
            if std::env::var("TSURU_FUZZ_TRACE").is_ok() {
                eprintln!("{kind}: {} faces, {ms:.1} ms", folding.sheet.paper.faces.len());
            }
            if !folding.sheet.paper.pos.iter().all(|p| p.is_finite()) {
                eprintln!("non-finite positions after {kind}");
                panics += 1;
                break;
            }
        }
    }
    eprintln!("over tolerance by kind: {kinds_over:?}");
    println!(
        "{{\"tried\":{tried},\"ok\":{ok},\"refused\":{refused},\"panics\":{panics},\"hangs\":{hangs},\"over_tolerance\":{over},\"slowest_ms\":{slowest_ms:.1},\"slowest\":{slowest:?},\"settled_above_tolerance\":{above_tolerance},\"commits_over_a_frame\":{over_frame},\"slowest_commit_ms\":{slowest_commit_ms:.1},\"peak_mb\":{:.1}}}",
        peak_mb()
    );
}

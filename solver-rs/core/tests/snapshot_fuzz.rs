//! Fuzzing the snapshot decoder: snapshots of real states, mutated (bytes
//! flipped, fields overwritten with edge values, truncated, ranges
//! duplicated), decoded; whatever the decoder accepts, the operations a user
//! can reach run on without a panic, the positions stay finite and the
//! paper's own snapshot reads back. Seeded; `TSURU_FUZZ_CASES=10000` runs
//! longer (`cargo test --release -p tsuru-core --test snapshot_fuzz -- --nocapture`
//! prints the counts).

mod common;

use std::f64::consts::PI;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::OnceLock;

use common::*;
use glam::{DVec2, DVec3};
use proptest::prelude::*;
use proptest::test_runner::{TestCaseError, TestRng, TestRunner};
use tsuru_core::layer_order::solved_layers;
use tsuru_core::model::{Paper, NO_FACE};
use tsuru_core::recording::{Folding, Gesture};
use tsuru_core::{snapshot, Sheet, Wedge};

/// Snapshots of real states: the square, a crease left flat, the book fold
/// (a crease folded flat), the diagonal fold creased through both layers, and
/// the preliminary base (a collapse).
fn seeds() -> &'static [Vec<u8>] {
    static SEEDS: OnceLock<Vec<Vec<u8>>> = OnceLock::new();
    SEEDS.get_or_init(|| {
        let mut creased = Sheet::default();
        creased.crease(&top_line([0.0, 0.3], [1.0, 0.8])).unwrap();
        creased.crease(&top_line([0.2, 0.0], [0.7, 1.0])).unwrap();
        vec![
            snapshot::encode(&Paper::square()),
            snapshot::encode(&creased.paper),
            snapshot::encode(&book_fold().sheet.paper),
            snapshot::encode(&point_with_line().sheet.paper),
            snapshot::encode(&preliminary_base().sheet.paper),
        ]
    })
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    U32,
    F64,
    Byte,
}

/// Where the fields of a snapshot lie (the layout `snapshot.rs` states):
/// offsets and kinds, for mutations aimed at whole fields.
fn fields(bytes: &[u8]) -> Vec<(usize, Kind)> {
    let paper = snapshot::decode(bytes).expect("a seed decodes");
    let mut out = vec![(4, Kind::U32), (8, Kind::U32), (12, Kind::U32), (16, Kind::U32)];
    let mut at = 20;
    for _ in &paper.pos {
        for _ in 0..5 {
            out.push((at, Kind::F64));
            at += 8;
        }
    }
    for _ in &paper.edges {
        for _ in 0..4 {
            out.push((at, Kind::U32));
            at += 4;
        }
        out.push((at, Kind::F64));
        out.push((at + 8, Kind::Byte));
        at += 9;
    }
    for face in &paper.faces {
        for _ in 0..2 + 2 * face.vertices.len() {
            out.push((at, Kind::U32));
            at += 4;
        }
    }
    assert_eq!(at, bytes.len());
    out
}

#[derive(Clone, Debug)]
enum Mutation {
    /// Xor one byte (anywhere) with `mask`.
    Flip { at: usize, mask: u8 },
    /// Overwrite a whole field (picked among the seed's) with an edge value.
    Field { field: usize, value: usize, small: u32, scale: f64 },
    /// Cut the snapshot short.
    Truncate { keep: usize },
    /// Copy a range over another place (or insert it there).
    Duplicate { from: usize, len: usize, to: usize, insert: bool },
    /// One vertex's 3D position moved onto another's (a face pinched).
    Pinch { from: usize, to: usize },
    /// Every vertex moved to its crease-pattern point (the sheet unfolded
    /// under creases that say it is folded), or only pressed flat (z = 0:
    /// the layers of a folded model in one plane).
    Flatten { unfold: bool },
}

const U32_EDGES: [u32; 6] = [0, 1, 2, u32::MAX, u32::MAX - 1, 1 << 31];
const F64_EDGES: [f64; 18] = [
    0.0,
    -0.0,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e300,
    -1e300,
    1e-300,
    f64::EPSILON,
    1.0,
    0.5,
    -1.0,
    1e4,
    1e4 + 1.0,
    PI,
    -PI,
    PI + 1e-6,
    1.0 + 1e-7,
];

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        2 => (any::<usize>(), 1..=255u8).prop_map(|(at, mask)| Mutation::Flip { at, mask }),
        5 => (any::<usize>(), any::<usize>(), 0..64u32, -2.0..2.0f64).prop_map(|(field, value, small, scale)| Mutation::Field { field, value, small, scale }),
        1 => any::<usize>().prop_map(|keep| Mutation::Truncate { keep }),
        1 => (any::<usize>(), 1..64usize, any::<usize>(), any::<bool>()).prop_map(|(from, len, to, insert)| Mutation::Duplicate { from, len, to, insert }),
        1 => (any::<usize>(), any::<usize>()).prop_map(|(from, to)| Mutation::Pinch { from, to }),
        1 => any::<bool>().prop_map(|unfold| Mutation::Flatten { unfold }),
    ]
}

fn mutate(bytes: &mut Vec<u8>, fields: &[(usize, Kind)], m: &Mutation) {
    if bytes.is_empty() {
        return;
    }
    // The seed's vertices: five f64 fields each after the header's four.
    let vertices = fields[4..].iter().take_while(|f| f.1 == Kind::F64).count() / 5;
    let vertex = |v: usize| 20 + 40 * (v % vertices);
    let f64_at = |bytes: &[u8], at: usize| f64::from_le_bytes(bytes[at..at + 8].try_into().unwrap());
    match *m {
        Mutation::Pinch { from, to } => {
            let (from, to) = (vertex(from), vertex(to));
            if from.max(to) + 24 <= bytes.len() {
                bytes.copy_within(from..from + 24, to);
            }
        }
        Mutation::Flatten { unfold } => {
            for v in 0..vertices {
                let at = vertex(v);
                if at + 40 > bytes.len() {
                    break;
                }
                if unfold {
                    bytes.copy_within(at + 24..at + 40, at);
                }
                bytes[at + 16..at + 24].copy_from_slice(&0.0f64.to_le_bytes());
            }
        }
        Mutation::Flip { at, mask } => {
            let at = at % bytes.len();
            bytes[at] ^= mask;
        }
        Mutation::Field { field, value, small, scale } => {
            let (at, kind) = fields[field % fields.len()];
            let slot = |len: usize| at + len <= bytes.len();
            match kind {
                Kind::U32 if slot(4) => {
                    let old = u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap());
                    let n = match value % 4 {
                        0 => U32_EDGES[value / 4 % U32_EDGES.len()],
                        1 => small,
                        2 => old.wrapping_add(1),
                        _ => old.wrapping_sub(1),
                    };
                    bytes[at..at + 4].copy_from_slice(&n.to_le_bytes());
                }
                Kind::F64 if slot(8) => {
                    let old = f64_at(bytes, at);
                    let x = match value % 4 {
                        0 | 1 => F64_EDGES[value / 4 % F64_EDGES.len()],
                        // Near the old value: noise, or a shift that keeps it plausible.
                        2 => old + scale * 1e-7,
                        _ => old + scale * 0.25,
                    };
                    bytes[at..at + 8].copy_from_slice(&x.to_le_bytes());
                }
                Kind::Byte if slot(1) => bytes[at] = [0, 1, 0xff, 2, 0x80][value % 5],
                _ => {}
            }
        }
        Mutation::Truncate { keep } => bytes.truncate(keep % bytes.len()),
        Mutation::Duplicate { from, len, to, insert } => {
            let from = from % bytes.len();
            let len = len.min(bytes.len() - from);
            let chunk = bytes[from..from + len].to_vec();
            let to = to % bytes.len();
            if insert {
                bytes.splice(to..to, chunk);
            } else {
                let len = len.min(bytes.len() - to);
                bytes[to..to + len].copy_from_slice(&chunk[..len]);
            }
        }
    }
}

/// A fold line across the whole model seen from above, through the point a
/// fraction (x, y) across its bounds, at `angle`.
fn line_across(paper: &Paper, x: f64, y: f64, angle: f64) -> Wedge {
    let (lo, hi) = paper.pos.iter().fold((DVec2::splat(f64::MAX), DVec2::splat(f64::MIN)), |(lo, hi), p| {
        (lo.min(p.truncate()), hi.max(p.truncate()))
    });
    let centre = lo + (hi - lo) * DVec2::new(x, y);
    let d = DVec2::new(angle.cos(), angle.sin()) * 4.0;
    Wedge::Orthographic { a: (centre - d).extend(5.0), b: (centre + d).extend(5.0), view: DVec3::NEG_Z }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Outcome {
    Refused,
    Accepted,
}

/// Checks the paper a user now holds: finite, and its snapshot reads back.
fn sound(folding: &Folding, after: &str) -> Result<(), String> {
    let paper = &folding.sheet.paper;
    if !paper.pos.iter().all(|p| p.is_finite()) {
        return Err(format!("a position is not finite after {after}"));
    }
    snapshot::decode(&snapshot::encode(paper)).map_err(|e| format!("the paper's own snapshot does not decode after {after}: {e}"))?;
    Ok(())
}

/// Whether the crease pattern of an accepted snapshot is one sheet lying
/// flat: every point of the unit square (sampled on a grid, at offsets no
/// crease of a real state runs along) inside exactly one face. The decoder
/// checks no such thing point by point: faces convex and counter-clockwise,
/// each crease run one way in each of its two faces, the border's edges on
/// the square's border, the areas summing to 1 and V − E + F = 1 make the
/// faces a one-sheeted cover of the square, and this is the check that
/// they do.
fn covers_the_square_once(paper: &Paper) -> Result<(), String> {
    const N: usize = 41;
    for i in 0..N {
        for j in 0..N {
            let jitter = |k: usize| 0.25 + 0.5 * (k as f64 * 0.618_034).fract();
            let p = DVec2::new((i as f64 + jitter(j)) / N as f64, (j as f64 + jitter(i + 7)) / N as f64);
            let mut inside = 0;
            let mut on_edge = false;
            for face in &paper.faces {
                let n = face.vertices.len();
                let sides: Vec<f64> = (0..n)
                    .map(|k| {
                        let (a, b) = (paper.cp[face.vertices[k] as usize], paper.cp[face.vertices[(k + 1) % n] as usize]);
                        (b - a).perp_dot(p - a) / (b - a).length().max(1e-300)
                    })
                    .collect();
                if sides.iter().all(|&s| s > 1e-9) {
                    inside += 1;
                } else if sides.iter().all(|&s| s > -1e-9) {
                    on_edge = true;
                }
            }
            if !on_edge && inside != 1 {
                return Err(format!("the accepted crease pattern covers the point {p} {inside} times"));
            }
        }
    }
    Ok(())
}

/// Decodes `bytes`; when accepted, runs what a user can reach on the paper:
/// restoring it, settling, the layer solver, a crease, a fold about a
/// crease, relaxing. An error names what broke (a panic included).
fn exercise(bytes: &[u8], (x, y, angle): (f64, f64, f64)) -> Result<Outcome, String> {
    let decoded = match catch_unwind(|| snapshot::decode(bytes)) {
        Ok(Ok(paper)) => paper,
        Ok(Err(_)) => return Ok(Outcome::Refused),
        Err(_) => return Err("decode panicked".into()),
    };
    let run = catch_unwind(AssertUnwindSafe(|| -> Result<(), String> {
        covers_the_square_once(&decoded)?;
        if snapshot::encode(&decoded) != bytes && bytes.len() > 4 && bytes[4] == 2 {
            return Err("a version 2 snapshot does not encode back to its bytes".into());
        }
        let mut folding = Folding::from_snapshot(bytes).map_err(|e| format!("from_snapshot refused what decode accepted: {}", e.message))?;
        sound(&folding, "restoring")?;
        folding.settle_finish();
        sound(&folding, "settling")?;
        let _ = solved_layers(&folding.sheet.paper);
        let wedge = line_across(&folding.sheet.paper, x, y, angle);
        let _ = folding.commit(&Gesture::Crease(wedge));
        sound(&folding, "a crease")?;
        folding.settle_finish();
        sound(&folding, "settling the crease")?;
        let _ = solved_layers(&folding.sheet.paper);
        let crease = folding.sheet.paper.edges.iter().position(|e| e.faces[1] != NO_FACE);
        if let Some(e) = crease {
            let f = folding.sheet.paper.edges[e].faces[0];
            if folding.begin_rotation(f, e as u32).is_ok() {
                let _ = folding.set_rotation(if x < 0.5 { PI / 2.0 } else { -PI });
                let _ = folding.end_rotation();
                sound(&folding, "a fold")?;
                folding.settle_finish();
                sound(&folding, "settling the fold")?;
            }
        }
        folding.sheet.relax(500, 1e-6);
        sound(&folding, "relaxing")?;
        Ok(())
    }));
    match run {
        Ok(Ok(())) => Ok(Outcome::Accepted),
        Ok(Err(e)) => Err(e),
        Err(panic) => {
            let message = panic.downcast_ref::<String>().cloned().or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()));
            Err(format!("the engine panicked on an accepted snapshot: {}", message.unwrap_or_default()))
        }
    }
}

fn case() -> impl Strategy<Value = (usize, Vec<Mutation>, (f64, f64, f64))> {
    (0..seeds().len(), prop::collection::vec(mutation(), 1..4), (0.05..0.95f64, 0.05..0.95f64, 0.0..PI))
}

/// Cases to run: a few seconds' worth, or `TSURU_FUZZ_CASES`.
fn cases() -> u32 {
    std::env::var("TSURU_FUZZ_CASES").ok().and_then(|n| n.parse().ok()).unwrap_or(256)
}

#[test]
fn no_mutated_snapshot_makes_the_engine_panic() {
    let seeds = seeds();
    let layouts: Vec<_> = seeds.iter().map(|s| fields(s)).collect();
    let config = ProptestConfig { cases: cases(), failure_persistence: None, ..ProptestConfig::default() };
    let mut runner = TestRunner::new_with_rng(config.clone(), TestRng::deterministic_rng(config.rng_algorithm));
    // `TSURU_FUZZ_TALLY=1`: count the failures (and name the kinds) instead of stopping at the first.
    let tally = std::env::var_os("TSURU_FUZZ_TALLY").is_some();
    if tally {
        std::panic::set_hook(Box::new(|_| {})); // the panics are counted, not printed
    }
    // Accepted, refused, failures by kind, the slowest case (ms), cases over 1 s.
    let counts = std::cell::RefCell::new((0u32, 0u32, std::collections::BTreeMap::<String, u32>::new(), 0.0f64, 0u32));
    let result = runner.run(&case(), |(seed, mutations, line)| {
        let mut bytes = seeds[seed].clone();
        for m in &mutations {
            mutate(&mut bytes, &layouts[seed], m);
        }
        let start = std::time::Instant::now();
        let outcome = exercise(&bytes, line);
        let ms = start.elapsed().as_secs_f64() * 1e3;
        let mut counts = counts.borrow_mut();
        counts.3 = counts.3.max(ms);
        if ms > 1000.0 {
            counts.4 += 1;
        }
        match outcome {
            Ok(Outcome::Accepted) => counts.0 += 1,
            Ok(Outcome::Refused) => counts.1 += 1,
            Err(e) if tally => *counts.2.entry(e.lines().next().unwrap_or_default().chars().take(120).collect()).or_default() += 1,
            Err(e) => return Err(TestCaseError::fail(format!("{e}\nseed {seed}, bytes {bytes:?}"))),
        }
        Ok(())
    });
    let (accepted, refused, failures, slowest_ms, hangs) = counts.into_inner();
    let failed: u32 = failures.values().sum();
    eprintln!("snapshot fuzz: {} cases, {accepted} accepted, {refused} refused, {failed} failed", accepted + refused + failed);
    // The line `npm run fuzz` reads (scripts/fuzz.mjs).
    let peak_mb = std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| s.lines().find(|l| l.starts_with("VmHWM:")).and_then(|l| l.split_whitespace().nth(1)?.parse::<f64>().ok()))
        .map_or(0.0, |kb| kb / 1024.0);
    eprintln!(
        "fuzz-result {{\"tried\":{},\"ok\":{accepted},\"refused\":{refused},\"panics\":{failed},\"hangs\":{hangs},\"over_tolerance\":0,\"slowest_ms\":{slowest_ms:.1},\"peak_mb\":{peak_mb:.1}}}",
        accepted + refused + failed
    );
    for (kind, n) in &failures {
        eprintln!("  {n} × {kind}");
    }
    if let Err(e) = result {
        panic!("{e}");
    }
}

#[test]
fn every_seed_decodes_and_survives_the_user_s_operations() {
    for (k, seed) in seeds().iter().enumerate() {
        assert_eq!(exercise(seed, (0.4, 0.6, 0.7)), Ok(Outcome::Accepted), "seed {k}");
    }
}

// ------------------------------------------------------------ regressions
// Each a snapshot the decoder once accepted; the engine then panicked or
// went non-finite (or the state was no sheet at all).

fn book() -> Paper {
    snapshot::decode(&seeds()[2]).unwrap()
}

fn refused(paper: &Paper, why: &str) {
    let bytes = snapshot::encode(paper);
    let error = snapshot::decode(&bytes).expect_err(why);
    assert!(!error.is_empty() && error.starts_with("snapshot"), "{why}: {error}");
    assert_eq!(exercise(&bytes, (0.5, 0.5, 0.3)), Ok(Outcome::Refused));
}

#[test]
fn an_edge_naming_a_face_that_does_not_hold_it_is_refused() {
    // A border edge given a second face: a crease the next cut crossed
    // panicked on (`split`: the face does not hold the edge).
    let mut paper = book();
    let border = paper.edges.iter().position(|e| e.faces[1] == NO_FACE).unwrap();
    let other = (paper.edges[border].faces[0] + 1) % paper.faces.len() as u32;
    paper.edges[border].faces[1] = other;
    refused(&paper, "an edge naming a face that does not hold it");
    // A crease naming a face other than its second.
    let mut paper = snapshot::decode(&seeds()[3]).unwrap();
    let crease = paper.edges.iter().position(|e| e.faces[1] != NO_FACE).unwrap();
    let [f0, f1] = paper.edges[crease].faces;
    paper.edges[crease].faces[1] = (0..paper.faces.len() as u32).find(|&g| g != f0 && g != f1).unwrap();
    refused(&paper, "a crease naming a third face");
}

#[test]
fn a_clockwise_or_non_convex_face_is_refused() {
    let mut paper = Paper::square();
    paper.faces[0].vertices.reverse();
    paper.faces[0].edges.reverse();
    paper.faces[0].edges.rotate_left(1);
    refused(&paper, "a clockwise face");
    // Its loop a bow tie.
    let mut paper = Paper::square();
    paper.cp.swap(2, 3);
    refused(&paper, "a bow tie");
    // The midline creased, then the right half across: the left half keeps
    // a straight vertex at (½, ½). Pulled into the left half, that vertex
    // makes a reflex corner there (and nothing else wrong: the areas still
    // sum to 1, the border is the square's).
    let mut sheet = Sheet::default();
    sheet.crease(&top_line([0.5, 0.0], [0.5, 1.0])).unwrap();
    sheet.crease(&top_line([0.5, 0.5], [1.2, 0.5])).unwrap();
    let mut paper = sheet.paper.clone();
    let left = face_at(&sheet, [0.2, 0.5]) as usize;
    assert_eq!(paper.faces[left].vertices.len(), 5, "a straight vertex in the left half");
    snapshot::decode(&snapshot::encode(&paper)).expect("straight vertices are convex");
    let middle = paper.cp.iter().position(|c| c.distance(DVec2::new(0.5, 0.5)) < 1e-9).unwrap();
    paper.cp[middle].x = 0.45;
    refused(&paper, "a reflex corner");
}

#[test]
fn a_sheet_of_the_wrong_size_or_out_of_bounds_is_refused() {
    // Faces covering a little more than the unit sheet (the corner within
    // the crease pattern's tolerance of it).
    let mut paper = Paper::square();
    paper.cp[2].y += 1e-7;
    refused(&paper, "an area off 1");
    let mut paper = Paper::square();
    for c in &mut paper.cp {
        *c *= 2.0;
    }
    refused(&paper, "a sheet twice the size");
    let mut paper = book();
    paper.pos[1].x = 1e300;
    refused(&paper, "a coordinate of 1e300");
    let mut paper = book();
    paper.pos[1].z = 1e4 + 1.0;
    refused(&paper, "a coordinate beyond the bound");
    let mut paper = book();
    let crease = paper.edges.iter().position(|e| e.faces[1] != NO_FACE).unwrap();
    paper.edges[crease].fold_angle = 4.0;
    refused(&paper, "a fold angle past π");
    let mut paper = book();
    paper.faces[0].layer = i32::MIN;
    refused(&paper, "a layer of i32::MIN");
}

#[test]
fn counts_beyond_the_engine_s_limits_are_refused_before_allocating() {
    let mut bytes = seeds()[0].clone();
    bytes[16..20].copy_from_slice(&(snapshot::MAX_FACES as u32 + 1).to_le_bytes());
    bytes.resize(bytes.len() + 8 * (snapshot::MAX_FACES + 1), 0);
    let error = snapshot::decode(&bytes).unwrap_err();
    assert!(error.contains("larger than Tsuru opens"), "{error}");
}



#[test]
fn a_tangled_sheet_is_opened_and_survives() {
    // The creased sheet with a vertex flung to y = 10, or one vertex moved
    // onto another (a face flipped over within the plane: a tangle the
    // solver cannot undo in the plane). Settling such a sheet drags it off
    // as a whole (by 7 to 10 units per settle: the solver's steps move the
    // centroid), so a bound of 10 on positions refused the paper's own
    // snapshot afterwards (found by the fuzz); the bound (1e4) is one of
    // precision. Both open, and what a user can do to them keeps them sound.
    let creased = snapshot::decode(&seeds()[1]).unwrap();
    let mut flung = creased.clone();
    flung.pos[5] = DVec3::new(0.0, 10.0, 0.0);
    let mut pinched = creased.clone();
    pinched.pos[3] = pinched.pos[4];
    // The same, lying at the edge of the bound: settling drags them across it, and the paper
    // is brought back to the table (moved as a whole) rather than left where its own
    // snapshot would not open.
    let at_the_edge = |paper: &Paper| {
        let mut far = paper.clone();
        far.pos.iter_mut().for_each(|p| *p += DVec3::new(snapshot::MAX_COORDINATE - 1.5, -(snapshot::MAX_COORDINATE - 1.5), 0.0));
        far
    };
    let far = [at_the_edge(&flung), at_the_edge(&pinched)];
    for paper in [flung, pinched].iter().chain(&far) {
        assert_eq!(exercise(&snapshot::encode(paper), (0.41, 0.05, 0.31)), Ok(Outcome::Accepted));
    }
}

/// A snapshot of the square with its border cut into `n` edges (n a
/// multiple of 4): one face of n corners, most of them straight.
fn subdivided_square(n: usize) -> Vec<u8> {
    let side = n / 4;
    let corners = [DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0), DVec2::new(1.0, 1.0), DVec2::new(0.0, 1.0)];
    let cp: Vec<DVec2> = (0..n).map(|k| corners[k / side].lerp(corners[(k / side + 1) % 4], (k % side) as f64 / side as f64)).collect();
    let mut bytes = Vec::new();
    bytes.extend_from_slice(b"TSRU");
    for x in [2, n as u32, n as u32, 1] {
        bytes.extend_from_slice(&x.to_le_bytes());
    }
    for c in &cp {
        for x in [c.x, c.y, 0.0, c.x, c.y] {
            bytes.extend_from_slice(&x.to_le_bytes());
        }
    }
    for k in 0..n as u32 {
        for x in [k, (k + 1) % n as u32, 0, NO_FACE] {
            bytes.extend_from_slice(&x.to_le_bytes());
        }
        bytes.extend_from_slice(&0.0f64.to_le_bytes());
        bytes.push(0);
    }
    bytes.extend_from_slice(&0i32.to_le_bytes());
    bytes.extend_from_slice(&(n as u32).to_le_bytes());
    for _ in 0..2 {
        for k in 0..n as u32 {
            bytes.extend_from_slice(&k.to_le_bytes());
        }
    }
    bytes
}

#[test]
fn a_face_of_too_many_corners_for_the_solver_is_refused() {
    // 100 straight corners are a sheet like any other; 2,100 make 2.2 million springs.
    let fine = subdivided_square(100);
    assert_eq!(snapshot::decode(&fine).map(|p| p.faces[0].vertices.len()), Ok(100));
    assert_eq!(exercise(&fine, (0.5, 0.5, 0.3)), Ok(Outcome::Accepted));
    let error = snapshot::decode(&subdivided_square(2_100)).unwrap_err();
    assert!(error.contains("more corners than Tsuru folds"), "{error}");
}

//! Flat-Folder's corpus (`shared/corpus/flat-folder/`): its 156 designer
//! crease patterns (FOLD files with M/V/F/B assignments) and the counts of
//! valid layer orders it published for them (`instagram_data.csv`), for the
//! layer-order test and the `corpus_layers` example.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use glam::DVec2;
use tsuru_core::layer_order::{fold_crease_pattern, FlatState};

/// The corpus folder: `$TSURU_CORPUS`, else `shared/corpus/flat-folder`
/// beside the repository or any folder above it, else the workplace's
/// `/work/shared` (where the project keeps it; a clone elsewhere finds it there).
pub fn corpus_dir() -> Option<PathBuf> {
    if let Ok(dir) = std::env::var("TSURU_CORPUS") {
        return Some(PathBuf::from(dir));
    }
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    here.ancestors()
        .map(|a| a.join("../shared/corpus/flat-folder"))
        .chain(std::iter::once(PathBuf::from("/work/shared/corpus/flat-folder")))
        .find(|p| p.join("instagram_data.csv").is_file())
}

/// One published row: the pattern's number and Flat-Folder's results.
#[derive(Clone, Debug)]
pub struct Published {
    pub number: String,
    pub title: String,
    pub faces: usize,
    pub variables: usize,
    pub taco_taco: usize,
    pub taco_tortilla: usize,
    pub tortilla_tortilla: usize,
    pub transitivity: usize,
    pub components: usize,
    /// Flat-Folder's tolerance: the shortest edge over 2^eps.
    pub eps: i32,
    /// "no limit", or the per-component limit the count was made with.
    pub limited: Option<u64>,
    /// The number of valid orders (can pass 2⁶⁴).
    pub states: u128,
    /// Per component, the orders found (the first is the forced part, 1).
    pub component_assignments: Vec<u64>,
    pub solve_sec: f64,
    pub setup_sec: f64,
}

pub fn published(dir: &Path) -> Vec<Published> {
    let text = std::fs::read_to_string(dir.join("instagram_data.csv")).expect("instagram_data.csv");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let column = |name: &str| header.iter().position(|&h| h == name).unwrap_or_else(|| panic!("column {name}"));
    let (number, title, faces, variables) = (column("number"), column("title"), column("faces"), column("variables"));
    let (tt, tto, toto, trans) = (column("taco-taco"), column("taco-tortilla"), column("tortilla-tortilla"), column("transitivity"));
    let (components, limited, states, assignments) = (column("components"), column("limited"), column("states"), column("component_assignments"));
    let (solve_sec, setup_sec, eps) = (column("solve_sec"), column("setup_sec"), column("eps"));
    lines
        .filter(|l| !l.trim().is_empty())
        .map(|line| {
            // Titles hold no commas in this file; a row splits cleanly.
            let cells: Vec<&str> = line.split(',').collect();
            let int = |k: usize| cells[k].trim().parse::<usize>().unwrap_or(0);
            Published {
                number: cells[number].to_string(),
                title: cells[title].to_string(),
                faces: int(faces),
                variables: int(variables),
                taco_taco: int(tt),
                taco_tortilla: int(tto),
                tortilla_tortilla: int(toto),
                transitivity: int(trans),
                components: int(components),
                eps: int(eps) as i32,
                limited: cells[limited].trim().parse().ok(),
                states: cells[states].trim().parse().unwrap_or(0),
                component_assignments: cells[assignments].split('|').filter_map(|x| x.parse().ok()).collect(),
                solve_sec: cells[solve_sec].trim().parse().unwrap_or(0.0),
                setup_sec: cells[setup_sec].trim().parse().unwrap_or(0.0),
            }
        })
        .collect()
}

/// The corpus's FOLD files, sorted by name.
pub fn fold_files(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir.join("examples"))
        .expect("examples/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "fold"))
        .collect();
    files.sort();
    files
}

/// The number a file's name starts with ("001_traditional_Sailboat.fold" → "001").
pub fn number_of(path: &Path) -> String {
    path.file_name().and_then(|n| n.to_str()).map(|n| n.chars().take(3).collect()).unwrap_or_default()
}

/// A FOLD crease pattern folded flat by reflection.
pub fn flat_state_of_fold(path: &Path) -> FlatState {
    read_fold(path).0
}

/// The tolerance Flat-Folder used for a pattern, as a fraction of its
/// folded state's bounding box: its shortest edge over 2^eps.
pub fn flat_folder_tolerance(path: &Path, eps: i32) -> f64 {
    let (state, shortest) = read_fold(path);
    let (lo, hi) = state.polygons.iter().flatten().fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), &p| (lo.min(p), hi.max(p)));
    shortest / 2f64.powi(eps) / (hi - lo).max_element()
}

/// The folded state and the crease pattern's shortest edge.
fn read_fold(path: &Path) -> (FlatState, f64) {
    let text = std::fs::read_to_string(path).expect("a FOLD file");
    let fold: serde_json::Value = serde_json::from_str(&text).expect("FOLD is JSON");
    let vertices: Vec<DVec2> = fold["vertices_coords"]
        .as_array()
        .expect("vertices_coords")
        .iter()
        .map(|p| DVec2::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
        .collect();
    let indices = |v: &serde_json::Value| -> Vec<usize> { v.as_array().unwrap().iter().map(|x| x.as_u64().unwrap() as usize).collect() };
    let faces: Vec<Vec<usize>> = fold["faces_vertices"].as_array().expect("faces_vertices").iter().map(indices).collect();
    let edges: Vec<[usize; 2]> = fold["edges_vertices"]
        .as_array()
        .expect("edges_vertices")
        .iter()
        .map(|e| {
            let e = indices(e);
            [e[0], e[1]]
        })
        .collect();
    let assignments: Vec<u8> = fold["edges_assignment"]
        .as_array()
        .expect("edges_assignment")
        .iter()
        .map(|a| a.as_str().and_then(|s| s.bytes().next()).unwrap_or(b'U'))
        .collect();
    let shortest = edges.iter().map(|e| vertices[e[0]].distance(vertices[e[1]])).fold(f64::INFINITY, f64::min);
    (fold_crease_pattern(&vertices, &faces, &edges, &assignments), shortest)
}

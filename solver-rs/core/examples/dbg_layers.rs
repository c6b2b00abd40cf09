#[path = "../tests/common/flat_folder_corpus.rs"]
mod corpus;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let dir = corpus::corpus_dir().unwrap();
    let path = corpus::fold_files(&dir).into_iter().find(|p| corpus::number_of(p) == args[1]).unwrap();
    let state = corpus::flat_state_of_fold(&path);
    let faces: Vec<usize> = args[2..].iter().map(|x| x.parse().unwrap()).collect();
    if faces.is_empty() {
        let problem = tsuru_core::layer_order::LayerProblem::new(&state, &Default::default());
        for &(f, g) in &problem.pairs { eprintln!("DBG pair {f} {g}"); }
    }
    for &f in &faces {
        println!("face {f} flipped {} {:?}", state.flipped[f], state.polygons[f]);
    }
    for (k, h) in state.hinges.iter().enumerate() {
        if faces.contains(&h.f) && faces.contains(&h.g) {
            println!("hinge {k} {} {} {:?} {:?} folded {} sense {}", h.f, h.g, h.a, h.b, h.folded, h.sense);
        }
    }
}

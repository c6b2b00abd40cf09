//! Regression: a flap folded onto a stack whose still faces share a vertex
//! of the fold line. The crane's step 4 folds the top of a preliminary
//! base down over its kite flaps; the line's ends (the kite creases' ends,
//! on a 2⁻²⁰ grid) lie a micrometre off the rotation's axis, so turning
//! half a turn moved them by 2.7e-6 — more than the 1e-6 by which
//! `stack_moved_faces` told moved faces from still ones. Every still face
//! holding such a vertex was taken for a moved one and shifted with the
//! flap, and the flap landed between the kite flaps instead of on them.
//! Vertices of the line now count as still (within twice the line
//! tolerance).

use glam::{DVec2, DVec3};
use tsuru_core::layers::stack_moved_faces;
use tsuru_core::model::Paper;
use tsuru_core::split::split_faces_along_segments;

#[test]
fn a_still_face_sharing_a_jittered_vertex_of_the_line_stays_under_the_flap() {
    // Four quarters; the upper half folds down onto the lower about y = 0.5.
    let mut paper = Paper::square();
    split_faces_along_segments(&mut paper, &[[DVec2::new(0.0, 0.5), DVec2::new(1.0, 0.5)]]);
    split_faces_along_segments(&mut paper, &[[DVec2::new(0.5, 0.0), DVec2::new(0.5, 0.5)]]);
    split_faces_along_segments(&mut paper, &[[DVec2::new(0.5, 0.5), DVec2::new(0.5, 1.0)]]);
    assert_eq!(paper.faces.len(), 4);
    let before = paper.pos.clone();
    for (p, cp) in paper.pos.iter_mut().zip(&paper.cp) {
        if cp.y > 0.5 + 1e-9 {
            *p = DVec3::new(p.x, 1.0 - p.y, 0.0);
        }
    }
    // The line's middle vertex, turned about an axis a hair off it.
    let middle = paper.cp.iter().position(|cp| cp.distance(DVec2::new(0.5, 0.5)) < 1e-12).unwrap();
    paper.pos[middle] += DVec3::new(0.0, 2.7e-6, 0.0);
    let rotated = paper.face_at_cp(DVec2::new(0.25, 0.75)).unwrap();
    stack_moved_faces(&mut paper, &before, rotated, |p| DVec3::new(0.0, 0.0, 1.0) + p * 0.0);
    let height = |paper: &Paper, at: [f64; 2]| {
        let f = paper.face_at_cp(DVec2::new(at[0], at[1])).unwrap();
        paper.faces[f as usize].layer * paper.face_normal(f).z.signum() as i32
    };
    for x in [0.25, 0.75] {
        assert_eq!(height(&paper, [x, 0.25]), 0, "the still quarter at x = {x} stays");
        assert_eq!(height(&paper, [x, 0.75]), 1, "the folded quarter at x = {x} lands on it");
    }
}

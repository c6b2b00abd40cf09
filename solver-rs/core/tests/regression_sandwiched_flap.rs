//! Regression: folding a model in half about a line that an inner flap is
//! hinged on. The paper airplane's corner flaps, once the edges are folded
//! to the centre, lie hinged along the centre line; folding the model in
//! half about that line left them behind (the flap prediction did not cross
//! a crease lying on the axis), so they stayed flat on the wrong side while
//! the layers around them turned over. Layers hinged on the axis on the
//! turning face's side now turn with it.

mod common;

use std::f64::consts::PI;

use common::*;
use glam::DVec3;
use tsuru_core::Sheet;

fn fold_over(sheet: &mut Sheet, at: [f64; 2], axis_point: [f64; 2], towards_viewer: bool) {
    let f = face_at(sheet, at);
    let e = crease_through(sheet, f, axis_point);
    let edge = &sheet.paper.edges[e as usize];
    let (a, b) = (sheet.paper.pos[edge.a as usize], sheet.paper.pos[edge.b as usize]);
    let press = sheet.paper.world_of_cp(f, glam::DVec2::new(at[0], at[1]));
    let left = (b - a).cross(press - a).z > 0.0;
    let angle = if left == towards_viewer { PI } else { -PI };
    let report = sheet.rotate_face(f, e, angle, 5f64.to_radians()).unwrap();
    assert!(report.settled, "{report:?}");
}

#[test]
fn inner_flaps_hinged_on_the_axis_turn_with_the_half() {
    let t = (PI / 8.0).tan();
    let mut sheet = Sheet::default();
    sheet.crease(&top_line([0.5, 0.0], [0.5, 1.0])).unwrap();
    sheet.crease(&top_line([0.5, 1.0], [0.0, 0.5])).unwrap();
    fold_over(&mut sheet, [0.02, 0.95], [0.25, 0.75], true);
    sheet.crease(&top_line([0.5, 1.0], [1.0, 0.5])).unwrap();
    fold_over(&mut sheet, [0.98, 0.95], [0.75, 0.75], true);
    sheet.crease(&top_line([0.5, 1.0], [0.5 - t, 0.0])).unwrap();
    fold_over(&mut sheet, [0.02, 0.3], [0.5 - t + 0.3 * t, 0.3], true);
    sheet.crease(&top_line([0.5, 1.0], [0.5 + t, 0.0])).unwrap();
    fold_over(&mut sheet, [0.98, 0.3], [0.5 + t - 0.3 * t, 0.3], true);
    // Fold in half, behind, about the centre line.
    fold_over(&mut sheet, [0.3, 0.1], [0.5, 0.1], false);
    check_invariants(&sheet.paper);
    assert!(sheet.max_spring_error() < 1e-9);
    for p in &sheet.paper.pos {
        assert!(p.x >= 0.5 - 1e-9, "a vertex was left on the near side: {p}");
        assert!(p.z.abs() < 1e-9);
    }
    // Every face turned over or not, none half way: all normals ±z.
    for f in 0..sheet.paper.faces.len() as u32 {
        assert!(sheet.paper.face_normal(f).abs().dot(DVec3::Z) > 1.0 - 1e-9);
    }
}

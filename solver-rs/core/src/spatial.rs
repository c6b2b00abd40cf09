//! Which faces' boxes meet a box: an R-tree (the `rstar` crate) over
//! axis-aligned boxes, so that a contact or stacking test looks at the faces
//! near a face and not at every face of the model.

use glam::DVec3;
use rstar::primitives::{GeomWithData, Rectangle};
use rstar::{RTree, AABB};

/// Boxes (lowest and highest corners), each known by its index in the list built from.
#[derive(Clone, Debug)]
pub struct BoxIndex {
    tree: RTree<GeomWithData<Rectangle<[f64; 3]>, u32>>,
}

impl BoxIndex {
    pub fn new(boxes: impl IntoIterator<Item = (DVec3, DVec3)>) -> Self {
        let items = boxes
            .into_iter()
            .enumerate()
            .map(|(k, (lo, hi))| {
                let (lo, hi) = finite(lo, hi);
                GeomWithData::new(Rectangle::from_corners(lo.to_array(), hi.to_array()), k as u32)
            })
            .collect();
        BoxIndex { tree: RTree::bulk_load(items) }
    }

    /// Adds a box known by `id` (an index may hold one id in several boxes,
    /// and boxes larger than what they stand for: a look-up finds candidates).
    pub fn insert(&mut self, lo: DVec3, hi: DVec3, id: u32) {
        let (lo, hi) = finite(lo, hi);
        self.tree.insert(GeomWithData::new(Rectangle::from_corners(lo.to_array(), hi.to_array()), id));
    }

    /// The indices of the boxes that meet the box lo–hi (touching counts), in no set order.
    pub fn meeting(&self, lo: DVec3, hi: DVec3) -> impl Iterator<Item = u32> + '_ {
        self.tree
            .locate_in_envelope_intersecting(AABB::from_corners(lo.to_array(), hi.to_array()))
            .map(|item| item.data)
    }
}

/// A box with a coordinate that is not a number stands for "anywhere": it
/// is met by every look-up (a degenerate face is then only looked at, as it
/// would be without the index).
fn finite(lo: DVec3, hi: DVec3) -> (DVec3, DVec3) {
    const FAR: f64 = 1e300;
    if lo.is_finite() && hi.is_finite() {
        (lo, hi)
    } else {
        (DVec3::splat(-FAR), DVec3::splat(FAR))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_exactly_the_boxes_that_meet() {
        let boxes: Vec<(DVec3, DVec3)> = (0..50)
            .map(|k| {
                let x = f64::from(k) * 0.1;
                (DVec3::new(x, 0.0, 0.0), DVec3::new(x + 0.15, 1.0, 0.0))
            })
            .collect();
        let index = BoxIndex::new(boxes.iter().copied());
        let (lo, hi) = (DVec3::new(1.0, 0.5, -1.0), DVec3::new(1.3, 0.6, 1.0));
        let mut found: Vec<u32> = index.meeting(lo, hi).collect();
        found.sort_unstable();
        let want: Vec<u32> = (0..50u32)
            .filter(|&k| {
                let (a, b) = boxes[k as usize];
                a.x <= hi.x && lo.x <= b.x && a.y <= hi.y && lo.y <= b.y && a.z <= hi.z && lo.z <= b.z
            })
            .collect();
        assert_eq!(found, want);
        assert_eq!(want, vec![9, 10, 11, 12, 13]);
    }

    #[test]
    fn a_box_that_is_not_a_number_is_met_everywhere() {
        let index = BoxIndex::new([(DVec3::ZERO, DVec3::ONE), (DVec3::splat(f64::NAN), DVec3::ONE)]);
        let found: Vec<u32> = index.meeting(DVec3::splat(5.0), DVec3::splat(6.0)).collect();
        assert_eq!(found, vec![1]);
    }
}

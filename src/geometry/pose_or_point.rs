//! MRPT's `CPoseOrPoint` members: distances and norms of the translation,
//! shared by [`crate::Pose3D`] and [`crate::Pose3DQuat`].
#![forbid(unsafe_code)]

use crate::Vec3;
use crate::scale::norm3;

/// A pose (or point) by its translation (MRPT `CPoseOrPoint`).
pub trait PoseOrPoint {
    /// The translation.
    fn translation(&self) -> &Vec3;

    /// ‖t − o.t‖² (MRPT `sqrDistanceTo`).
    #[inline]
    fn sqr_distance_to(&self, o: &Self) -> f64 {
        (self.translation() - o.translation()).norm_squared()
    }

    /// ‖t − o.t‖ (MRPT `distanceTo`), finite whenever representable.
    #[inline]
    fn distance_to(&self, o: &Self) -> f64 {
        norm3(&(self.translation() - o.translation()))
    }

    /// ‖t − a‖ for a point `a` (MRPT `distance3DTo`).
    #[inline]
    fn distance_3d_to(&self, a: &Vec3) -> f64 {
        norm3(&(self.translation() - a))
    }

    /// ‖t‖ (MRPT `norm`: the translation's).
    #[inline]
    fn norm(&self) -> f64 {
        norm3(self.translation())
    }
}

impl PoseOrPoint for crate::Pose3D {
    #[inline]
    fn translation(&self) -> &Vec3 {
        &self.t
    }
}

impl PoseOrPoint for crate::Pose3DQuat {
    #[inline]
    fn translation(&self) -> &Vec3 {
        &self.t
    }
}

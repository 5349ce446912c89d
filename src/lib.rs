//! rigid: SE(3) rigid-body transforms after J.L. Blanco's *A tutorial on SE(3)
//! transformation parameterizations and on-manifold optimization*, mirroring
//! MRPT 2.5.8's `CPose3D`, `CPose3DQuat` and `CQuaternion`, with a C ABI.
//!
//! Three products over one C ABI, each a folder of safe Rust on nalgebra,
//! organised by the tutorial's concepts:
//! - [`geometry`]: the SE(3) core (rotations, poses, SO(3)/SE(3), Jacobians,
//!   the manifold ⊕/⊖);
//! - [`extras`]: what MRPT offers around its poses (Gaussian poses and
//!   their propagation, interpolation, averages, text, the pinhole camera,
//!   batches);
//! - [`solver`]: on-manifold least squares (tutorial §10): the problem and
//!   its factors, pose graphs, g2o and TORO files, PnP and registration.
//!
//! Every module of the three is also at the crate root (`rigid::se3`,
//! `rigid::g2o`, …): that is the Rust API. [`ffi`] is the C ABI (rigid.h),
//! the only place with `unsafe` code besides the AVX2 kernels it calls
//! (`simd`, hidden here); matrices in the core are nalgebra (column-major)
//! types, which the C ABI converts to row-major arrays.

pub mod extras;
pub mod geometry;
pub mod solver;

pub mod ffi;
#[doc(hidden)]
pub mod simd;

// Every module at the root, whichever product it belongs to.
pub use extras::{average, batch, camera, gaussian, interpolation, spherical, text};
pub(crate) use geometry::scale;
pub use geometry::{
    jacobians, manifold, pose_or_point, pose3d, pose3d_quat, quaternion, se3, so3, tolerance, trig, ypr,
};
pub use solver::{estimation, factors, g2o, pose_graph};

pub use pose_or_point::PoseOrPoint;
pub use pose3d::Pose3D;
pub use pose3d_quat::Pose3DQuat;
pub use quaternion::Quaternion;

/// 3x3 matrix (column-major storage, as nalgebra).
pub type Mat3 = nalgebra::Matrix3<f64>;
/// 4x4 matrix.
pub type Mat4 = nalgebra::Matrix4<f64>;
/// 3-vector.
pub type Vec3 = nalgebra::Vector3<f64>;
/// 3x6 Jacobian.
pub type Mat3x6 = nalgebra::SMatrix<f64, 3, 6>;
/// 3x7 Jacobian.
pub type Mat3x7 = nalgebra::SMatrix<f64, 3, 7>;
/// 3x4 Jacobian.
pub type Mat3x4 = nalgebra::SMatrix<f64, 3, 4>;
/// 4x3 Jacobian.
pub type Mat4x3 = nalgebra::SMatrix<f64, 4, 3>;

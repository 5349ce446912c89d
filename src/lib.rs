//! rigid: SE(3) rigid-body transforms after J.L. Blanco's *A tutorial on SE(3)
//! transformation parameterizations and on-manifold optimization*, mirroring
//! MRPT 2.5.8's `CPose3D`, `CPose3DQuat` and `CQuaternion`, with a C ABI.
//!
//! The core (every module but [`ffi`] and the AVX2 kernels of [`simd`]) is
//! safe Rust on nalgebra, organised by the tutorial's concepts. Matrices in the core are nalgebra (column-major) types;
//! the C ABI converts them to row-major arrays in `src/ffi/`.

pub mod pose3d;
pub mod pose3d_quat;
pub mod pose_or_point;
pub mod quaternion;
mod scale;
pub mod se3;
pub mod so3;
pub mod spherical;
pub mod text;
pub mod tolerance;
pub mod trig;
pub mod ypr;

pub mod average;
pub mod batch;
pub mod camera;
pub mod estimation;
pub mod factors;
pub mod g2o;
pub mod gaussian;
pub mod interpolation;
pub mod jacobians;
pub mod manifold;
pub mod pose_graph;
pub mod simd;
pub mod solver;

pub mod ffi;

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

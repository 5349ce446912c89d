//! The SE(3) core (tutorial §1–10): the parameterizations of a rotation and
//! a pose (quaternion, yaw–pitch–roll, rotation matrix, rotation vector), the
//! poses MRPT calls `CPose3D` and `CPose3DQuat`, the Lie groups SO(3) and
//! SE(3) with their exponential, logarithm and Jacobians, the
//! parameterizations' Jacobians and the manifold ⊕/⊖, and the numerical
//! pieces they rest on (sine and cosine, tolerances, exact scaling). Safe
//! Rust throughout; the crate root re-exports every module.
#![forbid(unsafe_code)]

pub(crate) mod fixed;
pub mod jacobians;
pub mod manifold;
pub mod pose3d;
pub mod pose3d_quat;
pub mod pose_or_point;
pub mod quaternion;
pub(crate) mod scale;
pub mod se3;
pub mod so3;
pub mod tolerance;
pub mod trig;
pub mod ypr;

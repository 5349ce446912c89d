//! The C ABI: `#[repr(C)]` types, the status enum and every `extern "C"` export.
//! All `unsafe` code of the crate is here; each export checks and copies its
//! arguments, calls the safe core, and writes its outputs only on success.
#![allow(non_camel_case_types, clippy::missing_safety_doc)]

pub mod batch;
pub mod camera;
mod guard;
pub mod manifold;
pub mod matrix;
pub mod pdf_types;
pub mod pose3d;
pub mod pose3d_pdf;
pub mod pose3d_quat;
pub mod pose3d_quat_pdf;
pub mod quaternion;
pub mod se3;
mod simd;
pub mod so3;
pub mod status;
pub mod types;
pub mod version;

pub use camera::rigid_pinhole;
pub use status::rigid_status;
pub use types::{rigid_point3d, rigid_pose3d, rigid_pose3d_quat, rigid_quaternion};

//! What MRPT offers around its poses, on the core: Gaussian poses and
//! points with their uncertainty propagation (`CPose3DPDFGaussian`,
//! `CPose3DQuatPDFGaussian`, their information forms), interpolation
//! (`CPose3DInterpolator`, slerp), averages (`SO_average`, `SE_average`),
//! text forms, spherical coordinates, the pinhole camera (tutorial §11) and
//! batches of points and poses. Safe Rust throughout; the crate root
//! re-exports every module.
#![forbid(unsafe_code)]

pub mod average;
pub mod batch;
pub mod camera;
pub mod gaussian;
pub mod interpolation;
pub mod spherical;
pub mod text;

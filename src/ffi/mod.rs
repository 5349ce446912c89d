//! The C ABI: `#[repr(C)]` types, the status enum and every `extern "C"` export.
//! The crate's `unsafe` code is here and in the AVX2 kernels
//! (`src/simd/avx2.rs`, called only from here); each export checks and copies
//! its arguments, calls the safe core, and writes its outputs only on success.
//!
//! # Safety: the contract of every export
//! The exports are `unsafe extern "C"` functions; the caller promises, and
//! every `SAFETY:` comment in this module relies on, this contract (stated
//! once here rather than on each function):
//! 1. **Pointers.** Every pointer argument is NULL or valid for the access its
//!    documentation gives: reads of the documented count of its type for an
//!    input (`const`), writes of it for an output; any alignment (every access
//!    is `read_unaligned` / `write_unaligned`). NULL is checked before any
//!    access and is `RIGID_STATUS_NULL_ARGUMENT` (or skipped, for an optional
//!    output).
//! 2. **Aliasing.** An output may alias an input; nothing else may write the
//!    memory during the call. Every input is copied before the first output is
//!    written, so aliasing never changes a result. The batches name the
//!    overlaps they accept, and check for the others.
//! 3. **Counts.** A count `n` with its arrays means `n` elements behind each
//!    (for a strided view, the elements its stride reaches).
//! 4. **No unwinding.** Every body runs inside `guard::guard`; a panic becomes
//!    `RIGID_STATUS_PANIC` and never crosses into C.
//! 5. **Kernels.** A SIMD kernel ([`crate::simd`]) runs only through
//!    `simd::took`, which checks first that the CPU has the feature it is
//!    compiled for.
//!
//! # Values: what every export guarantees
//! - Every status but OK leaves every output untouched; OK never comes with a
//!   NaN or infinite output: a result beyond the double range (or a step to
//!   it) is `RIGID_STATUS_NOT_REPRESENTABLE`. The one exception is the point
//!   batches' pass-through of a non-finite point (or one beyond 1e150).
//! - Each export's comment lists exactly the statuses it returns:
//!   `c_tests/abi_contract.c` proves the lists of the value functions, and
//!   `c_tests/problem_test.c` those of the `rigid_problem_*` handle exports
//!   (every status each returns in the test against its list, and every
//!   listed one returned). `RIGID_STATUS_PANIC` is never listed: it is a bug.
//! - Fields that are not read: the angles of a `rigid_pose3d` whose
//!   `ypr_cached` is 0. `reserved` must be 0; a first rotation row of zeros
//!   (a zero-initialized record) is `RIGID_STATUS_NOT_A_ROTATION`.
//!
//! # Names of the Jacobian outputs
//! A Jacobian output is `out_d<y>_d<x>`: ∂y/∂x, row-major, with `f` for the
//! function's value, as MRPT names its optional outputs (`out_df_dpoint`,
//! `out_df_dpose`, `out_df_dse3`, `out_df_dx`; `out_dq_dr` is ∂q/∂(yaw,
//! pitch, roll), `out_dr_dq` its converse). An optional one may be NULL.
#![allow(non_camel_case_types)]
#![allow(
    rustdoc::broken_intra_doc_links,
    reason = "the exports' comments are rigid.h's Doxygen text, where [ω]× is math, not a link"
)]
#![allow(
    clippy::missing_safety_doc,
    reason = "the exports share one safety contract, written once in this module's documentation"
)]

pub mod average;
pub mod batch;
pub mod camera;
mod guard;
pub mod interpolation;
pub mod manifold;
pub mod matrix;
pub mod pdf_types;
pub mod pose3d;
pub mod pose3d_pdf;
pub mod pose3d_quat;
pub mod pose3d_quat_pdf;
pub mod quaternion;
pub mod se3;
pub mod so3;
pub mod solver;
pub mod spherical;
pub mod status;
pub mod text;
pub mod types;
pub mod uncertainty;
pub mod vectors;
pub mod version;

pub use camera::rigid_pinhole;
pub use status::rigid_status;
pub use types::{rigid_point3d, rigid_pose3d, rigid_pose3d_quat, rigid_quaternion};

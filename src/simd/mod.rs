//! The x86-64 AVX2 kernels of the hottest calls, chosen at run time where the
//! CPU has AVX2, and their one dispatch, [`took`]. The portable core is their
//! specification: a kernel calls the core where it can (the packed point
//! loops are the core's loops compiled for AVX2) and otherwise restates its
//! core function's operations in the same order (no FMA, no reassociation),
//! so that every result is the portable path's bit for bit, which
//! `tests/kernels.rs` checks against the portable path run explicitly.
//!
//! A kernel takes only the plain case (no NULL, norms in range, a finite
//! result) and returns whether it took the call, having written nothing when
//! it did not; the portable path then decides the status. Kernels read the C
//! records through `*const f64` at the offsets of [`layout`], so that this
//! module depends on the core only (the FFI layer asserts the offsets).

#[cfg(target_arch = "x86_64")]
mod avx2;
#[cfg(target_arch = "x86_64")]
pub use avx2::*;

/// Offsets, in doubles, into the C records the kernels read and write.
pub mod layout {
    /// `rigid_pose3d`: x, y, z at 0, the row-major rotation at `ROT`, yaw,
    /// pitch, roll at `YAW`, then the 32-bit `ypr_cached` at `FLAG` (and the
    /// reserved 32 bits): `LEN` doubles in all.
    pub const POSE3D_ROT: usize = 3;
    pub const POSE3D_YAW: usize = 12;
    pub const POSE3D_FLAG: usize = 15;
    pub const POSE3D_LEN: usize = 16;
    /// `rigid_pose3d_quat`: x, y, z at 0, qr, qx, qy, qz at `Q`.
    pub const POSE3D_QUAT_Q: usize = 3;
    /// 2⁵¹⁴, the scale of the probes of a plain record: `v·PLAIN_SCALE`
    /// overflows exactly when |v| ≥ 2⁵¹⁰.
    pub const PLAIN_SCALE: f64 = f64::from_bits((1023 + 514) << 52);
}
/// Whether this CPU runs the kernels (a cached CPUID bit). A build with
/// `RUSTFLAGS="--cfg rigid_portable"` never does: the portable path
/// everywhere, to measure what each kernel gains.
#[inline(always)]
pub fn available() -> bool {
    #[cfg(all(target_arch = "x86_64", not(rigid_portable)))]
    return std::arch::is_x86_feature_detected!("avx2");
    #[cfg(any(not(target_arch = "x86_64"), rigid_portable))]
    false
}

/// The one way a kernel runs: where the CPU has AVX2, reporting whether it
/// took the call. The C ABI calls it inside its panic guard, so a panic in a
/// kernel is `RIGID_STATUS_PANIC` like one anywhere else.
#[inline(always)]
pub fn took(kernel: impl FnOnce() -> bool) -> bool {
    available() && kernel()
}

//! Every tolerance and series switch point of the library, with where it comes from.
#![forbid(unsafe_code)]

/// A matrix is accepted as a rotation when every entry of `RᵀR − I` and `det R − 1`
/// is within this bound. It admits the drift of ~10⁶ chained double-precision
/// compositions and matrices printed with 12 significant digits, and rejects
/// scaled, sheared or reflected matrices. The matrix is then stored as given
/// (MRPT copies it too), not re-orthonormalized.
pub const ROTATION_TOLERANCE: f64 = 1e-9;

/// Below this ‖q_v‖ the quaternion logarithm uses its series
/// ω = (2/qr)(1 − ‖q_v‖²/(3qr²))·q_v (errata N1, step 4); the next term is
/// O(‖q_v‖⁴) < 1e-32 relative.
pub const QUAT_LN_SERIES_BELOW: f64 = 1e-8;

/// Below this rotation angle the quaternion exponential uses the series
/// sin(θ/2)/θ = ½ − θ²/48 + θ⁴/3840; truncation < 1e-26 relative.
pub const QUAT_EXP_SERIES_BELOW: f64 = 1e-4;

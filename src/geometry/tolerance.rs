//! Every tolerance, range and series switch point of the library, with where it
//! comes from, and the finiteness probe the inputs are checked with.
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

/// Below this θ the SO(3)/SE(3) coefficient functions A, B, C, D (and those of
/// the SE(3) Jacobian) use their series (errata N2: truncation < 1e-18 at the
/// switch; above it the closed forms lose at most ~eps relative to the term they
/// scale).
pub const SERIES_BELOW: f64 = 1e-2;

/// Below this θ the SO(3) log uses k = ½ + θ²/12 + 7θ⁴/720 for θ/(2 sin θ)
/// (errata N1 step 2: there is no cancellation, the series only guards 0/0).
pub const LOG_SERIES_BELOW: f64 = 1e-4;

/// Below this θ the coefficients C = (θ − sin θ)/θ³ and D of SO(3), and c₂, c₃
/// of the SE(3) Jacobian's Q block, use 10-term series (truncation < 1e-17
/// relative at θ = 1). Their closed forms cancel as eps/θ², eps/θ² and eps/θ⁴:
/// at θ = 1e-2 that put 1.4e-14 into the SE(3) J_l and 2e-15 into D(0.5).
pub const LONG_SERIES_BELOW: f64 = 1.0;

/// Below this θ the a-coefficient of eq. 10.11, (θ cos θ − sin θ)/(4 sin³θ),
/// uses its 11-term series: the closed form cancels as 3·eps/θ² relative
/// (7e-12 at θ = 1e-2, errata T10b), the series truncates below 2e-18 here.
pub const DLOGV_SERIES_BELOW: f64 = 0.5;

/// The YPR rate map E⁻¹ (entries ~1/cos pitch) is formed from R directly
/// while |sin pitch| = |R₃₁| is below this (cos pitch > 0.14); above it the
/// callers take the quaternion route.
pub const YPR_DIRECT_BELOW: f64 = 0.99;

/// R → YPR uses eq. 2.20/2.22 directly (atan2 of the input entries: correctly
/// rounded for the given matrix) while cos pitch = ‖(R₁₁, R₂₁)‖ is at least
/// this, and Shepperd's quaternion with the half-angle formulas (errata N3,
/// N4) below it, where yaw and roll are ill-conditioned and only the rotation
/// they make is determined.
pub const YPR_LOCK_COS: f64 = 1e-3;

/// `|1 − ‖q‖²|` below which a quaternion is unit to rounding (2⁻⁵⁰): SLERP
/// takes it as stored, where the angle between two quaternions needs both
/// unit (the result then moves by under that, relative).
pub const UNIT_TO_ROUNDING: f64 = 8.881_784_197_001_252e-16;

/// `|1 − ‖q‖²|` below which `1/‖q‖²` is taken as `2 − ‖q‖²` (2⁻²⁸; the
/// neglected term is under 2⁻⁵⁶) and `1/‖q‖` as `1 + e/2 + 3e²/8` (neglected
/// under 2⁻⁸⁵), e = 1 − ‖q‖².
pub const NEWTON_UNIT_BAND: f64 = 3.725_290_298_461_914e-9;

/// Relative tolerance of a covariance or information matrix: symmetric within
/// this times its largest diagonal entry, and no eigenvalue below minus that.
pub const COVARIANCE_TOLERANCE: f64 = 1e-9;

/// The same tolerance for the information matrix of a least-squares factor
/// (`rigid::solver`, the g2o and TORO readers).
pub const INFORMATION_TOLERANCE: f64 = 1e-12;

/// A matrix to invert is singular when a Cholesky pivot falls below this times
/// its diagonal entry (cond ≳ 1e12: the inverse would have no correct digit
/// left after the rounding of a rank-deficient matrix).
pub const SINGULAR_PIVOT_RATIO: f64 = 1e-12;

/// The squared norms ‖q‖² a quaternion is used at as stored: inside this range
/// every component is finite, q is not zero and no product of two components
/// overflows or underflows to zero. Outside it (and outside the unit band) the
/// C ABI rescales q by a power of two, which leaves the rotation unchanged.
pub const QUAT_NORM_SQR_RANGE: std::ops::RangeInclusive<f64> = 1e-300..=1e300;

/// The largest component magnitude a quaternion is used at without rescaling
/// when its ‖q‖² is outside [`QUAT_NORM_SQR_RANGE`].
pub const QUAT_COMPONENT_RANGE: std::ops::RangeInclusive<f64> = 1e-150..=1e150;

/// The largest ‖ω‖ of a rotation vector (and of the ω part of an se(3)
/// vector) any function accepts; beyond it `INVALID_ARGUMENT`. ω·ω and the
/// products of the Jacobians stay in the double range up to here, and the angle
/// carries no digit of a rotation long before (ulp(1e17) > 2π).
pub const ROTATION_VECTOR_NORM_MAX: f64 = 1e150;

/// A singular point of a function of θ (J⁻¹ at θ = 2πk, ∂log/∂R at θ = π) is
/// rejected with `INVALID_ARGUMENT` within this relative distance: there the
/// result's condition number exceeds 1e8, so half its digits or fewer are
/// determined by the input's rounding, and its entries exceed ~1e8.
pub const SINGULAR_BAND: f64 = 1e-8;

/// The finiteness probe `v − v`: +0 exactly for finite `v`, NaN for NaN and
/// ±∞. Summed or ORed over many values it tests them all with one branch and
/// vectorizes, which `is_finite` per value does not.
#[inline(always)]
#[allow(clippy::eq_op, reason = "v − v is the probe: +0 for finite v, NaN otherwise")]
pub fn nan_probe(v: f64) -> f64 {
    v - v
}

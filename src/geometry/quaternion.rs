//! Unit quaternions `(qr, qx, qy, qz)`, Hamilton product, scalar first
//! (tutorial §1.2, §2; MRPT `mrpt::math::CQuaternion`).
//!
//! Every function that maps a quaternion to a rotation treats `q` as the
//! rotation of `q/‖q‖`: an unnormalized input is not an error (MRPT instead
//! assumes ‖q‖ = 1 and returns a scaled, non-rotation result).
#![forbid(unsafe_code)]

use crate::scale::{exponent, times_pow2};
use crate::tolerance::{NEWTON_UNIT_BAND, QUAT_EXP_SERIES_BELOW, QUAT_LN_SERIES_BELOW, QUAT_NORM_SQR_RANGE};
use crate::{Mat3, Mat3x4, Mat4, Mat4x3, Vec3};
use std::f64::consts::{FRAC_PI_2, PI};

/// A quaternion `qr + qx i + qy j + qz k`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quaternion {
    pub r: f64,
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

/// Whether `n2 = ‖q‖²` is within the unit band [`NEWTON_UNIT_BAND`], where
/// the rotation formulas take q as stored (Newton's 1/‖q‖², no rescaling):
/// every stored unit quaternion. False for NaN and ∞.
#[inline(always)]
pub(crate) fn in_unit_band(n2: f64) -> bool {
    (1.0 - n2).abs() < NEWTON_UNIT_BAND
}

/// [`Quaternion::inv_norm_sqr`] as a function of `n2 = ‖q‖²` (the SIMD
/// kernels compute the squared norm in lanes).
#[inline(always)]
pub fn inv_of_norm_sqr(n2: f64) -> f64 {
    let e = 1.0 - n2;
    if e.abs() < NEWTON_UNIT_BAND { 1.0 + e } else { 1.0 / n2 }
}

/// [`Quaternion::inv_norm`] as a function of `n2 = ‖q‖²`: `None` unless `n2`
/// is a normal double (zero, subnormal, ∞ and NaN have lost the norm's digits).
#[inline(always)]
pub fn inv_sqrt_of_norm_sqr(n2: f64) -> Option<f64> {
    let e = 1.0 - n2;
    if e.abs() < NEWTON_UNIT_BAND {
        return Some(1.0 + e * (0.5 + 0.375 * e));
    }
    norm_sqr_is_normal(n2).then(|| 1.0 / n2.sqrt())
}

/// Whether a squared norm kept its digits: neither zero, subnormal, ∞ nor NaN.
#[inline(always)]
fn norm_sqr_is_normal(n2: f64) -> bool {
    (f64::MIN_POSITIVE..=f64::MAX).contains(&n2)
}

impl Quaternion {
    pub const IDENTITY: Quaternion = Quaternion { r: 1.0, x: 0.0, y: 0.0, z: 0.0 };

    pub const fn new(r: f64, x: f64, y: f64, z: f64) -> Self {
        Quaternion { r, x, y, z }
    }

    #[inline]
    pub fn to_array(&self) -> [f64; 4] {
        [self.r, self.x, self.y, self.z]
    }

    #[inline]
    pub fn from_array(a: [f64; 4]) -> Self {
        Quaternion::new(a[0], a[1], a[2], a[3])
    }

    #[inline]
    pub fn norm_sqr(&self) -> f64 {
        self.r * self.r + self.x * self.x + self.y * self.y + self.z * self.z
    }

    /// `1/‖q‖²`. Within 2⁻²⁸ of unit norm it is one Newton step `2 − ‖q‖²`
    /// (error (1 − ‖q‖²)² ≤ 2⁻⁵⁶, under half an ulp), which spares the division
    /// on the unit quaternions rigid stores; else the division.
    #[inline(always)]
    pub fn inv_norm_sqr(&self) -> f64 {
        inv_of_norm_sqr(self.norm_sqr())
    }

    #[inline]
    pub fn norm(&self) -> f64 {
        self.norm_sqr().sqrt()
    }

    #[inline]
    pub fn is_finite(&self) -> bool {
        self.to_array().iter().all(|v| v.is_finite())
    }

    pub(crate) fn scaled(&self, s: f64) -> Self {
        Quaternion::new(self.r * s, self.x * s, self.y * s, self.z * s)
    }

    /// `q` times the power of two that brings its largest component into
    /// [1, 2): the same rotation, exactly (components more than 2¹⁰⁷⁴ below
    /// the largest may round to subnormals or zero, far below its rounding),
    /// with a normal ‖q‖². `None` for zero or a non-finite component.
    #[inline(always)]
    pub fn rescaled(&self) -> Option<Self> {
        Some(self.times_pow2(-rescale_exponent(self.r, self.x, self.y, self.z)?))
    }

    /// Each component times 2^k (|k| ≤ 2044), exact as [`Self::rescaled`] says.
    #[inline(always)]
    pub(crate) fn times_pow2(&self, k: i32) -> Self {
        Quaternion::from_array(self.to_array().map(|v| times_pow2(v, k)))
    }

    /// `q` as stored where ‖q‖² is in [`QUAT_NORM_SQR_RANGE`], else
    /// [`Self::rescaled`]: the same rotation, usable by every formula here.
    #[inline]
    pub fn in_range(&self) -> Option<Self> {
        if QUAT_NORM_SQR_RANGE.contains(&self.norm_sqr()) { Some(*self) } else { self.rescaled() }
    }

    /// [`Self::rescaled`] and the exponent `k` with `q = rescaled · 2^k`.
    fn rescaled_parts(&self) -> Option<(Self, i32)> {
        let e = rescale_exponent(self.r, self.x, self.y, self.z)?;
        Some((self.times_pow2(-e), e))
    }

    /// `q/‖q‖`, keeping the sign; `None` for zero or a non-finite component.
    /// Every non-zero finite `q` is normalized, whatever its magnitude.
    #[inline(always)]
    pub fn unit(&self) -> Option<Self> {
        let n2 = self.norm_sqr();
        if norm_sqr_is_normal(n2) {
            return Some(self.scaled(1.0 / n2.sqrt()));
        }
        let q = self.rescaled()?;
        Some(q.scaled(1.0 / q.norm()))
    }

    /// MRPT `CQuaternion::normalize`: `q/‖q‖` with `qr ≥ 0` (tutorial eq. 1.6),
    /// for every non-zero finite `q`; `None` for zero or a non-finite component.
    #[inline(always)]
    pub fn normalize(&self) -> Option<Self> {
        match self.inv_norm() {
            Some(k) => Some(self.normalized_by(k)),
            None => {
                let q = self.rescaled()?;
                Some(q.normalized_by(q.inv_norm()?))
            }
        }
    }

    /// `q·(±k)` with the sign of `qr·k` (k = [`Self::inv_norm`]: [`Self::normalize`]).
    #[inline(always)]
    pub(crate) fn normalized_by(&self, k: f64) -> Self {
        // The sign folded into the scale by its bit, without a branch: the sign
        // of a product's qr is a coin toss, which a branch mispredicts.
        let flip = u64::from(self.r * k < 0.0) << 63;
        self.scaled(f64::from_bits(k.to_bits() ^ flip))
    }

    /// `1/‖q‖`, `None` for zero or non-finite. Within 2⁻²⁸ of unit norm it is
    /// `1 + e/2 + 3e²/8`, e = 1 − ‖q‖² (exact there): the neglected 5e³/16 is
    /// under 2⁻⁸⁵, so this is within half an ulp plus 2⁻⁷⁹, closer than
    /// `1/√‖q‖²` with its two roundings, and it spares the square root and
    /// the division on the products of unit quaternions.
    #[inline(always)]
    pub fn inv_norm(&self) -> Option<f64> {
        inv_sqrt_of_norm_sqr(self.norm_sqr())
    }

    /// MRPT `CQuaternion::conj`: `(qr, −qx, −qy, −qz)`.
    #[inline]
    pub fn conj(&self) -> Self {
        Quaternion::new(self.r, -self.x, -self.y, -self.z)
    }

    /// Raw Hamilton product `a ⊗ b`, not normalized.
    #[inline]
    pub fn hamilton(a: &Self, b: &Self) -> Self {
        Quaternion::new(
            a.r * b.r - a.x * b.x - a.y * b.y - a.z * b.z,
            a.r * b.x + a.x * b.r + a.y * b.z - a.z * b.y,
            a.r * b.y - a.x * b.z + a.y * b.r + a.z * b.x,
            a.r * b.z + a.x * b.y - a.y * b.x + a.z * b.r,
        )
    }

    /// The Jacobians of the raw product `a ⊗ b`: `(∂/∂a, ∂/∂b) = (Q_R(b), Q_L(a))`
    /// (tutorial eq. 5.6–5.7; the 4x4 blocks of MRPT's
    /// `CPose3DQuatPDF::jacobiansPoseComposition` before `J_norm`).
    #[inline]
    pub fn hamilton_jacobians(a: &Self, b: &Self) -> (Mat4, Mat4) {
        let d_da = Mat4::new(
            b.r, -b.x, -b.y, -b.z, //
            b.x, b.r, b.z, -b.y, //
            b.y, -b.z, b.r, b.x, //
            b.z, b.y, -b.x, b.r,
        );
        let d_db = Mat4::new(
            a.r, -a.x, -a.y, -a.z, //
            a.x, a.r, -a.z, a.y, //
            a.y, a.z, a.r, -a.x, //
            a.z, -a.y, a.x, a.r,
        );
        (d_da, d_db)
    }

    /// MRPT `CQuaternion::crossProduct`: `normalize(a ⊗ b)`, so `qr ≥ 0`
    /// (tutorial eq. 5.5, quaternion rows). `None` if the product is zero.
    #[inline]
    pub fn cross_product(a: &Self, b: &Self) -> Option<Self> {
        Self::hamilton(a, b).normalize()
    }

    /// Normalization Jacobian `∂(q/‖q‖)/∂q = (‖q‖² I − q qᵀ)/‖q‖³` (tutorial eq. 1.7;
    /// MRPT `CQuaternion::normalizationJacobian`). At ‖q‖ = 1 it is `I − qqᵀ`, not `I`.
    #[inline]
    pub fn normalization_jacobian(&self) -> Mat4 {
        let q = nalgebra::Vector4::from(self.to_array());
        let n2 = self.norm_sqr();
        (Mat4::identity() * n2 - q * q.transpose()) / (n2 * n2.sqrt())
    }

    /// [`Self::normalization_jacobian`] for every non-zero finite `q`: where
    /// ‖q‖³ leaves the double range, `(I − nnᵀ)/‖q‖` with `n = q/‖q‖`, through
    /// the exact rescaling. `None` for zero or a non-finite component; entries
    /// beyond the double range (‖q‖ below ~1e-308) are ∞.
    #[inline]
    pub fn normalization_jacobian_any(&self) -> Option<Mat4> {
        self.normalization_jacobian_direct()
            .or_else(|| Self::normalization_jacobian_cold(self.r, self.x, self.y, self.z))
    }

    /// [`Self::normalization_jacobian`] where ‖q‖² ∈ [1e-200, 1e200] (so ‖q‖³
    /// is in [1e-300, 1e300] and every component finite), else `None`.
    #[inline(always)]
    pub(crate) fn normalization_jacobian_direct(&self) -> Option<Mat4> {
        (1e-200..=1e200).contains(&self.norm_sqr()).then(|| self.normalization_jacobian())
    }

    /// [`Self::normalization_jacobian_any`] outside ‖q‖² ∈ [1e-200, 1e200].
    #[cold]
    #[inline(never)]
    fn normalization_jacobian_cold(r: f64, x: f64, y: f64, z: f64) -> Option<Mat4> {
        let (q, k) = Quaternion::new(r, x, y, z).rescaled_parts()?;
        let n = nalgebra::Vector4::from(q.unit()?.to_array());
        Some((Mat4::identity() - n * n.transpose()).map(|v| times_pow2(v / q.norm(), -k)))
    }

    /// `2/‖q‖²`, the scale of the rotation formulas: within the unit band
    /// Newton's `2(2 − ‖q‖²)`, else the division by ‖q‖² summed with its
    /// rounding errors (fused multiply-adds; ≤ 1 ulp), since a rounded
    /// ‖q‖² put up to ~12 ulp into an unnormalized q's rotation (measured).
    #[inline(always)]
    fn rotation_scale(&self) -> f64 {
        let n2 = self.norm_sqr();
        let e = 1.0 - n2;
        if e.abs() < NEWTON_UNIT_BAND {
            2.0 * (1.0 + e)
        } else {
            2.0 / accurate_norm_sqr(self.r, self.x, self.y, self.z)
        }
    }

    /// Rotation matrix of `q/‖q‖` (tutorial eq. 2.19 as corrected, errata: entry
    /// (1,1) is `qr²+qx²−qy²−qz²`; MRPT `CQuaternion::rotationMatrix`).
    #[inline]
    pub fn rotation_matrix(&self) -> Mat3 {
        let (r, x, y, z) = (self.r, self.x, self.y, self.z);
        let e = 1.0 - self.norm_sqr();
        if e.abs() >= NEWTON_UNIT_BAND {
            return rotation_matrix_cold(r, x, y, z);
        }
        let s = 2.0 * (1.0 + e);
        Mat3::new(
            1.0 - s * (y * y + z * z),
            s * (x * y - r * z),
            s * (x * z + r * y),
            s * (x * y + r * z),
            1.0 - s * (x * x + z * z),
            s * (y * z - r * x),
            s * (x * z - r * y),
            s * (y * z + r * x),
            1.0 - s * (x * x + y * y),
        )
    }

    /// MRPT `CQuaternion::rotatePoint`: `q p q*` for `q/‖q‖`.
    #[inline]
    pub fn rotate_point(&self, p: &Vec3) -> Vec3 {
        self.rotate_scaled(p, 1.0)
    }

    /// `R(q/‖q‖)·p` or, with `sign` = −1, `R(q/‖q‖)ᵀ·p` without forming R:
    /// `p + (2/‖q‖²)(±r·(u×p) + u×(u×p))`, u = (x, y, z) (tutorial eq. 2.19 as
    /// corrected, expanded; one division, no square root).
    #[inline(always)]
    fn rotate_scaled(&self, p: &Vec3, sign: f64) -> Vec3 {
        let u = Vec3::new(self.x, self.y, self.z);
        let c = u.cross(p);
        p + (c * (sign * self.r) + u.cross(&c)) * self.rotation_scale()
    }

    /// MRPT `CQuaternion::inverseRotatePoint`: `q* p q` for `q/‖q‖`.
    #[inline]
    pub fn inverse_rotate_point(&self, p: &Vec3) -> Vec3 {
        self.rotate_scaled(p, -1.0)
    }

    /// Matrix → quaternion by Shepperd's method, pivoting on the largest of
    /// `tr R, R11, R22, R33`; returns `qr ≥ 0`, unit (errata N4; the tutorial's
    /// §2.6 route through YPR loses accuracy at gimbal lock).
    #[inline]
    pub fn from_rotation_matrix(m: &Mat3) -> Self {
        let tr = m[(0, 0)] + m[(1, 1)] + m[(2, 2)];
        let q = if tr >= m[(0, 0)] && tr >= m[(1, 1)] && tr >= m[(2, 2)] {
            let s = 2.0 * (1.0 + tr).sqrt();
            Quaternion::new(
                0.25 * s,
                (m[(2, 1)] - m[(1, 2)]) / s,
                (m[(0, 2)] - m[(2, 0)]) / s,
                (m[(1, 0)] - m[(0, 1)]) / s,
            )
        } else if m[(0, 0)] >= m[(1, 1)] && m[(0, 0)] >= m[(2, 2)] {
            let s = 2.0 * (1.0 + m[(0, 0)] - m[(1, 1)] - m[(2, 2)]).sqrt();
            Quaternion::new(
                (m[(2, 1)] - m[(1, 2)]) / s,
                0.25 * s,
                (m[(0, 1)] + m[(1, 0)]) / s,
                (m[(0, 2)] + m[(2, 0)]) / s,
            )
        } else if m[(1, 1)] >= m[(2, 2)] {
            let s = 2.0 * (1.0 + m[(1, 1)] - m[(0, 0)] - m[(2, 2)]).sqrt();
            Quaternion::new(
                (m[(0, 2)] - m[(2, 0)]) / s,
                (m[(0, 1)] + m[(1, 0)]) / s,
                0.25 * s,
                (m[(1, 2)] + m[(2, 1)]) / s,
            )
        } else {
            let s = 2.0 * (1.0 + m[(2, 2)] - m[(0, 0)] - m[(1, 1)]).sqrt();
            Quaternion::new(
                (m[(1, 0)] - m[(0, 1)]) / s,
                (m[(0, 2)] + m[(2, 0)]) / s,
                (m[(1, 2)] + m[(2, 1)]) / s,
                0.25 * s,
            )
        };
        // A finite rotation gives ‖q‖ ≈ 1, never 0.
        q.normalize().unwrap_or(Quaternion::IDENTITY)
    }

    /// YPR → quaternion by half angles (tutorial eq. 2.3–2.6; MRPT
    /// `TPose3D::getAsQuaternion`). No sign normalization: `qr` may be negative,
    /// as in MRPT. Optionally the 4x3 Jacobian `∂q/∂(yaw, pitch, roll)` (eq. 2.8).
    #[inline]
    pub fn from_ypr(yaw: f64, pitch: f64, roll: f64, dq_dypr: Option<&mut Mat4x3>) -> Self {
        let (s, c) = crate::trig::sin_cos_n([0.5 * yaw, 0.5 * pitch, 0.5 * roll]);
        Self::from_half_angles(s, c, dq_dypr)
    }

    /// [`Self::from_ypr`] of two triples of angles, their six sines and
    /// cosines in one [`crate::trig::sin_cos_n`].
    #[inline(always)]
    pub fn from_ypr_pair(a: [f64; 3], b: [f64; 3]) -> (Self, Self) {
        let (s, c) = crate::trig::sin_cos_n([a[0], a[1], a[2], b[0], b[1], b[2]].map(|v| 0.5 * v));
        (
            Self::from_half_angles([s[0], s[1], s[2]], [c[0], c[1], c[2]], None),
            Self::from_half_angles([s[3], s[4], s[5]], [c[3], c[4], c[5]], None),
        )
    }

    /// Eq. 2.3–2.6 (and 2.8) from the sines and cosines of the half angles.
    #[inline(always)]
    fn from_half_angles(s: [f64; 3], c: [f64; 3], dq_dypr: Option<&mut Mat4x3>) -> Self {
        let ([sy, sp, sr], [cy, cp, cr]) = (s, c);
        let (ccc, ccs, csc, css) = (cr * cp * cy, cr * cp * sy, cr * sp * cy, cr * sp * sy);
        let (scc, scs, ssc, sss) = (sr * cp * cy, sr * cp * sy, sr * sp * cy, sr * sp * sy);
        if let Some(j) = dq_dypr {
            *j = 0.5
                * Mat4x3::new(
                    ssc - ccs,
                    scs - csc,
                    css - scc, //
                    -csc - scs,
                    -ccs - ssc,
                    ccc + sss, //
                    scc - css,
                    ccc - sss,
                    ccs - ssc, //
                    ccc + sss,
                    -css - scc,
                    -csc - scs,
                );
        }
        Quaternion::new(ccc + sss, scc - css, csc + scs, ccs - ssc)
    }

    /// Quaternion → (yaw, pitch, roll), accurate to a few ulp of the largest
    /// angle everywhere, gimbal lock included (errata N3), for 1e-150 ≤ ‖q‖ ≤
    /// 1e150 (the C ABI rescales into it). Angles in (−π, π], pitch in
    /// [−π/2, π/2]. At the exact lock `roll = 0` (tutorial eq. 2.10).
    ///
    /// While |sin pitch| < ½: pitch = asin(2(qr·qy − qx·qz)/‖q‖²) (eq. 2.9;
    /// asin's condition number is at most 1.1 there), yaw and roll by eq.
    /// 2.9's atan2 of R's entries times ‖q‖² (relative accuracy for small
    /// angles, either sign of q). Nearer the lock pitch = atan2(2(qr·qy −
    /// qx·qz), a·b) with a·b = ‖q‖² cos(pitch) from the half-angle norms (no
    /// cancellation anywhere), yaw and roll by the half-angle atan2s, whose
    /// sum and difference are wrapped without rounding 2π.
    #[inline]
    pub fn rpy(&self) -> [f64; 3] {
        self.rpy_parts().0
    }

    /// (yaw, pitch, roll) and `b = √(1−sin χ)`, `a = √(1+sin χ)` (times ‖q‖).
    fn rpy_parts(&self) -> ([f64; 3], f64, f64) {
        let (r, x, y, z) = (self.r, self.x, self.y, self.z);
        // √(u² + v²) rather than libm's slower hypot: the components are
        // O(‖q‖) and the C ABI rescales ‖q‖ into [1e-150, 1e150], so nothing
        // overflows or underflows.
        let (u, v) = (r + y, x - z);
        let a = (u * u + v * v).sqrt();
        let (u, v) = (r - y, x + z);
        let b = (u * u + v * v).sqrt();
        // −R₃₁·‖q‖² and cos(pitch)·‖q‖² = a·b.
        let s = 2.0 * (r * y - x * z);
        let n2 = (r * r + x * x) + (y * y + z * z);
        if s.abs() < 0.5 * n2 {
            let (r11, r21) = ((r * r + x * x) - (y * y + z * z), 2.0 * (x * y + r * z));
            let (r32, r33) = (2.0 * (y * z + r * x), (r * r + z * z) - (x * x + y * y));
            return ([crate::trig::atan2(r21, r11), (s / n2).asin(), crate::trig::atan2(r32, r33)], a, b);
        }
        let pitch = crate::trig::atan2(s, a * b);
        let h_minus = crate::trig::atan2(z - x, r + y);
        let h_plus = crate::trig::atan2(z + x, r - y);
        let ypr = if b == 0.0 {
            [wrapped_sum(h_minus, h_minus), FRAC_PI_2, 0.0]
        } else if a == 0.0 {
            [wrapped_sum(h_plus, h_plus), -FRAC_PI_2, 0.0]
        } else {
            [wrapped_sum(h_plus, h_minus), pitch, wrapped_sum(h_plus, -h_minus)]
        };
        (ypr, a, b)
    }

    /// MRPT `CQuaternion::rpy_and_jacobian`: (yaw, pitch, roll) as [`Self::rpy`] and
    /// the 3x4 Jacobian, rows (yaw, pitch, roll), columns (qr, qx, qy, qz), of
    /// the tutorial's formulas (eq. 2.9–2.10, errata 2.13) at `n = q/‖q‖`, as MRPT
    /// returns it for a unit `q`. Multiply by [`Self::normalization_jacobian`] for
    /// the derivative with respect to a raw `q`. At the exact lock the rows are
    /// `(±2qx, ∓2qr, 0, 0)/(qr²+qx²)`, 0, 0 (errata 2.13; MRPT #1290). Near the lock
    /// the entries grow as 1/cos(pitch), which is inherent.
    #[inline]
    pub fn rpy_and_jacobian(&self) -> Option<([f64; 3], Mat3x4)> {
        // The angles and the ratios below from q as given (scale-invariant:
        // normalizing first would round the components the atan2s difference);
        // the polynomial rows from q/‖q‖.
        let (ypr, a, b) = self.rpy_parts();
        let (qr, qx, qy, qz) = (self.r, self.x, self.y, self.z);
        let n = self.unit()?;
        let (r, x, y, z) = (n.r, n.x, n.y, n.z);
        let mut j = Mat3x4::zeros();
        if b == 0.0 || a == 0.0 {
            let s = if b == 0.0 { 1.0 } else { -1.0 };
            let d = r * r + x * x;
            j[(0, 0)] = s * 2.0 * x / d;
            j[(0, 1)] = -s * 2.0 * r / d;
        } else {
            // cos(pitch) = 2ab/(a² + b²) (= a·b at ‖q‖ = 1): no cancellation, unlike
            // √(1−4Δ²), and exact whatever rounding left in ‖n‖.
            let cp = 2.0 * a * b / (a * a + b * b);
            // yaw = h₊ + h₋ and roll = h₊ − h₋ with the half-angle atan2s of
            // `rpy_parts`, whose cos/sin are their arguments over a and b: the
            // sines and cosines of yaw and roll without trigonometry.
            let (cm, sm) = ((qr + qy) / a, (qz - qx) / a);
            let (cpl, spl) = ((qr - qy) / b, (qz + qx) / b);
            let (cyaw, syaw) = (cpl * cm - spl * sm, spl * cm + cpl * sm);
            let (croll, sroll) = (cpl * cm + spl * sm, spl * cm - cpl * sm);
            let dn1 = [2.0 * z, 2.0 * y, 2.0 * x, 2.0 * r];
            let dd1 = [0.0, 0.0, -4.0 * y, -4.0 * z];
            let dpitch = [2.0 * y, -2.0 * z, 2.0 * r, -2.0 * x];
            let dn3 = [2.0 * x, 2.0 * r, 2.0 * z, 2.0 * y];
            let dd3 = [0.0, -4.0 * x, -4.0 * y, 0.0];
            for c in 0..4 {
                j[(0, c)] = (cyaw * dn1[c] - syaw * dd1[c]) / cp;
                j[(1, c)] = dpitch[c] / cp;
                j[(2, c)] = (croll * dn3[c] - sroll * dd3[c]) / cp;
            }
        }
        Some((ypr, j))
    }

    /// MRPT `CQuaternion::ln`: the rotation vector θ·u of `q/‖q‖` (twice the
    /// quaternion logarithm), θ = 2·atan2(‖q_v‖, qr) ∈ [0, 2π] (errata N1 step 4;
    /// MRPT uses acos, which loses digits near the identity).
    #[inline]
    pub fn ln(&self) -> Vec3 {
        let v = Vec3::new(self.x, self.y, self.z);
        let nv = v.norm();
        if nv < QUAT_LN_SERIES_BELOW * self.r.abs() && self.r > 0.0 {
            let t = nv / self.r;
            return v * ((2.0 / self.r) * (1.0 - t * t / 3.0));
        }
        if nv == 0.0 {
            return Vec3::zeros();
        }
        v * (2.0 * crate::trig::atan2(nv, self.r) / nv)
    }

    /// MRPT `CQuaternion::exp` / `fromRodriguesVector`: the unit quaternion
    /// `(cos(θ/2), sin(θ/2)/θ · ω)` of the rotation vector ω, θ = ‖ω‖.
    #[inline(always)]
    pub fn exp(w: &Vec3) -> Self {
        let th = w.norm();
        let (sh, ch) = crate::trig::sin_cos(0.5 * th);
        let k = if th < QUAT_EXP_SERIES_BELOW {
            let t2 = th * th;
            0.5 - t2 / 48.0 + t2 * t2 / 3840.0
        } else {
            sh / th
        };
        Quaternion::new(ch, k * w.x, k * w.y, k * w.z)
    }

    /// `∂(R_h(q)·l)/∂q` (3x4) of the homogeneous quadratic form of tutorial
    /// eq. 3.6, i.e. the polynomial matrix of eq. 3.9 before `J_norm`.
    #[inline]
    pub(crate) fn rotate_point_polynomial_jacobian(&self, l: &Vec3) -> Mat3x4 {
        let (r, x, y, z) = (self.r, self.x, self.y, self.z);
        let (lx, ly, lz) = (l.x, l.y, l.z);
        2.0 * Mat3x4::new(
            r * lx - z * ly + y * lz,
            x * lx + y * ly + z * lz,
            -y * lx + x * ly + r * lz,
            -z * lx - r * ly + x * lz,
            z * lx + r * ly - x * lz,
            y * lx - x * ly - r * lz,
            x * lx + y * ly + z * lz,
            r * lx - z * ly + y * lz,
            -y * lx + x * ly + r * lz,
            z * lx + r * ly - x * lz,
            -r * lx + z * ly - y * lz,
            x * lx + y * ly + z * lz,
        )
    }

    /// `∂(R(q/‖q‖)·l)/∂q` (3x4): eq. 3.9 = polynomial matrix × `J_norm`.
    /// Uses `P(n)·n = 2R(n)l` (Euler, degree 2) to apply `J_norm = (I − nnᵀ)/‖q‖`.
    #[inline]
    pub fn rotate_point_jacobian(&self, l: &Vec3) -> Option<Mat3x4> {
        self.rotate_point_jacobian_at(l, &self.rotate_point(l))
    }

    /// [`Self::rotate_point_jacobian`] given `rl = R(q/‖q‖)·l` already computed.
    #[inline]
    pub(crate) fn rotate_point_jacobian_at(&self, l: &Vec3, rl: &Vec3) -> Option<Mat3x4> {
        let norm = self.norm();
        if !(norm > 0.0 && norm.is_finite()) {
            return None;
        }
        let inv = 1.0 / norm;
        let n = self.scaled(inv);
        let p = n.rotate_point_polynomial_jacobian(l);
        let nrow = nalgebra::RowVector4::from(n.to_array());
        Some((p - 2.0 * rl * nrow) * inv)
    }

    /// `∂(R(q/‖q‖)ᵀ·d)/∂q` (3x4): tutorial eq. 4.5 as corrected (errata 4.5).
    #[inline]
    pub fn inverse_rotate_point_jacobian(&self, d: &Vec3) -> Option<Mat3x4> {
        let mut j = self.conj().rotate_point_jacobian(d)?;
        for c in 1..4 {
            j.column_mut(c).neg_mut();
        }
        Some(j)
    }
}

/// `a + b` for a, b in [−π, π], wrapped to (−π, π]: beyond ±π as
/// (a ∓ π) + (b ∓ π) with π in two parts, so that no rounded 2π is
/// subtracted (the subtractions of π_hi from angles near ±π are exact).
#[inline]
fn wrapped_sum(a: f64, b: f64) -> f64 {
    const PI_LO: f64 = 1.2246467991473532e-16;
    let s = a + b;
    if s > PI {
        ((a - PI) - PI_LO) + ((b - PI) - PI_LO)
    } else if s <= -PI {
        ((a + PI) + PI_LO) + ((b + PI) + PI_LO)
    } else {
        s
    }
}

/// ‖q‖² to within about half an ulp: the squares' rounding errors (by FMA) and
/// the sum's (Neumaier) added back. The components as scalars: a cold call
/// that took the quaternion by reference would keep the hot path's q in memory.
#[cold]
#[inline(never)]
fn accurate_norm_sqr(r: f64, x: f64, y: f64, z: f64) -> f64 {
    let (mut s, mut c) = (0.0f64, 0.0f64);
    for v in [r, x, y, z] {
        let p = v * v;
        c += v.mul_add(v, -p);
        let t = s + p;
        c += if s.abs() >= p { (s - t) + p } else { (p - t) + s };
        s = t;
    }
    s + c
}

/// [`Quaternion::rotation_matrix`] of a q outside the unit band: the scale
/// 2/‖q‖² from the compensated ‖q‖², and the diagonal in the homogeneous form
/// (qr² + qx² − qy² − qz²)/‖q‖² of the corrected eq. 2.19, since 1 − s(qy² + qz²)
/// with a rounded s lost up to 5 ulp of an entry near −1 (measured).
#[cold]
#[inline(never)]
fn rotation_matrix_cold(r: f64, x: f64, y: f64, z: f64) -> Mat3 {
    let h = 1.0 / accurate_norm_sqr(r, x, y, z);
    let s = 2.0 * h;
    let (rr, xx, yy, zz) = (r * r, x * x, y * y, z * z);
    Mat3::new(
        h * ((rr + xx) - (yy + zz)),
        s * (x * y - r * z),
        s * (x * z + r * y),
        s * (x * y + r * z),
        h * ((rr + yy) - (xx + zz)),
        s * (y * z - r * x),
        s * (x * z - r * y),
        s * (y * z + r * x),
        h * ((rr + zz) - (xx + yy)),
    )
}

/// The exponent e of the largest component (2^e ≤ m < 2^(e+1)), by which
/// [`Quaternion::rescaled`] divides; `None` for zero or a non-finite
/// component. Off the hot path, and given the components as scalars: a cold
/// call that took or returned the quaternion would keep the caller's q in
/// memory on the hot path too.
#[cold]
#[inline(never)]
pub(crate) fn rescale_exponent(r: f64, x: f64, y: f64, z: f64) -> Option<i32> {
    let m = [r, x, y, z].iter().fold(0.0f64, |m, v| m.max(v.abs()));
    (m > 0.0 && m.is_finite() && [r, x, y, z].iter().all(|v| v.is_finite())).then(|| exponent(m))
}

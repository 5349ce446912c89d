//! Weighted averages of rotations and poses (MRPT `SO_average<3>`,
//! `SE_average<3>`): the rotation nearest the weighted sum of rotation
//! matrices (Moakher 2002, eq. 3.7), the translation the weighted mean.
#![forbid(unsafe_code)]

use crate::geometry::fixed;
use crate::{Mat3, Vec3};

/// The running sums of `SO_average<3>` / `SE_average<3>`: Σw, Σw·t, Σw·R.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sums {
    pub count: f64,
    pub t: Vec3,
    pub rot: Mat3,
}

/// Why an average is not determined.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Undetermined {
    /// Σw ≤ 0 (MRPT asserts `m_count > 0`).
    NoWeight,
    /// Σw·R has rank below 2: no unique nearest rotation (MRPT divides by
    /// √0 and returns inf or NaN, or throws with `enable_exception_on_undeterminate`).
    Rank,
}

impl Sums {
    pub const EMPTY: Sums =
        Sums { count: 0.0, t: Vec3::new(0.0, 0.0, 0.0), rot: Mat3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0) };

    /// MRPT `append(p, weight)`.
    pub fn append(&self, rot: &Mat3, t: &Vec3, weight: f64) -> Sums {
        Sums { count: self.count + weight, t: self.t + t * weight, rot: self.rot + rot * weight }
    }

    /// MRPT `SO_average<3>::get_average`: the rotation R maximizing
    /// tr(Rᵀ M), M = Σw·R, i.e. `U diag(1, 1, det(U Vᵀ)) Vᵀ` from the SVD
    /// `M = U S Vᵀ` (MRPT: `M·(MᵀM)^(−½)` with the same sign fix, from an
    /// SVD of MᵀM, which squares M's condition number).
    pub fn rotation(&self) -> Result<Mat3, Undetermined> {
        if self.count.is_nan() || self.count <= 0.0 {
            return Err(Undetermined::NoWeight);
        }
        nearest_rotation(&self.rot)
    }

    /// MRPT `SE_average<3>::get_average`: (Σw·t / Σw, [`Self::rotation`]).
    pub fn pose(&self) -> Result<(Mat3, Vec3), Undetermined> {
        let r = self.rotation()?;
        Ok((r, self.t / self.count))
    }
}

/// The rotation nearest `m` in the Frobenius norm (the orthogonal
/// Procrustes solution with det = +1); `Rank` when `m` has rank below 2
/// (its second singular value below 1e-12 of the first). Where det m is
/// well away from 0 (σ₁σ₂σ₃ > 1e-3·‖m‖³) the polar factor by Higham's
/// scaled Newton iteration; else from the SVD `m = U S Vᵀ`.
pub fn nearest_rotation(m: &Mat3) -> Result<Mat3, Undetermined> {
    let scale = m.abs().max();
    if scale.is_nan() || scale <= 0.0 {
        return Err(Undetermined::Rank);
    }
    let x = m / scale;
    let n = x.norm();
    if x.determinant() > 1e-3 * n * n * n
        && let Some(r) = polar_newton(&x)
    {
        return Ok(r);
    }
    let svd = x.svd(true, true);
    let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else { return Err(Undetermined::Rank) };
    let s = svd.singular_values;
    if s[1].is_nan() || s[1] <= 1e-12 * s[0] {
        return Err(Undetermined::Rank);
    }
    let d = (u * v_t).determinant().signum();
    Ok(u * Mat3::from_diagonal(&Vec3::new(1.0, 1.0, d)) * v_t)
}

/// The orthogonal polar factor of `x` (det x > 0): `X ← (γX + X⁻ᵀ/γ)/2`
/// with γ = (‖X⁻¹‖/‖X‖)^½ while the step exceeds 1e-4, then unscaled
/// steps (quadratic convergence) until the step is below 1e-15 or stops
/// shrinking. X⁻ᵀ is the cofactor matrix over det X.
fn polar_newton(x: &Mat3) -> Option<Mat3> {
    let mut x = *x;
    let mut scaled = true;
    let mut last = f64::INFINITY;
    for _ in 0..40 {
        let c0: Vec3 = fixed::column(&x, 0);
        let c1: Vec3 = fixed::column(&x, 1);
        let c2: Vec3 = fixed::column(&x, 2);
        // Columns of the cofactor matrix: cross products of X's columns.
        let cof = Mat3::from_columns(&[c1.cross(&c2), c2.cross(&c0), c0.cross(&c1)]);
        let det = c0.dot(&cof.column(0));
        if det.is_nan() || det <= 0.0 {
            return None;
        }
        let inv_t = cof / det;
        let g = if scaled { (inv_t.norm_squared() / x.norm_squared()).sqrt().sqrt() } else { 1.0 };
        let next = (x * g + inv_t / g) * 0.5;
        let step = (next - x).norm_squared();
        x = next;
        if scaled {
            scaled = step > 1e-8;
        } else if step >= last || step <= 1e-30 {
            return Some(x);
        }
        last = if scaled { f64::INFINITY } else { step };
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ypr::rotation_from_ypr;

    #[test]
    fn average_of_one_is_itself_and_symmetric_pairs_meet_halfway() {
        let r = rotation_from_ypr(0.3, -0.7, 2.0);
        let s = Sums::EMPTY.append(&r, &Vec3::new(1.0, 2.0, 3.0), 2.5);
        assert!((s.rotation().unwrap() - r).abs().max() < 1e-15);
        // Rz(a) and Rz(−a) average to I; their translations to the mean.
        let a = rotation_from_ypr(0.4, 0.0, 0.0);
        let b = rotation_from_ypr(-0.4, 0.0, 0.0);
        let s = Sums::EMPTY.append(&a, &Vec3::new(1.0, 0.0, 0.0), 1.0).append(&b, &Vec3::new(3.0, 0.0, 0.0), 1.0);
        let (r, t) = s.pose().unwrap();
        assert!((r - Mat3::identity()).abs().max() < 1e-15);
        assert!((t - Vec3::new(2.0, 0.0, 0.0)).abs().max() < 1e-15);
        // The result maximizes tr(Rᵀ M) against nearby rotations.
        let m = a * 0.3 + rotation_from_ypr(1.0, 0.5, -0.2) * 0.7;
        let best = nearest_rotation(&m).unwrap();
        // Newton's polar factor and the SVD's agree.
        let svd = m.svd(true, true);
        let (u, v_t) = (svd.u.unwrap(), svd.v_t.unwrap());
        let d = (u * v_t).determinant().signum();
        let by_svd = u * Mat3::from_diagonal(&Vec3::new(1.0, 1.0, d)) * v_t;
        assert!((best - by_svd).abs().max() < 1e-14);
        assert!((best.transpose() * best - Mat3::identity()).abs().max() < 1e-15);
        let score = |q: &Mat3| (q.transpose() * m).trace();
        for k in 0..50 {
            let e = rotation_from_ypr(1e-3 * (k as f64).sin(), 1e-3 * (k as f64).cos(), 1e-3 * ((2 * k) as f64).sin());
            assert!(score(&best) >= score(&(best * e)));
        }
    }

    #[test]
    fn undetermined_cases() {
        assert_eq!(Sums::EMPTY.rotation(), Err(Undetermined::NoWeight));
        // Rz(π/2)·0 … rank: Rz(0) and Rz(π) sum to diag(0, 0, 2), rank 1.
        let s = Sums::EMPTY.append(&Mat3::identity(), &Vec3::zeros(), 1.0).append(
            &rotation_from_ypr(std::f64::consts::PI, 0.0, 0.0),
            &Vec3::zeros(),
            1.0,
        );
        assert_eq!(s.rotation(), Err(Undetermined::Rank));
        let neg = Sums::EMPTY.append(&Mat3::identity(), &Vec3::zeros(), -1.0);
        assert_eq!(neg.rotation(), Err(Undetermined::NoWeight));
    }
}

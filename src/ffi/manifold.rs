//! Exports for ⊞/⊟ on the quaternion pose in the shape of Ceres' `Manifold`:
//! x = [x y z qr qx qy qz] (AmbientSize 7), δ = (t, ω) (TangentSize 6), every
//! Jacobian row-major. x ⊞ δ = e^δ·x (left increment, true SE(3) exponential).

use super::guard::{finite_out, guard, input, matrix_out, output, pass, read_finite, required, rotation_vector, write};
use super::status::rigid_status;
use super::status::rigid_status::*;
use crate::manifold;
use crate::quaternion::Quaternion;

unsafe fn x_in(x: *const f64) -> Result<[f64; 7], rigid_status> {
    let x = input!(read_finite::<7>(x)?);
    if Quaternion::new(x[3], x[4], x[5], x[6]).to_array().iter().all(|v| *v == 0.0) {
        return Err(RIGID_STATUS_ZERO_QUATERNION);
    }
    Ok(x)
}

/// Ceres `Manifold::Plus`: `out` (7) = x ⊞ δ: t' = R(ω)t + V(ω)t_δ, q' = q(ω) ⊗ q
/// (‖q‖ kept, so x ⊞ 0 = x). `out` may alias `x`. Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// ZERO_QUATERNION, INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_manifold_plus(
    x: *const f64,
    delta: *const f64,
    out: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (x, d) = input!((x_in(x)?, read_finite::<6>(delta)?));
        rotation_vector(&d[3..])?;
        let r = manifold::plus(&x, &d).ok_or(RIGID_STATUS_ZERO_QUATERNION)?;
        finite_out(&r)?;
        output!(write(out.cast::<[f64; 7]>(), r));
        Ok(())
    })
}

/// Ceres `Manifold::PlusJacobian`: `out` (7x6) = ∂(x ⊞ δ)/∂δ at δ = 0 =
/// [[I, −[t]×], [0, ½·Q_R(q)[:, 1..4]]]. Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// ZERO_QUATERNION.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_manifold_plus_jacobian(x: *const f64, out: *mut f64) -> rigid_status {
    matrix_out(out, || Ok(manifold::plus_jacobian(&pass!(x_in(x)?))))
}

/// Ceres `Manifold::Minus`: `out` (6) = y ⊟ x = log(y·x⁻¹), so that
/// x ⊞ (y ⊟ x) = y. Statuses: OK, NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION,
/// NOT_REPRESENTABLE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_manifold_minus(y: *const f64, x: *const f64, out: *mut f64) -> rigid_status {
    guard(|| {
        required(out)?;
        let (y, x) = pass!((x_in(y)?, x_in(x)?));
        let r = manifold::minus(&y, &x).ok_or(RIGID_STATUS_ZERO_QUATERNION)?;
        finite_out(&r)?;
        output!(write(out.cast::<[f64; 6]>(), r));
        Ok(())
    })
}

/// Ceres `Manifold::MinusJacobian`: `out` (6x7) = ∂(y ⊟ x)/∂y at y = x; for a unit
/// q, MinusJacobian·PlusJacobian = I₆. Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// ZERO_QUATERNION, NOT_REPRESENTABLE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_manifold_minus_jacobian(x: *const f64, out: *mut f64) -> rigid_status {
    matrix_out(out, || manifold::minus_jacobian(&pass!(x_in(x)?)).ok_or(RIGID_STATUS_ZERO_QUATERNION))
}

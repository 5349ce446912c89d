//! Exports for the pinhole camera (tutorial §11 / appendix A).

use super::guard::{finite, finite_requested, guard, input, output, pass, read, required, write, write_optional};
use super::status::rigid_status;
use super::status::rigid_status::*;
use super::types::{read_point, read_pose3d, rigid_point3d, rigid_pose3d};
use crate::camera::{Pinhole, Projection};

/// Pinhole intrinsics in pixels: u = fx·x/z + cx, v = fy·y/z + cy.
///
/// \ingroup camera
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct rigid_pinhole {
    /// Focal length along u (px).
    pub fx: f64,
    /// Focal length along v (px).
    pub fy: f64,
    /// Principal point, u (px).
    pub cx: f64,
    /// Principal point, v (px).
    pub cy: f64,
}

const _: () = assert!(std::mem::size_of::<rigid_pinhole>() == 32);

pub(crate) unsafe fn camera_in(c: *const rigid_pinhole) -> Result<Pinhole, rigid_status> {
    let c = input!(read(c)?);
    finite(&[c.fx, c.fy, c.cx, c.cy])?;
    Ok(Pinhole { fx: c.fx, fy: c.fy, cx: c.cx, cy: c.cy })
}

unsafe fn write_projection(
    p: &Projection,
    out_pixel: *mut f64,
    out_df_dpoint: *mut f64,
    out_df_dse3: *mut f64,
    out_df_dintrinsics: *mut f64,
) {
    pass!({
        write(out_pixel.cast::<[f64; 2]>(), [p.pixel.x, p.pixel.y]);
        write_optional(out_df_dpoint, &p.d_point);
        write_optional(out_df_dse3, &p.d_se3);
        write_optional(out_df_dintrinsics, &p.d_intrinsics);
    })
}

/// `out_pixel` (2) = h(p) (tutorial eq. A.2) of a point in the camera frame;
/// optional row-major Jacobians ∂h/∂p (2x3, eq. A.3) and ∂h/∂(fx, fy, cx, cy)
/// (2x4). Statuses: OK, NULL_ARGUMENT, NON_FINITE, BEHIND_CAMERA (z ≤ 0),
/// NOT_REPRESENTABLE.
///
/// \ingroup camera
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pinhole_project(
    camera: *const rigid_pinhole,
    p: *const rigid_point3d,
    out_pixel: *mut f64,
    out_df_dpoint: *mut f64,
    out_df_dintrinsics: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out_pixel)?;
        let (cam, p) = input!((camera_in(camera)?, read_point(p)?));
        let px = cam.project(&p).ok_or(RIGID_STATUS_BEHIND_CAMERA)?;
        let (j, ji) = (
            cam.jacobian(&p).ok_or(RIGID_STATUS_BEHIND_CAMERA)?,
            cam.intrinsics_jacobian(&p).ok_or(RIGID_STATUS_BEHIND_CAMERA)?,
        );
        finite_requested(&[
            (px.as_slice(), true),
            (j.as_slice(), !out_df_dpoint.is_null()),
            (ji.as_slice(), !out_df_dintrinsics.is_null()),
        ])?;
        pass!({
            write(out_pixel.cast::<[f64; 2]>(), [px.x, px.y]);
            write_optional(out_df_dpoint, &j);
            write_optional(out_df_dintrinsics, &ji);
        });
        Ok(())
    })
}

type ProjectFn = fn(&Pinhole, &crate::Pose3D, &crate::Vec3) -> Option<Projection>;

#[allow(clippy::too_many_arguments)]
unsafe fn project_with_pose(
    camera: *const rigid_pinhole,
    a: *const rigid_pose3d,
    p: *const rigid_point3d,
    out_pixel: *mut f64,
    out_df_dpoint: *mut f64,
    out_df_dse3: *mut f64,
    out_df_dintrinsics: *mut f64,
    project: ProjectFn,
) -> rigid_status {
    guard(|| {
        required(out_pixel)?;
        let (cam, a, p) = input!((camera_in(camera)?, read_pose3d(a)?, read_point(p)?));
        let r = project(&cam, &a, &p).ok_or(RIGID_STATUS_BEHIND_CAMERA)?;
        finite_requested(&[
            (r.pixel.as_slice(), true),
            (r.d_point.as_slice(), !out_df_dpoint.is_null()),
            (r.d_se3.as_slice(), !out_df_dse3.is_null()),
            (r.d_intrinsics.as_slice(), !out_df_dintrinsics.is_null()),
        ])?;
        output!(write_projection(&r, out_pixel, out_df_dpoint, out_df_dse3, out_df_dintrinsics));
        Ok(())
    })
}

/// `out_pixel` (2) = h(e^ε ⊕ A ⊕ p) at ε = 0, A the world-to-camera pose; optional
/// row-major Jacobians w.r.t. p (2x3, eq. A.6), ε = (t, ω) (2x6, eq. A.8) and the
/// intrinsics (2x4). Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT,
/// BEHIND_CAMERA, NOT_REPRESENTABLE.
///
/// \ingroup camera
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pinhole_project_composed(
    camera: *const rigid_pinhole,
    a: *const rigid_pose3d,
    p: *const rigid_point3d,
    out_pixel: *mut f64,
    out_df_dpoint: *mut f64,
    out_df_dse3: *mut f64,
    out_df_dintrinsics: *mut f64,
) -> rigid_status {
    pass!({
        project_with_pose(
            camera,
            a,
            p,
            out_pixel,
            out_df_dpoint,
            out_df_dse3,
            out_df_dintrinsics,
            Pinhole::project_composed,
        )
    })
}

/// `out_pixel` (2) = h(p ⊖ (e^ε ⊕ A)) at ε = 0, A the camera pose in the world;
/// optional row-major Jacobians w.r.t. p (2x3, eq. A.11, at l = p ⊖ A), ε (2x6,
/// eq. A.13) and the intrinsics (2x4). Statuses: as `rigid_pinhole_project_composed`.
///
/// \ingroup camera
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pinhole_project_inverse_composed(
    camera: *const rigid_pinhole,
    a: *const rigid_pose3d,
    p: *const rigid_point3d,
    out_pixel: *mut f64,
    out_df_dpoint: *mut f64,
    out_df_dse3: *mut f64,
    out_df_dintrinsics: *mut f64,
) -> rigid_status {
    pass!({
        project_with_pose(
            camera,
            a,
            p,
            out_pixel,
            out_df_dpoint,
            out_df_dse3,
            out_df_dintrinsics,
            Pinhole::project_inverse_composed,
        )
    })
}

//! Batch operations over many points or poses: the single-call core functions
//! applied in a loop, so every result is bit-for-bit the single call's (no
//! reassociation: Rust does not contract or reorder floating point, also where
//! the compiler vectorizes the packed loops over points).
//! Allocation-free; the caller owns every buffer.
#![forbid(unsafe_code)]

use crate::{Mat3, Mat3x6, Mat3x7, Pose3D, Pose3DQuat, Vec3};

/// Receives the per-point Jacobians (df_dpoint, df_dpose) of point i.
pub type JacobianFn<'a, J> = &'a mut dyn FnMut(usize, &Mat3, &J);

/// A point source: `get(i)` is the i-th point.
pub trait PointSource {
    fn len(&self) -> usize;
    fn get(&self, i: usize) -> Vec3;
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// A point sink: `set(i, p)` writes the i-th point.
pub trait PointSink {
    fn set(&mut self, i: usize, p: &Vec3);
}

/// `out[i] = pose ⊕ points[i]` with optional per-point Jacobians (as
/// [`Pose3D::compose_point`]); `jac(i, df_dpoint, df_dpose)` receives them.
#[inline(always)]
pub fn pose3d_compose_points(
    pose: &Pose3D,
    points: &impl PointSource,
    out: &mut impl PointSink,
    mut jac: Option<JacobianFn<'_, Mat3x6>>,
) {
    let (mut jp, mut jx) = (Mat3::zeros(), Mat3x6::zeros());
    for i in 0..points.len() {
        let l = points.get(i);
        if let Some(f) = jac.as_mut() {
            let g = pose.compose_point(&l, Some(&mut jp), Some(&mut jx), None, false);
            f(i, &jp, &jx);
            out.set(i, &g);
        } else {
            out.set(i, &pose.compose_point(&l, None, None, None, false));
        }
    }
}

/// `out[i] = points[i] ⊖ pose` with optional per-point Jacobians (as
/// [`Pose3D::inverse_compose_point`]).
#[inline(always)]
pub fn pose3d_inverse_compose_points(
    pose: &Pose3D,
    points: &impl PointSource,
    out: &mut impl PointSink,
    mut jac: Option<JacobianFn<'_, Mat3x6>>,
) {
    let (mut jp, mut jx) = (Mat3::zeros(), Mat3x6::zeros());
    for i in 0..points.len() {
        let g = points.get(i);
        if let Some(f) = jac.as_mut() {
            let l = pose.inverse_compose_point(&g, Some(&mut jp), Some(&mut jx), None);
            f(i, &jp, &jx);
            out.set(i, &l);
        } else {
            out.set(i, &pose.inverse_compose_point(&g, None, None, None));
        }
    }
}

/// AoS points packed at a stride of `S` doubles (`double[N][3]`, or
/// PCL-style `double[N][4]` with the 4th double untouched), as plain slices of
/// `S·(N−1) + 3` doubles, read from `input` or, with `None`, in place: the
/// layouts the batch functions run without Jacobians as a loop free of index
/// arithmetic, which the compiler vectorizes.
pub struct Packed<'a, const S: usize> {
    pub input: Option<&'a [f64]>,
    pub out: &'a mut [f64],
}

impl<const S: usize> Packed<'_, S> {
    /// `out[k] = f(point k)`; `f` is a single-point call, so the same rounding.
    #[inline(always)]
    fn map(self, f: impl Fn(&Vec3) -> Vec3) {
        // Whole strides, then the last point (its padding may lie past the buffer).
        let head = self.out.len() - 3;
        let (body, last) = self.out.split_at_mut(head);
        match self.input {
            Some(input) => {
                for (i, o) in input.chunks_exact(S).zip(body.chunks_exact_mut(S)) {
                    map_point(&f, [i[0], i[1], i[2]], o);
                }
                map_point(&f, [input[head], input[head + 1], input[head + 2]], last);
            }
            None => {
                for o in body.chunks_exact_mut(S) {
                    map_point(&f, [o[0], o[1], o[2]], o);
                }
                map_point(&f, [last[0], last[1], last[2]], last);
            }
        }
    }
}

#[inline(always)]
fn map_point(f: &impl Fn(&Vec3) -> Vec3, i: [f64; 3], o: &mut [f64]) {
    o[..3].copy_from_slice(f(&Vec3::from(i)).as_slice());
}

/// Packed AoS at stride 3 or 4.
pub enum PackedAos<'a> {
    Stride3(Packed<'a, 3>),
    Stride4(Packed<'a, 4>),
}

impl PackedAos<'_> {
    #[inline(always)]
    fn map(self, f: impl Fn(&Vec3) -> Vec3) {
        match self {
            PackedAos::Stride3(p) => p.map(f),
            PackedAos::Stride4(p) => p.map(f),
        }
    }
}

/// [`pose3d_compose_points`] (or the inverse) without Jacobians on packed points.
#[inline(always)]
pub fn pose3d_points_packed(pose: &Pose3D, inverse: bool, points: PackedAos<'_>) {
    if inverse {
        points.map(|l| pose.inverse_compose_point(l, None, None, None));
    } else {
        points.map(|l| pose.compose_point(l, None, None, None, false));
    }
}

/// [`pose3d_quat_compose_points`] without Jacobians on packed points (the
/// quaternion is non-zero: the point calls cannot fail).
#[inline(always)]
pub fn pose3d_quat_points_packed(pose: &Pose3DQuat, inverse: bool, points: PackedAos<'_>) {
    if inverse {
        points.map(|l| pose.q.inverse_rotate_point(&(l - pose.t)));
    } else {
        points.map(|l| pose.q.rotate_point(l) + pose.t);
    }
}

/// `out[i] = pose ⊕ points[i]` for the quaternion pose with optional per-point
/// Jacobians (as [`Pose3DQuat::compose_point`]); `None` for a zero quaternion.
#[inline(always)]
pub fn pose3d_quat_compose_points(
    pose: &Pose3DQuat,
    points: &impl PointSource,
    out: &mut impl PointSink,
    jac: Option<JacobianFn<'_, Mat3x7>>,
) -> Option<()> {
    quat_points(pose, points, out, jac, Pose3DQuat::compose_point)
}

/// `out[i] = points[i] ⊖ pose` for the quaternion pose with optional per-point
/// Jacobians (as [`Pose3DQuat::inverse_compose_point`]).
#[inline(always)]
pub fn pose3d_quat_inverse_compose_points(
    pose: &Pose3DQuat,
    points: &impl PointSource,
    out: &mut impl PointSink,
    jac: Option<JacobianFn<'_, Mat3x7>>,
) -> Option<()> {
    quat_points(pose, points, out, jac, Pose3DQuat::inverse_compose_point)
}

/// The loop of the two quaternion-pose point batches.
#[inline(always)]
fn quat_points(
    pose: &Pose3DQuat,
    points: &impl PointSource,
    out: &mut impl PointSink,
    mut jac: Option<JacobianFn<'_, Mat3x7>>,
    op: impl Fn(&Pose3DQuat, &Vec3, Option<&mut Mat3>, Option<&mut Mat3x7>) -> Option<Vec3>,
) -> Option<()> {
    let (mut jp, mut jx) = (Mat3::zeros(), Mat3x7::zeros());
    for i in 0..points.len() {
        let p = points.get(i);
        let want = jac.is_some();
        let r = op(pose, &p, want.then_some(&mut jp), want.then_some(&mut jx))?;
        if let Some(f) = jac.as_mut() {
            f(i, &jp, &jx);
        }
        out.set(i, &r);
    }
    Some(())
}

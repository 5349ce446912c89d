//! The `#[repr(C)]` types of the ABI and their one conversion each to the core.

use super::guard::{FfiResult, finite, input, read, scalar_out};
use super::status::rigid_status::{self, *};
use crate::geometry::fixed;
use crate::quaternion::in_unit_band;
use crate::tolerance::{QUAT_COMPONENT_RANGE, QUAT_NORM_SQR_RANGE, nan_probe};
use crate::{Mat3, Pose3D, Pose3DQuat, Quaternion, Vec3};

/// A 3D point or vector (MRPT `TPoint3D`).
///
/// \ingroup records
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct rigid_point3d {
    /// x coordinate.
    pub x: f64,
    /// y coordinate.
    pub y: f64,
    /// z coordinate.
    pub z: f64,
}

/// A quaternion `qr + qx i + qy j + qz k`, scalar first (MRPT `CQuaternionDouble`).
/// Functions that use it as a rotation take the rotation of `q/‖q‖`.
///
/// \ingroup records
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct rigid_quaternion {
    /// Scalar part.
    pub qr: f64,
    /// i component.
    pub qx: f64,
    /// j component.
    pub qy: f64,
    /// k component.
    pub qz: f64,
}

/// A 3D pose `[R | t]` (MRPT `CPose3D`). `x, y, z` and the row-major rotation
/// `rot` are the pose. `yaw, pitch, roll` and `ypr_cached` are internal: the
/// angles the pose was built from, read back exactly when `ypr_cached` is 1
/// (MRPT's YPR cache). A caller that fills `rot` directly must set `ypr_cached`
/// to 0; then the angles are never read (any value, NaN included, is
/// ignored). `ypr_cached` other than 0 or 1, or `reserved` not 0, is
/// `RIGID_STATUS_INVALID_ARGUMENT`; a first row of `rot` that is all zero (a
/// zero-initialized record) is `RIGID_STATUS_NOT_A_ROTATION`. Build poses with
/// `RIGID_POSE3D_IDENTITY` or the `rigid_pose3d_identity` and
/// `rigid_pose3d_from_*` functions.
///
/// \ingroup records
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct rigid_pose3d {
    /// Translation, x.
    pub x: f64,
    /// Translation, y.
    pub y: f64,
    /// Translation, z.
    pub z: f64,
    /// Rotation matrix, row-major 3x3.
    pub rot: [f64; 9],
    /// Cached yaw (rad), read only when `ypr_cached` is 1.
    pub yaw: f64,
    /// Cached pitch (rad), read only when `ypr_cached` is 1.
    pub pitch: f64,
    /// Cached roll (rad), read only when `ypr_cached` is 1.
    pub roll: f64,
    /// 1 when `yaw, pitch, roll` are the angles `rot` was built from, else 0.
    pub ypr_cached: u32,
    /// Zero (checked): reserved for a later version.
    pub reserved: u32,
}

/// A 3D pose as translation and quaternion `[x y z qr qx qy qz]` (MRPT
/// `CPose3DQuat`). rigid's constructors store a unit quaternion.
///
/// \ingroup records
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct rigid_pose3d_quat {
    /// Translation, x.
    pub x: f64,
    /// Translation, y.
    pub y: f64,
    /// Translation, z.
    pub z: f64,
    /// Quaternion, scalar part.
    pub qr: f64,
    /// Quaternion, i component.
    pub qx: f64,
    /// Quaternion, j component.
    pub qy: f64,
    /// Quaternion, k component.
    pub qz: f64,
}

const _: () = {
    use crate::simd::layout::*;
    use std::mem::{align_of, offset_of, size_of};
    // The record layouts the SIMD kernels read.
    assert!(offset_of!(rigid_pose3d, rot) == 8 * POSE3D_ROT && offset_of!(rigid_pose3d, yaw) == 8 * POSE3D_YAW);
    assert!(offset_of!(rigid_pose3d, ypr_cached) == 8 * POSE3D_FLAG && size_of::<rigid_pose3d>() == 8 * POSE3D_LEN);
    assert!(offset_of!(rigid_pose3d_quat, qr) == 8 * POSE3D_QUAT_Q);
    assert!(size_of::<rigid_point3d>() == 24 && align_of::<rigid_point3d>() == 8);
    assert!(size_of::<rigid_quaternion>() == 32 && align_of::<rigid_quaternion>() == 8);
    assert!(size_of::<rigid_pose3d>() == 128 && align_of::<rigid_pose3d>() == 8);
    assert!(size_of::<rigid_pose3d_quat>() == 56 && align_of::<rigid_pose3d_quat>() == 8);
};

impl rigid_point3d {
    #[inline(always)]
    pub fn from_vec(v: &Vec3) -> Self {
        rigid_point3d { x: v.x, y: v.y, z: v.z }
    }
    #[inline(always)]
    pub fn to_vec(&self) -> Vec3 {
        Vec3::new(self.x, self.y, self.z)
    }
}

impl rigid_quaternion {
    #[inline(always)]
    pub fn from_core(q: &Quaternion) -> Self {
        rigid_quaternion { qr: q.r, qx: q.x, qy: q.y, qz: q.z }
    }
    #[inline(always)]
    pub fn to_core(&self) -> Quaternion {
        Quaternion::new(self.qr, self.qx, self.qy, self.qz)
    }
}

impl rigid_pose3d {
    #[inline(always)]
    pub fn from_core(p: &Pose3D) -> Self {
        let mut rot = [0.0; 9];
        for r in 0..3 {
            for c in 0..3 {
                rot[3 * r + c] = p.rot[(r, c)];
            }
        }
        let (ypr, cached) = match p.ypr {
            Some(a) => (a, 1),
            None => ([0.0; 3], 0),
        };
        rigid_pose3d {
            x: p.t.x,
            y: p.t.y,
            z: p.t.z,
            rot,
            yaw: ypr[0],
            pitch: ypr[1],
            roll: ypr[2],
            ypr_cached: cached,
            reserved: 0,
        }
    }
    /// The core pose of a valid record ([`Self::is_valid`], checked in its
    /// order to give the first failure's status: NON_FINITE for x, y, z,
    /// `rot`, then the cache's).
    #[inline(always)]
    pub fn to_core(&self) -> FfiResult<Pose3D> {
        // One test of the 12 doubles (either failure is NON_FINITE).
        finite(&self.doubles())?;
        self.to_core_deferred()
    }
    /// The record of a computed pose whose 12 doubles are finite, else
    /// NOT_REPRESENTABLE (its flag and cached angles come from the core: 0 or
    /// 1, and atan2s of finite entries).
    #[inline(always)]
    pub(crate) fn checked_from_core(p: &Pose3D) -> FfiResult<Self> {
        let o = Self::from_core(p);
        super::guard::finite_out(&o.doubles())?;
        Ok(o)
    }
    /// `x, y, z` and `rot`: the doubles a finiteness test of the record covers
    /// (the cached angles are the flag's to decide).
    #[inline(always)]
    pub(crate) fn doubles(&self) -> [f64; 12] {
        let r = &self.rot;
        [self.x, self.y, self.z, r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8]]
    }
    /// The validity rule of a `rigid_pose3d`, the one the portable path, the
    /// batches and (restated in lanes, tested equal) the SIMD kernels apply:
    /// `x, y, z` and `rot` finite, `ypr_cached` 0 or 1, and the angles finite
    /// where it is 1. Without branches: [`nan_probe`] summed over the doubles.
    #[inline(always)]
    pub fn is_valid(&self) -> bool {
        self.probes_pass(1.0)
    }
    /// [`Self::is_valid`] with x, y, z and `rot` below 2⁵¹⁰ in magnitude (the
    /// probe of `v·2⁵¹⁴` is NaN beyond): products of two entries and sums of
    /// three stay finite, so a composition of plain records is finite.
    #[inline(always)]
    pub fn is_plain(&self) -> bool {
        self.probes_pass(PLAIN_SCALE)
    }
    /// The probes of every double times `k` sum to zero and the flag is 0 or 1.
    #[inline(always)]
    fn probes_pass(&self, k: f64) -> bool {
        let d = |v: f64| nan_probe(v * k);
        let r = &self.rot;
        let s = ((d(self.x) + d(self.y)) + (d(self.z) + d(r[0])))
            + ((d(r[1]) + d(r[2])) + (d(r[3]) + d(r[4])))
            + ((d(r[5]) + d(r[6])) + (d(r[7]) + d(r[8])));
        // The cached angles enter no product: finite suffices, unscaled.
        let angles = (nan_probe(self.yaw) + nan_probe(self.pitch)) + nan_probe(self.roll);
        let s = s + if self.ypr_cached == 1 { angles } else { 0.0 };
        (s == 0.0) & (self.flag_word() <= 1) & !self.zero_first_row()
    }
    /// [`Self::to_core`] without the finiteness of `x, y, z, rot`: for exports
    /// that check them through their output (`guard::finite_through`).
    #[inline(always)]
    pub fn to_core_deferred(&self) -> FfiResult<Pose3D> {
        match self.flag_word() {
            0 => {}
            1 => finite(&[self.yaw, self.pitch, self.roll])?,
            _ => return Err(RIGID_STATUS_INVALID_ARGUMENT),
        }
        if self.zero_first_row() {
            return Err(RIGID_STATUS_NOT_A_ROTATION);
        }
        Ok(self.to_core_valid())
    }
    /// `ypr_cached | reserved << 32`: 0 or 1 in a valid record (`reserved`
    /// must be zero, so that a later version can give it a meaning).
    #[inline(always)]
    fn flag_word(&self) -> u64 {
        u64::from(self.ypr_cached) | u64::from(self.reserved) << 32
    }
    /// The first row of `rot` all zero: not a rotation, and what a
    /// zero-initialized record (`rigid_pose3d p = {0};`) holds. The full
    /// rotation test is left to the functions that document NOT_A_ROTATION
    /// for their matrix inputs; this one costs one comparison.
    #[inline(always)]
    fn zero_first_row(&self) -> bool {
        // One compare, on the doubles already loaded for the finiteness test
        // (a sum of magnitudes is zero only if each is).
        let r = &self.rot;
        (r[0].abs() + r[1].abs()) + r[2].abs() == 0.0
    }
}

impl rigid_pose3d_quat {
    #[inline(always)]
    pub fn from_core(p: &Pose3DQuat) -> Self {
        rigid_pose3d_quat { x: p.t.x, y: p.t.y, z: p.t.z, qr: p.q.r, qx: p.q.x, qy: p.q.y, qz: p.q.z }
    }
    #[inline(always)]
    pub fn to_core(&self) -> FfiResult<Pose3DQuat> {
        finite(&[self.x, self.y, self.z])?;
        self.to_core_deferred()
    }
    /// [`Self::to_core`] without the finiteness of `x, y, z` (the quaternion
    /// is checked): see [`rigid_pose3d::to_core_deferred`].
    #[inline(always)]
    pub fn to_core_deferred(&self) -> FfiResult<Pose3DQuat> {
        let q = rotation_quaternion(&rigid_quaternion { qr: self.qr, qx: self.qx, qy: self.qy, qz: self.qz })?;
        Ok(Pose3DQuat { t: Vec3::new(self.x, self.y, self.z), q })
    }
    /// [`Self::to_core`] and the exponent e of the quaternion's rescaling
    /// (used q = q·2⁻ᵉ, 0 where taken as stored): a derivative in the raw
    /// q is 2⁻ᵉ times the one in the used q (`raw_q_columns`).
    #[inline(always)]
    pub fn to_core_exponent(&self) -> FfiResult<(Pose3DQuat, i32)> {
        finite(&[self.x, self.y, self.z])?;
        let (q, e) =
            rotation_quaternion_exponent(&rigid_quaternion { qr: self.qr, qx: self.qx, qy: self.qy, qz: self.qz })?;
        Ok((Pose3DQuat { t: Vec3::new(self.x, self.y, self.z), q }, e))
    }
}

/// A pose record read without per-field branches: the validity test of
/// [`rigid_pose3d::to_core`] / [`rigid_pose3d_quat::to_core`] as one boolean, and the
/// conversion of a record that passed it (the pairwise batches' two passes).
pub(crate) trait Element: Copy {
    type Core;
    /// The record is valid and every composition of two such records is
    /// finite (the pairwise batches' fast test).
    fn is_plain(&self) -> bool;
    /// The record is valid (a finite result, for an output record).
    fn is_valid(&self) -> bool;
    fn to_core_valid(&self) -> Self::Core;
}

/// 2⁵¹⁴: `v·PLAIN_SCALE` overflows exactly when |v| ≥ 2⁵¹⁰.
pub(crate) const PLAIN_SCALE: f64 = crate::simd::layout::PLAIN_SCALE;

impl Element for rigid_pose3d {
    type Core = Pose3D;
    #[inline(always)]
    fn is_plain(&self) -> bool {
        rigid_pose3d::is_plain(self)
    }
    #[inline(always)]
    fn is_valid(&self) -> bool {
        rigid_pose3d::is_valid(self)
    }
    /// [`Self::to_core`] of a pose that [`Self::is_valid`] accepted.
    #[inline(always)]
    fn to_core_valid(&self) -> Pose3D {
        Pose3D {
            rot: fixed::from_rows::<3, 3>(&self.rot),
            t: Vec3::new(self.x, self.y, self.z),
            ypr: (self.ypr_cached == 1).then_some([self.yaw, self.pitch, self.roll]),
        }
    }
}

impl Element for rigid_pose3d_quat {
    type Core = Pose3DQuat;
    /// Whether [`Self::to_core`] would return the quaternion as stored (finite
    /// `x, y, z`, ‖q‖² in [1e-300, 1e300]: no rescaling), without branches.
    #[inline(always)]
    fn is_valid(&self) -> bool {
        let s = nan_probe(self.x) + nan_probe(self.y) + nan_probe(self.z);
        let n2 = self.qr * self.qr + self.qx * self.qx + self.qy * self.qy + self.qz * self.qz;
        (s == 0.0) & QUAT_NORM_SQR_RANGE.contains(&n2)
    }
    /// x, y, z below 2⁵¹⁰ and ‖q‖² in [¼, 4] (every quaternion rigid builds
    /// is unit): the rotation and the product stay finite.
    #[inline(always)]
    fn is_plain(&self) -> bool {
        let d = |v: f64| nan_probe(v * PLAIN_SCALE);
        let s = d(self.x) + d(self.y) + d(self.z);
        let n2 = self.qr * self.qr + self.qx * self.qx + self.qy * self.qy + self.qz * self.qz;
        (s == 0.0) & (0.25..=4.0).contains(&n2)
    }
    /// [`Self::to_core`] of a pose that [`Self::is_valid`] accepted.
    #[inline(always)]
    fn to_core_valid(&self) -> Pose3DQuat {
        Pose3DQuat { t: Vec3::new(self.x, self.y, self.z), q: Quaternion::new(self.qr, self.qx, self.qy, self.qz) }
    }
}

/// The fast path of the exports that use `q` as a rotation: `q` as stored when
/// it is not NULL and ‖q‖² is within the unit band (every stored unit
/// quaternion), where the formulas need no rescaling, no accurate scale and no
/// result check. `None` sends the call to the export's checked path, a cold
/// function taking the export's pointers, so the fast path keeps no frame.
#[inline(always)]
pub(crate) unsafe fn unit_band_quaternion(q: *const rigid_quaternion) -> Option<Quaternion> {
    if q.is_null() {
        return None;
    }
    let q = input!(q.read_unaligned()).to_core();
    in_unit_band(q.norm_sqr()).then_some(q)
}

/// [`unit_band_quaternion`] for a quaternion pose: the pose as stored when
/// `p` is not NULL, x, y, z are finite and ‖q‖² is within the unit band
/// (every pose rigid writes); `None` sends the call to the checked path.
#[inline(always)]
pub(crate) unsafe fn unit_band_pose3d_quat(p: *const rigid_pose3d_quat) -> Option<Pose3DQuat> {
    if p.is_null() {
        return None;
    }
    let r = input!(p.read_unaligned());
    let q = Quaternion::new(r.qr, r.qx, r.qy, r.qz);
    let t_finite = nan_probe(r.x) + nan_probe(r.y) + nan_probe(r.z) == 0.0;
    (t_finite & in_unit_band(q.norm_sqr())).then(|| Pose3DQuat { t: Vec3::new(r.x, r.y, r.z), q })
}

/// A quaternion used as a rotation: finite and non-zero. A quaternion whose
/// squared norm would overflow or underflow is rescaled by a power of two
/// (exact), which leaves the rotation unchanged.
#[inline(always)]
pub(crate) fn rotation_quaternion(q: &rigid_quaternion) -> FfiResult<Quaternion> {
    Ok(rotation_quaternion_exponent(q)?.0)
}

/// [`rotation_quaternion`] and the exponent e it divided q by (q used =
/// q·2⁻ᵉ; 0 on the fast path, where the compiler then knows it).
#[inline(always)]
pub(crate) fn rotation_quaternion_exponent(q: &rigid_quaternion) -> FfiResult<(Quaternion, i32)> {
    let q = q.to_core();
    // Fast path: ‖q‖² in [1e-300, 1e300] means every component is finite, q is
    // not zero and no component exceeds 1e150 (NaN and ∞ fail the range test).
    // The unit band first: the same test as `Quaternion::inv_norm_sqr`, which
    // the compiler then knows the answer of (one branch for a stored unit q).
    let n2 = q.norm_sqr();
    if in_unit_band(n2) || QUAT_NORM_SQR_RANGE.contains(&n2) {
        return Ok((q, 0));
    }
    // The cold checks return an exponent (a register): a returned or borrowed
    // quaternion would keep the fast path's q in memory.
    let e = cold_rescaling(q.r, q.x, q.y, q.z)?;
    Ok((q.times_pow2(-e), e))
}

/// [`rotation_quaternion`] off the fast path: NON_FINITE, ZERO_QUATERNION, or
/// the exponent to divide q by: 0 where it is used as stored (its components
/// in [`QUAT_COMPONENT_RANGE`]), else that of [`Quaternion::rescaled`].
#[cold]
#[inline(never)]
fn cold_rescaling(r: f64, x: f64, y: f64, z: f64) -> FfiResult<i32> {
    let a = [r, x, y, z];
    finite(&a)?;
    let m = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if m == 0.0 {
        return Err(RIGID_STATUS_ZERO_QUATERNION);
    }
    if QUAT_COMPONENT_RANGE.contains(&m) {
        return Ok(0);
    }
    Ok(crate::scale::exponent(m))
}

/// A pose whose `x, y, z, rot` are checked later ([`rigid_pose3d::to_core_deferred`]).
#[inline(always)]
pub(crate) unsafe fn read_pose3d_deferred(p: *const rigid_pose3d) -> FfiResult<Pose3D> {
    input!(read(p)?).to_core_deferred()
}

#[inline(always)]
pub(crate) unsafe fn read_pose3d_quat_deferred(p: *const rigid_pose3d_quat) -> FfiResult<Pose3DQuat> {
    input!(read(p)?).to_core_deferred()
}

#[inline(always)]
pub(crate) unsafe fn read_point(p: *const rigid_point3d) -> FfiResult<Vec3> {
    let v = input!(read(p)?);
    finite(&[v.x, v.y, v.z])?;
    Ok(v.to_vec())
}

#[inline(always)]
pub(crate) unsafe fn read_pose3d(p: *const rigid_pose3d) -> FfiResult<Pose3D> {
    input!(read(p)?).to_core()
}

/// [`read_pose3d`] and the pose's [`Pose3D::yaw_pitch_roll`], the cached
/// angles taken from the record itself: read back from the core pose's
/// `Option` just built, they stall on store forwarding (about 12 ns a pose).
#[inline(always)]
pub(crate) unsafe fn read_pose3d_and_angles(p: *const rigid_pose3d) -> FfiResult<(Pose3D, [f64; 3])> {
    let r = input!(read(p)?);
    let pose = r.to_core()?;
    let angles = if r.ypr_cached == 1 { [r.yaw, r.pitch, r.roll] } else { pose.yaw_pitch_roll() };
    Ok((pose, angles))
}

#[inline(always)]
pub(crate) unsafe fn read_pose3d_quat(p: *const rigid_pose3d_quat) -> FfiResult<Pose3DQuat> {
    input!(read(p)?).to_core()
}

/// The maps of quaternion poses and points that are linear in the
/// translations and points and blind to ‖q‖ (compose, inverse compose, a
/// point through a pose or a quaternion) overflow midway where ‖q‖·‖t‖ or
/// 2‖t‖ leaves the double range, though the result may be representable.
/// Their cold paths retry on these inputs: each q brought below 2, every
/// translation and point by one power of two 2⁻ᵏ, k the exponent of the
/// largest of them, all exact; the result's translation times 2ᵏ.
pub(crate) struct Rescaled {
    pub(crate) k: i32,
}

impl Rescaled {
    /// The rescaling of these translations and points.
    pub(crate) fn of(vectors: &[&Vec3]) -> Self {
        let m = vectors.iter().flat_map(|v| v.iter()).fold(0.0f64, |m, v| m.max(v.abs()));
        Rescaled { k: if m > 0.0 && m.is_finite() { crate::scale::exponent(m) } else { 0 } }
    }

    /// `v`·2⁻ᵏ.
    pub(crate) fn vector(&self, v: &Vec3) -> Vec3 {
        v.map(|x| crate::scale::times_pow2(x, -self.k))
    }

    /// `p` with t·2⁻ᵏ and q [`Quaternion::rescaled`] (a valid q: never `None`).
    pub(crate) fn pose(&self, p: &Pose3DQuat) -> Pose3DQuat {
        Pose3DQuat { t: self.vector(&p.t), q: p.q.rescaled().unwrap_or(p.q) }
    }

    /// A result's translation or point scaled back: `v`·2ᵏ, finite or
    /// NOT_REPRESENTABLE.
    pub(crate) fn back(&self, v: &Vec3) -> FfiResult<Vec3> {
        let r = v.map(|x| crate::scale::times_pow2(x, self.k));
        super::guard::finite_out(r.as_slice())?;
        Ok(r)
    }
}

/// Columns 3..7 (the quaternion's) of `j`, a derivative in the used q of
/// [`rigid_pose3d_quat::to_core_exponent`], made the derivative in the raw
/// q: times 2⁻ᵉ (∞ or 0 where that leaves the double range, which the
/// caller's finiteness check reports). Nothing where e = 0.
#[inline(always)]
pub(crate) fn raw_q_columns<const R: usize>(j: &mut nalgebra::SMatrix<f64, R, 7>, e: i32) {
    if e != 0 {
        rescaled_q_columns(j, e);
    }
}

/// [`raw_q_columns`] of a rescaled quaternion.
#[cold]
#[inline(never)]
fn rescaled_q_columns<const R: usize>(j: &mut nalgebra::SMatrix<f64, R, 7>, e: i32) {
    j.fixed_columns_mut::<4>(3).iter_mut().for_each(|v| *v = crate::scale::times_pow2(*v, -e));
}

/// `out` = `f` of the record at `p`, read by `read` ([`scalar_out`]).
///
/// # Safety
/// `p` and `out` as the ffi contract (1-3) gives an export's pointers.
#[inline(always)]
pub(crate) unsafe fn scalar_of<R, T>(
    p: *const R,
    out: *mut f64,
    read: unsafe fn(*const R) -> FfiResult<T>,
    f: impl FnOnce(&T) -> FfiResult<f64>,
) -> rigid_status {
    scalar_out(out, || {
        // SAFETY: `read` takes a pointer that is NULL (rejected) or valid for reads (ffi contract 1).
        f(&unsafe { read(p)? })
    })
}

/// `out` = `f` of the records at `a` and `b`, read by `read` ([`scalar_out`]).
///
/// # Safety
/// `a`, `b` and `out` as the ffi contract (1-3) gives an export's pointers.
#[inline(always)]
pub(crate) unsafe fn scalar_of_pair<R, T>(
    a: *const R,
    b: *const R,
    out: *mut f64,
    read: unsafe fn(*const R) -> FfiResult<T>,
    f: impl FnOnce(&T, &T) -> f64,
) -> rigid_status {
    scalar_out(out, || {
        // SAFETY: `read` takes pointers that are NULL (rejected) or valid for reads (ffi contract 1).
        let (a, b) = unsafe { (read(a)?, read(b)?) };
        Ok(f(&a, &b))
    })
}

#[inline(always)]
pub(crate) unsafe fn read_rotation_quaternion(p: *const rigid_quaternion) -> FfiResult<Quaternion> {
    rotation_quaternion(&input!(read(p)?))
}

/// A row-major 3x3 rotation (checked by [`rotation`]).
#[inline(always)]
pub(crate) unsafe fn read_rotation(p: *const f64) -> FfiResult<Mat3> {
    let m = input!(super::guard::read_matrix_any::<3, 3>(p)?);
    rotation(&m)?;
    Ok(m)
}

/// [`crate::so3::is_rotation`] as a status: NON_FINITE for a NaN or ±∞
/// entry (tested only where the rotation test fails, which they make it do),
/// else NOT_A_ROTATION.
#[inline(always)]
fn rotation(m: &Mat3) -> FfiResult<()> {
    if crate::so3::is_rotation(m) {
        return Ok(());
    }
    finite(m.as_slice())?;
    Err(RIGID_STATUS_NOT_A_ROTATION)
}

/// A row-major 4x4 rigid transform `[R t; 0 0 0 1]`: the last row must be
/// (0, 0, 0, 1) within the rotation tolerance, else `INVALID_ARGUMENT`.
#[inline(always)]
pub(crate) unsafe fn read_homogeneous(p: *const f64) -> FfiResult<(Mat3, Vec3)> {
    let m = input!(super::guard::read_matrix_any::<4, 4>(p)?);
    let tol = crate::tolerance::ROTATION_TOLERANCE;
    let rot: Mat3 = fixed::block::<3, 3>(&m, 0, 0);
    let t = Vec3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]);
    // The entries the rotation test does not see; R's own only where a test
    // fails (it fails on a NaN or ±∞ of R), so that any non-finite entry is
    // NON_FINITE before the other statuses, as one pass over all 16 gave.
    let last = [m[(3, 0)], m[(3, 1)], m[(3, 2)], m[(3, 3)]];
    finite(&[t.x, t.y, t.z, last[0], last[1], last[2], last[3]])?;
    if last.iter().zip([0.0, 0.0, 0.0, 1.0]).any(|(v, e)| (v - e).abs() > tol) {
        finite(rot.as_slice())?;
        return Err(RIGID_STATUS_INVALID_ARGUMENT);
    }
    rotation(&rot)?;
    Ok((rot, t))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `read_homogeneous`: NON_FINITE for a NaN or ±∞ at any of the 16
    /// entries whatever else is wrong, then INVALID_ARGUMENT for a last row
    /// off (0, 0, 0, 1), then NOT_A_ROTATION.
    #[test]
    fn a_homogeneous_matrix_read_reports_non_finite_first() {
        let p = Pose3D::from_xyz_ypr(1.0, -2.0, 3.0, 0.3, -1.2, 2.0);
        let good: [f64; 16] = std::array::from_fn(|k| match (k / 4, k % 4) {
            (3, c) => f64::from(c == 3),
            (r, 3) => p.t[r],
            (r, c) => p.rot[(r, c)],
        });
        // SAFETY: each pointer is to 16 readable doubles.
        let read = |m: &[f64; 16]| unsafe { read_homogeneous(m.as_ptr()) };
        assert_eq!(read(&good), Ok((p.rot, p.t)));
        let with = |changes: &[(usize, f64)]| {
            let mut m = good;
            for &(k, v) in changes {
                m[k] = v;
            }
            read(&m)
        };
        for k in 0..16 {
            for bad in [f64::NAN, f64::INFINITY] {
                assert_eq!(with(&[(k, bad)]), Err(RIGID_STATUS_NON_FINITE), "entry {k}");
                // With a wrong last row, or a matrix that is not a rotation, too.
                for other in [(12, 0.5), (0, good[0] + 0.1)].into_iter().filter(|o| o.0 != k) {
                    assert_eq!(with(&[(k, bad), other]), Err(RIGID_STATUS_NON_FINITE), "entry {k}, {other:?}");
                }
            }
        }
        assert_eq!(with(&[(15, 1.1)]), Err(RIGID_STATUS_INVALID_ARGUMENT));
        assert_eq!(with(&[(13, 0.5), (0, good[0] + 0.1)]), Err(RIGID_STATUS_INVALID_ARGUMENT));
        assert_eq!(with(&[(5, good[5] + 1e-6)]), Err(RIGID_STATUS_NOT_A_ROTATION));
    }

    /// `read_rotation`: a rotation as it is; NON_FINITE for a NaN or ±∞ at
    /// any entry (the rotation test fails on it first), NOT_A_ROTATION for a
    /// finite matrix that is not one, NULL_ARGUMENT for NULL.
    #[test]
    fn a_rotation_read_is_checked_finite_then_orthonormal() {
        let r = Pose3D::from_xyz_ypr(0.0, 0.0, 0.0, 0.3, -1.2, 2.0).rot;
        let rows: [f64; 9] = std::array::from_fn(|k| r[(k / 3, k % 3)]);
        // SAFETY: each pointer is to 9 readable doubles, or NULL.
        let read = |m: &[f64; 9]| unsafe { read_rotation(m.as_ptr()) };
        assert_eq!(read(&rows), Ok(r));
        for k in 0..9 {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut m = rows;
                m[k] = bad;
                assert_eq!(read(&m), Err(RIGID_STATUS_NON_FINITE), "entry {k} = {bad}");
            }
            let mut m = rows;
            m[k] += 1e-6;
            assert_eq!(read(&m), Err(RIGID_STATUS_NOT_A_ROTATION), "entry {k}");
        }
        // A reflection (the last row negated): orthonormal, det −1.
        let mut flipped = rows;
        flipped[6..9].copy_from_slice(&[-rows[6], -rows[7], -rows[8]]);
        assert_eq!(read(&flipped), Err(RIGID_STATUS_NOT_A_ROTATION));
        // SAFETY: NULL is rejected before any read.
        assert_eq!(unsafe { read_rotation(std::ptr::null()) }, Err(RIGID_STATUS_NULL_ARGUMENT));
    }

    /// `read_pose3d_and_angles` is `read_pose3d` and its `yaw_pitch_roll`:
    /// cached angles as stored (a pitch past ±π/2 too), else from R; the
    /// statuses of `to_core`.
    #[test]
    fn angles_read_from_the_record_are_the_core_pose_angles() {
        let good = rigid_pose3d::from_core(&Pose3D::from_xyz_ypr(1.0, -2.0, 3.0, 0.3, -0.2, 0.1));
        use std::f64::consts::PI;
        let far = rigid_pose3d { yaw: 0.3 - PI, pitch: PI + 0.2, roll: 0.1 - PI, ..good };
        let bad = rigid_pose3d { ypr_cached: 1, pitch: f64::NAN, ..good };
        for r in [good, far, rigid_pose3d { ypr_cached: 0, ..good }, bad, rigid_pose3d { ypr_cached: 2, ..good }] {
            // SAFETY: a reference is a valid pointer.
            let got = unsafe { read_pose3d_and_angles(&r) };
            let want = r.to_core().map(|p| (p, p.yaw_pitch_roll()));
            assert_eq!(got, want);
        }
    }

    /// `to_core`, which checks field by field for the status, applies the rule
    /// of `is_valid`: NaN or ±∞ in each double, each cache flag.
    #[test]
    fn to_core_applies_the_validity_rule() {
        let good = rigid_pose3d::from_core(&Pose3D::from_xyz_ypr(1.0, -2.0, 3.0, 0.3, -0.2, 0.1));
        let mut cases = vec![good, rigid_pose3d { ypr_cached: 0, ..good }];
        for k in 0..15 {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                for flag in [0, 1, 2] {
                    let mut p = rigid_pose3d { ypr_cached: flag, ..good };
                    let mut v = [p.x, p.y, p.z, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, p.yaw, p.pitch, p.roll];
                    v[3..12].copy_from_slice(&p.rot);
                    v[k] = bad;
                    (p.x, p.y, p.z) = (v[0], v[1], v[2]);
                    p.rot.copy_from_slice(&v[3..12]);
                    (p.yaw, p.pitch, p.roll) = (v[12], v[13], v[14]);
                    cases.push(p);
                }
            }
        }
        cases.push(rigid_pose3d { ypr_cached: 7, ..good });
        for p in cases {
            assert_eq!(p.to_core().is_ok(), p.is_valid(), "{p:?}");
        }
    }
}

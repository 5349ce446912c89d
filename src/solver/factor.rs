//! The factors of the solver (tutorial §10): the [`Residual`] trait that
//! every factor kind implements, and the kinds rigid ships. A new kind is
//! one type here with its residual, its Jacobians and its variables; the
//! engine (assembly, kernels, gauge, marginals) needs nothing else.
//!
//! Residuals have at most 6 rows and join one to [`MAX_VARIABLES`]
//! variables; each Jacobian block is the residual's derivative with respect
//! to the ⊞ increment of its variable (eq. 10.6 or 10.7 for a pose, `+` for
//! points and vectors), padded to 6x6 with zeros.
#![forbid(unsafe_code)]

use super::{Variable, VariableKind};
use crate::camera::{Bundler, Pinhole, Vec2};
use crate::factors::{self, Increment};
use crate::se3::{self, Mat6, Vec6};
use crate::{Pose3D, Vec3};
use std::any::Any;
use std::fmt::Debug;

/// The most variables a factor joins.
pub const MAX_VARIABLES: usize = 3;

/// A factor's variables: the used slots first, the rest None.
pub type Variables = [Option<usize>; MAX_VARIABLES];

/// The kind of each of a factor's variables (any kind in an unused slot).
pub type Kinds = [VariableKind; MAX_VARIABLES];

/// A residual (padded to 6 rows with zeros) and its Jacobian blocks, one
/// per variable slot (rows padded likewise; columns the variable's
/// dimension, the rest zero; zero for an unused slot).
pub type Linear = (Vec6, [Mat6; MAX_VARIABLES]);

/// A factor kind: `r(x)` of dimension [`Residual::dim`] over the variables
/// [`Residual::variables`], with its exact Jacobians. Derive `Clone`,
/// `PartialEq` and `Debug` and the problem can hold it
/// ([`crate::solver::Problem::add_factor`]).
pub trait Residual: Debug + Send + Sync + 'static {
    /// The residual's dimension, 1 to 6.
    fn dim(&self) -> usize;
    /// The variables the residual depends on, the used slots first.
    fn variables(&self) -> Variables;
    /// The kind each variable must be.
    fn kinds(&self) -> Kinds;
    /// The residual at `x` (padded to 6); None where it is not defined (a
    /// point behind its camera).
    fn residual(&self, x: &[Variable]) -> Option<Vec6>;
    /// The residual and its Jacobians at `x`, the poses incremented on the
    /// side `increment`; None where the residual is not defined.
    fn linearize(&self, x: &[Variable], increment: Increment) -> Option<Linear>;
    /// [`Residual::linearize`] into `out`; false where the residual is not
    /// defined (`out` then unspecified). The engine reads only the rows
    /// below [`Residual::dim`] and, of each block, the columns below its
    /// variable's dimension, and passes the same `out` from factor to
    /// factor: a kind may write those entries alone (no padding, no copy).
    fn linearize_into(&self, x: &[Variable], increment: Increment, out: &mut Linear) -> bool {
        self.linearize(x, increment).map(|l| *out = l).is_some()
    }
}

/// What the problem needs of a factor beyond [`Residual`]: cloning and
/// comparing behind a pointer. Every `Residual + Clone + PartialEq` has it.
pub trait DynResidual: Residual {
    fn clone_box(&self) -> Box<dyn DynResidual>;
    fn eq_dyn(&self, other: &dyn DynResidual) -> bool;
    fn as_any(&self) -> &dyn Any;
}

impl<T: Residual + Clone + PartialEq> DynResidual for T {
    fn clone_box(&self) -> Box<dyn DynResidual> {
        Box::new(self.clone())
    }

    fn eq_dyn(&self, other: &dyn DynResidual) -> bool {
        other.as_any().downcast_ref::<T>() == Some(self)
    }

    fn as_any(&self) -> &dyn Any {
        self
    }
}

impl Clone for Box<dyn DynResidual> {
    fn clone(&self) -> Self {
        self.clone_box()
    }
}

/// Pads an R x C block to 6x6.
pub fn pad<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> Mat6 {
    let mut out = Mat6::zeros();
    out.fixed_view_mut::<R, C>(0, 0).copy_from(m);
    out
}

/// Pads an R-vector to 6.
pub fn pad_vec<const R: usize>(v: &nalgebra::SVector<f64, R>) -> Vec6 {
    let mut out = Vec6::zeros();
    out.fixed_rows_mut::<R>(0).copy_from(v);
    out
}

/// Variable `k` of `x` as a pose (the problem checks the kinds when the
/// factor is added).
pub fn pose(x: &[Variable], k: usize) -> &Pose3D {
    match &x[k] {
        Variable::Pose(p) => p,
        _ => unreachable!("factor variables are checked when added"),
    }
}

/// Variable `k` of `x` as a point.
pub fn point(x: &[Variable], k: usize) -> &Vec3 {
    match &x[k] {
        Variable::Point(p) => p,
        _ => unreachable!("factor variables are checked when added"),
    }
}

/// Variable `k` of `x` as a vector's entries.
pub fn vector(x: &[Variable], k: usize) -> &[f64] {
    match &x[k] {
        Variable::Vector(v) => v.as_slice(),
        _ => unreachable!("factor variables are checked when added"),
    }
}

/// The kinds of a factor of a pose and a point.
pub const POSE_POINT: Kinds = [VariableKind::Pose, VariableKind::Point, VariableKind::Point];

/// Point `point` of `x` in the frame of pose `pose`: `p ⊖ X`.
pub fn local(x: &[Variable], pose_id: usize, point_id: usize) -> Vec3 {
    pose(x, pose_id).inverse_compose_point(point(x, point_id), None, None, None)
}

/// The relative pose `r = log(Z⁻¹·Xᵢ⁻¹·Xⱼ)` ([`factors::between`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Between {
    pub from: usize,
    pub to: usize,
    pub z: Pose3D,
}

impl Residual for Between {
    fn dim(&self) -> usize {
        6
    }
    fn variables(&self) -> Variables {
        [Some(self.from), Some(self.to), None]
    }
    fn kinds(&self) -> Kinds {
        [VariableKind::Pose; MAX_VARIABLES]
    }
    fn residual(&self, x: &[Variable]) -> Option<Vec6> {
        Some(factors::between_residual(pose(x, self.from), pose(x, self.to), &self.z))
    }
    fn linearize(&self, x: &[Variable], increment: Increment) -> Option<Linear> {
        let (r, ji, jj) = factors::between(pose(x, self.from), pose(x, self.to), &self.z, increment);
        Some((r, [ji, jj, Mat6::zeros()]))
    }
    fn linearize_into(&self, x: &[Variable], increment: Increment, out: &mut Linear) -> bool {
        (out.0, out.1[0], out.1[1]) = factors::between(pose(x, self.from), pose(x, self.to), &self.z, increment);
        true
    }
}

/// A pose prior `r = log(Z⁻¹·X)` ([`factors::prior`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Prior {
    pub pose: usize,
    pub z: Pose3D,
}

impl Residual for Prior {
    fn dim(&self) -> usize {
        6
    }
    fn variables(&self) -> Variables {
        [Some(self.pose), None, None]
    }
    fn kinds(&self) -> Kinds {
        [VariableKind::Pose; MAX_VARIABLES]
    }
    fn residual(&self, x: &[Variable]) -> Option<Vec6> {
        Some(se3::log(&self.z.inverse().compose(pose(x, self.pose))))
    }
    fn linearize(&self, x: &[Variable], increment: Increment) -> Option<Linear> {
        let (r, j) = factors::prior(pose(x, self.pose), &self.z, increment);
        Some((r, [j, Mat6::zeros(), Mat6::zeros()]))
    }
}

/// A point seen from a pose, `r = (p ⊖ X) − z` (eq. 10.25,
/// [`factors::point_observation`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointObservation {
    pub pose: usize,
    pub point: usize,
    pub z: Vec3,
}

impl Residual for PointObservation {
    fn dim(&self) -> usize {
        3
    }
    fn variables(&self) -> Variables {
        [Some(self.pose), Some(self.point), None]
    }
    fn kinds(&self) -> Kinds {
        POSE_POINT
    }
    fn residual(&self, x: &[Variable]) -> Option<Vec6> {
        Some(pad_vec(&(local(x, self.pose, self.point) - self.z)))
    }
    fn linearize(&self, x: &[Variable], increment: Increment) -> Option<Linear> {
        let (r, jx, jp) = factors::point_observation(pose(x, self.pose), point(x, self.point), &self.z, increment);
        Some((pad_vec(&r), [pad(&jx), pad(&jp), Mat6::zeros()]))
    }
}

/// A pinhole pixel of a point, `r = h(p ⊖ X) − z` (§11.2–11.3,
/// [`factors::projection`]); undefined behind the camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection {
    pub pose: usize,
    pub point: usize,
    pub camera: Pinhole,
    pub z: Vec2,
}

impl Residual for Projection {
    fn dim(&self) -> usize {
        2
    }
    fn variables(&self) -> Variables {
        [Some(self.pose), Some(self.point), None]
    }
    fn kinds(&self) -> Kinds {
        POSE_POINT
    }
    fn residual(&self, x: &[Variable]) -> Option<Vec6> {
        Some(pad_vec(&(self.camera.project(&local(x, self.pose, self.point))? - self.z)))
    }
    fn linearize(&self, x: &[Variable], increment: Increment) -> Option<Linear> {
        let (r, jx, jp) =
            factors::projection(pose(x, self.pose), point(x, self.point), &self.camera, &self.z, increment)?;
        Some((pad_vec(&r), [pad(&jx), pad(&jp), Mat6::zeros()]))
    }
}

/// A pinhole pixel of a point anchored in a camera (relative bundle
/// adjustment, [`factors::anchored_projection`]): `point` holds the point
/// in the frame of pose `anchor`, seen from pose `pose`. Seen from its
/// anchor itself (`anchor == pose`) the pixel is `h(q) − z`, a function of
/// the point alone. Undefined behind the camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnchoredProjection {
    pub anchor: usize,
    pub pose: usize,
    pub point: usize,
    pub camera: Pinhole,
    pub z: Vec2,
}

impl AnchoredProjection {
    fn seen_by_anchor(&self) -> bool {
        self.anchor == self.pose
    }
}

impl Residual for AnchoredProjection {
    fn dim(&self) -> usize {
        2
    }
    fn variables(&self) -> Variables {
        if self.seen_by_anchor() {
            [Some(self.point), None, None]
        } else {
            [Some(self.anchor), Some(self.pose), Some(self.point)]
        }
    }
    fn kinds(&self) -> Kinds {
        if self.seen_by_anchor() {
            [VariableKind::Point; MAX_VARIABLES]
        } else {
            [VariableKind::Pose, VariableKind::Pose, VariableKind::Point]
        }
    }
    fn residual(&self, x: &[Variable]) -> Option<Vec6> {
        let q = point(x, self.point);
        let l = if self.seen_by_anchor() {
            *q
        } else {
            let w = pose(x, self.anchor).compose_point(q, None, None, None, false);
            pose(x, self.pose).inverse_compose_point(&w, None, None, None)
        };
        Some(pad_vec(&(self.camera.project(&l)? - self.z)))
    }
    fn linearize(&self, x: &[Variable], increment: Increment) -> Option<Linear> {
        let q = point(x, self.point);
        if self.seen_by_anchor() {
            let r = self.camera.project(q)? - self.z;
            return Some((pad_vec(&r), [pad(&self.camera.jacobian(q)?), Mat6::zeros(), Mat6::zeros()]));
        }
        let (r, ja, jc, jq) = factors::anchored_projection(
            pose(x, self.anchor),
            pose(x, self.pose),
            q,
            &self.camera,
            &self.z,
            increment,
        )?;
        Some((pad_vec(&r), [pad(&ja), pad(&jc), pad(&jq)]))
    }
}

/// A prior on a vector variable, `r = v − z` (`z` as long as the vector);
/// its Jacobian is I.
#[derive(Clone, Debug, PartialEq)]
pub struct VectorPrior {
    pub vector: usize,
    pub z: Vec6,
    pub dim: usize,
}

impl Residual for VectorPrior {
    fn dim(&self) -> usize {
        self.dim
    }
    fn variables(&self) -> Variables {
        [Some(self.vector), None, None]
    }
    fn kinds(&self) -> Kinds {
        [VariableKind::Vector(self.dim); MAX_VARIABLES]
    }
    fn residual(&self, x: &[Variable]) -> Option<Vec6> {
        let v = vector(x, self.vector);
        Some(Vec6::from_fn(|r, _| if r < self.dim { v[r] - self.z[r] } else { 0.0 }))
    }
    fn linearize(&self, x: &[Variable], _: Increment) -> Option<Linear> {
        let j = Mat6::from_fn(|r, c| if r == c && r < self.dim { 1.0 } else { 0.0 });
        Some((self.residual(x)?, [j, Mat6::zeros(), Mat6::zeros()]))
    }
}

/// A point seen from a pose through a plane: the signed distance of the
/// point from the plane `n·l = d` of the pose's frame, `r = n·(p ⊖ X) − d`
/// (1 row; `n` a unit normal). Its Jacobians are the first row of
/// [`factors::point_observation`]'s, turned by nᵀ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointOnPlane {
    pub pose: usize,
    pub point: usize,
    pub normal: Vec3,
    pub offset: f64,
}

impl Residual for PointOnPlane {
    fn dim(&self) -> usize {
        1
    }
    fn variables(&self) -> Variables {
        [Some(self.pose), Some(self.point), None]
    }
    fn kinds(&self) -> Kinds {
        POSE_POINT
    }
    fn residual(&self, x: &[Variable]) -> Option<Vec6> {
        Some(pad_vec(&nalgebra::Vector1::new(self.normal.dot(&local(x, self.pose, self.point)) - self.offset)))
    }
    fn linearize(&self, x: &[Variable], increment: Increment) -> Option<Linear> {
        let (l, jx, jp) =
            factors::point_observation(pose(x, self.pose), point(x, self.point), &Vec3::zeros(), increment);
        let nt = self.normal.transpose();
        let r = nalgebra::Vector1::new(self.normal.dot(&l) - self.offset);
        Some((pad_vec(&r), [pad(&(nt * jx)), pad(&(nt * jp)), Mat6::zeros()]))
    }
}

/// A pixel of a point seen by a Bundler camera (BAL's model), `r = u(p ⊖ X)
/// − z` ([`factors::bundler_projection`]): the camera's pose, the point and
/// the camera's intrinsics `[f, k1, k2]` (a vector of 3, which cameras may
/// share); undefined behind the camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BundlerProjection {
    pub pose: usize,
    pub point: usize,
    pub intrinsics: usize,
    pub z: Vec2,
}

impl BundlerProjection {
    fn camera(&self, x: &[Variable]) -> Bundler {
        Bundler::from_slice(vector(x, self.intrinsics))
    }
}

impl Residual for BundlerProjection {
    fn dim(&self) -> usize {
        2
    }
    fn variables(&self) -> Variables {
        [Some(self.pose), Some(self.point), Some(self.intrinsics)]
    }
    fn kinds(&self) -> Kinds {
        [VariableKind::Pose, VariableKind::Point, VariableKind::Vector(3)]
    }
    fn residual(&self, x: &[Variable]) -> Option<Vec6> {
        Some(pad_vec(&(self.camera(x).project(&local(x, self.pose, self.point))? - self.z)))
    }
    fn linearize(&self, x: &[Variable], increment: Increment) -> Option<Linear> {
        let mut out = (Vec6::zeros(), [Mat6::zeros(); MAX_VARIABLES]);
        self.linearize_into(x, increment, &mut out).then_some(out)
    }
    fn linearize_into(&self, x: &[Variable], increment: Increment, out: &mut Linear) -> bool {
        let camera = self.camera(x);
        let Some((r, jx, jp, jk)) =
            factors::bundler_projection(pose(x, self.pose), point(x, self.point), &camera, &self.z, increment)
        else {
            return false;
        };
        out.0.fixed_rows_mut::<2>(0).copy_from(&r);
        out.1[0].fixed_view_mut::<2, 6>(0, 0).copy_from(&jx);
        out.1[1].fixed_view_mut::<2, 3>(0, 0).copy_from(&jp);
        out.1[2].fixed_view_mut::<2, 3>(0, 0).copy_from(&jk);
        true
    }
}

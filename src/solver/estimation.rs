//! Single-pose estimation on the §10 engine ([`crate::solver`]): a camera
//! pose from 2D–3D matches (PnP, pinhole, §11) and a rigid transform from
//! 3D–3D matches (registration), each a closed-form start refined on the
//! manifold, with the pose's covariance from the same normal equations.
#![forbid(unsafe_code)]

use crate::camera::{Pinhole, Vec2};
use crate::extras::average::nearest_rotation;
use crate::se3::Mat6;
use crate::solver::{Mat2, Options, Problem, ProblemError, Summary, Variable};
use crate::{Mat3, Pose3D, Vec3};
use nalgebra::{DMatrix, SMatrix};

/// Why a pose cannot be estimated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EstimationError {
    /// Fewer matches than the method needs (PnP without a start: 6;
    /// registration: 3), or σ ≤ 0.
    TooFew,
    /// The matches do not determine the pose: collinear points, or (PnP
    /// without a start) coplanar ones, whose DLT is degenerate.
    Degenerate,
    /// An input is NaN or infinite.
    NonFinite,
    /// A point is behind the camera at the start (PnP).
    BehindCamera,
    /// The refinement failed (the problem's error).
    Solver(ProblemError),
}

/// A pose, its 6x6 covariance over the left increment (rigid's (t, ω)
/// order; infinite entries where σ²·(JᵀJ)⁻¹ is beyond the double range),
/// and what the refinement did.
#[derive(Clone, Debug, PartialEq)]
pub struct Estimate {
    pub pose: Pose3D,
    pub covariance: Mat6,
    pub summary: Summary,
}

fn finite<const N: usize>(v: &[SMatrix<f64, N, 1>]) -> bool {
    v.iter().all(|p| p.iter().all(|x| x.is_finite()))
}

/// Horn's closed form (Umeyama's, without scale): the pose X minimizing
/// Σ‖wᵢ − X⊕lᵢ‖², from the SVD of the centred cross-covariance.
pub fn horn(local: &[Vec3], world: &[Vec3]) -> Result<Pose3D, EstimationError> {
    if local.len() != world.len() || local.len() < 3 {
        return Err(EstimationError::TooFew);
    }
    if !finite(local) || !finite(world) {
        return Err(EstimationError::NonFinite);
    }
    let n = local.len() as f64;
    let (cl, cw) = (local.iter().sum::<Vec3>() / n, world.iter().sum::<Vec3>() / n);
    let mut h = Mat3::zeros();
    for (l, w) in local.iter().zip(world) {
        h += (w - cw) * (l - cl).transpose();
    }
    // Rank < 2 (all points on a line): the rotation about it is free.
    let s = h.singular_values();
    let spread = s[1] > 1e-12 * s[0];
    if !spread {
        return Err(EstimationError::Degenerate);
    }
    let r = nearest_rotation(&h).map_err(|_| EstimationError::Degenerate)?;
    Ok(Pose3D::from_rotation_translation(r, cw - r * cl))
}

/// The camera pose (in the world) from the DLT of the projections: the 3x4
/// matrix [Rᵀ | −Rᵀt] up to scale, from the null vector of the 2n x 12
/// system in normalized coordinates (world points centred and scaled),
/// then the nearest rotation. Needs 6 matches not on one plane.
pub fn dlt(pixels: &[Vec2], points: &[Vec3], camera: &Pinhole) -> Result<Pose3D, EstimationError> {
    if pixels.len() != points.len() || points.len() < 6 {
        return Err(EstimationError::TooFew);
    }
    let n = points.len();
    let c = points.iter().sum::<Vec3>() / n as f64;
    let scale = points.iter().map(|p| (p - c).norm()).sum::<f64>() / n as f64 / 3f64.sqrt();
    let spread = scale > 0.0;
    if !spread {
        return Err(EstimationError::Degenerate);
    }
    let mut ata = SMatrix::<f64, 12, 12>::zeros();
    for (uv, p) in pixels.iter().zip(points) {
        let q = (p - c) / scale;
        let (x, y) = ((uv.x - camera.cx) / camera.fx, (uv.y - camera.cy) / camera.fy);
        let ph = [q.x, q.y, q.z, 1.0];
        let mut r1 = SMatrix::<f64, 1, 12>::zeros();
        let mut r2 = SMatrix::<f64, 1, 12>::zeros();
        for k in 0..4 {
            r1[k] = ph[k];
            r1[8 + k] = -x * ph[k];
            r2[4 + k] = ph[k];
            r2[8 + k] = -y * ph[k];
        }
        ata += r1.transpose() * r1 + r2.transpose() * r2;
    }
    let eig = nalgebra::SymmetricEigen::new(ata);
    let mut order: Vec<usize> = (0..12).collect();
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    // A second null vector: the points do not fix the 3x4 matrix (coplanar).
    let unique = eig.eigenvalues[order[1]] > 1e-10 * eig.eigenvalues[order[11]];
    if !unique {
        return Err(EstimationError::Degenerate);
    }
    let m = eig.eigenvectors.column(order[0]);
    let mut a = Mat3::from_fn(|r, k| m[4 * r + k]);
    let mut b = Vec3::new(m[3], m[7], m[11]);
    if a.determinant() < 0.0 {
        a = -a;
        b = -b;
    }
    let s = a.singular_values().mean();
    let r_cw = nearest_rotation(&a).map_err(|_| EstimationError::Degenerate)?;
    // [A | b] acts on the normalized point (p − c)/scale.
    let t_cw = b / s * scale - r_cw * c;
    let rot = r_cw.transpose();
    Ok(Pose3D::from_rotation_translation(rot, -(rot * t_cw)))
}

/// The pose's covariance over the left increment, whatever side `options`
/// solved with, scaled by σ² (a covariance beyond the double range comes
/// out infinite).
fn covariance(p: &Problem, options: &Options, sigma: f64) -> Result<Mat6, EstimationError> {
    let left = Options { increment: crate::factors::Increment::Left, ..*options };
    let cov = p.marginal_covariances(&left, &[0]).map_err(EstimationError::Solver)?;
    let m: DMatrix<f64> = cov.into_iter().next().flatten().ok_or(EstimationError::Solver(ProblemError::Singular))?;
    Ok(Mat6::from_fn(|r, c| m[(r, c)] * sigma * sigma))
}

/// Solves the problem `build` makes with the information weight 1/σ², and
/// takes the covariance from its factorization, or, where 1/σ² underflows
/// the factorization, from the problem `build` makes with weight 1 at the
/// solution, scaled by σ².
fn estimate(
    build: impl Fn(f64) -> Result<Problem, ProblemError>,
    sigma: f64,
    options: &Options,
) -> Result<Estimate, EstimationError> {
    let mut p = build(1.0 / (sigma * sigma)).map_err(EstimationError::Solver)?;
    let summary = p.optimize(options).map_err(|e| match e {
        ProblemError::BehindCamera(_) => EstimationError::BehindCamera,
        e => EstimationError::Solver(e),
    })?;
    let Some(&solved @ Variable::Pose(pose)) = p.variable(0) else {
        return Err(EstimationError::Solver(ProblemError::WrongKind(0)));
    };
    // The covariance of the weighted problem, unless its information
    // underflows (a singular or non-finite result): then the unit one's.
    let covariance = match covariance(&p, options, 1.0) {
        Ok(c) if c.iter().all(|v| v.is_finite()) => c,
        _ => {
            let mut unit = build(1.0).map_err(EstimationError::Solver)?;
            unit.set_variable(0, &solved).map_err(EstimationError::Solver)?;
            covariance(&unit, options, sigma)?
        }
    };
    Ok(Estimate { pose, covariance, summary })
}

/// PnP: the camera pose X (in the world) minimizing Σ‖h(pᵢ ⊖ X) − uvᵢ‖²/σ²
/// (tutorial §11), from `initial` or, when None, from [`dlt`]; the
/// covariance is for pixels of standard deviation `sigma` (px).
pub fn pnp(
    pixels: &[Vec2],
    points: &[Vec3],
    camera: &Pinhole,
    sigma: f64,
    initial: Option<&Pose3D>,
    options: &Options,
) -> Result<Estimate, EstimationError> {
    if !finite(pixels) || !finite(points) || !sigma.is_finite() {
        return Err(EstimationError::NonFinite);
    }
    let positive = sigma > 0.0;
    if pixels.len() != points.len() || points.len() < 3 || !positive {
        return Err(EstimationError::TooFew);
    }
    let start = match initial {
        Some(x) => *x,
        None => dlt(pixels, points, camera)?,
    };
    let build = |weight: f64| {
        let mut p = Problem::new();
        p.add_pose(&start, false)?;
        for (uv, w) in pixels.iter().zip(points) {
            let id = p.add_point(w, true)?;
            p.add_projection(0, id, camera, uv, &(Mat2::identity() * weight))?;
        }
        Ok(p)
    };
    estimate(build, sigma, options)
}

/// Registration: the pose X minimizing Σ‖(wᵢ ⊖ X) − lᵢ‖²/σ² (eq. 10.25)
/// over matches of points `local` (in X's frame) and `world`, from
/// [`horn`]; the covariance is for coordinates of standard deviation
/// `sigma`.
pub fn register(local: &[Vec3], world: &[Vec3], sigma: f64, options: &Options) -> Result<Estimate, EstimationError> {
    if !sigma.is_finite() {
        return Err(EstimationError::NonFinite);
    }
    let positive = sigma > 0.0;
    if !positive {
        return Err(EstimationError::TooFew);
    }
    let start = horn(local, world)?;
    let build = |weight: f64| {
        let mut p = Problem::new();
        p.add_pose(&start, false)?;
        for (l, w) in local.iter().zip(world) {
            let id = p.add_point(w, true)?;
            p.add_point_observation(0, id, l, &(Mat3::identity() * weight))?;
        }
        Ok(p)
    };
    estimate(build, sigma, options)
}

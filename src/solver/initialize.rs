//! The chordal initialization of a pose graph (Carlone, Tron, Daniilidis,
//! Dellaert, "Initialization techniques for 3D SLAM: a survey on rotation
//! estimation and its use in pose graph optimization", ICRA 2015; GTSAM's
//! `InitializePose3`): the rotations first, as the unconstrained 3x3
//! matrices nearest every relative rotation in the Frobenius norm, each
//! projected onto SO(3); then the translations, linear once the rotations
//! are known. Two sparse linear solves, no iteration, and no start needed:
//! it reaches the basin of the minimum where the local methods from a
//! file's start stall (torus3D, sphere_bignoise_vertex3: docs/solver.md).
#![forbid(unsafe_code)]

use super::factor::{Between, Prior};
use super::linear::{Layout, SLOT_PAIRS, Solver};
use super::{Problem, Variable};
use crate::average::nearest_rotation;
use crate::geometry::fixed;
use crate::se3::Mat6;
use crate::{Mat3, Pose3D, Vec3};

/// A 3x3 block padded to the layout's 6x6.
fn pad3(m: &Mat3) -> Mat6 {
    let mut out = Mat6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(m);
    out
}

/// The relative-pose and prior factors of a pure pose graph: (from, to, Z,
/// Ω), `to` None for a prior; None when another factor or a free point is
/// there.
type Edge<'a> = (usize, Option<usize>, &'a Pose3D, &'a Mat6);

fn edges(p: &Problem) -> Option<Vec<Edge<'_>>> {
    let free_point = p.values.iter().zip(&p.fixed).any(|(v, &f)| !f && matches!(v, Variable::Point(_)));
    if free_point {
        return None;
    }
    p.factors
        .iter()
        .map(|f| {
            let any = f.residual.as_any();
            if let Some(b) = any.downcast_ref::<Between>() {
                Some((b.from, Some(b.to), &b.z, &*f.information))
            } else {
                any.downcast_ref::<Prior>().map(|q| (q.pose, None, &q.z, &*f.information))
            }
        })
        .collect()
}

/// The poses of a pure pose graph (relative-pose factors and pose priors,
/// anchored by fixed poses or priors) from the chordal relaxation: the
/// problem's values with every free pose replaced; fixed variables keep
/// theirs. None when the problem has other factors or free points, or
/// when a linear system is singular (an edge whose rotation or translation
/// information is zero where it is the only link).
///
/// Rotations: with x the transpose of one row of a rotation, `Rⱼ ≈ Rᵢ·R_z`
/// gives `xⱼ ≈ R_zᵀ·xᵢ` for each of the three rows, one linear system for
/// the three, each edge weighted by the mean of its rotation information's
/// diagonal; then each 3x3 estimate is projected onto SO(3). Translations:
/// `tⱼ ≈ tᵢ + Rᵢ·t_z`, weighted by the translation block of the
/// information turned into the world frame, `(RᵢR_z)·Ω_tt·(RᵢR_z)ᵀ`
/// (the residual's translation is `(RᵢR_z)ᵀ(tⱼ − tᵢ − Rᵢt_z)` to first
/// order). Priors `log(Z⁻¹X)` enter as edges from a fixed Z.
pub fn initialize(p: &Problem) -> Option<Vec<Variable>> {
    chordal(p, None)
}

/// [`initialize`], leaving its fill-reducing ordering to `then`, the
/// problem's layout ([`Layout::adopt_ordering`]).
pub(super) fn chordal(p: &Problem, then: Option<&Layout>) -> Option<Vec<Variable>> {
    let edges = edges(p)?;
    let n = p.values.len();
    let pose = |k: usize| match &p.values[k] {
        Variable::Pose(x) => *x,
        _ => Pose3D::identity(),
    };
    let pairs: Vec<_> = edges.iter().map(|&(i, j, _, _)| [Some(i), j, None]).collect();
    let layout = Layout::new(vec![3; n], &p.fixed, &pairs);
    if layout.dim == 0 {
        return None;
    }
    let col = |k: usize| layout.column[k];
    let add_rhs = |b: &mut [f64], k: usize, v: &Vec3| {
        if let Some(c) = col(k) {
            for r in 0..3 {
                b[c + r] += v[r];
            }
        }
    };
    let lower = |h: &mut [f64], e: usize, i: usize, j: usize, block_ji: &Mat3| {
        // block_ji is H[j, i]; the layout holds the block of the higher index.
        if i < j {
            layout.add_lower(h, SLOT_PAIRS.len() * e, i, j, &pad3(block_ji));
        } else {
            layout.add_lower(h, SLOT_PAIRS.len() * e, j, i, &pad3(&block_ji.transpose()));
        }
    };

    // The rotations, row by row: x = (row a of R)ᵀ.
    let (mut h, _) = layout.zeros();
    let mut b: [Vec<f64>; 3] = std::array::from_fn(|_| vec![0.0; layout.dim]);
    for (e, &(i, j, z, info)) in edges.iter().enumerate() {
        let w = (info[(3, 3)] + info[(4, 4)] + info[(5, 5)]) / 3.0;
        let a = z.rot.transpose();
        let wi = pad3(&(Mat3::identity() * w));
        layout.add_diagonal(&mut h, i, &wi);
        let Some(j) = j else {
            // A prior: xᵢ ≈ (row of R_z)ᵀ.
            for (r, br) in b.iter_mut().enumerate() {
                add_rhs(br, i, &(z.rot.row(r).transpose() * w));
            }
            continue;
        };
        layout.add_diagonal(&mut h, j, &wi);
        if col(i).is_some() && col(j).is_some() {
            lower(&mut h, e, i, j, &(-a * w));
        }
        for (r, br) in b.iter_mut().enumerate() {
            if col(i).is_none() {
                add_rhs(br, j, &(a * pose(i).rot.row(r).transpose() * w));
            }
            if col(j).is_none() {
                add_rhs(br, i, &(a.transpose() * pose(j).rot.row(r).transpose() * w));
            }
        }
    }
    // One symbolic analysis for the two systems, which share a pattern.
    let mut solver = Solver::new(&layout, &[])?;
    if let Some(then) = then {
        then.adopt_ordering(&layout);
    }
    let rows = {
        let mut chol = solver.factor(&h)?;
        [chol.solve(&b[0])?, chol.solve(&b[1])?, chol.solve(&b[2])?]
    };
    let mut rot: Vec<Mat3> = (0..n).map(|k| pose(k).rot).collect();
    for (k, r) in rot.iter_mut().enumerate() {
        if let Some(c) = col(k) {
            let m = Mat3::from_fn(|a, q| rows[a][c + q]);
            *r = nearest_rotation(&m).ok()?;
        }
    }

    // The translations, with the rotations known.
    let (mut h, _) = layout.zeros();
    let mut b = vec![0.0; layout.dim];
    for (e, &(i, j, z, info)) in edges.iter().enumerate() {
        let omega = fixed::block::<3, 3>(info, 0, 0);
        let Some(j) = j else {
            let w = z.rot * omega * z.rot.transpose();
            layout.add_diagonal(&mut h, i, &pad3(&w));
            add_rhs(&mut b, i, &(w * z.t));
            continue;
        };
        let frame = rot[i] * z.rot;
        let w = frame * omega * frame.transpose();
        let c = rot[i] * z.t;
        layout.add_diagonal(&mut h, i, &pad3(&w));
        layout.add_diagonal(&mut h, j, &pad3(&w));
        if col(i).is_some() && col(j).is_some() {
            lower(&mut h, e, i, j, &-w);
        }
        match (col(i), col(j)) {
            (Some(_), Some(_)) => {
                add_rhs(&mut b, j, &(w * c));
                add_rhs(&mut b, i, &-(w * c));
            }
            (None, _) => add_rhs(&mut b, j, &(w * (pose(i).t + c))),
            (_, None) => add_rhs(&mut b, i, &(w * (pose(j).t - c))),
        }
    }
    let t = solver.factor(&h)?.solve(&b)?;
    let mut out = p.values.clone();
    for (k, v) in out.iter_mut().enumerate() {
        if let Some(c) = col(k) {
            *v = Variable::Pose(Pose3D::from_rotation_translation(rot[k], Vec3::new(t[c], t[c + 1], t[c + 2])));
        }
    }
    Some(out)
}

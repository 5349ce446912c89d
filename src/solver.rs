//! On-manifold least squares (tutorial §10): Gauss–Newton and
//! Levenberg–Marquardt over a product of SE(3) poses and R³ points (§10.2),
//! with the factors of [`crate::factors`] and pinhole projections (§11),
//! robust kernels, fixed variables (the gauge), a per-iteration report, and
//! marginal covariances from the factorization of the normal equations.
//!
//! The cost is `F = ½ Σ ρ(rₖᵀ Ωₖ rₖ)`; χ² = 2F without a kernel. A pose is
//! updated by `x ← e^ε·x` (eq. 10.6; [`Increment::Right`] for eq. 10.7), a
//! point by `p ← p + δ`. Levenberg–Marquardt damps with `λ·diag(H)`
//! (Marquardt's scaling, the diagonal clamped to [1e-6, 1e32] as in Ceres)
//! and updates λ by Nielsen's rule; a rejected step keeps the linearization.
//!
//! The normal equations `H δ = −g` are assembled in the lower triangle of a
//! sparse matrix whose pattern is computed once per solve; faer's sparse
//! Cholesky orders it (AMD), analyses it once and factors it numerically at
//! each trial (supernodal when the fill pays for it). Systems of at most
//! [`DENSE_MAX`] unknowns are factored densely.
#![forbid(unsafe_code)]

use crate::camera::{Pinhole, Vec2};
use crate::factors::{self, Increment};
use crate::se3::{self, Mat6, Vec6};
use crate::{Mat3, Pose3D, Vec3};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::cholesky::{LltRef, SymbolicCholesky, factorize_symbolic_cholesky};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, Par, Side};
use nalgebra::{DMatrix, Matrix2};
use std::time::Instant;

pub type Mat2 = Matrix2<f64>;

/// Systems of at most this many unknowns are factored densely.
pub const DENSE_MAX: usize = 96;

/// A robust kernel ρ on the squared Mahalanobis norm `s = rᵀΩr` of a factor:
/// the cost is `½ Σ ρ(sₖ)`, linearized by the weights `ρ'(sₖ)` (iteratively
/// reweighted least squares).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Robust {
    /// ρ(s) = s.
    None,
    /// ρ(s) = s for s ≤ δ², else 2δ√s − δ² (linear in the norm beyond δ).
    Huber(f64),
    /// ρ(s) = δ²·ln(1 + s/δ²).
    Cauchy(f64),
}

impl Robust {
    /// (ρ(s), ρ'(s)).
    pub fn rho(self, s: f64) -> (f64, f64) {
        match self {
            Robust::None => (s, 1.0),
            Robust::Huber(d) if s <= d * d => (s, 1.0),
            Robust::Huber(d) => (2.0 * d * s.sqrt() - d * d, d / s.sqrt()),
            Robust::Cauchy(d) => {
                let d2 = d * d;
                (d2 * (s / d2).ln_1p(), 1.0 / (1.0 + s / d2))
            }
        }
    }

    fn valid(self) -> bool {
        match self {
            Robust::None => true,
            Robust::Huber(d) | Robust::Cauchy(d) => d.is_finite() && d > 0.0,
        }
    }
}

/// The method and its stopping rules.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Levenberg–Marquardt (else Gauss–Newton, undamped).
    pub levenberg_marquardt: bool,
    pub max_iterations: usize,
    /// Stop when ‖g‖∞ ≤ this (g = Σ w Jᵀ Ω r, the cost's gradient).
    pub gradient_tolerance: f64,
    /// Stop when ‖δ‖ ≤ this · (‖x‖ + this), x the stacked logs of the free
    /// poses and the free points.
    pub step_tolerance: f64,
    /// Stop when an accepted step lowers F by at most this · F.
    pub cost_tolerance: f64,
    /// λ₀, the first damping (on diag(H), so dimensionless).
    pub initial_damping: f64,
    /// The kernel of every factor.
    pub robust: Robust,
    /// The side of the pose increment.
    pub increment: Increment,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            levenberg_marquardt: true,
            max_iterations: 100,
            gradient_tolerance: 1e-10,
            step_tolerance: 1e-12,
            cost_tolerance: 1e-12,
            initial_damping: 1e-4,
            robust: Robust::None,
            increment: Increment::Left,
        }
    }
}

impl Options {
    fn valid(&self) -> bool {
        let tol = |t: f64| t.is_finite() && t >= 0.0;
        tol(self.gradient_tolerance)
            && tol(self.step_tolerance)
            && tol(self.cost_tolerance)
            && self.initial_damping.is_finite()
            && self.initial_damping > 0.0
            && self.robust.valid()
    }
}

/// One iteration: the cost after it, ‖g‖∞ and ‖δ‖ of its linearization, λ,
/// whether its step was accepted, and the seconds since the solve began.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Iteration {
    pub cost: f64,
    pub gradient_norm: f64,
    pub step_norm: f64,
    pub damping: f64,
    pub accepted: bool,
    pub seconds: f64,
}

/// Why the optimization stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    Gradient,
    Step,
    Cost,
    MaxIterations,
    /// No free variable, or no factor.
    NothingToDo,
    /// The normal equations could not be factored, even damped by 1e16
    /// (Levenberg–Marquardt) or undamped (Gauss–Newton): a direction the
    /// factors do not constrain.
    Singular,
    /// The per-iteration callback asked to stop.
    Interrupted,
}

/// Where the time of a solve went, in seconds.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Timing {
    /// The sparsity pattern, the fill-reducing ordering and the symbolic
    /// factorization (once per solve).
    pub symbolic: f64,
    /// Residuals, Jacobians and the assembly of H and g.
    pub linearize: f64,
    /// Numeric factorizations and triangular solves.
    pub factorize: f64,
    /// Costs of the trial steps.
    pub evaluate: f64,
    pub total: f64,
}

/// What a solve did.
#[derive(Clone, Debug, PartialEq)]
pub struct Summary {
    pub initial_cost: f64,
    pub final_cost: f64,
    pub iterations: Vec<Iteration>,
    pub stop: Stop,
    pub timing: Timing,
    /// Unknowns, and the entries of the Cholesky factor (0 when dense).
    pub unknowns: usize,
    pub factor_entries: usize,
}

/// Why a problem cannot be built or solved; the problem is unchanged.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProblemError {
    /// A factor or a call names no variable of the problem.
    UnknownVariable(usize),
    /// A factor names a point where it needs a pose, or the reverse.
    WrongKind(usize),
    /// A relative-pose factor between a pose and itself.
    SameVariable(usize),
    /// An input, or the initial cost, is not finite.
    NonFinite,
    /// An information matrix is not symmetric positive semi-definite.
    NotPositiveSemiDefinite,
    /// A connected group of free variables with no fixed variable and no
    /// prior (the gauge is free), or a free variable without factors.
    Unconstrained(usize),
    /// A projection factor's point is not in front of its camera at the
    /// initial estimate.
    BehindCamera(usize),
    /// An option out of its range (a negative or NaN tolerance, λ₀ ≤ 0, a
    /// kernel width ≤ 0).
    InvalidOption,
    /// The normal equations are not positive definite (marginals).
    Singular,
}

/// A variable and its value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Variable {
    Pose(Pose3D),
    Point(Vec3),
}

impl Variable {
    fn is_finite(&self) -> bool {
        match self {
            Variable::Pose(p) => finite_pose(p),
            Variable::Point(p) => p.iter().all(|v| v.is_finite()),
        }
    }

    fn dim(&self) -> usize {
        match self {
            Variable::Pose(_) => 6,
            Variable::Point(_) => 3,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    Between { from: usize, to: usize, z: Pose3D },
    Prior { pose: usize, z: Pose3D },
    PointObservation { pose: usize, point: usize, z: Vec3 },
    Projection { pose: usize, point: usize, camera: Pinhole, z: Vec2 },
}

/// A factor: its kind and its information, padded to 6x6 with zeros.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Factor {
    kind: Kind,
    information: Mat6,
}

/// A residual (padded to 6 with zeros) and its Jacobian blocks (rows padded
/// likewise, columns the variable's dimension).
type Linear = (Vec6, [Mat6; 2]);

fn pad<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> Mat6 {
    let mut out = Mat6::zeros();
    out.fixed_view_mut::<R, C>(0, 0).copy_from(m);
    out
}

fn pad_vec<const R: usize>(v: &nalgebra::SVector<f64, R>) -> Vec6 {
    let mut out = Vec6::zeros();
    out.fixed_rows_mut::<R>(0).copy_from(v);
    out
}

impl Factor {
    /// The factor's variables; the second is None for a prior.
    fn variables(&self) -> [Option<usize>; 2] {
        match self.kind {
            Kind::Between { from, to, .. } => [Some(from), Some(to)],
            Kind::Prior { pose, .. } => [Some(pose), None],
            Kind::PointObservation { pose, point, .. } | Kind::Projection { pose, point, .. } => {
                [Some(pose), Some(point)]
            }
        }
    }

    /// The factor's pose and point arguments.
    fn pose(x: &[Variable], k: usize) -> &Pose3D {
        match &x[k] {
            Variable::Pose(p) => p,
            Variable::Point(_) => unreachable!("factor variables are checked when added"),
        }
    }

    fn point(x: &[Variable], k: usize) -> &Vec3 {
        match &x[k] {
            Variable::Point(p) => p,
            Variable::Pose(_) => unreachable!("factor variables are checked when added"),
        }
    }

    /// The residual alone (padded to 6); None when a projected point is
    /// behind the camera.
    fn residual(&self, x: &[Variable]) -> Option<Vec6> {
        let (pose, point) = (Self::pose, Self::point);
        Some(match &self.kind {
            Kind::Between { from, to, z } => factors::between_residual(pose(x, *from), pose(x, *to), z),
            Kind::Prior { pose: k, z } => se3::log(&z.inverse().compose(pose(x, *k))),
            Kind::PointObservation { pose: a, point: b, z } => {
                pad_vec(&(pose(x, *a).inverse_compose_point(point(x, *b), None, None, None) - z))
            }
            Kind::Projection { pose: a, point: b, camera, z } => {
                let l = pose(x, *a).inverse_compose_point(point(x, *b), None, None, None);
                pad_vec(&(camera.project(&l)? - z))
            }
        })
    }

    /// The residual and its Jacobians; None when a projected point is
    /// behind the camera.
    fn linearize(&self, x: &[Variable], increment: Increment) -> Option<Linear> {
        let (pose, point) = (Self::pose, Self::point);
        Some(match &self.kind {
            Kind::Between { from, to, z } => {
                let (r, ji, jj) = factors::between(pose(x, *from), pose(x, *to), z, increment);
                (r, [ji, jj])
            }
            Kind::Prior { pose: k, z } => {
                let (r, j) = factors::prior(pose(x, *k), z, increment);
                (r, [j, Mat6::zeros()])
            }
            Kind::PointObservation { pose: a, point: b, z } => {
                let (r, jx, jp) = factors::point_observation(pose(x, *a), point(x, *b), z, increment);
                (pad_vec(&r), [pad(&jx), pad(&jp)])
            }
            Kind::Projection { pose: a, point: b, camera, z } => {
                let (r, jx, jp) = factors::projection(pose(x, *a), point(x, *b), camera, z, increment)?;
                (pad_vec(&r), [pad(&jx), pad(&jp)])
            }
        })
    }
}

/// A factor's information: finite (else NonFinite), symmetric positive
/// semi-definite ([`crate::gaussian::check_information`]).
fn symmetric_psd<const N: usize>(m: &nalgebra::SMatrix<f64, N, N>) -> Result<(), ProblemError> {
    if !m.iter().all(|v| v.is_finite()) {
        return Err(ProblemError::NonFinite);
    }
    crate::gaussian::check_information(m).map_err(|_| ProblemError::NotPositiveSemiDefinite)
}

fn finite_pose(p: &Pose3D) -> bool {
    p.rot.iter().chain(p.t.iter()).all(|v| v.is_finite())
}

/// A least-squares problem: variables (poses and points, each free or fixed)
/// and the factors between them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Problem {
    values: Vec<Variable>,
    fixed: Vec<bool>,
    factors: Vec<Factor>,
}

impl Problem {
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a variable and returns its index.
    pub fn add_variable(&mut self, value: &Variable, fixed: bool) -> Result<usize, ProblemError> {
        if !value.is_finite() {
            return Err(ProblemError::NonFinite);
        }
        self.values.push(*value);
        self.fixed.push(fixed);
        Ok(self.values.len() - 1)
    }

    /// Adds a pose variable and returns its index.
    pub fn add_pose(&mut self, pose: &Pose3D, fixed: bool) -> Result<usize, ProblemError> {
        self.add_variable(&Variable::Pose(*pose), fixed)
    }

    /// Adds a point variable and returns its index.
    pub fn add_point(&mut self, point: &Vec3, fixed: bool) -> Result<usize, ProblemError> {
        self.add_variable(&Variable::Point(*point), fixed)
    }

    pub fn variable_count(&self) -> usize {
        self.values.len()
    }

    pub fn factor_count(&self) -> usize {
        self.factors.len()
    }

    pub fn variable(&self, k: usize) -> Option<&Variable> {
        self.values.get(k)
    }

    pub fn is_fixed(&self, k: usize) -> Option<bool> {
        self.fixed.get(k).copied()
    }

    /// Fixes or frees variable `k`.
    pub fn set_fixed(&mut self, k: usize, fixed: bool) -> Result<(), ProblemError> {
        *self.fixed.get_mut(k).ok_or(ProblemError::UnknownVariable(k))? = fixed;
        Ok(())
    }

    /// Replaces the value of variable `k` by one of the same kind.
    pub fn set_variable(&mut self, k: usize, value: &Variable) -> Result<(), ProblemError> {
        let slot = self.values.get_mut(k).ok_or(ProblemError::UnknownVariable(k))?;
        if std::mem::discriminant(slot) != std::mem::discriminant(value) {
            return Err(ProblemError::WrongKind(k));
        }
        if !value.is_finite() {
            return Err(ProblemError::NonFinite);
        }
        *slot = *value;
        Ok(())
    }

    /// The relative-pose factors: (from, to, Z, Ω).
    pub fn between_factors(&self) -> impl Iterator<Item = (usize, usize, &Pose3D, &Mat6)> {
        self.factors.iter().filter_map(|f| match &f.kind {
            Kind::Between { from, to, z } => Some((*from, *to, z, &f.information)),
            _ => None,
        })
    }

    fn check_kind(&self, k: usize, pose: bool) -> Result<(), ProblemError> {
        match self.values.get(k) {
            None => Err(ProblemError::UnknownVariable(k)),
            Some(Variable::Pose(_)) if pose => Ok(()),
            Some(Variable::Point(_)) if !pose => Ok(()),
            Some(_) => Err(ProblemError::WrongKind(k)),
        }
    }

    /// A relative-pose factor, `r = log(Z⁻¹·Xᵢ⁻¹·Xⱼ)` (6x6 information over
    /// rigid's (t, ω) order).
    pub fn add_between(&mut self, from: usize, to: usize, z: &Pose3D, information: &Mat6) -> Result<(), ProblemError> {
        self.check_kind(from, true)?;
        self.check_kind(to, true)?;
        if from == to {
            return Err(ProblemError::SameVariable(from));
        }
        if !finite_pose(z) {
            return Err(ProblemError::NonFinite);
        }
        symmetric_psd(information)?;
        self.factors.push(Factor { kind: Kind::Between { from, to, z: *z }, information: *information });
        Ok(())
    }

    /// A pose prior, `r = log(Z⁻¹·X)`.
    pub fn add_prior(&mut self, pose: usize, z: &Pose3D, information: &Mat6) -> Result<(), ProblemError> {
        self.check_kind(pose, true)?;
        if !finite_pose(z) {
            return Err(ProblemError::NonFinite);
        }
        symmetric_psd(information)?;
        self.factors.push(Factor { kind: Kind::Prior { pose, z: *z }, information: *information });
        Ok(())
    }

    /// A point observed in a pose's frame, `r = (p ⊖ X) − z` (eq. 10.25).
    pub fn add_point_observation(
        &mut self,
        pose: usize,
        point: usize,
        z: &Vec3,
        information: &Mat3,
    ) -> Result<(), ProblemError> {
        self.check_kind(pose, true)?;
        self.check_kind(point, false)?;
        if !z.iter().all(|v| v.is_finite()) {
            return Err(ProblemError::NonFinite);
        }
        symmetric_psd(information)?;
        self.factors
            .push(Factor { kind: Kind::PointObservation { pose, point, z: *z }, information: pad(information) });
        Ok(())
    }

    /// A pixel `z` of a point seen by a pinhole camera at a pose (the pose is
    /// the camera's in the world; §11.2–11.3): `r = h(p ⊖ X) − z`.
    pub fn add_projection(
        &mut self,
        pose: usize,
        point: usize,
        camera: &Pinhole,
        z: &Vec2,
        information: &Mat2,
    ) -> Result<(), ProblemError> {
        self.check_kind(pose, true)?;
        self.check_kind(point, false)?;
        let intrinsics = [camera.fx, camera.fy, camera.cx, camera.cy];
        if !intrinsics.iter().chain(z.iter()).all(|v| v.is_finite()) {
            return Err(ProblemError::NonFinite);
        }
        symmetric_psd(information)?;
        self.factors.push(Factor {
            kind: Kind::Projection { pose, point, camera: *camera, z: *z },
            information: pad(information),
        });
        Ok(())
    }

    /// The cost `½ Σ ρ(rᵀΩr)` at the current values; None when a projected
    /// point is behind its camera.
    pub fn cost(&self, robust: Robust) -> Option<f64> {
        cost(&self.factors, &self.values, robust)
    }

    /// Every free variable must reach a fixed variable or a prior through the
    /// factors; `Unconstrained` names the first that does not.
    fn check_gauge(&self) -> Result<(), ProblemError> {
        let n = self.values.len();
        let mut parent: Vec<usize> = (0..n).collect();
        fn root(parent: &mut [usize], mut k: usize) -> usize {
            while parent[k] != k {
                parent[k] = parent[parent[k]];
                k = parent[k];
            }
            k
        }
        let mut anchored = self.fixed.clone();
        for f in &self.factors {
            match f.variables() {
                [Some(a), Some(b)] => {
                    let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
                    if ra != rb {
                        parent[ra] = rb;
                        anchored[rb] |= anchored[ra];
                    }
                }
                [Some(a), None] => anchored[a] = true,
                _ => {}
            }
        }
        for f in &self.factors {
            if let [Some(a), None] = f.variables() {
                let r = root(&mut parent, a);
                anchored[r] = true;
            }
        }
        for k in 0..n {
            if self.fixed[k] {
                let r = root(&mut parent, k);
                anchored[r] = true;
            }
        }
        for k in 0..n {
            let r = root(&mut parent, k);
            if !self.fixed[k]
                && (!anchored[r] || r == k && !self.factors.iter().any(|f| f.variables().contains(&Some(k))))
            {
                return Err(ProblemError::Unconstrained(k));
            }
        }
        Ok(())
    }

    fn check(&self, options: &Options) -> Result<(), ProblemError> {
        if !options.valid() {
            return Err(ProblemError::InvalidOption);
        }
        for (k, f) in self.factors.iter().enumerate() {
            if let Kind::Projection { .. } = f.kind
                && f.residual(&self.values).is_none()
            {
                return Err(ProblemError::BehindCamera(k));
            }
        }
        self.check_gauge()
    }

    /// Minimizes the cost over the free variables, in place.
    pub fn optimize(&mut self, options: &Options) -> Result<Summary, ProblemError> {
        self.optimize_with(options, &mut |_| true)
    }

    /// As [`Problem::optimize`], calling `on_iteration` after each iteration;
    /// it returns false to stop ([`Stop::Interrupted`]).
    pub fn optimize_with(
        &mut self,
        options: &Options,
        on_iteration: &mut dyn FnMut(&Iteration) -> bool,
    ) -> Result<Summary, ProblemError> {
        let start = Instant::now();
        self.check(options)?;
        let f0 = self.cost(options.robust).filter(|f| f.is_finite()).ok_or(ProblemError::NonFinite)?;
        let mut summary = Summary {
            initial_cost: f0,
            final_cost: f0,
            iterations: Vec::new(),
            stop: Stop::MaxIterations,
            timing: Timing::default(),
            unknowns: 0,
            factor_entries: 0,
        };
        let layout = Layout::new(&self.values, &self.fixed, &self.factors);
        summary.unknowns = layout.dim;
        if layout.dim == 0 || self.factors.is_empty() {
            summary.stop = Stop::NothingToDo;
            summary.timing.total = start.elapsed().as_secs_f64();
            return Ok(summary);
        }
        let t = Instant::now();
        let mut solver = Solver::new(&layout);
        summary.factor_entries = solver.factor_entries();
        summary.timing.symbolic = t.elapsed().as_secs_f64();
        let mut x = self.values.clone();
        let mut f = f0;
        let lm = options.levenberg_marquardt;
        let mut lambda = if lm { options.initial_damping } else { 0.0 };
        let mut nu = 2.0;
        let t = Instant::now();
        // `a` is H + λ_a·D: damped in place, re-damped by the change of λ
        // after a rejected step; `d` is D, from the undamped diagonal.
        let (mut a, mut g) = layout.linearize(&self.factors, &x, options);
        let mut d = layout.damping_diagonal(&a);
        let mut lambda_a = 0.0;
        summary.timing.linearize += t.elapsed().as_secs_f64();
        for _ in 0..options.max_iterations {
            let gradient_norm = g.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            if gradient_norm <= options.gradient_tolerance {
                summary.stop = Stop::Gradient;
                break;
            }
            let t = Instant::now();
            layout.damp(&mut a, &d, lambda - lambda_a);
            lambda_a = lambda;
            let step = solver.factor(&layout, &a).and_then(|c| c.solve(&g.iter().map(|v| -v).collect::<Vec<_>>()));
            summary.timing.factorize += t.elapsed().as_secs_f64();
            let Some(delta) = step else {
                if lm && lambda < 1e16 {
                    lambda *= nu;
                    nu *= 2.0;
                    continue;
                }
                summary.stop = Stop::Singular;
                break;
            };
            let step_norm = delta.iter().map(|v| v * v).sum::<f64>().sqrt();
            let t = Instant::now();
            // x moves in place; `backup` holds the free variables before.
            let backup: Vec<Variable> = layout.free.iter().map(|&k| x[k]).collect();
            layout.retract(&mut x, &delta, options.increment);
            let f_new = cost(&self.factors, &x, options.robust).unwrap_or(f64::INFINITY);
            summary.timing.evaluate += t.elapsed().as_secs_f64();
            // The decrease the linear model predicts, −gᵀδ − ½δᵀHδ, which is
            // ½(−gᵀδ + λ δᵀDδ) since (H + λD)δ = −g.
            let g_delta: f64 = g.iter().zip(&delta).map(|(a, b)| a * b).sum();
            let d_term: f64 = d.iter().zip(&delta).map(|(d, v)| d * v * v).sum();
            let predicted = 0.5 * (-g_delta + lambda * d_term);
            let rho = if predicted > 0.0 { (f - f_new) / predicted } else { -1.0 };
            let accepted = f_new.is_finite() && (!lm || rho > 0.0);
            let it = Iteration {
                cost: if accepted { f_new } else { f },
                gradient_norm,
                step_norm,
                damping: lambda,
                accepted,
                seconds: start.elapsed().as_secs_f64(),
            };
            summary.iterations.push(it);
            if accepted {
                let decrease = f - f_new;
                let x_norm = norm_of(&backup);
                f = f_new;
                if lm {
                    lambda *= (1.0f64 / 3.0).max(1.0 - (2.0 * rho - 1.0).powi(3));
                    nu = 2.0;
                }
                if step_norm <= options.step_tolerance * (x_norm + options.step_tolerance) {
                    summary.stop = Stop::Step;
                } else if decrease.abs() <= options.cost_tolerance * f.max(f64::MIN_POSITIVE) {
                    summary.stop = Stop::Cost;
                }
            } else {
                for (&k, v) in layout.free.iter().zip(backup) {
                    x[k] = v;
                }
                lambda *= nu;
                nu *= 2.0;
            }
            if !on_iteration(&it) && summary.stop == Stop::MaxIterations {
                summary.stop = Stop::Interrupted;
            }
            if summary.stop != Stop::MaxIterations {
                break;
            }
            if accepted {
                let t = Instant::now();
                (a, g) = layout.linearize(&self.factors, &x, options);
                d = layout.damping_diagonal(&a);
                lambda_a = 0.0;
                summary.timing.linearize += t.elapsed().as_secs_f64();
            }
        }
        self.values = x;
        summary.final_cost = f;
        summary.timing.total = start.elapsed().as_secs_f64();
        Ok(summary)
    }

    /// The marginal covariances of the variables `ids` at the current values
    /// (over their increments: 6x6 for a pose, 3x3 for a point): the diagonal
    /// blocks of H⁻¹, H = Σ w Jᵀ Ω J with the robust weights at the current
    /// residuals. None for a fixed variable.
    pub fn marginal_covariances(
        &self,
        options: &Options,
        ids: &[usize],
    ) -> Result<Vec<Option<DMatrix<f64>>>, ProblemError> {
        self.check(options)?;
        if let Some(&k) = ids.iter().find(|&&k| k >= self.values.len()) {
            return Err(ProblemError::UnknownVariable(k));
        }
        let layout = Layout::new(&self.values, &self.fixed, &self.factors);
        if layout.dim == 0 {
            return Ok(vec![None; ids.len()]);
        }
        let mut solver = Solver::new(&layout);
        let (h, _) = layout.linearize(&self.factors, &self.values, options);
        let mut chol = solver.factor(&layout, &h).ok_or(ProblemError::Singular)?;
        let covariances = ids
            .iter()
            .map(|&k| {
                layout.column[k].map(|a| {
                    let d = self.values[k].dim();
                    let block = chol.solve_block(a, d);
                    DMatrix::from_fn(d, d, |r, c| 0.5 * (block[(a + r, c)] + block[(a + c, r)]))
                })
            })
            .collect::<Vec<_>>();
        if covariances.iter().flatten().any(|m| !m.iter().all(|v| v.is_finite())) {
            return Err(ProblemError::Singular);
        }
        Ok(covariances)
    }
}

fn cost(factors: &[Factor], x: &[Variable], robust: Robust) -> Option<f64> {
    let mut sum = 0.0;
    for f in factors {
        let r = f.residual(x)?;
        sum += 0.5 * robust.rho(r.dot(&(f.information * r))).0;
    }
    Some(sum)
}

/// ‖x‖ of the stacked logs of poses and points.
fn norm_of(x: &[Variable]) -> f64 {
    x.iter()
        .map(|v| match v {
            Variable::Pose(p) => se3::log(p).norm_squared(),
            Variable::Point(p) => p.norm_squared(),
        })
        .sum::<f64>()
        .sqrt()
}

/// The unknowns of a problem and the pattern of the lower triangle of H in
/// compressed columns: free variable k owns columns `column[k]..+dim`; the
/// column of its local index j holds its own rows j.. first, then the rows
/// of each neighbour of higher index, in order.
struct Layout {
    column: Vec<Option<usize>>,
    dims: Vec<usize>,
    dim: usize,
    pattern: SymbolicSparseColMat<usize>,
    /// The entry of each diagonal element of H.
    diag: Vec<usize>,
    /// Per factor (used when its two variables are free): the offset of the
    /// higher one's rows in the lower one's columns, after its own rows.
    offsets: Vec<usize>,
    /// The free variables, in column order.
    free: Vec<usize>,
}

impl Layout {
    fn new(values: &[Variable], fixed: &[bool], factors: &[Factor]) -> Layout {
        let n = values.len();
        let dims: Vec<usize> = values.iter().map(Variable::dim).collect();
        let mut column = vec![None; n];
        let mut dim = 0;
        for k in 0..n {
            if !fixed[k] {
                column[k] = Some(dim);
                dim += dims[k];
            }
        }
        let pair = |f: &Factor| match f.variables() {
            [Some(a), Some(b)] if column[a].is_some() && column[b].is_some() => Some((a.min(b), a.max(b))),
            _ => None,
        };
        let mut neighbours: Vec<Vec<usize>> = vec![Vec::new(); n];
        for (lo, hi) in factors.iter().filter_map(pair) {
            neighbours[lo].push(hi);
        }
        for v in &mut neighbours {
            v.sort_unstable();
            v.dedup();
        }
        // offset[lo][i]: where neighbour i's rows start after lo's own.
        let starts: Vec<Vec<usize>> = neighbours
            .iter()
            .map(|v| {
                v.iter()
                    .scan(0, |acc, &hi| {
                        let s = *acc;
                        *acc += dims[hi];
                        Some(s)
                    })
                    .collect()
            })
            .collect();
        let offsets = factors
            .iter()
            .map(|f| pair(f).map_or(0, |(lo, hi)| starts[lo][neighbours[lo].binary_search(&hi).unwrap_or(0)]))
            .collect();
        let mut col_ptr = Vec::with_capacity(dim + 1);
        let mut row_idx = Vec::new();
        let mut diag = Vec::with_capacity(dim);
        col_ptr.push(0);
        for k in 0..n {
            let Some(c0) = column[k] else { continue };
            for j in 0..dims[k] {
                diag.push(row_idx.len());
                row_idx.extend(c0 + j..c0 + dims[k]);
                for &hi in &neighbours[k] {
                    let r0 = column[hi].unwrap_or(0);
                    row_idx.extend(r0..r0 + dims[hi]);
                }
                col_ptr.push(row_idx.len());
            }
        }
        let free = (0..n).filter(|&k| column[k].is_some()).collect();
        let pattern = SymbolicSparseColMat::new_checked(dim, dim, col_ptr, None, row_idx);
        Layout { column, dims, dim, pattern, diag, offsets, free }
    }

    /// The entries of the lower triangle of H and g, at `x`.
    fn linearize(&self, factors: &[Factor], x: &[Variable], options: &Options) -> (Vec<f64>, Vec<f64>) {
        let mut h = vec![0.0; self.pattern.row_idx().len()];
        let mut g = vec![0.0; self.dim];
        for (f, &off) in factors.iter().zip(&self.offsets) {
            let Some((r, j)) = f.linearize(x, options.increment) else { continue };
            let w = options.robust.rho(r.dot(&(f.information * r))).1;
            let vars = f.variables();
            let free: [Option<(usize, usize)>; 2] =
                std::array::from_fn(|s| vars[s].and_then(|v| self.column[v].map(|c| (v, c))));
            let sums = (&mut h[..], &mut g[..]);
            match f.kind {
                Kind::Between { .. } | Kind::Prior { .. } => self.accumulate::<6>(sums, f, w, &r, &j, free, off),
                Kind::PointObservation { .. } => self.accumulate::<3>(sums, f, w, &r, &j, free, off),
                Kind::Projection { .. } => self.accumulate::<2>(sums, f, w, &r, &j, free, off),
            }
        }
        (h, g)
    }

    /// Adds one factor's w·JᵀΩJ and w·JᵀΩr, its residual of dimension M
    /// (the first M rows of the padded r and J).
    #[allow(clippy::too_many_arguments)]
    fn accumulate<const M: usize>(
        &self,
        (h, g): (&mut [f64], &mut [f64]),
        f: &Factor,
        w: f64,
        r: &Vec6,
        j: &[Mat6; 2],
        free: [Option<(usize, usize)>; 2],
        off: usize,
    ) {
        let wi = f.information.fixed_view::<M, M>(0, 0) * w;
        let r = r.fixed_rows::<M>(0);
        let jm = [j[0].fixed_rows::<M>(0), j[1].fixed_rows::<M>(0)];
        let mut jt_w = [nalgebra::SMatrix::<f64, 6, M>::zeros(); 2];
        for s in 0..2 {
            let Some((v, c)) = free[s] else { continue };
            jt_w[s] = jm[s].transpose() * wi;
            let gs = jt_w[s] * r;
            for (k, gk) in g[c..c + self.dims[v]].iter_mut().enumerate() {
                *gk += gs[k];
            }
            let hss = jt_w[s] * jm[s];
            for jj in 0..self.dims[v] {
                let p = self.pattern.col_ptr()[c + jj];
                for ii in jj..self.dims[v] {
                    h[p + ii - jj] += hss[(ii, jj)];
                }
            }
        }
        if let [Some((a, ca)), Some((b, cb))] = free {
            // Lower block (hi, lo): rows of the higher variable.
            let (lo, clo, hi, s_lo, s_hi) = if a < b { (a, ca, b, 0, 1) } else { (b, cb, a, 1, 0) };
            let block = jt_w[s_hi] * jm[s_lo];
            let (dlo, dhi) = (self.dims[lo], self.dims[hi]);
            for jj in 0..dlo {
                let p = self.pattern.col_ptr()[clo + jj] + (dlo - jj) + off;
                for ii in 0..dhi {
                    h[p + ii] += block[(ii, jj)];
                }
            }
        }
    }

    /// D = diag(H) clamped to [1e-6, 1e32], of the entries `h` of H.
    fn damping_diagonal(&self, h: &[f64]) -> Vec<f64> {
        self.diag.iter().map(|&k| h[k].clamp(1e-6, 1e32)).collect()
    }

    /// Adds `dlambda`·D to the diagonal of the entries `a`.
    fn damp(&self, a: &mut [f64], d: &[f64], dlambda: f64) {
        if dlambda != 0.0 {
            for (&k, &dk) in self.diag.iter().zip(d) {
                a[k] += dlambda * dk;
            }
        }
    }

    /// Moves the free variables of `x` by the step δ.
    fn retract(&self, x: &mut [Variable], delta: &[f64], increment: Increment) {
        for &k in &self.free {
            let a = self.column[k].unwrap_or(0);
            x[k] = match x[k] {
                Variable::Pose(p) => {
                    let e = se3::exp(&Vec6::from_column_slice(&delta[a..a + 6]));
                    Variable::Pose(match increment {
                        Increment::Left => e.compose(&p),
                        Increment::Right => p.compose(&e),
                    })
                }
                Variable::Point(p) => Variable::Point(p + Vec3::from_column_slice(&delta[a..a + 3])),
            };
        }
    }
}

/// The factorization of a pattern: dense below [`DENSE_MAX`] unknowns, else
/// faer's symbolic sparse Cholesky (AMD ordering), computed once, with the
/// factor's entries and the scratch memory kept for every numeric
/// factorization of the solve.
enum Solver {
    Dense,
    Sparse(Box<Sparse>),
}

struct Sparse {
    symbolic: SymbolicCholesky<usize>,
    l: Vec<f64>,
    scratch: MemBuffer,
}

enum Factorization<'a> {
    Dense(nalgebra::Cholesky<f64, nalgebra::Dyn>),
    Sparse(&'a SymbolicCholesky<usize>, &'a [f64], &'a mut MemBuffer),
}

impl Solver {
    fn new(layout: &Layout) -> Solver {
        if layout.dim <= DENSE_MAX {
            return Solver::Dense;
        }
        match factorize_symbolic_cholesky(layout.pattern.as_ref(), Side::Lower, Default::default(), Default::default())
        {
            Ok(symbolic) => {
                let l = vec![0.0; symbolic.len_val()];
                let scratch = MemBuffer::new(
                    symbolic
                        .factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default())
                        .or(symbolic.solve_in_place_scratch::<f64>(6, Par::Seq)),
                );
                Solver::Sparse(Box::new(Sparse { symbolic, l, scratch }))
            }
            Err(_) => Solver::Dense,
        }
    }

    fn factor_entries(&self) -> usize {
        match self {
            Solver::Dense => 0,
            Solver::Sparse(s) => s.l.len(),
        }
    }

    /// The Cholesky factor of the lower-triangle entries `values`; None when
    /// not positive definite.
    fn factor(&mut self, layout: &Layout, values: &[f64]) -> Option<Factorization<'_>> {
        match self {
            Solver::Dense => {
                let mut m = DMatrix::zeros(layout.dim, layout.dim);
                for c in 0..layout.dim {
                    let span = layout.pattern.col_ptr()[c]..layout.pattern.col_ptr()[c + 1];
                    for (&r, &v) in layout.pattern.row_idx()[span.clone()].iter().zip(&values[span]) {
                        m[(r, c)] = v;
                        m[(c, r)] = v;
                    }
                }
                m.cholesky().map(Factorization::Dense)
            }
            Solver::Sparse(s) => {
                let Sparse { symbolic, l, scratch } = &mut **s;
                let a = SparseColMatRef::new(layout.pattern.as_ref(), values);
                symbolic
                    .factorize_numeric_llt(
                        l,
                        a,
                        Side::Lower,
                        Default::default(),
                        Par::Seq,
                        MemStack::new(scratch),
                        Default::default(),
                    )
                    .ok()?;
                Some(Factorization::Sparse(symbolic, l, scratch))
            }
        }
    }
}

impl Factorization<'_> {
    fn sparse_solve(symbolic: &SymbolicCholesky<usize>, l: &[f64], scratch: &mut MemBuffer, rhs: &mut faer::Mat<f64>) {
        LltRef::new(symbolic, l).solve_in_place_with_conj(Conj::No, rhs.as_mut(), Par::Seq, MemStack::new(scratch));
    }

    /// H⁻¹·b; None when the solution is not finite.
    fn solve(self, b: &[f64]) -> Option<Vec<f64>> {
        let x: Vec<f64> = match self {
            Factorization::Dense(c) => c.solve(&nalgebra::DVector::from_column_slice(b)).as_slice().to_vec(),
            Factorization::Sparse(symbolic, l, scratch) => {
                let mut rhs = faer::Mat::from_fn(b.len(), 1, |i, _| b[i]);
                Self::sparse_solve(symbolic, l, scratch, &mut rhs);
                (0..b.len()).map(|i| rhs[(i, 0)]).collect()
            }
        };
        x.iter().all(|v| v.is_finite()).then_some(x)
    }

    /// The columns a..a+d of H⁻¹ (n x d).
    fn solve_block(&mut self, a: usize, d: usize) -> DMatrix<f64> {
        match self {
            Factorization::Dense(c) => {
                let n = c.l_dirty().nrows();
                c.solve(&DMatrix::from_fn(n, d, |r, k| if r == a + k { 1.0 } else { 0.0 }))
            }
            Factorization::Sparse(symbolic, l, scratch) => {
                let n = symbolic.nrows();
                let mut rhs = faer::Mat::from_fn(n, d, |r, k| if r == a + k { 1.0 } else { 0.0 });
                Self::sparse_solve(symbolic, l, scratch, &mut rhs);
                DMatrix::from_fn(n, d, |r, k| rhs[(r, k)])
            }
        }
    }
}

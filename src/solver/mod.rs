//! On-manifold least squares (tutorial §10): Powell's dogleg,
//! Levenberg–Marquardt and Gauss–Newton over a product of SE(3) poses, R³
//! points and small vectors (§10.2), with the factor kinds of [`factor`]
//! (the residuals of [`crate::factors`] and pinhole projections, §11),
//! robust kernels, fixed variables (the gauge), the chordal start of
//! [`initialize`], a per-iteration report, and marginal covariances from
//! the factorization of the normal equations.
//!
//! The cost is `F = ½ Σ ρ(rₖᵀ Ωₖ rₖ)`; χ² = 2F without a kernel. A pose is
//! updated by `x ← x·e^ε` (eq. 10.7, [`Increment::Right`]) or `x ← e^ε·x`
//! (eq. 10.6), a point or a vector by `v ← v + δ`. docs/solver.md gives
//! the methods, their stopping rules and the measurements behind the
//! defaults.
//!
//! The normal equations `H δ = −g` are assembled in the lower triangle of a
//! sparse matrix whose pattern is computed once per solve and factored by
//! `linear` on a fill-reducing ordering of the variables' blocks: by variable blocks
//! below [`BLOCKS_MAX`] unknowns, by faer's supernodal Cholesky above.
#![forbid(unsafe_code)]

use crate::camera::{Pinhole, Vec2};
use crate::factors::Increment;
use crate::geometry::fixed;
use crate::se3::{self, Mat6, Vec6};
use crate::{Mat3, Pose3D, Vec3};
use factor::{Between, DynResidual, PointObservation, Prior, Projection, pad};
use linear::{Layout, Solver};
use nalgebra::{DMatrix, Matrix2};
use std::time::Instant;

pub mod bal;
mod blocks;
pub mod estimation;
pub mod factor;
pub mod factors;
pub mod g2o;
mod initialize;
mod linear;
pub mod pose_graph;
mod schur;
mod threads;

pub use factor::Residual;
pub use initialize::initialize;
pub use linear::BLOCKS_MAX;

pub type Mat2 = Matrix2<f64>;

/// After a full Gauss–Newton step, a Newton decrement of at most CHORD of
/// the cost and CHORD_RATE of that step's decrease (convergence seen to be
/// quadratic) marks the region where H changes little: the next step is
/// tried on the last factor before H is factored again.
const CHORD: f64 = 1e-4;
/// Below this many factors per thread, linearize on one.
const FACTORS_PER_THREAD: usize = 2048;
const CHORD_RATE: f64 = 1e-2;

/// A robust kernel ρ on the squared Mahalanobis norm `s = rᵀΩr` of a factor:
/// the cost is `½ Σ ρ(sₖ)`, linearized by the weights `ρ'(sₖ)` (iteratively
/// reweighted least squares). A width δ of 0 stands for the factor's own:
/// δ² the 95 % quantile of χ² with the residual's dimension (3.84, 5.99,
/// 7.81, 9.49, 11.07, 12.59 for 1 to 6 rows), so that an inlier of any
/// dimension is weighted 1 nineteen times in twenty.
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
            Robust::Huber(d) | Robust::Cauchy(d) => d.is_finite() && d >= 0.0,
        }
    }

    /// The kernel with a width of 0 replaced by the factor's own for a
    /// residual of `dim` rows.
    pub fn for_dimension(self, dim: usize) -> Robust {
        /// χ²'s 95 % quantiles for 1 to 6 degrees of freedom.
        const CHI2_95: [f64; 6] = [3.841459, 5.991465, 7.814728, 9.487729, 11.070498, 12.591587];
        let auto = |d: f64| if d == 0.0 { CHI2_95[dim.clamp(1, 6) - 1].sqrt() } else { d };
        match self {
            Robust::None => Robust::None,
            Robust::Huber(d) => Robust::Huber(auto(d)),
            Robust::Cauchy(d) => Robust::Cauchy(auto(d)),
        }
    }
}

/// How a step is found from the linearization.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Levenberg–Marquardt: `(H + λD)δ = −g`, λ by Nielsen's rule.
    LevenbergMarquardt,
    /// Gauss–Newton, undamped: `Hδ = −g`. A step that does not lower the
    /// cost is refused and the solve stops ([`Stop::NoDecrease`]).
    GaussNewton,
    /// Powell's dogleg in a trust region of radius Δ (on ‖δ‖): the
    /// Gauss–Newton step where it fits, else towards it from the
    /// steepest-descent (Cauchy) step; Δ grows to 3‖δ‖ when the model
    /// predicts the decrease well (ρ > ¾) and shrinks to ‖δ‖/4 when not
    /// (ρ < ¼). A rejected step costs no factorization. Where H is
    /// singular the Gauss–Newton step is damped by the least μ·D (μ from
    /// 1e-12 up by 100) that factors; when the points are eliminated, D is
    /// the cameras' diagonal only (a point's singular block brings back
    /// the whole of it).
    Dogleg,
}

/// The D of Levenberg–Marquardt's `(H + λD)δ = −g`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Damping {
    /// D = diag(H), clamped to [1e-6, 1e32]: Marquardt's scaling (Ceres's).
    Marquardt,
    /// D = I (GTSAM's default).
    Identity,
}

/// Which unknowns the normal equations eliminate before the Cholesky
/// factorization.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Elimination {
    /// The free points by the Schur complement when they are at least half
    /// the unknowns (bundle adjustment), else none.
    Auto,
    /// None: the full system.
    None,
    /// The free points by the Schur complement whenever there are any
    /// (those that share no factor with another point).
    Points,
}

/// How the reduced camera system `S x_c = b` of the Schur complement is
/// solved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReducedSolver {
    /// By S's Cholesky factor (dense blocks or supernodal).
    Cholesky,
    /// By conjugate gradients to a relative residual of 1e-2 (an inexact
    /// step, as Ceres's ITERATIVE_SCHUR), preconditioned by the inverses of
    /// S's diagonal blocks (a camera's pose and intrinsics together:
    /// Schur–Jacobi), with products by S formed from B, E and C⁻¹: S is
    /// never assembled, only its diagonal blocks. For reduced systems too
    /// large to factor; it pairs with Levenberg–Marquardt, whose damping
    /// conditions S. Marginals are always solved by the factor.
    ConjugateGradients,
}

/// Where the free poses start.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initialization {
    /// At their values in the problem.
    None,
    /// From the chordal relaxation of the rotations (Carlone et al., ICRA
    /// 2015) and the translations then linear, when every factor is a
    /// relative pose or a pose prior; else at their values
    /// ([`initialize`]).
    Chordal,
    /// [`Initialization::Chordal`] unless the start already fits the
    /// factors: its χ² (no robust kernel) at most the 99 % quantile of χ²
    /// with as many degrees of freedom as residual entries
    /// (Wilson–Hilferty's approximation, within 0.2 % from 6 on).
    Auto,
}

/// Whether a χ² of `dof` degrees of freedom (Σ rᵀΩr over residuals of Σ
/// dim(r) entries) fits: at most the 99 % quantile of χ² with `dof`
/// degrees of freedom (Wilson–Hilferty, within 0.2 % from 6 degrees of
/// freedom on).
fn fits((chi2, dof): (f64, usize)) -> bool {
    chi2 <= chi2_quantile_99(dof)
}

/// The 99 % quantile of χ² with `dof` degrees of freedom (Wilson–Hilferty).
fn chi2_quantile_99(dof: usize) -> f64 {
    const Z99: f64 = 2.326_347_874_040_840_8;
    let m = dof.max(1) as f64;
    let a = 2.0 / (9.0 * m);
    m * (1.0 - a + Z99 * a.sqrt()).powi(3)
}

/// The method and its stopping rules.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    pub method: Method,
    pub damping: Damping,
    pub initialization: Initialization,
    pub max_iterations: usize,
    /// Stop when ‖g‖∞ ≤ this (g = Σ w Jᵀ Ω r, the cost's gradient).
    pub gradient_tolerance: f64,
    /// Stop when ‖δ‖ ≤ this · (‖x‖ + this), x the stacked logs of the free
    /// poses and the free points.
    pub step_tolerance: f64,
    /// Stop when an accepted step lowers F by at most this · F, or (after a
    /// full Gauss–Newton step) the next one is predicted to (default 2e-7,
    /// five times inside the 1e-6 to which the benchmarks are checked).
    pub cost_tolerance: f64,
    /// λ₀, the first damping (dimensionless on diag(H)).
    pub initial_damping: f64,
    /// Δ₀, the first trust radius of the dogleg (on ‖δ‖; Ceres's default).
    pub initial_radius: f64,
    /// The kernel of every factor.
    pub robust: Robust,
    /// The side of the pose increment.
    pub increment: Increment,
    /// Which unknowns the normal equations eliminate.
    pub elimination: Elimination,
    /// How the reduced system is solved when points are eliminated.
    pub reduced_solver: ReducedSolver,
    /// The threads that linearize the factors and assemble the Schur
    /// complement (1 to 64; default 1). Each thread beyond the first
    /// sums into its own copy of H (more memory), and the sums in another
    /// order change the result by rounding.
    pub threads: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            method: Method::Dogleg,
            damping: Damping::Marquardt,
            initialization: Initialization::Auto,
            max_iterations: 100,
            gradient_tolerance: 1e-10,
            step_tolerance: 1e-12,
            cost_tolerance: 2e-7,
            initial_damping: 1e-4,
            initial_radius: 1e4,
            robust: Robust::None,
            increment: Increment::Right,
            elimination: Elimination::Auto,
            reduced_solver: ReducedSolver::Cholesky,
            threads: 1,
        }
    }
}

impl Options {
    /// Whether every option is in its range (tolerances finite and ≥ 0, λ₀
    /// and Δ₀ finite and > 0, a kernel's width finite and ≥ 0, threads 1
    /// to 64).
    pub fn is_valid(&self) -> bool {
        let tol = |t: f64| t.is_finite() && t >= 0.0;
        tol(self.gradient_tolerance)
            && tol(self.step_tolerance)
            && tol(self.cost_tolerance)
            && self.initial_damping.is_finite()
            && self.initial_damping > 0.0
            && self.initial_radius.is_finite()
            && self.initial_radius > 0.0
            && self.robust.valid()
            && (1..=threads::MAX_THREADS).contains(&self.threads)
    }
}

/// One iteration: the cost after it, ‖g‖∞ and ‖δ‖ of its linearization, λ
/// (the dogleg's radius Δ), whether its step was accepted, and the seconds
/// since the solve began.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Iteration {
    pub cost: f64,
    pub gradient_norm: f64,
    pub step_norm: f64,
    pub damping: f64,
    pub accepted: bool,
    pub seconds: f64,
}

/// Why the optimization stopped. The first three are convergence; the
/// others are not.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    Gradient,
    Step,
    Cost,
    /// The iterations ran out before a convergence rule held.
    MaxIterations,
    /// No free variable, or no factor.
    NothingToDo,
    /// The normal equations could not be factored, even damped by 1e16
    /// (Levenberg–Marquardt) or undamped (Gauss–Newton): a direction the
    /// factors do not constrain.
    Singular,
    /// The per-iteration callback asked to stop.
    Interrupted,
    /// A Gauss–Newton step did not lower the cost: it is refused and the
    /// last estimate kept.
    NoDecrease,
}

impl Stop {
    /// Whether a convergence rule stopped the solve (or there was nothing
    /// to do).
    pub fn converged(self) -> bool {
        matches!(self, Stop::Gradient | Stop::Step | Stop::Cost | Stop::NothingToDo)
    }
}

/// Where the time of a solve went, in seconds.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Timing {
    /// The initialization (the chordal relaxation and its linear solves).
    pub initialize: f64,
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
    /// The cost at the problem's values.
    pub initial_cost: f64,
    pub final_cost: f64,
    /// The cost the iterations started from (after the initialization).
    pub start_cost: f64,
    pub iterations: Vec<Iteration>,
    pub stop: Stop,
    pub timing: Timing,
    /// Unknowns, and the entries of the Cholesky factor (0 when dense).
    pub unknowns: usize,
    pub factor_entries: usize,
    /// The numeric factorizations of H (the chord steps and the dogleg's
    /// re-used factor save them).
    pub factorizations: usize,
    /// The initialization the solve started from: [`Initialization::None`]
    /// when it was not asked for, does not apply, or the start fit
    /// ([`Initialization::Auto`]); never `Auto`.
    pub initialization: Initialization,
    /// The normal equations were singular at a linearization: a diagonal
    /// entry of H was zero (an unknown no factor informs), or the dogleg's
    /// Gauss–Newton step needed damping. The directions the factors do not
    /// determine stay near where they started: the solve may stop on a
    /// convergence rule, but the estimate is not unique there.
    pub rank_deficient: bool,
    /// [`Initialization::Auto`] kept the problem's values: their χ² was
    /// within its 99 % quantile, so no chordal start was tried (false when
    /// one was tried and failed, and under the other initializations).
    pub start_fit: bool,
}

impl Summary {
    /// The iterations whose step was accepted.
    pub fn accepted(&self) -> usize {
        self.iterations.iter().filter(|i| i.accepted).count()
    }
}

/// Why a problem cannot be built or solved; the problem is unchanged.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProblemError {
    /// A factor or a call names no variable of the problem.
    UnknownVariable(usize),
    /// A call names no factor of the problem.
    UnknownFactor(usize),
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
    /// An option out of its range (a negative or NaN tolerance, λ₀ or Δ₀
    /// ≤ 0, a kernel width < 0, threads not 1 to 64), or a factor of no row
    /// or more than 6, or information outside its leading dim x dim block.
    InvalidOption,
    /// The normal equations are not positive definite (marginals).
    Singular,
    /// The factorization of the normal equations does not fit in memory.
    OutOfMemory,
}

/// A vector variable of 1 to 6 entries (camera intrinsics, biases), moved
/// by `v ← v + δ`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vector {
    dim: usize,
    data: [f64; 6],
}

impl Vector {
    /// The vector of `v`'s entries; None for fewer than 1 or more than 6.
    pub fn new(v: &[f64]) -> Option<Vector> {
        if v.is_empty() || v.len() > 6 {
            return None;
        }
        let mut data = [0.0; 6];
        data[..v.len()].copy_from_slice(v);
        Some(Vector { dim: v.len(), data })
    }

    pub fn as_slice(&self) -> &[f64] {
        &self.data[..self.dim]
    }

    pub fn dim(&self) -> usize {
        self.dim
    }
}

/// A variable and its value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Variable {
    Pose(Pose3D),
    Point(Vec3),
    Vector(Vector),
}

/// The kind of a variable, a vector's with its length.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VariableKind {
    Pose,
    Point,
    Vector(usize),
}

impl Variable {
    fn is_finite(&self) -> bool {
        match self {
            Variable::Pose(p) => finite_pose(p),
            Variable::Point(p) => p.iter().all(|v| v.is_finite()),
            Variable::Vector(v) => v.as_slice().iter().all(|v| v.is_finite()),
        }
    }

    /// The dimension of its increment.
    pub fn dim(&self) -> usize {
        match self {
            Variable::Pose(_) => 6,
            Variable::Point(_) => 3,
            Variable::Vector(v) => v.dim,
        }
    }

    pub fn kind(&self) -> VariableKind {
        match self {
            Variable::Pose(_) => VariableKind::Pose,
            Variable::Point(_) => VariableKind::Point,
            Variable::Vector(v) => VariableKind::Vector(v.dim),
        }
    }
}

/// A factor of the problem: its residual, its information (padded to 6x6
/// with zeros) and its own kernel (None: the kernel of the options).
#[derive(Clone, Debug)]
struct Factor {
    residual: Box<dyn DynResidual>,
    /// Shared with the factor added before it when equal (bundle
    /// adjustment's I for every pixel: one matrix, not one per factor).
    information: std::sync::Arc<Mat6>,
    robust: Option<Robust>,
}

impl PartialEq for Factor {
    fn eq(&self, other: &Self) -> bool {
        self.residual.eq_dyn(other.residual.as_ref())
            && self.information == other.information
            && self.robust == other.robust
    }
}

impl Factor {
    fn variables(&self) -> factor::Variables {
        self.residual.variables()
    }

    /// The kernel of the factor under `options`' kernel `default`, with its
    /// width for the factor's dimension.
    fn kernel(&self, default: Robust) -> Robust {
        self.robust.unwrap_or(default).for_dimension(self.residual.dim())
    }

    /// rᵀΩr at the residual `r`.
    fn chi2(&self, r: &Vec6) -> f64 {
        r.dot(&(*self.information * r))
    }

    /// ½ρ(rᵀΩr), the factor's cost at the residual `r`.
    fn cost(&self, r: &Vec6, default: Robust) -> f64 {
        self.cost_of(self.chi2(r), default)
    }

    /// ½ρ(s), the factor's cost where rᵀΩr = s.
    fn cost_of(&self, s: f64, default: Robust) -> f64 {
        0.5 * self.kernel(default).rho(s).0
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

/// A least-squares problem: variables (poses, points and vectors, each free
/// or fixed) and the factors between them.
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

    /// Room for `variables` more variables and `factors` more factors.
    pub fn reserve(&mut self, variables: usize, factors: usize) {
        self.values.reserve_exact(variables);
        self.fixed.reserve_exact(variables);
        self.factors.reserve_exact(factors);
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
        if slot.kind() != value.kind() {
            return Err(ProblemError::WrongKind(k));
        }
        if !value.is_finite() {
            return Err(ProblemError::NonFinite);
        }
        *slot = *value;
        Ok(())
    }

    /// The factors of kind `R`, with their information (padded to 6x6).
    pub fn factors_of<R: Residual>(&self) -> impl Iterator<Item = (&R, &Mat6)> {
        self.factors.iter().filter_map(|f| f.residual.as_any().downcast_ref::<R>().map(|r| (r, &*f.information)))
    }

    /// The relative-pose factors: (from, to, Z, Ω).
    pub fn between_factors(&self) -> impl Iterator<Item = (usize, usize, &Pose3D, &Mat6)> {
        self.factors_of::<Between>().map(|(b, info)| (b.from, b.to, &b.z, info))
    }

    /// The pose priors: (pose, Z, Ω).
    pub fn prior_factors(&self) -> impl Iterator<Item = (usize, &Pose3D, &Mat6)> {
        self.factors_of::<Prior>().map(|(p, info)| (p.pose, &p.z, info))
    }

    /// Adds the factor `residual` with the information `information` (its
    /// leading dim x dim block; the rest must be zero) and returns the
    /// factor's index. The factor's variables must exist and be of the
    /// kinds it names, and differ; the information finite and symmetric
    /// positive semi-definite.
    pub fn add_factor<R: Residual + Clone + PartialEq>(
        &mut self,
        residual: R,
        information: &Mat6,
    ) -> Result<usize, ProblemError> {
        self.check_factor(&residual, information)?;
        let information = match self.factors.last() {
            Some(f) if *f.information == *information => f.information.clone(),
            _ => std::sync::Arc::new(*information),
        };
        self.factors.push(Factor { residual: Box::new(residual), information, robust: None });
        Ok(self.factors.len() - 1)
    }

    /// The factor's variables exist, are of the kinds it names, and differ.
    fn check_variables(&self, residual: &dyn Residual) -> Result<(), ProblemError> {
        let vars = residual.variables();
        for (v, kind) in vars.iter().zip(residual.kinds()) {
            if let Some(v) = *v {
                self.check_kind(v, kind)?;
            }
        }
        for (s, a) in vars.iter().enumerate() {
            if let Some(a) = *a
                && vars[s + 1..].contains(&Some(a))
            {
                return Err(ProblemError::SameVariable(a));
            }
        }
        Ok(())
    }

    /// That variable `v` exists and is of `kind`.
    fn check_kind(&self, v: usize, kind: VariableKind) -> Result<(), ProblemError> {
        match self.values.get(v) {
            None => Err(ProblemError::UnknownVariable(v)),
            Some(x) if x.kind() != kind => Err(ProblemError::WrongKind(v)),
            Some(_) => Ok(()),
        }
    }

    /// What [`Problem::add_factor`] checks.
    fn check_factor(&self, residual: &dyn Residual, information: &Mat6) -> Result<(), ProblemError> {
        let dim = residual.dim();
        if !(1..=6).contains(&dim) {
            return Err(ProblemError::InvalidOption);
        }
        self.check_variables(residual)?;
        if !information.iter().all(|v| v.is_finite()) {
            return Err(ProblemError::NonFinite);
        }
        let outside = (0..36).any(|k| (k / 6 >= dim || k % 6 >= dim) && information[(k / 6, k % 6)] != 0.0);
        if outside {
            return Err(ProblemError::InvalidOption);
        }
        symmetric_psd(information)
    }

    /// Adds a factor whose measurement must be finite: its variables are
    /// checked first, then `finite`, then the rest.
    fn add_measured<R: Residual + Clone + PartialEq>(
        &mut self,
        residual: R,
        finite: bool,
        information: &Mat6,
    ) -> Result<(), ProblemError> {
        self.check_variables(&residual)?;
        if !finite {
            return Err(ProblemError::NonFinite);
        }
        self.add_factor(residual, information).map(drop)
    }

    /// Gives factor `k` its own kernel (None: the options' kernel).
    pub fn set_robust(&mut self, k: usize, robust: Option<Robust>) -> Result<(), ProblemError> {
        if robust.is_some_and(|r| !r.valid()) {
            return Err(ProblemError::InvalidOption);
        }
        self.factors.get_mut(k).ok_or(ProblemError::UnknownFactor(k))?.robust = robust;
        Ok(())
    }

    /// A relative-pose factor, `r = log(Z⁻¹·Xᵢ⁻¹·Xⱼ)` (6x6 information over
    /// rigid's (t, ω) order).
    pub fn add_between(&mut self, from: usize, to: usize, z: &Pose3D, information: &Mat6) -> Result<(), ProblemError> {
        self.add_measured(Between { from, to, z: *z }, finite_pose(z), information)
    }

    /// A pose prior, `r = log(Z⁻¹·X)`.
    pub fn add_prior(&mut self, pose: usize, z: &Pose3D, information: &Mat6) -> Result<(), ProblemError> {
        self.add_measured(Prior { pose, z: *z }, finite_pose(z), information)
    }

    /// A point observed in a pose's frame, `r = (p ⊖ X) − z` (eq. 10.25).
    pub fn add_point_observation(
        &mut self,
        pose: usize,
        point: usize,
        z: &Vec3,
        information: &Mat3,
    ) -> Result<(), ProblemError> {
        let finite = z.iter().all(|v| v.is_finite());
        self.add_measured(PointObservation { pose, point, z: *z }, finite, &pad(information))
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
        let finite = pinhole_finite(camera, z);
        self.add_measured(Projection { pose, point, camera: *camera, z: *z }, finite, &pad(information))
    }

    /// A pixel of a point anchored in a camera (relative bundle
    /// adjustment): `point` in the frame of pose `anchor`, seen by the
    /// pinhole `camera` at pose `pose` (which may be the anchor)
    /// ([`factor::AnchoredProjection`]).
    pub fn add_anchored_projection(
        &mut self,
        anchor: usize,
        pose: usize,
        point: usize,
        camera: &Pinhole,
        z: &Vec2,
        information: &Mat2,
    ) -> Result<(), ProblemError> {
        // Seen from the anchor, the factor's variables are the point's
        // alone: the anchor is checked here.
        self.check_kind(anchor, VariableKind::Pose)?;
        let finite = pinhole_finite(camera, z);
        let f = factor::AnchoredProjection { anchor, pose, point, camera: *camera, z: *z };
        self.add_measured(f, finite, &pad(information))
    }

    /// A pixel of point `point` seen by a Bundler camera (BAL's model) at
    /// pose `pose` with the intrinsics `[f, k1, k2]` of vector `intrinsics`
    /// ([`factor::BundlerProjection`]).
    pub fn add_bundler_projection(
        &mut self,
        pose: usize,
        point: usize,
        intrinsics: usize,
        z: &Vec2,
        information: &Mat2,
    ) -> Result<(), ProblemError> {
        let finite = z.iter().all(|v| v.is_finite());
        self.add_measured(factor::BundlerProjection { pose, point, intrinsics, z: *z }, finite, &pad(information))
    }

    /// The cost `½ Σ ρ(rᵀΩr)` at the current values, each factor with its
    /// own kernel or else `robust`; None where a residual is not defined (a
    /// projected point behind its camera).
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
        let mut touched = vec![false; n];
        for f in &self.factors {
            let vars = f.variables();
            for v in vars.into_iter().flatten() {
                touched[v] = true;
            }
            let mut used = vars.into_iter().flatten();
            if let Some(a) = used.next() {
                for b in used {
                    let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
                    if ra != rb {
                        parent[ra] = rb;
                    }
                }
            }
        }
        let mut anchored = vec![false; n];
        for f in &self.factors {
            if let [Some(a), None, None] = f.variables() {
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
        for (k, &seen) in touched.iter().enumerate() {
            let r = root(&mut parent, k);
            if !self.fixed[k] && (!anchored[r] || !seen) {
                return Err(ProblemError::Unconstrained(k));
            }
        }
        Ok(())
    }

    /// The first free variable that no fixed variable or prior reaches
    /// through the factors, or that no factor names; None when the gauge is
    /// held.
    pub fn unconstrained(&self) -> Option<usize> {
        match self.check_gauge() {
            Err(ProblemError::Unconstrained(k)) => Some(k),
            _ => None,
        }
    }

    /// The options valid, every residual defined and the gauge fixed: the
    /// cost at the problem's values, and their χ² (Σ rᵀΩr, no kernel) with
    /// its degrees of freedom (Σ dim r), for [`fits`].
    fn check(&self, options: &Options) -> Result<(f64, (f64, usize)), ProblemError> {
        if !options.is_valid() {
            return Err(ProblemError::InvalidOption);
        }
        let (mut f, mut chi2, mut dof) = (0.0, 0.0, 0);
        for (k, factor) in self.factors.iter().enumerate() {
            let r = factor.residual.residual(&self.values).ok_or(ProblemError::BehindCamera(k))?;
            let s = factor.chi2(&r);
            f += factor.cost_of(s, options.robust);
            chi2 += s;
            dof += factor.residual.dim();
        }
        self.check_gauge().map(|()| (f, (chi2, dof)))
    }

    /// Minimizes the cost over the free variables, in place.
    pub fn optimize(&mut self, options: &Options) -> Result<Summary, ProblemError> {
        self.optimize_with(options, &mut |_| true)
    }

    /// The layout of the problem's normal equations.
    /// The variables the solver eliminates under `elimination` (flags
    /// over the variables; empty for none).
    fn eliminated(&self, layout: &Layout, elimination: Elimination) -> Vec<bool> {
        let points: Vec<bool> =
            self.values.iter().zip(&self.fixed).map(|(v, &f)| !f && matches!(v, Variable::Point(_))).collect();
        let share = 3 * points.iter().filter(|&&p| p).count();
        match elimination {
            Elimination::None => Vec::new(),
            Elimination::Auto if 2 * share < layout.dim => Vec::new(),
            _ => points,
        }
    }

    fn layout(&self) -> Layout {
        let vars: Vec<_> = self.factors.iter().map(Factor::variables).collect();
        Layout::new(self.values.iter().map(Variable::dim).collect(), &self.fixed, &vars)
    }

    /// As [`Problem::optimize`], calling `on_iteration` after each iteration;
    /// it returns false to stop ([`Stop::Interrupted`]).
    pub fn optimize_with(
        &mut self,
        options: &Options,
        on_iteration: &mut dyn FnMut(&Iteration) -> bool,
    ) -> Result<Summary, ProblemError> {
        let start = Instant::now();
        let (f_file, start_chi2) = self.check(options)?;
        let f_file = Some(f_file).filter(|f| f.is_finite()).ok_or(ProblemError::NonFinite)?;
        let mut x = self.values.clone();
        let mut f0 = f_file;
        let mut timing = Timing::default();
        let mut initialization = Initialization::None;
        let layout = self.layout();
        let start_fit = options.initialization == Initialization::Auto && fits(start_chi2);
        let chordal = match options.initialization {
            Initialization::None => false,
            Initialization::Chordal => true,
            Initialization::Auto => !start_fit,
        };
        if chordal {
            let t = Instant::now();
            if let Some(start) = initialize::chordal(self, Some(&layout))
                && let Some(f) = cost(&self.factors, &start, options.robust).filter(|f| f.is_finite())
            {
                (x, f0) = (start, f);
                initialization = Initialization::Chordal;
            }
            timing.initialize = t.elapsed().as_secs_f64();
        }
        let mut summary = Summary {
            initial_cost: f_file,
            final_cost: f0,
            start_cost: f0,
            iterations: Vec::new(),
            stop: Stop::MaxIterations,
            timing,
            unknowns: 0,
            factor_entries: 0,
            factorizations: 0,
            initialization,
            rank_deficient: false,
            start_fit,
        };
        summary.unknowns = layout.dim;
        if layout.dim == 0 || self.factors.is_empty() {
            summary.stop = Stop::NothingToDo;
            summary.final_cost = f_file;
            summary.timing.total = start.elapsed().as_secs_f64();
            return Ok(summary);
        }
        let t = Instant::now();
        let eliminated = self.eliminated(&layout, options.elimination);
        let mut solver = Solver::new(&layout, &eliminated).ok_or(ProblemError::OutOfMemory)?;
        solver.set_threads(options.threads);
        solver.set_iterative(options.reduced_solver == ReducedSolver::ConjugateGradients);
        summary.factor_entries = solver.factor_entries();
        summary.timing.symbolic = t.elapsed().as_secs_f64();
        let mut f = f0;
        let method = options.method;
        let lm = method == Method::LevenbergMarquardt;
        let mut lambda = if lm { options.initial_damping } else { 0.0 };
        let mut nu = 2.0;
        let mut radius = options.initial_radius;
        let t = Instant::now();
        // `a` is H + λ_a·D: damped in place, re-damped by the change of λ
        // after a rejected step; `d` is D.
        let (mut a, mut g) = layout.zeros();
        let mut partition = self.partition(&layout, options.threads);
        self.linearize(&layout, &x, options, (&mut a, &mut g), &mut partition);
        let diagonal = |a: &[f64]| match options.damping {
            Damping::Marquardt => layout.damping_diagonal(a),
            Damping::Identity => vec![1.0; layout.dim],
        };
        let mut d = diagonal(&a);
        // The dogleg's D ([`Dogleg::new`]).
        let mut d_gn = kept_diagonal(&layout, &solver, &d);
        summary.rank_deficient |= layout.zero_diagonal(&a);
        let mut lambda_a = 0.0;
        // Dogleg: the Gauss–Newton and Cauchy steps of the linearization,
        // and the μ its last factorization needed (a singular H stays
        // singular: the next linearization starts there).
        let mut steps: Option<Dogleg> = None;
        let mut mu_start = 0.0;
        summary.timing.linearize += t.elapsed().as_secs_f64();
        // The last accepted step was a full, undamped Gauss–Newton step.
        let mut newton = false;
        // The decrease of the last accepted step.
        let mut decrease = f64::INFINITY;
        // The last accepted step when it was a full Gauss–Newton step.
        let mut last_full: Option<Vec<f64>> = None;
        for _ in 0..options.max_iterations {
            let gradient_norm = g.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            if gradient_norm <= options.gradient_tolerance {
                summary.stop = Stop::Gradient;
                break;
            }
            let t = Instant::now();
            // After a full Gauss–Newton step, the decrease the next one would
            // make, ½gᵀH⁻¹g (the Newton decrement), with the factor of the
            // last H (two triangular solves, no factorization): to first
            // order in the change of H, which is second order near the
            // minimum. Within the cost tolerance the solve has converged;
            // within CHORD of it, that step −H⁻¹g is tried first (the chord
            // method: a Newton step on the last factor), kept when it makes
            // at least half the decrease its model predicts.
            let mut chord = None;
            if std::mem::take(&mut newton)
                && let Some(h_g) = solver.last(&a).and_then(|mut c| c.solve(&g))
            {
                let decrement = 0.5 * dot(&g, &h_g);
                if decrement <= options.cost_tolerance * f {
                    summary.timing.factorize += t.elapsed().as_secs_f64();
                    summary.stop = Stop::Cost;
                    break;
                }
                if decrement <= CHORD * f && decrement <= CHORD_RATE * decrease {
                    chord = Some(h_g.iter().map(|v| -v).collect::<Vec<f64>>());
                }
            }
            let is_chord = chord.is_some();
            let step = if is_chord {
                chord
            } else if method == Method::Dogleg {
                if steps.is_none() {
                    steps = Dogleg::new(&layout, &mut solver, &mut a, &d, &mut d_gn, &mut lambda_a, mu_start, &g);
                    summary.rank_deficient |= lambda_a > 0.0;
                    mu_start = lambda_a;
                }
                steps.as_mut().map(|s| s.step(radius, || cauchy(&layout, &a, &d_gn, lambda_a, &g)))
            } else {
                layout.damp(&mut a, &d, lambda - lambda_a);
                lambda_a = lambda;
                let minus_g: Vec<f64> = g.iter().map(|v| -v).collect();
                solver.factor(&a).and_then(|mut c| c.solve(&minus_g))
            };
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
            let step_norm = norm(&delta);
            let t = Instant::now();
            // x moves in place; `backup` holds the free variables before.
            let backup = snapshot(&layout, &x);
            retract(&layout, &mut x, &delta, options.increment);
            let f_new = cost(&self.factors, &x, options.robust).unwrap_or(f64::INFINITY);
            summary.timing.evaluate += t.elapsed().as_secs_f64();
            // The step solved (H + λD)δ = −g: Gauss–Newton's (λ = 0, or the
            // dogleg's μ) when it fit in the dogleg's radius.
            let gauss_newton = is_chord
                || match method {
                    Method::GaussNewton => true,
                    Method::Dogleg => steps.as_ref().is_some_and(|s| s.fits(radius)),
                    Method::LevenbergMarquardt => false,
                };
            // The decrease the linear model predicts, −gᵀδ − ½δᵀHδ: for
            // (H + λD)δ = −g, ½(−gᵀδ + λ δᵀDδ).
            let g_delta = dot(&g, &delta);
            let d_term = weighted_square(if method == Method::Dogleg { &d_gn } else { &d }, &delta);
            let predicted = if method == Method::Dogleg && !gauss_newton {
                let h_delta = layout.multiply(&a, &delta);
                -g_delta - 0.5 * (dot(&h_delta, &delta) - lambda_a * d_term)
            } else {
                let damping = if method == Method::Dogleg { lambda_a } else { lambda };
                0.5 * (-g_delta + damping * d_term)
            };
            let rho = if predicted > 0.0 { (f - f_new) / predicted } else { -1.0 };
            let accepted = f_new.is_finite()
                && if is_chord {
                    rho >= 0.5
                } else if method == Method::GaussNewton {
                    f_new < f
                } else {
                    rho > 0.0
                };
            // Linear convergence (large residuals: GN's rate is the
            // curvature the residuals' second derivatives add): where this
            // full Gauss–Newton step continues the last one at a steady
            // ratio c, its geometric series δ/(1 − c) (Aitken) is tried too
            // and kept when it lowers the cost further.
            let (mut f_new, mut step_norm, mut extrapolated) = (f_new, step_norm, false);
            let full = accepted && gauss_newton && lambda_a == 0.0;
            if full && let Some(alpha) = last_full.as_deref().and_then(|p| aitken(p, &delta)) {
                let t = Instant::now();
                let plain = snapshot(&layout, &x);
                restore(&layout, &mut x, &backup);
                let longer: Vec<f64> = delta.iter().map(|v| alpha * v).collect();
                retract(&layout, &mut x, &longer, options.increment);
                let f_ext = cost(&self.factors, &x, options.robust).unwrap_or(f64::INFINITY);
                if f_ext < f_new {
                    (f_new, step_norm, extrapolated) = (f_ext, alpha * step_norm, true);
                } else {
                    restore(&layout, &mut x, &plain);
                }
                summary.timing.evaluate += t.elapsed().as_secs_f64();
            }
            last_full = (full && !extrapolated).then(|| delta.clone());
            let it = Iteration {
                cost: if accepted { f_new } else { f },
                gradient_norm,
                step_norm,
                damping: if method == Method::Dogleg { radius } else { lambda },
                accepted,
                seconds: start.elapsed().as_secs_f64(),
            };
            summary.iterations.push(it);
            let tol = options.step_tolerance;
            // ‖x‖ only where the step is below tol·(a bound of ‖x‖ + tol).
            let small_step =
                step_norm <= tol * (norm_bound(&backup) + tol) && step_norm <= tol * (norm_of(&backup) + tol);
            let within_tolerance = (f - f_new).abs() <= options.cost_tolerance * f.max(f64::MIN_POSITIVE);
            if accepted {
                newton = full;
                decrease = f - f_new;
                f = f_new;
                match method {
                    _ if is_chord => {}
                    Method::LevenbergMarquardt => {
                        lambda *= (1.0f64 / 3.0).max(1.0 - (2.0 * rho - 1.0).powi(3));
                        nu = 2.0;
                    }
                    Method::Dogleg if rho > 0.75 => radius = radius.max(3.0 * step_norm),
                    Method::Dogleg if rho < 0.25 => radius = step_norm / 4.0,
                    _ => {}
                }
                if small_step {
                    summary.stop = Stop::Step;
                } else if within_tolerance {
                    summary.stop = Stop::Cost;
                }
            } else {
                restore(&layout, &mut x, &backup);
                match method {
                    // The last factor no longer models the cost well: the
                    // next step factors H at x.
                    _ if is_chord => {}
                    Method::LevenbergMarquardt => {
                        lambda *= nu;
                        nu *= 2.0;
                    }
                    // A full Gauss–Newton step that changes the cost by
                    // less than the tolerance either way is at the minimum.
                    Method::GaussNewton if within_tolerance && f_new.is_finite() => summary.stop = Stop::Cost,
                    Method::GaussNewton => summary.stop = Stop::NoDecrease,
                    Method::Dogleg => {
                        if gauss_newton && within_tolerance && f_new.is_finite() {
                            summary.stop = Stop::Cost;
                        } else if small_step {
                            summary.stop = Stop::Step;
                        }
                        radius = step_norm / 4.0;
                    }
                }
            }
            if !on_iteration(&it) && summary.stop == Stop::MaxIterations {
                summary.stop = Stop::Interrupted;
            }
            if summary.stop != Stop::MaxIterations {
                break;
            }
            if accepted {
                let t = Instant::now();
                self.linearize(&layout, &x, options, (&mut a, &mut g), &mut partition);
                d = diagonal(&a);
                d_gn = kept_diagonal(&layout, &solver, &d);
                summary.rank_deficient |= layout.zero_diagonal(&a);
                lambda_a = 0.0;
                steps = None;
                summary.timing.linearize += t.elapsed().as_secs_f64();
            }
        }
        self.values = x;
        summary.factorizations = solver.factorizations;
        summary.final_cost = f;
        summary.timing.total = start.elapsed().as_secs_f64();
        Ok(summary)
    }

    /// The entries of the lower triangle of H and g at `x`, into `h` and `g`.
    /// Over the threads of `partition` when there is one ([`Partition`]).
    fn linearize(
        &self,
        layout: &Layout,
        x: &[Variable],
        options: &Options,
        (h, g): (&mut [f64], &mut [f64]),
        partition: &mut Option<Partition>,
    ) {
        let Some(part) = partition else {
            h.fill(0.0);
            g.fill(0.0);
            let mut sums = Sums::whole(h, g);
            return self.linearize_factors(0..self.factors.len() as u32, layout, x, options, &mut sums);
        };
        let (tail_at, tail_column) = (part.entries[part.factors.len()], part.columns[part.factors.len()]);
        let (mut head, tail) = h.split_at_mut(tail_at);
        let (mut g_head, g_tail) = g.split_at_mut(tail_column);
        let mut jobs: Vec<threads::Job<'_, ()>> = Vec::with_capacity(part.factors.len());
        let mut tails = part.tails.iter_mut();
        let mut first = Some((tail, g_tail));
        for (t, list) in part.factors.iter().enumerate() {
            let (e, c) = (part.entries[t + 1] - part.entries[t], part.columns[t + 1] - part.columns[t]);
            let (mine, rest) = std::mem::take(&mut head).split_at_mut(e);
            let (g_mine, g_rest) = std::mem::take(&mut g_head).split_at_mut(c);
            (head, g_head) = (rest, g_rest);
            // The first thread sums into H's own tail; each other into its copy.
            let (tail, g_tail) = match first.take() {
                Some(own) => own,
                None => tails.next().map(|(h, g)| (h.as_mut_slice(), g.as_mut_slice())).unwrap_or_default(),
            };
            let (head_at, g_head_at) = (part.entries[t], part.columns[t]);
            jobs.push(Box::new(move || {
                for v in [&mut *mine, &mut *tail, &mut *g_mine, &mut *g_tail] {
                    v.fill(0.0);
                }
                let mut sums = Sums {
                    head: (mine, head_at),
                    tail: (tail, tail_at),
                    g_head: (g_mine, g_head_at),
                    g_tail: (g_tail, tail_column),
                    tail_column,
                };
                self.linearize_factors(list.iter().copied(), layout, x, options, &mut sums);
            }));
        }
        threads::run_all(jobs);
        for (h_copy, g_copy) in &part.tails {
            h[tail_at..].iter_mut().zip(h_copy).for_each(|(a, b)| *a += b);
            g[tail_column..].iter_mut().zip(g_copy).for_each(|(a, b)| *a += b);
        }
    }

    /// The split of the linearization over `threads` threads, when it has
    /// one: the free points come before every other free variable and each
    /// factor joins at most one of them (bundle adjustment), and there are
    /// at least [`FACTORS_PER_THREAD`] factors a thread. Each thread takes
    /// the factors of a range of points (about as many factors each), so
    /// that it alone writes those points' columns of H and rows of g; what
    /// it adds to the other variables' columns (the cameras') goes to its
    /// own copy of them, added after. Factors of no point go to the first.
    fn partition(&self, layout: &Layout, threads: usize) -> Option<Partition> {
        let (n, nf) = (self.values.len(), self.factors.len());
        let threads = threads.min(nf / FACTORS_PER_THREAD);
        if threads < 2 {
            return None;
        }
        let free = |v: usize| layout.column[v].is_some();
        let point = |v: usize| free(v) && matches!(self.values[v], Variable::Point(_));
        let tail = (0..n).find(|&v| free(v) && !point(v))?;
        if (tail..n).any(point) {
            return None;
        }
        let mut of = Vec::with_capacity(nf);
        let mut count = vec![0usize; tail + 1];
        for f in &self.factors {
            let mut points = f.variables().into_iter().flatten().filter(|&v| point(v));
            let head = points.next();
            if points.next().is_some() {
                return None;
            }
            count[head.map_or(tail, |v| v)] += 1;
            of.push(head);
        }
        // Thread t takes the points below[t]..below[t + 1].
        let mut below = vec![0];
        let mut acc = 0;
        for (v, &c) in count[..tail].iter().enumerate() {
            if acc * threads >= below.len() * nf && below.len() < threads {
                below.push(v);
            }
            acc += c;
        }
        below.resize(threads, tail);
        below.push(tail);
        let thread_of = |v: usize| below.partition_point(|&b| b <= v) - 1;
        let mut factors = vec![Vec::new(); threads];
        for (k, head) in of.iter().enumerate() {
            factors[head.map_or(0, thread_of)].push(k as u32);
        }
        // The first column at or after variable v (the tail's for none).
        let first_column = |v: usize| (v..n).find_map(|u| layout.column[u]).unwrap_or(layout.dim);
        let columns: Vec<usize> = below.iter().map(|&v| first_column(v)).collect();
        let entries: Vec<usize> = columns.iter().map(|&c| layout.col_ptr()[c]).collect();
        let (tail_entries, tail_rows) =
            (layout.col_ptr()[layout.dim] - entries[threads], layout.dim - columns[threads]);
        let tails = (1..threads).map(|_| (vec![0.0; tail_entries], vec![0.0; tail_rows])).collect();
        Some(Partition { factors, entries, columns, tails })
    }

    /// H and g of the factors `list` alone, into `sums`.
    fn linearize_factors(
        &self,
        list: impl Iterator<Item = u32>,
        layout: &Layout,
        x: &[Variable],
        options: &Options,
        sums: &mut Sums<'_>,
    ) {
        let mut linear: factor::Linear = (Vec6::zeros(), [Mat6::zeros(); factor::MAX_VARIABLES]);
        for k in list {
            let (k, f) = (k as usize, &self.factors[k as usize]);
            if !f.residual.linearize_into(x, options.increment, &mut linear) {
                continue;
            }
            let (r, j) = (&linear.0, &linear.1);
            let w = match f.kernel(options.robust) {
                Robust::None => 1.0,
                kernel => {
                    // The rows below the dimension only (`linearize_into`).
                    let m = f.residual.dim();
                    let r = r.rows(0, m);
                    kernel.rho(r.dot(&(f.information.view((0, 0), (m, m)) * r))).1
                }
            };
            match f.residual.dim() {
                1 => accumulate::<1>(layout, sums, f, k, w, r, j),
                2 => accumulate::<2>(layout, sums, f, k, w, r, j),
                3 => accumulate::<3>(layout, sums, f, k, w, r, j),
                4 => accumulate::<4>(layout, sums, f, k, w, r, j),
                5 => accumulate::<5>(layout, sums, f, k, w, r, j),
                _ => accumulate::<6>(layout, sums, f, k, w, r, j),
            }
        }
    }

    /// The marginal covariances of the variables `ids` at the current values
    /// (over their increments: 6x6 for a pose, 3x3 for a point, d x d for a
    /// vector of d entries): the diagonal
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
        let layout = self.layout();
        if layout.dim == 0 {
            return Ok(vec![None; ids.len()]);
        }
        let eliminated = self.eliminated(&layout, options.elimination);
        let mut solver = Solver::new(&layout, &eliminated).ok_or(ProblemError::OutOfMemory)?;
        // Marginals need exact solves: the reduced system by its factor.
        solver.set_threads(options.threads);
        let (mut h, mut g) = layout.zeros();
        self.linearize(&layout, &self.values, options, (&mut h, &mut g), &mut None);
        let mut chol = solver.factor(&h).ok_or(ProblemError::Singular)?;
        let covariances = ids
            .iter()
            .map(|&k| {
                layout.column[k].map(|a| {
                    let d = self.values[k].dim();
                    let block = chol.solve_block(layout.dim, a, d);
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
        sum += f.cost(&f.residual.residual(x)?, robust);
    }
    Some(sum)
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(a, b)| a * b).sum()
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

/// vᵀ·diag(d)·v.
fn weighted_square(d: &[f64], v: &[f64]) -> f64 {
    d.iter().zip(v).map(|(d, x)| d * x * x).sum()
}

/// Powell's dogleg at one linearization (H in `a`, g): the Gauss–Newton
/// step `−H⁻¹g`, and the Cauchy step `−α g`, α = gᵀg / gᵀHg (the model's
/// minimum along −g), computed when first needed.
struct Dogleg {
    gn: Vec<f64>,
    gn_norm: f64,
    sd: Option<Vec<f64>>,
}

impl Dogleg {
    /// The Gauss–Newton step; when H is not positive definite it is damped
    /// by μ·D', μ from 1e-12 up by 100 to 1e16 (`lambda_a` receives μ);
    /// None beyond. The first try is μ = `start` (0, or the μ a singular H
    /// of the same problem needed). D' (`d_gn`, in and out) is D on the
    /// variables that are not eliminated, 0 on the eliminated points (a
    /// singular reduced system is damped without assembling it again:
    /// [`Solver::refactor`]), and D itself once a point's block fails.
    #[allow(clippy::too_many_arguments)]
    fn new(
        layout: &Layout,
        solver: &mut Solver,
        a: &mut [f64],
        d: &[f64],
        d_gn: &mut Vec<f64>,
        lambda_a: &mut f64,
        start: f64,
        g: &[f64],
    ) -> Option<Dogleg> {
        let minus_g: Vec<f64> = g.iter().map(|v| -v).collect();
        let mut mu = start;
        layout.damp(a, d_gn, mu - *lambda_a);
        *lambda_a = mu;
        let mut first = true;
        loop {
            let factor = if std::mem::take(&mut first) { solver.factor(a) } else { solver.refactor(a) };
            if let Some(gn) = factor.and_then(|mut c| c.solve(&minus_g)) {
                return Some(Dogleg { gn_norm: norm(&gn), gn, sd: None });
            }
            if solver.points_failed() && d_gn.as_slice() != d {
                layout.damp(a, d_gn, -*lambda_a);
                *lambda_a = 0.0;
                d_gn.copy_from_slice(d);
            }
            mu = if mu == 0.0 { 1e-12 } else { mu * 100.0 };
            if mu > 1e16 {
                return None;
            }
            layout.damp(a, d_gn, mu - *lambda_a);
            *lambda_a = mu;
        }
    }

    /// Whether the Gauss–Newton step fits in the radius.
    fn fits(&self, radius: f64) -> bool {
        self.gn_norm <= radius
    }

    /// The step of radius Δ: the Gauss–Newton step inside the region; else
    /// the Cauchy step cut to the boundary when it reaches it; else the
    /// point of the boundary on the segment from the Cauchy step to the
    /// Gauss–Newton step.
    fn step(&mut self, radius: f64, cauchy: impl FnOnce() -> Vec<f64>) -> Vec<f64> {
        if self.fits(radius) {
            return self.gn.clone();
        }
        let sd = self.sd.get_or_insert_with(cauchy);
        let n_sd = norm(sd);
        if n_sd >= radius || !n_sd.is_finite() {
            let s = if n_sd.is_finite() { radius / n_sd } else { 0.0 };
            return sd.iter().map(|v| s * v).collect();
        }
        // ‖sd + β(gn − sd)‖ = Δ, β in (0, 1].
        let p: Vec<f64> = self.gn.iter().zip(sd.iter()).map(|(a, b)| a - b).collect();
        let (a, b, c) = (dot(&p, &p), 2.0 * dot(sd, &p), n_sd * n_sd - radius * radius);
        let disc = (b * b - 4.0 * a * c).max(0.0).sqrt();
        // The positive root, without cancellation.
        let beta = if b > 0.0 { -2.0 * c / (b + disc) } else { (disc - b) / (2.0 * a) };
        sd.iter().zip(&p).map(|(s, p)| s + beta * p).collect()
    }
}

/// The Cauchy step −α g, α = gᵀg / gᵀHg, H the undamped matrix of the
/// entries `a` (H + μD); −g itself where gᵀHg ≤ 0.
fn cauchy(layout: &Layout, a: &[f64], d: &[f64], mu: f64, g: &[f64]) -> Vec<f64> {
    let hg = layout.multiply(a, g);
    let ghg = dot(&hg, g) - mu * weighted_square(d, g);
    let alpha = if ghg > 0.0 { dot(g, g) / ghg } else { 1.0 };
    g.iter().map(|v| -alpha * v).collect()
}

/// An upper bound of [`norm_of`]: ‖log X‖² ≤ π² + (π/2)²‖t‖² (|ω| ≤ π,
/// and ‖V⁻¹(ω)‖ ≤ π/2, reached at θ = π).
fn norm_bound(x: &[Variable]) -> f64 {
    const PI2: f64 = std::f64::consts::PI * std::f64::consts::PI;
    stacked_norm(x, |p| PI2 + 0.25 * PI2 * p.t.norm_squared()) * (1.0 + 1e-12)
}

/// ‖x‖ of the stacked logs of poses and points.
fn norm_of(x: &[Variable]) -> f64 {
    stacked_norm(x, |p| se3::log(p).norm_squared())
}

/// ‖x‖ of the variables stacked, a pose counting `pose_squared` of it.
fn stacked_norm(x: &[Variable], pose_squared: impl Fn(&Pose3D) -> f64) -> f64 {
    x.iter()
        .map(|v| match v {
            Variable::Pose(p) => pose_squared(p),
            Variable::Point(p) => p.norm_squared(),
            Variable::Vector(v) => v.as_slice().iter().map(|e| e * e).sum(),
        })
        .sum::<f64>()
        .sqrt()
}

/// Adds one factor's w·JᵀΩJ and w·JᵀΩr, its residual of dimension M (the
/// first M rows of the padded r and J); `k` is the factor's index. Each
/// block is formed for its variables' dimensions only, straight into H.
fn accumulate<const M: usize>(
    layout: &Layout,
    sums: &mut Sums<'_>,
    f: &Factor,
    k: usize,
    w: f64,
    r: &Vec6,
    j: &[Mat6; factor::MAX_VARIABLES],
) {
    const N: usize = factor::MAX_VARIABLES;
    let vars = f.variables();
    let free: [Option<usize>; N] = std::array::from_fn(|s| vars[s].filter(|&v| layout.column[v].is_some()));
    let dims: [usize; N] = std::array::from_fn(|s| free[s].map_or(0, |v| layout.dims[v]));
    // Column c of J_s (its first M rows), and of (wΩ)·J_s.
    let jc = |s: usize, c: usize| -> &[f64] { &j[s].as_slice()[6 * c..6 * c + M] };
    let omega: [[f64; M]; M] = std::array::from_fn(|q| std::array::from_fn(|p| w * f.information[(p, q)]));
    let times_omega = |x: &[f64]| -> [f64; M] {
        let mut out = [0.0; M];
        for (q, col) in omega.iter().enumerate() {
            for (o, &v) in out.iter_mut().zip(col) {
                *o += v * x[q];
            }
        }
        out
    };
    let dot = |a: &[f64], b: &[f64; M]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let w_r = times_omega(&r.as_slice()[..M]);
    let mut w_j = [[[0.0; M]; 6]; N];
    for s in 0..N {
        let Some(v) = free[s] else { continue };
        for (c, col) in w_j[s].iter_mut().enumerate().take(dims[s]) {
            *col = times_omega(jc(s, c));
        }
        if let Some(col) = layout.column[v] {
            let (g, at) = sums.g(col);
            for (c, gc) in g[col - at..col - at + dims[s]].iter_mut().enumerate() {
                *gc += dot(jc(s, c), &w_r);
            }
            layout.add_diagonal_with(sums.h(col), v, |ii, jj| dot(jc(s, ii), &w_j[s][jj]));
        }
    }
    for (pair, (s, t)) in linear::SLOT_PAIRS.into_iter().enumerate() {
        if let (Some(a), Some(b)) = (free[s], free[t]) {
            // The lower block (hi, lo): rows of the higher variable.
            let (lo, hi, s_lo, s_hi) = if a < b { (a, b, s, t) } else { (b, a, t, s) };
            let at = k * linear::SLOT_PAIRS.len() + pair;
            let column = layout.column[lo].unwrap_or(0);
            layout.add_lower_with(sums.h(column), at, lo, hi, |ii, jj| dot(jc(s_hi, ii), &w_j[s_lo][jj]));
        }
    }
}

/// Whether a pinhole's intrinsics and a pixel are finite.
fn pinhole_finite(camera: &Pinhole, z: &Vec2) -> bool {
    [camera.fx, camera.fy, camera.cx, camera.cy].iter().chain(z.iter()).all(|v| v.is_finite())
}

/// The split of a linearization over threads ([`Problem::partition`]):
/// per thread its factors, and where its points' entries of H and rows of
/// g start (`entries[t]`, `columns[t]`; the tail's at `[threads]`); per
/// thread beyond the first its copy of the tail of H and of g.
struct Partition {
    factors: Vec<Vec<u32>>,
    entries: Vec<usize>,
    columns: Vec<usize>,
    tails: Vec<(Vec<f64>, Vec<f64>)>,
}

/// Where a linearization adds: slices of H's entries and of g, each with
/// the index of its first element, the head (columns before
/// `tail_column`) and the tail.
struct Sums<'a> {
    head: (&'a mut [f64], usize),
    tail: (&'a mut [f64], usize),
    g_head: (&'a mut [f64], usize),
    g_tail: (&'a mut [f64], usize),
    tail_column: usize,
}

impl<'a> Sums<'a> {
    /// All of H and g.
    fn whole(h: &'a mut [f64], g: &'a mut [f64]) -> Sums<'a> {
        Sums {
            head: (h, 0),
            tail: (&mut [], usize::MAX),
            g_head: (g, 0),
            g_tail: (&mut [], usize::MAX),
            tail_column: usize::MAX,
        }
    }

    /// The entries of the slice that holds column `c`, and its first
    /// entry's index.
    fn h(&mut self, c: usize) -> (&mut [f64], usize) {
        let (s, at) = if c >= self.tail_column { &mut self.tail } else { &mut self.head };
        (s, *at)
    }

    /// The rows of g's slice that holds row `c`, and its first row.
    fn g(&mut self, c: usize) -> (&mut [f64], usize) {
        let (s, at) = if c >= self.tail_column { &mut self.g_tail } else { &mut self.g_head };
        (s, *at)
    }
}

/// `d` (one entry per column) with 0 on the columns `solver` eliminates.
fn kept_diagonal(layout: &Layout, solver: &Solver, d: &[f64]) -> Vec<f64> {
    let mut out = d.to_vec();
    for &k in &layout.free {
        if let Some(c) = layout.column[k].filter(|_| solver.eliminates(k)) {
            out[c..c + layout.dims[k]].fill(0.0);
        }
    }
    out
}

/// The free variables of `x`, in `layout.free` order.
fn snapshot(layout: &Layout, x: &[Variable]) -> Vec<Variable> {
    layout.free.iter().map(|&k| x[k]).collect()
}

/// The free variables of `x` set back to `saved` (a [`snapshot`]).
fn restore(layout: &Layout, x: &mut [Variable], saved: &[Variable]) {
    for (&k, v) in layout.free.iter().zip(saved) {
        x[k] = *v;
    }
}

/// The factor 1/(1 − c) that sums the geometric series of steps when `step`
/// continues `last` at a steady ratio c = ⟨step, last⟩/‖last‖² (their angle
/// within 25°, c in [0.2, 0.9]); None otherwise.
fn aitken(last: &[f64], step: &[f64]) -> Option<f64> {
    let (dot_ls, last2, step2) = (dot(last, step), dot(last, last), dot(step, step));
    let c = dot_ls / last2;
    let aligned = dot_ls >= 0.9 * (last2 * step2).sqrt();
    (aligned && (0.2..=0.9).contains(&c)).then(|| 1.0 / (1.0 - c))
}

/// Moves the free variables of `x` by the step δ.
fn retract(layout: &Layout, x: &mut [Variable], delta: &[f64], increment: Increment) {
    for &k in &layout.free {
        let a = layout.column[k].unwrap_or(0);
        x[k] = match x[k] {
            Variable::Pose(p) => {
                let e = se3::exp(&fixed::from_cols::<6, 1>(&delta[a..a + 6]));
                Variable::Pose(match increment {
                    Increment::Left => e.compose(&p),
                    Increment::Right => p.compose(&e),
                })
            }
            Variable::Point(p) => Variable::Point(p + fixed::from_cols::<3, 1>(&delta[a..a + 3])),
            Variable::Vector(mut v) => {
                for (e, d) in v.data[..v.dim].iter_mut().zip(&delta[a..]) {
                    *e += d;
                }
                Variable::Vector(v)
            }
        };
    }
}

#[cfg(test)]
mod tests {
    use super::chi2_quantile_99;

    #[test]
    fn the_chi2_quantile_is_within_its_documented_error() {
        // mpmath: findroot of gammainc(m/2, 0, x/2, regularized) = 0.99.
        let exact = [
            (6, 16.8118938297709),
            (12, 26.2169673055359),
            (36, 58.6192145016871),
            (66, 95.6257190001129),
            (264, 320.37684100512),
            (1000, 1106.96899435222),
            (37650, 38291.3092778399),
        ];
        for (dof, q) in exact {
            let rel = (chi2_quantile_99(dof) - q).abs() / q;
            assert!(rel < 2e-3, "{dof} dof: {rel:e}");
        }
    }
}

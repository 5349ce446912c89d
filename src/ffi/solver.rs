//! The least-squares problem handle (tutorial §10): create → add variables
//! and factors → optimize → read back → destroy, and the g2o / TORO files.
//!
//! The only exports that allocate. The handle contract (docs/abi.md): a
//! `rigid_problem *` comes from `rigid_problem_new` or `rigid_problem_read`
//! and is passed to `rigid_problem_free` once; a call that changes a problem
//! must not run concurrently with any other call on the same handle (calls
//! that only read it may); every call returns a status, and a failed call
//! leaves the problem as it was. `rigid_problem_free(NULL)` does nothing.

use super::camera::{camera_in, rigid_pinhole};
use super::guard::{
    FfiResult, array_bytes, flag, guard, input, output, pass, read, read_finite, read_matrix_any, required, write,
    write_if,
};
use super::status::rigid_status;
use super::status::rigid_status::*;
use super::text::{text_in, text_out};
use super::types::*;
use crate::Vec3;
use crate::camera::Vec2;
use crate::factors::Increment;
use crate::g2o::{self, Edge, InfoOrder, Information, PoseGraph, Vertex};
use crate::geometry::fixed;
use crate::pose_graph::GraphError;
use crate::solver::bal;
use crate::solver::{
    self, Damping, Elimination, Initialization, Mat2, Method, Options, Problem, ProblemError, ReducedSolver, Robust,
    Stop, Variable,
};
use std::ffi::{c_char, c_void};

/// A least-squares problem: its variables (poses and points, each free or
/// fixed), its factors, and the file id of each variable. Opaque.
///
/// \ingroup solver
pub struct rigid_problem {
    problem: Problem,
    ids: Vec<u64>,
}

/// `method` of `rigid_solver_options`: Levenberg–Marquardt (Nielsen's
/// damping update on λ·diag(H)).
///
/// \ingroup solver
pub const RIGID_SOLVER_LM: i32 = 0;
/// `method` of `rigid_solver_options`: Gauss–Newton (undamped); a step
/// that does not lower the cost stops the solve (`RIGID_STOP_NO_DECREASE`).
///
/// \ingroup solver
pub const RIGID_SOLVER_GN: i32 = 1;
/// `method`: Powell's dogleg in a trust region (docs/solver.md): the
/// Gauss–Newton step where it fits in the radius, which grows and shrinks
/// with how well the linear model predicts the cost.
///
/// \ingroup solver
pub const RIGID_SOLVER_DOGLEG: i32 = 2;
/// `damping` of `rigid_solver_options`: λ·diag(H), the diagonal clamped to
/// [1e-6, 1e32] (Marquardt's scaling, as Ceres).
///
/// \ingroup solver
pub const RIGID_DAMPING_MARQUARDT: i32 = 0;
/// `damping`: λ·I (GTSAM's default).
///
/// \ingroup solver
pub const RIGID_DAMPING_IDENTITY: i32 = 1;
/// `initialization` of `rigid_solver_options`: the poses start where the
/// problem holds them.
///
/// \ingroup solver
pub const RIGID_INITIALIZE_NONE: i32 = 0;
/// `initialization`: the free poses of a pure pose graph (relative-pose
/// factors and priors only) start from the chordal relaxation of the
/// rotations and then linear translations (Carlone et al., ICRA 2015);
/// other problems start where they are.
///
/// \ingroup solver
pub const RIGID_INITIALIZE_CHORDAL: i32 = 1;
/// `initialization` (default): `RIGID_INITIALIZE_CHORDAL` unless the start
/// already fits the factors, its χ² (no robust kernel) at most the 99 %
/// quantile of χ² with as many degrees of freedom as residual entries; then
/// the poses start where they are. The summary says which was used.
///
/// \ingroup solver
pub const RIGID_INITIALIZE_AUTO: i32 = 2;
/// `elimination` of `rigid_solver_options`: the free points are eliminated
/// by the Schur complement when they are at least half the unknowns
/// (bundle adjustment), else nothing is.
///
/// \ingroup solver
pub const RIGID_ELIMINATE_AUTO: i32 = 0;
/// `elimination`: nothing is eliminated; the full normal equations.
///
/// \ingroup solver
pub const RIGID_ELIMINATE_NONE: i32 = 1;
/// `reduced_solver`: the reduced system by its Cholesky factor (the
/// default).
///
/// \ingroup solver
pub const RIGID_REDUCED_CHOLESKY: i32 = 0;
/// `reduced_solver`: the reduced system by conjugate gradients with the
/// inverses of its diagonal blocks as preconditioner (Schur–Jacobi, Ceres's
/// ITERATIVE_SCHUR); S is never assembled.
///
/// \ingroup solver
pub const RIGID_REDUCED_CG: i32 = 1;
/// `elimination`: the free points are eliminated by the Schur complement
/// whenever there are any.
///
/// \ingroup solver
pub const RIGID_ELIMINATE_POINTS: i32 = 2;
/// `robust` of `rigid_solver_options`: plain least squares.
///
/// \ingroup solver
pub const RIGID_ROBUST_NONE: i32 = 0;
/// `robust`: Huber's kernel of width `robust_width` (in σ).
///
/// \ingroup solver
pub const RIGID_ROBUST_HUBER: i32 = 1;
/// `robust`: Cauchy's kernel of width `robust_width` (in σ).
///
/// \ingroup solver
pub const RIGID_ROBUST_CAUCHY: i32 = 2;
/// `increment`: poses updated as x ← e^ε·x (tutorial eq. 10.6).
///
/// \ingroup solver
pub const RIGID_INCREMENT_LEFT: i32 = 0;
/// `increment`: poses updated as x ← x·e^ε (tutorial eq. 10.7).
///
/// \ingroup solver
pub const RIGID_INCREMENT_RIGHT: i32 = 1;
/// `format` of the file functions: g2o's `VERTEX_SE3:QUAT` / `EDGE_SE3:QUAT`
/// / `FIX`, the information for g2o's own error `[t; q_v]` (files written
/// by g2o): its rotation block is read as `S·Ω·S`, S = diag(1,1,1,½,½,½).
///
/// \ingroup solver
pub const RIGID_FORMAT_G2O: i32 = 0;
/// `format`: TORO's `VERTEX3` / `EDGE3`, information entries over (x, y, z,
/// roll, pitch, yaw), translation first, as MRPT reads them.
///
/// \ingroup solver
pub const RIGID_FORMAT_TORO: i32 = 1;
/// `format`: TORO, information entries over (roll, pitch, yaw, x, y, z),
/// rotation first, as GTSAM reads them.
///
/// \ingroup solver
pub const RIGID_FORMAT_TORO_ROTATION_FIRST: i32 = 2;
/// `format`: g2o's lines, the information on the rotation's log ω, used as
/// is: how GTSAM, Ceres's `pose_graph_3d` and SE-Sync read the public
/// benchmark files (docs/solver.md).
///
/// \ingroup solver
pub const RIGID_FORMAT_G2O_LOG: i32 = 3;
/// `format`: the BAL bundle-adjustment problems (Agarwal et al., ECCV
/// 2010): a point variable per point, then per camera a pose variable (the
/// camera's pose in the world) and its intrinsics `[f, k1, k2]` (a vector of
/// 3), and a `rigid_problem_add_bundler_projection` factor of information I
/// per observation; camera 0's pose fixed (docs/solver.md).
///
/// \ingroup solver
pub const RIGID_FORMAT_BAL: i32 = 4;
/// `kind` of `rigid_problem_variable`: an SE(3) pose.
///
/// \ingroup solver
pub const RIGID_VARIABLE_POSE: i32 = 0;
/// `kind`: an R³ point.
///
/// \ingroup solver
pub const RIGID_VARIABLE_POINT: i32 = 1;
/// `kind`: a vector of 1 to 6 entries (`rigid_problem_add_vector`).
///
/// \ingroup solver
pub const RIGID_VARIABLE_VECTOR: i32 = 2;
/// `stop` of `rigid_solver_summary`: ‖g‖∞ ≤ gradient_tolerance.
///
/// \ingroup solver
pub const RIGID_STOP_GRADIENT: i32 = 0;
/// `stop`: ‖δ‖ ≤ step_tolerance·(‖x‖ + step_tolerance).
///
/// \ingroup solver
pub const RIGID_STOP_STEP: i32 = 1;
/// `stop`: an accepted step lowered the cost by at most cost_tolerance·F.
///
/// \ingroup solver
pub const RIGID_STOP_COST: i32 = 2;
/// `stop`: max_iterations reached.
///
/// \ingroup solver
pub const RIGID_STOP_MAX_ITERATIONS: i32 = 3;
/// `stop`: no free variable or no factor; nothing was done.
///
/// \ingroup solver
pub const RIGID_STOP_NOTHING_TO_DO: i32 = 4;
/// `stop`: the normal equations could not be factored even damped by 1e16
/// (LM) or undamped (GN); the last accepted estimate is kept.
///
/// \ingroup solver
pub const RIGID_STOP_SINGULAR: i32 = 5;
/// `stop`: the callback returned non-zero.
///
/// \ingroup solver
pub const RIGID_STOP_INTERRUPTED: i32 = 6;
/// `stop`: a Gauss–Newton step did not lower the cost; it was refused and
/// the last estimate kept.
///
/// \ingroup solver
pub const RIGID_STOP_NO_DECREASE: i32 = 7;

/// The method, its start and its stopping rules;
/// `rigid_solver_options_default` writes the defaults, `size` included.
/// The struct grows at its end: a caller built against an older header
/// passes its smaller `size`, and the fields beyond it take their defaults.
///
/// \ingroup solver
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct rigid_solver_options {
    /// `sizeof(rigid_solver_options)` of the caller's header (set by
    /// `rigid_solver_options_default`): from the size through
    /// `initial_damping` up to this header's size.
    pub size: size_t,
    /// `RIGID_SOLVER_DOGLEG` (default), `RIGID_SOLVER_LM` or `RIGID_SOLVER_GN`.
    pub method: i32,
    /// `RIGID_ROBUST_NONE` (default), `_HUBER` or `_CAUCHY`.
    pub robust: i32,
    /// The kernel's width δ on the Mahalanobis norm (≥ 0; default 0: each
    /// factor's own, δ² the 95 % quantile of χ² with its dimension, 12.59
    /// for a 6-row residual).
    pub robust_width: f64,
    /// `RIGID_INCREMENT_RIGHT` (default) or `_LEFT`.
    pub increment: i32,
    /// At most this many iterations (≥ 0; default 100).
    pub max_iterations: i32,
    /// Stop when ‖g‖∞ ≤ this (default 1e-10).
    pub gradient_tolerance: f64,
    /// Stop when ‖δ‖ ≤ this·(‖x‖ + this) (default 1e-12).
    pub step_tolerance: f64,
    /// Stop when an accepted step lowers the cost by at most this·F, when
    /// after a full Gauss–Newton step the next is predicted to, or when a
    /// full Gauss–Newton step changes it by at most this·F (default 2e-7).
    pub cost_tolerance: f64,
    /// λ₀ (> 0; default 1e-4).
    pub initial_damping: f64,
    /// `RIGID_DAMPING_MARQUARDT` (default) or `_IDENTITY`.
    pub damping: i32,
    /// `RIGID_INITIALIZE_AUTO` (default), `_CHORDAL` or `_NONE`.
    pub initialization: i32,
    /// Δ₀, the dogleg's first trust radius on ‖δ‖ (> 0; default 1e4).
    pub initial_radius: f64,
    /// `RIGID_ELIMINATE_AUTO` (default), `_NONE` or `_POINTS`.
    pub elimination: i32,
    /// The threads that linearize the factors and assemble the Schur
    /// complement (1 to 64; default 1). Each thread beyond the first sums
    /// into its own copy of the normal equations (more memory); the result
    /// changes by rounding with the number.
    pub threads: size_t,
    /// How the reduced system is solved when points are eliminated:
    /// `RIGID_REDUCED_CHOLESKY` (default) or `RIGID_REDUCED_CG`.
    pub reduced_solver: i32,
}

/// One iteration: the cost F = ½Σρ(rᵀΩr) after it, ‖g‖∞ and ‖δ‖ of its
/// linearization, λ, whether its step was accepted (1) or not (0), and the
/// seconds since the solve began.
///
/// \ingroup solver
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct rigid_solver_iteration {
    /// The cost F after the iteration (the previous one when rejected).
    pub cost: f64,
    /// ‖g‖∞ of the linearization the step solved.
    pub gradient_norm: f64,
    /// ‖δ‖ of the step.
    pub step_norm: f64,
    /// λ of the step (0 for Gauss–Newton; the trust radius Δ for the dogleg).
    pub damping: f64,
    /// Seconds since the solve began.
    pub seconds: f64,
    /// 1 when the step was accepted, else 0.
    pub accepted: i32,
    /// 0-based.
    pub index: i32,
}

/// What a solve did (χ² = 2·cost without a robust kernel), and where its
/// time went, in seconds.
///
/// \ingroup solver
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct rigid_solver_summary {
    /// The cost F at the start.
    pub initial_cost: f64,
    /// The cost F at the end.
    pub final_cost: f64,
    /// The cost F the iterations started from (after the initialization).
    pub start_cost: f64,
    /// Iterations run (accepted or not).
    pub iterations: i32,
    /// Iterations whose step was accepted.
    pub accepted: i32,
    /// A `RIGID_STOP_*`.
    pub stop: i32,
    /// The initialization the solve started from (`RIGID_INITIALIZE_CHORDAL`
    /// or `_NONE`: NONE when it was not asked for, does not apply, or the
    /// start fit under `_AUTO`). `initial_cost` is the cost before it.
    pub initialization: i32,
    /// 1 when the normal equations were singular at a linearization (an
    /// unknown no factor informs, or the dogleg's step needed damping): the
    /// directions the factors leave free stay near where they started.
    pub rank_deficient: i32,
    /// 1 when `RIGID_INITIALIZE_AUTO` kept the problem's values because
    /// their χ² was within its 99 % quantile (no chordal start tried); 0
    /// when one was tried and failed, and under the other initializations.
    pub start_fit: i32,
    /// Unknowns of the normal equations.
    pub unknowns: size_t,
    /// Entries of the Cholesky factor.
    pub factor_entries: size_t,
    /// Numeric factorizations of H (the initialization's not counted):
    /// fewer than the iterations where the dogleg re-uses a factor after a
    /// refused step or a chord step re-uses the last one.
    pub factorizations: size_t,
    /// The initialization.
    pub time_initialize: f64,
    /// The sparsity pattern, the fill-reducing ordering and the symbolic
    /// factorization.
    pub time_symbolic: f64,
    /// Residuals, Jacobians and assembly of H and g.
    pub time_linearize: f64,
    /// Numeric factorizations and solves.
    pub time_factorize: f64,
    /// The costs of the trial steps.
    pub time_evaluate: f64,
    /// The whole solve.
    pub time_total: f64,
}

// On 64-bit targets `start_fit` took the padding after `rank_deficient`: the
// size and every other field's offset are those of the summary without it.
#[cfg(target_pointer_width = "64")]
const _: () = assert!(std::mem::offset_of!(rigid_solver_summary, unknowns) == 48);

#[allow(non_camel_case_types)]
type size_t = usize;

/// Called after each iteration with the iteration and the caller's `user`
/// pointer; return 0 to go on, non-zero to stop (`RIGID_STOP_INTERRUPTED`).
///
/// \ingroup solver
pub type rigid_solver_callback =
    Option<unsafe extern "C" fn(iteration: *const rigid_solver_iteration, user: *mut c_void) -> i32>;

/// Where a file is malformed: its 1-based line and a NUL-terminated message.
///
/// \ingroup solver
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct rigid_read_error {
    /// 1-based; 0 when the file reads but is not a problem (an edge from a
    /// vertex to itself).
    pub line: size_t,
    /// What is wrong there, NUL-terminated.
    pub message: [c_char; 128],
}

fn status_of(e: ProblemError) -> rigid_status {
    match e {
        ProblemError::UnknownVariable(_) => RIGID_STATUS_UNKNOWN_VARIABLE,
        ProblemError::UnknownFactor(_) => RIGID_STATUS_INVALID_ARGUMENT,
        ProblemError::WrongKind(_) | ProblemError::SameVariable(_) | ProblemError::InvalidOption => {
            RIGID_STATUS_INVALID_ARGUMENT
        }
        ProblemError::NonFinite => RIGID_STATUS_NON_FINITE,
        ProblemError::NotPositiveSemiDefinite => RIGID_STATUS_NOT_SYMMETRIC_PSD,
        ProblemError::Unconstrained(_) => RIGID_STATUS_UNCONSTRAINED,
        ProblemError::BehindCamera(_) => RIGID_STATUS_BEHIND_CAMERA,
        ProblemError::Singular => RIGID_STATUS_SINGULAR,
        ProblemError::OutOfMemory => RIGID_STATUS_OUT_OF_MEMORY,
    }
}

/// The value a C code stands for in `table`; INVALID_ARGUMENT for another.
fn code<T: Copy>(value: i32, table: &[(i32, T)]) -> FfiResult<T> {
    table.iter().find(|(c, _)| *c == value).map(|&(_, t)| t).ok_or(RIGID_STATUS_INVALID_ARGUMENT)
}

impl rigid_solver_options {
    fn defaults() -> Self {
        let d = Options::default();
        rigid_solver_options {
            size: size_of::<rigid_solver_options>(),
            method: RIGID_SOLVER_DOGLEG,
            robust: RIGID_ROBUST_NONE,
            robust_width: 0.0,
            increment: RIGID_INCREMENT_RIGHT,
            max_iterations: d.max_iterations as i32,
            gradient_tolerance: d.gradient_tolerance,
            step_tolerance: d.step_tolerance,
            cost_tolerance: d.cost_tolerance,
            initial_damping: d.initial_damping,
            damping: RIGID_DAMPING_MARQUARDT,
            initialization: RIGID_INITIALIZE_AUTO,
            initial_radius: d.initial_radius,
            elimination: RIGID_ELIMINATE_AUTO,
            threads: d.threads,
            reduced_solver: RIGID_REDUCED_CHOLESKY,
        }
    }

    fn to_core(self) -> FfiResult<Options> {
        let bad = RIGID_STATUS_INVALID_ARGUMENT;
        let robust = match self.robust {
            RIGID_ROBUST_NONE => Robust::None,
            RIGID_ROBUST_HUBER => Robust::Huber(self.robust_width),
            RIGID_ROBUST_CAUCHY => Robust::Cauchy(self.robust_width),
            _ => return Err(bad),
        };
        let increment = code(
            self.increment,
            &[(RIGID_INCREMENT_LEFT, Increment::Left), (RIGID_INCREMENT_RIGHT, Increment::Right)],
        )?;
        let method = code(
            self.method,
            &[
                (RIGID_SOLVER_LM, Method::LevenbergMarquardt),
                (RIGID_SOLVER_GN, Method::GaussNewton),
                (RIGID_SOLVER_DOGLEG, Method::Dogleg),
            ],
        )?;
        let damping = code(
            self.damping,
            &[(RIGID_DAMPING_MARQUARDT, Damping::Marquardt), (RIGID_DAMPING_IDENTITY, Damping::Identity)],
        )?;
        let initialization = code(
            self.initialization,
            &[
                (RIGID_INITIALIZE_NONE, Initialization::None),
                (RIGID_INITIALIZE_CHORDAL, Initialization::Chordal),
                (RIGID_INITIALIZE_AUTO, Initialization::Auto),
            ],
        )?;
        let elimination = code(
            self.elimination,
            &[
                (RIGID_ELIMINATE_AUTO, Elimination::Auto),
                (RIGID_ELIMINATE_NONE, Elimination::None),
                (RIGID_ELIMINATE_POINTS, Elimination::Points),
            ],
        )?;
        let reduced_solver = code(
            self.reduced_solver,
            &[(RIGID_REDUCED_CHOLESKY, ReducedSolver::Cholesky), (RIGID_REDUCED_CG, ReducedSolver::ConjugateGradients)],
        )?;
        let max_iterations = usize::try_from(self.max_iterations).map_err(|_| bad)?;
        let o = Options {
            elimination,
            reduced_solver,
            threads: self.threads,
            method,
            damping,
            initialization,
            max_iterations,
            gradient_tolerance: self.gradient_tolerance,
            step_tolerance: self.step_tolerance,
            cost_tolerance: self.cost_tolerance,
            initial_damping: self.initial_damping,
            initial_radius: self.initial_radius,
            robust,
            increment,
        };
        let doubles = [
            self.robust_width,
            o.gradient_tolerance,
            o.step_tolerance,
            o.cost_tolerance,
            o.initial_damping,
            o.initial_radius,
        ];
        if doubles.iter().any(|v| v.is_nan()) {
            return Err(RIGID_STATUS_NON_FINITE);
        }
        if !o.is_valid() {
            return Err(bad);
        }
        Ok(o)
    }
}

/// The options at `options`, or the defaults for NULL: the caller's first
/// `size` bytes over the defaults (INVALID_ARGUMENT for a size below the
/// first version's or above this one's), checked.
unsafe fn options_in(options: *const rigid_solver_options) -> FfiResult<Options> {
    let mut o = rigid_solver_options::defaults();
    if !options.is_null() {
        let size: size_t = input!(read(options.cast::<size_t>())?);
        if !(OPTIONS_MIN_SIZE..=size_of::<rigid_solver_options>()).contains(&size) {
            return Err(RIGID_STATUS_INVALID_ARGUMENT);
        }
        // SAFETY: the caller's struct is valid for reads of its `size` bytes (its own header's
        // sizeof, ffi contract 1); `o` is a plain-old-data struct of at least `size` bytes, every
        // bit pattern of whose fields is valid, and the two do not overlap.
        unsafe { std::ptr::copy_nonoverlapping(options.cast::<u8>(), (&raw mut o).cast::<u8>(), size) };
    }
    o.to_core()
}

/// The size of the options through `initial_damping`, the first version.
const OPTIONS_MIN_SIZE: usize = std::mem::offset_of!(rigid_solver_options, initial_damping) + size_of::<f64>();

/// The problem behind a handle, for reading.
unsafe fn problem_ref<'a>(p: *const rigid_problem) -> FfiResult<&'a rigid_problem> {
    // SAFETY: `p` is NULL (rejected) or a live handle not being changed by another call (handle contract).
    unsafe { p.as_ref() }.ok_or(RIGID_STATUS_NULL_ARGUMENT)
}

/// The problem behind a handle, for changing.
unsafe fn problem_mut<'a>(p: *mut rigid_problem) -> FfiResult<&'a mut rigid_problem> {
    // SAFETY: `p` is NULL (rejected) or a live handle no other call is using (handle contract).
    unsafe { p.as_mut() }.ok_or(RIGID_STATUS_NULL_ARGUMENT)
}

fn new_handle(problem: Problem, ids: Vec<u64>) -> *mut rigid_problem {
    Box::into_raw(Box::new(rigid_problem { problem, ids }))
}

/// Adds `value`, fixed (1) or free (0), its id into `out_id` (optional).
unsafe fn add_variable(p: *mut rigid_problem, value: Variable, fixed: i32, out_id: *mut size_t) -> FfiResult<()> {
    let fixed = flag(fixed)?;
    // SAFETY: the handle contract.
    let h = unsafe { problem_mut(p)? };
    let id = h.problem.add_variable(&value, fixed).map_err(status_of)?;
    h.ids.push(id as u64);
    // SAFETY: `out_id` is NULL (skipped) or valid for writes (ffi contract 1).
    unsafe { write_if(out_id, id) };
    Ok(())
}

/// Writes the defaults of every option into `out`. Statuses: OK,
/// NULL_ARGUMENT.
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_solver_options_default(out: *mut rigid_solver_options) -> rigid_status {
    guard(|| {
        required(out)?;
        output!(write(out, rigid_solver_options::defaults()));
        Ok(())
    })
}

/// A new, empty problem into `*out` (allocates; free it with
/// `rigid_problem_free`). Statuses: OK, NULL_ARGUMENT.
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_new(out: *mut *mut rigid_problem) -> rigid_status {
    guard(|| {
        required(out)?;
        output!(write(out, new_handle(Problem::new(), Vec::new())));
        Ok(())
    })
}

/// Frees a problem of `rigid_problem_new` or `rigid_problem_read`; NULL does
/// nothing. The handle must not be used afterwards.
///
/// \ingroup solver
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_free(p: *mut rigid_problem) {
    if !p.is_null() {
        // SAFETY: `p` came from `Box::into_raw` in `new_handle` and is freed once (handle contract).
        drop(unsafe { Box::from_raw(p) });
    }
}

/// Adds a pose variable at `initial`, fixed (1) or free (0); its id (0, 1,
/// ... in the order of addition, shared with points) into `out_id`
/// (optional). Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION,
/// INVALID_ARGUMENT (flag, record).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_add_pose(
    p: *mut rigid_problem,
    initial: *const rigid_pose3d,
    fixed: i32,
    out_id: *mut size_t,
) -> rigid_status {
    guard(|| {
        let x = input!(read(initial)?).to_core()?;
        pass!(add_variable(p, Variable::Pose(x), fixed, out_id))
    })
}

/// Adds a point variable at `xyz` (3 doubles), fixed (1) or free (0); its id
/// into `out_id` (optional). Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// INVALID_ARGUMENT (flag).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_add_point(
    p: *mut rigid_problem,
    xyz: *const f64,
    fixed: i32,
    out_id: *mut size_t,
) -> rigid_status {
    guard(|| {
        let v = input!(read_finite::<3>(xyz)?);
        pass!(add_variable(p, Variable::Point(Vec3::from(v)), fixed, out_id))
    })
}

/// Fixes (1) or frees (0) variable `id`. Statuses: OK, NULL_ARGUMENT,
/// UNKNOWN_VARIABLE, INVALID_ARGUMENT (flag).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_set_fixed(p: *mut rigid_problem, id: size_t, fixed: i32) -> rigid_status {
    guard(|| {
        let fixed = flag(fixed)?;
        // SAFETY: the handle contract.
        let h = unsafe { problem_mut(p)? };
        h.problem.set_fixed(id, fixed).map_err(status_of)
    })
}

/// Adds the relative-pose factor `r = log(Z⁻¹·X_from⁻¹·X_to)` with the 6x6
/// row-major information `info` over rigid's (t, ω) order (tutorial §10.3).
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, UNKNOWN_VARIABLE,
/// INVALID_ARGUMENT (a point id, from = to, record), NOT_SYMMETRIC_PSD.
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_add_between(
    p: *mut rigid_problem,
    from: size_t,
    to: size_t,
    z: *const rigid_pose3d,
    info: *const f64,
) -> rigid_status {
    guard(|| {
        let (z, info) = input!((read(z)?.to_core()?, read_matrix_any::<6, 6>(info)?));
        // SAFETY: the handle contract.
        let h = unsafe { problem_mut(p)? };
        h.problem.add_between(from, to, &z, &info).map_err(status_of)
    })
}

/// Adds the pose prior `r = log(Z⁻¹·X)` with the 6x6 information `info`.
/// Statuses: as `rigid_problem_add_between`.
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_add_prior(
    p: *mut rigid_problem,
    pose: size_t,
    z: *const rigid_pose3d,
    info: *const f64,
) -> rigid_status {
    guard(|| {
        let (z, info) = input!((read(z)?.to_core()?, read_matrix_any::<6, 6>(info)?));
        // SAFETY: the handle contract.
        let h = unsafe { problem_mut(p)? };
        h.problem.add_prior(pose, &z, &info).map_err(status_of)
    })
}

/// Adds a point seen in a pose's frame, `r = (p ⊖ X) − z` (tutorial eq.
/// 10.25), `z` 3 doubles, `info` 3x3. Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, UNKNOWN_VARIABLE, INVALID_ARGUMENT (a pose where a point is
/// needed or the reverse), NOT_SYMMETRIC_PSD.
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_add_point_observation(
    p: *mut rigid_problem,
    pose: size_t,
    point: size_t,
    z: *const f64,
    info: *const f64,
) -> rigid_status {
    guard(|| {
        let (z, info) = input!((read_finite::<3>(z)?, read_matrix_any::<3, 3>(info)?));
        // SAFETY: the handle contract.
        let h = unsafe { problem_mut(p)? };
        h.problem.add_point_observation(pose, point, &Vec3::from(z), &info).map_err(status_of)
    })
}

/// `dim` (1 to 6) doubles at `p`, finite (NULL: NULL_ARGUMENT).
unsafe fn vector_in(p: *const f64, dim: size_t) -> FfiResult<solver::Vector> {
    if p.is_null() {
        return Err(RIGID_STATUS_NULL_ARGUMENT);
    }
    if !(1..=6).contains(&dim) {
        return Err(RIGID_STATUS_INVALID_ARGUMENT);
    }
    let mut v = [0.0; 6];
    for (k, slot) in v.iter_mut().enumerate().take(dim) {
        *slot = input!(p.add(k).read_unaligned());
    }
    super::guard::finite(&v)?;
    solver::Vector::new(&v[..dim]).ok_or(RIGID_STATUS_INVALID_ARGUMENT)
}

/// A `dim` x `dim` row-major information at `p`, padded to 6x6.
unsafe fn information_in(p: *const f64, dim: usize) -> FfiResult<crate::se3::Mat6> {
    if p.is_null() {
        return Err(RIGID_STATUS_NULL_ARGUMENT);
    }
    let mut m = crate::se3::Mat6::zeros();
    for r in 0..dim {
        for c in 0..dim {
            m[(r, c)] = input!(p.add(r * dim + c).read_unaligned());
        }
    }
    Ok(m)
}

/// Adds a vector variable of `dim` (1 to 6) entries `values` (camera
/// intrinsics, biases; moved by `v ← v + δ`), fixed (1) or free (0), its id
/// into `out_id` (optional). Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// INVALID_ARGUMENT (dim, fixed).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_add_vector(
    p: *mut rigid_problem,
    values: *const f64,
    dim: size_t,
    fixed: i32,
    out_id: *mut size_t,
) -> rigid_status {
    guard(|| {
        let v = input!(vector_in(values, dim)?);
        pass!(add_variable(p, Variable::Vector(v), fixed, out_id))
    })
}

/// The current value of vector `id` into `out` (`dim` doubles, the
/// vector's length). Statuses: OK, NULL_ARGUMENT, UNKNOWN_VARIABLE,
/// INVALID_ARGUMENT (not a vector, or another length).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_vector(
    p: *const rigid_problem,
    id: size_t,
    out: *mut f64,
    dim: size_t,
) -> rigid_status {
    guard(|| {
        required(out)?;
        // SAFETY: the handle contract.
        let h = unsafe { problem_ref(p)? };
        match h.problem.variable(id) {
            None => Err(RIGID_STATUS_UNKNOWN_VARIABLE),
            Some(Variable::Vector(v)) if v.dim() == dim => {
                for (k, &e) in v.as_slice().iter().enumerate() {
                    output!(write(out.add(k), e));
                }
                Ok(())
            }
            Some(_) => Err(RIGID_STATUS_INVALID_ARGUMENT),
        }
    })
}

/// Sets vector `id` to the `dim` doubles `values` (its length). Statuses:
/// OK, NULL_ARGUMENT, NON_FINITE, UNKNOWN_VARIABLE, INVALID_ARGUMENT (not a
/// vector, or another length).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_set_vector(
    p: *mut rigid_problem,
    id: size_t,
    values: *const f64,
    dim: size_t,
) -> rigid_status {
    guard(|| {
        let v = input!(vector_in(values, dim)?);
        // SAFETY: the handle contract.
        let h = unsafe { problem_mut(p)? };
        h.problem.set_variable(id, &Variable::Vector(v)).map_err(status_of)
    })
}

/// Adds a prior on vector `id`, `r = v − z` (`z` and the `dim` x `dim`
/// `info` of its length `dim`). Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// UNKNOWN_VARIABLE, INVALID_ARGUMENT (not a vector of length `dim`),
/// NOT_SYMMETRIC_PSD.
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_add_vector_prior(
    p: *mut rigid_problem,
    id: size_t,
    z: *const f64,
    dim: size_t,
    info: *const f64,
) -> rigid_status {
    guard(|| {
        let (z, info) = input!((vector_in(z, dim)?, information_in(info, dim)?));
        // SAFETY: the handle contract.
        let h = unsafe { problem_mut(p)? };
        let mut zv = crate::se3::Vec6::zeros();
        zv.as_mut_slice()[..dim].copy_from_slice(z.as_slice());
        let f = solver::factor::VectorPrior { vector: id, z: zv, dim };
        h.problem.add_factor(f, &info).map(drop).map_err(status_of)
    })
}

/// Adds a point seen from a pose on a plane of the pose's frame: `r =
/// n·(p ⊖ X) − d`, `normal` the plane's unit normal n (3 doubles), `offset`
/// d, `info` the residual's 1x1 information (1 double). Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE, UNKNOWN_VARIABLE, INVALID_ARGUMENT (a pose
/// where a point is needed or the reverse; a normal not of unit length
/// within 1e-9), NOT_SYMMETRIC_PSD.
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_add_point_on_plane(
    p: *mut rigid_problem,
    pose: size_t,
    point: size_t,
    normal: *const f64,
    offset: f64,
    info: *const f64,
) -> rigid_status {
    guard(|| {
        let (n, info) = input!((read_finite::<3>(normal)?, information_in(info, 1)?));
        if !offset.is_finite() {
            return Err(RIGID_STATUS_NON_FINITE);
        }
        let normal = Vec3::from(n);
        if (normal.norm() - 1.0).abs() > 1e-9 {
            return Err(RIGID_STATUS_INVALID_ARGUMENT);
        }
        // SAFETY: the handle contract.
        let h = unsafe { problem_mut(p)? };
        let f = solver::factor::PointOnPlane { pose, point, normal, offset };
        h.problem.add_factor(f, &info).map(drop).map_err(status_of)
    })
}

/// Gives factor `factor` (0-based, in the order added) its own kernel
/// `robust` (`RIGID_ROBUST_*`) of width `width` (≥ 0 on the Mahalanobis
/// norm; 0: the factor's own, δ² the 95 % quantile of χ² with its
/// dimension), or −1 for `robust`: the options' kernel again. The usual
/// SLAM setup: no kernel on odometry, Cauchy on loop closures. Statuses:
/// OK, NULL_ARGUMENT, NON_FINITE, INVALID_ARGUMENT (no such factor, kind,
/// width < 0).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_set_robust(
    p: *mut rigid_problem,
    factor: size_t,
    robust: i32,
    width: f64,
) -> rigid_status {
    guard(|| {
        if width.is_nan() {
            return Err(RIGID_STATUS_NON_FINITE);
        }
        let kernel = match robust {
            -1 => None,
            RIGID_ROBUST_NONE => Some(Robust::None),
            RIGID_ROBUST_HUBER => Some(Robust::Huber(width)),
            RIGID_ROBUST_CAUCHY => Some(Robust::Cauchy(width)),
            _ => return Err(RIGID_STATUS_INVALID_ARGUMENT),
        };
        // SAFETY: the handle contract.
        let h = unsafe { problem_mut(p)? };
        h.problem.set_robust(factor, kernel).map_err(status_of)
    })
}

/// Adds the pixel `uv` (2 doubles) of a point seen by the pinhole `camera`
/// at a pose (the camera's pose in the world; tutorial §11.2–11.3): `r =
/// h(p ⊖ X) − uv`, `info` 2x2 (px⁻²). Statuses: as
/// `rigid_problem_add_point_observation`.
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_add_projection(
    p: *mut rigid_problem,
    pose: size_t,
    point: size_t,
    camera: *const rigid_pinhole,
    uv: *const f64,
    info: *const f64,
) -> rigid_status {
    guard(|| {
        let (c, uv, info) = input!((camera_in(camera)?, read_finite::<2>(uv)?, read_matrix_any::<2, 2>(info)?));
        // SAFETY: the handle contract.
        let h = unsafe { problem_mut(p)? };
        h.problem.add_projection(pose, point, &c, &Vec2::from(uv), &Mat2::from(info)).map_err(status_of)
    })
}

/// Adds the pixel `uv` (2 doubles) of a point anchored in a camera
/// (relative bundle adjustment): the point variable `point` holds it in
/// the frame of pose `anchor`, seen by the pinhole `camera` at pose `pose`
/// (the camera's pose in the world): `r = h(X_pose⁻¹ ⊕ (X_anchor ⊕ q)) −
/// uv`, `info` 2x2 (px⁻²). `pose` may be `anchor` (the anchor's own pixel,
/// `h(q) − uv`). Statuses: as `rigid_problem_add_point_observation`
/// (UNKNOWN_VARIABLE, INVALID_ARGUMENT for an anchor or a pose that is not
/// a pose, a point that is not a point, or the point named as a pose).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_add_anchored_projection(
    p: *mut rigid_problem,
    anchor: size_t,
    pose: size_t,
    point: size_t,
    camera: *const rigid_pinhole,
    uv: *const f64,
    info: *const f64,
) -> rigid_status {
    guard(|| {
        let (c, uv, info) = input!((camera_in(camera)?, read_finite::<2>(uv)?, read_matrix_any::<2, 2>(info)?));
        // SAFETY: the handle contract.
        let h = unsafe { problem_mut(p)? };
        h.problem
            .add_anchored_projection(anchor, pose, point, &c, &Vec2::from(uv), &Mat2::from(info))
            .map_err(status_of)
    })
}

/// Adds the pixel `uv` (2 doubles, from the image centre) of point `point`
/// seen by a Bundler camera (the BAL problems' model: it looks down −z and
/// projects to `f·(1 + k1‖q‖² + k2‖q‖⁴)·q`, `q = −(l_x, l_y)/l_z`) at pose
/// `pose` (the camera's pose in the world) whose intrinsics `[f, k1, k2]`
/// are the vector variable `intrinsics` (of 3; cameras may share one):
/// `r = u(p ⊖ X) − uv`, `info` 2x2 (px⁻²). Statuses: as
/// `rigid_problem_add_point_observation`, INVALID_ARGUMENT also for an
/// intrinsics variable that is not a vector of 3, or a variable named
/// twice.
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_add_bundler_projection(
    p: *mut rigid_problem,
    pose: size_t,
    point: size_t,
    intrinsics: size_t,
    uv: *const f64,
    info: *const f64,
) -> rigid_status {
    guard(|| {
        let (uv, info) = input!((read_finite::<2>(uv)?, read_matrix_any::<2, 2>(info)?));
        // SAFETY: the handle contract.
        let h = unsafe { problem_mut(p)? };
        h.problem.add_bundler_projection(pose, point, intrinsics, &Vec2::from(uv), &Mat2::from(info)).map_err(status_of)
    })
}

/// The numbers of variables and factors (each output optional). Statuses:
/// OK, NULL_ARGUMENT.
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_counts(
    p: *const rigid_problem,
    out_variables: *mut size_t,
    out_factors: *mut size_t,
) -> rigid_status {
    guard(|| {
        // SAFETY: the handle contract.
        let h = unsafe { problem_ref(p)? };
        // SAFETY: each output is NULL (skipped) or valid for writes (ffi contract 1).
        unsafe {
            write_if(out_variables, h.problem.variable_count());
            write_if(out_factors, h.problem.factor_count());
        }
        Ok(())
    })
}

/// Variable `id`: its kind (`RIGID_VARIABLE_*`), whether fixed (1/0), and
/// its id in the file it was read from (else `id`); each output optional.
/// Statuses: OK, NULL_ARGUMENT, UNKNOWN_VARIABLE.
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_variable(
    p: *const rigid_problem,
    id: size_t,
    out_kind: *mut i32,
    out_fixed: *mut i32,
    out_file_id: *mut u64,
) -> rigid_status {
    guard(|| {
        // SAFETY: the handle contract.
        let h = unsafe { problem_ref(p)? };
        let v = h.problem.variable(id).ok_or(RIGID_STATUS_UNKNOWN_VARIABLE)?;
        let kind = match v {
            Variable::Pose(_) => RIGID_VARIABLE_POSE,
            Variable::Point(_) => RIGID_VARIABLE_POINT,
            Variable::Vector(_) => RIGID_VARIABLE_VECTOR,
        };
        let fixed = h.problem.is_fixed(id).unwrap_or(false) as i32;
        // SAFETY: each output is NULL (skipped) or valid for writes (ffi contract 1).
        unsafe {
            write_if(out_kind, kind);
            write_if(out_fixed, fixed);
            write_if(out_file_id, h.ids[id]);
        }
        Ok(())
    })
}

/// The current value of pose `id` into `out`. Statuses: OK, NULL_ARGUMENT,
/// UNKNOWN_VARIABLE, INVALID_ARGUMENT (a point).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_pose(
    p: *const rigid_problem,
    id: size_t,
    out: *mut rigid_pose3d,
) -> rigid_status {
    guard(|| {
        required(out)?;
        // SAFETY: the handle contract.
        let h = unsafe { problem_ref(p)? };
        match h.problem.variable(id) {
            None => Err(RIGID_STATUS_UNKNOWN_VARIABLE),
            Some(Variable::Point(_) | Variable::Vector(_)) => Err(RIGID_STATUS_INVALID_ARGUMENT),
            Some(Variable::Pose(x)) => {
                output!(write(out, rigid_pose3d::from_core(x)));
                Ok(())
            }
        }
    })
}

/// Sets pose `id` to `value` (a start, or a peer's estimate to evaluate).
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, UNKNOWN_VARIABLE,
/// INVALID_ARGUMENT (a point, record).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_set_pose(
    p: *mut rigid_problem,
    id: size_t,
    value: *const rigid_pose3d,
) -> rigid_status {
    guard(|| {
        let x = input!(read(value)?).to_core()?;
        // SAFETY: the handle contract.
        let h = unsafe { problem_mut(p)? };
        h.problem.set_variable(id, &Variable::Pose(x)).map_err(status_of)
    })
}

/// Sets point `id` to `xyz` (3 doubles). Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, UNKNOWN_VARIABLE, INVALID_ARGUMENT (a pose).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_set_point(p: *mut rigid_problem, id: size_t, xyz: *const f64) -> rigid_status {
    guard(|| {
        let v = input!(read_finite::<3>(xyz)?);
        // SAFETY: the handle contract.
        let h = unsafe { problem_mut(p)? };
        h.problem.set_variable(id, &Variable::Point(Vec3::from(v))).map_err(status_of)
    })
}

/// The current value of point `id` into `out` (3 doubles). Statuses: OK,
/// NULL_ARGUMENT, UNKNOWN_VARIABLE, INVALID_ARGUMENT (a pose).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_point(p: *const rigid_problem, id: size_t, out: *mut f64) -> rigid_status {
    guard(|| {
        required(out)?;
        // SAFETY: the handle contract.
        let h = unsafe { problem_ref(p)? };
        match h.problem.variable(id) {
            None => Err(RIGID_STATUS_UNKNOWN_VARIABLE),
            Some(Variable::Pose(_) | Variable::Vector(_)) => Err(RIGID_STATUS_INVALID_ARGUMENT),
            Some(Variable::Point(v)) => {
                output!(write(out.cast::<[f64; 3]>(), [v.x, v.y, v.z]));
                Ok(())
            }
        }
    })
}

/// Where the gauge is free: the id of the first free variable that no
/// fixed variable or prior reaches through the factors, or that no factor
/// names (what makes `rigid_problem_optimize` return UNCONSTRAINED), into
/// `out`; SIZE_MAX when every free variable is held. Statuses: OK,
/// NULL_ARGUMENT.
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_unconstrained(p: *const rigid_problem, out: *mut size_t) -> rigid_status {
    guard(|| {
        required(out)?;
        // SAFETY: the handle contract.
        let h = unsafe { problem_ref(p)? };
        output!(write(out, h.problem.unconstrained().unwrap_or(size_t::MAX)));
        Ok(())
    })
}

/// The cost F = ½Σρ(rᵀΩr) at the current values, with the kernel of
/// `options` (NULL: the defaults), into `out` (χ² = 2F without
/// a kernel). Statuses: OK, NULL_ARGUMENT, NON_FINITE, INVALID_ARGUMENT
/// (options out of their ranges, a kernel's width ≤ 0 among them),
/// BEHIND_CAMERA, NOT_REPRESENTABLE.
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_cost(
    p: *const rigid_problem,
    options: *const rigid_solver_options,
    out: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out)?;
        // SAFETY: the handle contract; `options` is NULL or valid for reads (ffi contract 1).
        let (h, o) = unsafe { (problem_ref(p)?, options_in(options)?) };
        let f = h.problem.cost(o.robust).ok_or(RIGID_STATUS_BEHIND_CAMERA)?;
        if !f.is_finite() {
            return Err(RIGID_STATUS_NOT_REPRESENTABLE);
        }
        output!(write(out, f));
        Ok(())
    })
}

fn summary_out(s: &solver::Summary) -> rigid_solver_summary {
    rigid_solver_summary {
        initial_cost: s.initial_cost,
        final_cost: s.final_cost,
        start_cost: s.start_cost,
        iterations: s.iterations.len() as i32,
        accepted: s.accepted() as i32,
        initialization: match s.initialization {
            Initialization::None => RIGID_INITIALIZE_NONE,
            Initialization::Chordal => RIGID_INITIALIZE_CHORDAL,
            Initialization::Auto => RIGID_INITIALIZE_AUTO,
        },
        stop: match s.stop {
            Stop::Gradient => RIGID_STOP_GRADIENT,
            Stop::Step => RIGID_STOP_STEP,
            Stop::Cost => RIGID_STOP_COST,
            Stop::MaxIterations => RIGID_STOP_MAX_ITERATIONS,
            Stop::NothingToDo => RIGID_STOP_NOTHING_TO_DO,
            Stop::Singular => RIGID_STOP_SINGULAR,
            Stop::Interrupted => RIGID_STOP_INTERRUPTED,
            Stop::NoDecrease => RIGID_STOP_NO_DECREASE,
        },
        rank_deficient: s.rank_deficient as i32,
        start_fit: s.start_fit as i32,
        unknowns: s.unknowns,
        factor_entries: s.factor_entries,
        factorizations: s.factorizations,
        time_initialize: s.timing.initialize,
        time_symbolic: s.timing.symbolic,
        time_linearize: s.timing.linearize,
        time_factorize: s.timing.factorize,
        time_evaluate: s.timing.evaluate,
        time_total: s.timing.total,
    }
}

/// Minimizes the cost over the free variables (tutorial §10), in place, with
/// `options` (NULL: the defaults). `summary` (optional) receives what
/// happened; `iterations` (optional, `capacity` records) the first
/// `capacity` iterations; `callback` (optional) is called after each
/// iteration with `user`. A stop for singularity or by the callback is OK
/// with its `stop` code: the problem then holds the last accepted estimate.
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE (options, or an initial cost
/// beyond the double range), INVALID_ARGUMENT (options, or `iterations`
/// NULL with `capacity` > 0), UNCONSTRAINED, BEHIND_CAMERA (a projection at
/// the initial values), OUT_OF_MEMORY (the factorization; nothing changed).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_optimize(
    p: *mut rigid_problem,
    options: *const rigid_solver_options,
    summary: *mut rigid_solver_summary,
    iterations: *mut rigid_solver_iteration,
    capacity: size_t,
    callback: rigid_solver_callback,
    user: *mut c_void,
) -> rigid_status {
    guard(|| {
        if iterations.is_null() && capacity > 0 {
            return Err(RIGID_STATUS_INVALID_ARGUMENT);
        }
        // SAFETY: `options` is NULL or valid for reads (ffi contract 1).
        let o = unsafe { options_in(options)? };
        // SAFETY: the handle contract.
        let h = unsafe { problem_mut(p)? };
        let mut index = 0usize;
        let mut on_iteration = |it: &solver::Iteration| {
            let rec = rigid_solver_iteration {
                cost: it.cost,
                gradient_norm: it.gradient_norm,
                step_norm: it.step_norm,
                damping: it.damping,
                seconds: it.seconds,
                accepted: it.accepted as i32,
                index: index as i32,
            };
            if index < capacity {
                // SAFETY: `iterations` holds `capacity` > index records (ffi contract 1, 3).
                unsafe { write(iterations.add(index), rec) };
            }
            index += 1;
            // SAFETY: the caller's callback, called as its documentation gives.
            callback.is_none_or(|f| unsafe { f(&rec, user) } == 0)
        };
        let s = h.problem.optimize_with(&o, &mut on_iteration).map_err(status_of)?;
        // SAFETY: `summary` is NULL (skipped) or valid for writes (ffi contract 1).
        unsafe { write_if(summary, summary_out(&s)) };
        Ok(())
    })
}

/// The marginal covariance of variable `id` at the current values, over its
/// increment (6x6 row-major for a pose, in (t, ω) order, on the side of
/// `options`' increment; 3x3 for a point; d x d for a vector of length d),
/// into `out`: the block of H⁻¹, H = Σ w Jᵀ Ω J with the kernel's weights of
/// `options` (NULL: the defaults). Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// INVALID_ARGUMENT (options, or a fixed variable), UNKNOWN_VARIABLE,
/// UNCONSTRAINED, BEHIND_CAMERA, SINGULAR (H not positive definite),
/// OUT_OF_MEMORY.
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_marginal(
    p: *const rigid_problem,
    options: *const rigid_solver_options,
    id: size_t,
    out: *mut f64,
) -> rigid_status {
    pass!(rigid_problem_marginals(p, options, &id, 1, out, size_t::MAX))
}

/// The marginal covariances of the `n` variables `ids` from one
/// factorization, as `rigid_problem_marginal` gives each: their blocks one
/// after the other into `out` (`size` doubles: 36 per pose, 9 per point,
/// d² per vector of length d; all or nothing). Statuses: as
/// `rigid_problem_marginal`, and BUFFER_TOO_SMALL (`size` below the blocks'
/// total; nothing written).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_marginals(
    p: *const rigid_problem,
    options: *const rigid_solver_options,
    ids: *const size_t,
    n: size_t,
    out: *mut f64,
    size: size_t,
) -> rigid_status {
    guard(|| {
        required(out)?;
        if ids.is_null() {
            return Err(RIGID_STATUS_NULL_ARGUMENT);
        }
        array_bytes::<size_t>(n)?;
        let ids = input!(std::slice::from_raw_parts(ids, n));
        // SAFETY: the handle contract; `options` is NULL or valid for reads (ffi contract 1).
        let (h, o) = unsafe { (problem_ref(p)?, options_in(options)?) };
        let cov = h.problem.marginal_covariances(&o, ids).map_err(status_of)?;
        let blocks = cov.into_iter().collect::<Option<Vec<_>>>().ok_or(RIGID_STATUS_INVALID_ARGUMENT)?;
        let total: usize = blocks.iter().map(|m| m.len()).sum();
        if total > size {
            return Err(RIGID_STATUS_BUFFER_TOO_SMALL);
        }
        let mut k = 0;
        for m in &blocks {
            for r in 0..m.nrows() {
                for c in 0..m.ncols() {
                    output!(write(out.add(k), m[(r, c)]));
                    k += 1;
                }
            }
        }
        Ok(())
    })
}

/// The information `Ω = diag(1/σᵢ²)` of `n` (1 to 6) standard deviations
/// `sigmas` into `out` (n x n row-major): for a relative pose, σ of x, y, z
/// (m) and of the rotation's ω (rad) give the 36 doubles of
/// `rigid_problem_add_between`'s `info`. Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, INVALID_ARGUMENT (n outside 1..6, a σ ≤ 0),
/// NOT_REPRESENTABLE (a 1/σ² beyond the double range).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_information_from_sigmas(sigmas: *const f64, n: size_t, out: *mut f64) -> rigid_status {
    guard(|| {
        required(out)?;
        let v = input!(vector_in(sigmas, n)?);
        let s = v.as_slice();
        if s.iter().any(|x| *x <= 0.0) {
            return Err(RIGID_STATUS_INVALID_ARGUMENT);
        }
        let mut inv = [0.0f64; 6];
        for (slot, x) in inv.iter_mut().zip(s) {
            *slot = 1.0 / (x * x);
        }
        super::guard::finite_out(&inv[..n])?;
        for (r, d) in inv.iter().enumerate().take(n) {
            for c in 0..n {
                output!(write(out.add(r * n + c), if r == c { *d } else { 0.0 }));
            }
        }
        Ok(())
    })
}

/// The information `Ω = C⁻¹` of an `n` x `n` (1 to 6) row-major covariance
/// `cov` into `out` (n x n): C symmetric positive definite (checked as the
/// Gaussians' covariances are, then by its Cholesky pivots). Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE, INVALID_ARGUMENT (n outside 1..6),
/// NOT_SYMMETRIC_PSD, SINGULAR (C only semi-definite, or C⁻¹ beyond the
/// double range).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_information_from_covariance(cov: *const f64, n: size_t, out: *mut f64) -> rigid_status {
    guard(|| {
        required(out)?;
        if cov.is_null() {
            return Err(RIGID_STATUS_NULL_ARGUMENT);
        }
        if !(1..=6).contains(&n) {
            return Err(RIGID_STATUS_INVALID_ARGUMENT);
        }
        let m = input!(information_in(cov, n)?);
        let info = match n {
            1 => inverse_of::<1>(&m),
            2 => inverse_of::<2>(&m),
            3 => inverse_of::<3>(&m),
            4 => inverse_of::<4>(&m),
            5 => inverse_of::<5>(&m),
            _ => inverse_of::<6>(&m),
        }?; // finite: `spd_inverse` checks it
        for r in 0..n {
            for c in 0..n {
                output!(write(out.add(r * n + c), info[(r, c)]));
            }
        }
        Ok(())
    })
}

/// C⁻¹ of the leading N x N block of `m` (a covariance), padded to 6x6.
fn inverse_of<const N: usize>(m: &crate::se3::Mat6) -> FfiResult<crate::se3::Mat6> {
    let c: nalgebra::SMatrix<f64, N, N> = fixed::block::<N, N>(m, 0, 0);
    crate::gaussian::check_covariance(&c).map_err(|e| super::pdf_types::covariance_status(e, &[&c]))?;
    let inv = crate::gaussian::spd_inverse(&c).map_err(|_| RIGID_STATUS_SINGULAR)?;
    let mut out = crate::se3::Mat6::zeros();
    out.fixed_view_mut::<N, N>(0, 0).copy_from(&inv);
    Ok(out)
}

/// A file format: g2o with its information convention, TORO with its
/// entry order, or BAL.
enum FileFormat {
    G2o(Information),
    Toro(InfoOrder),
    Bal,
}

fn format_in(format: i32) -> FfiResult<FileFormat> {
    match format {
        RIGID_FORMAT_G2O => Ok(FileFormat::G2o(Information::QuaternionVector)),
        RIGID_FORMAT_G2O_LOG => Ok(FileFormat::G2o(Information::Log)),
        RIGID_FORMAT_TORO => Ok(FileFormat::Toro(InfoOrder::TranslationFirst)),
        RIGID_FORMAT_TORO_ROTATION_FIRST => Ok(FileFormat::Toro(InfoOrder::RotationFirst)),
        RIGID_FORMAT_BAL => Ok(FileFormat::Bal),
        _ => Err(RIGID_STATUS_INVALID_ARGUMENT),
    }
}

fn read_error(line: usize, message: &str) -> rigid_read_error {
    let mut e = rigid_read_error { line, message: [0; 128] };
    for (slot, b) in e.message.iter_mut().zip(message.bytes().take(127)) {
        *slot = b as c_char;
    }
    e
}

/// A new problem from the `len` bytes of a g2o, TORO or BAL file at `text`
/// (`RIGID_FORMAT_*`) into `*out` (allocates; free it with
/// `rigid_problem_free`). g2o and TORO: a pose variable per vertex, in file
/// order (the file's ids kept, `rigid_problem_variable`), a relative-pose
/// factor per edge, the `FIX` vertices fixed; g2o's information is
/// converted to rigid's residual (docs/solver.md); a file without vertices
/// is posed by composing its edges. BAL: as `RIGID_FORMAT_BAL` says, the
/// ids the variables' indices. On PARSE_ERROR, `error` (optional) receives
/// the line and what is wrong there. Statuses: OK, NULL_ARGUMENT,
/// INVALID_ARGUMENT (format), PARSE_ERROR (not UTF-8, or a malformed line).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_read(
    text: *const c_char,
    len: size_t,
    format: i32,
    out: *mut *mut rigid_problem,
    error: *mut rigid_read_error,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let bytes = input!(text_in(text, len)?);
        let order = format_in(format)?;
        let fail = |line: usize, msg: &str| {
            // SAFETY: `error` is NULL (skipped) or valid for writes (ffi contract 1).
            unsafe { write_if(error, read_error(line, msg)) };
            RIGID_STATUS_PARSE_ERROR
        };
        let s = std::str::from_utf8(bytes).map_err(|e| {
            let line = 1 + bytes[..e.valid_up_to()].iter().filter(|&&b| b == b'\n').count();
            fail(line, "not UTF-8 text")
        })?;
        // A reader's error is "line N: what"; the line goes to its own field.
        let reported = |line: usize, e: &dyn std::fmt::Display| {
            let msg = e.to_string();
            fail(line, msg.split_once(": ").map_or(msg.as_str(), |(_, what)| what))
        };
        // Line 0: the graph is read but cannot be a problem.
        let graph_problem = |read: Result<PoseGraph, g2o::ReadError>| {
            let graph = read.map_err(|e| reported(e.line, &e))?;
            let (problem, _) = crate::pose_graph::problem(&graph).map_err(|e| match e {
                GraphError::Problem(ProblemError::SameVariable(_)) => fail(0, "an edge joins a vertex to itself"),
                _ => fail(0, "the graph cannot be a problem"),
            })?;
            Ok::<_, rigid_status>((problem, graph.vertices.iter().map(|v| v.id).collect()))
        };
        let (problem, ids): (Problem, Vec<u64>) = match order {
            FileFormat::G2o(info) => graph_problem(g2o::read_g2o(s, info))?,
            FileFormat::Toro(o) => graph_problem(g2o::read_toro(s, o))?,
            FileFormat::Bal => {
                let b = bal::read_bal(s).map_err(|e| reported(e.line, &e))?;
                let (problem, _) = bal::problem(&b, false).map_err(|_| fail(0, "the file cannot be a problem"))?;
                let ids = (0..problem.variable_count() as u64).collect();
                (problem, ids)
            }
        };
        output!(write(out, new_handle(problem, ids)));
        Ok(())
    })
}

/// The problem's poses (with their file ids), relative-pose factors and, in
/// g2o, pose priors (`EDGE_SE3_PRIOR` through an identity
/// `PARAMS_SE3OFFSET 0`, as g2o writes them; `rigid_problem_read` reads
/// them back) as a g2o or TORO file (points and the other factors are not
/// part of these formats and are left out); or, in BAL, a problem of
/// Bundler projections only: its poses as the cameras (each with the
/// intrinsics its observations use), its points, its factors as the
/// observations. Into `buf` (`size` bytes, with a NUL) and its length into
/// `out_len` (optional when `size` > 0), as `snprintf`: `size` 0 queries
/// the length. Statuses: OK, NULL_ARGUMENT, INVALID_ARGUMENT (format; TORO
/// for a problem with priors, which TORO cannot hold: refused rather than
/// dropped; BAL for a problem with another factor or variable, or a camera
/// seen through two intrinsics or never), BUFFER_TOO_SMALL,
/// NOT_REPRESENTABLE (an information entry beyond the double range in the
/// format's convention: above DBL_MAX/4 in a rotation row for
/// `RIGID_FORMAT_G2O`).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_problem_write(
    p: *const rigid_problem,
    format: i32,
    buf: *mut c_char,
    size: size_t,
    out_len: *mut size_t,
) -> rigid_status {
    guard(|| {
        let order = format_in(format)?;
        // SAFETY: the handle contract.
        let h = unsafe { problem_ref(p)? };
        let mut text = String::new();
        // Writing to a String fails only on an entry beyond the double range.
        match order {
            FileFormat::G2o(info) => g2o::write_g2o(&pose_graph_of(h), info, &mut text),
            FileFormat::Toro(o) => {
                let g = pose_graph_of(h);
                if !g.priors.is_empty() {
                    return Err(RIGID_STATUS_INVALID_ARGUMENT); // TORO has no priors: refused, not dropped
                }
                g2o::write_toro(&g, o, &mut text)
            }
            FileFormat::Bal => {
                let b = bal::from_problem(&h.problem).ok_or(RIGID_STATUS_INVALID_ARGUMENT)?;
                bal::write_bal(&b, &mut text)
            }
        }
        .map_err(|_| RIGID_STATUS_NOT_REPRESENTABLE)?;
        pass!(text_out(text.as_bytes(), buf, size, out_len))
    })
}

/// The poses (with their file ids, the fixed ones listed), relative-pose
/// factors and pose priors of a problem, as a pose graph.
fn pose_graph_of(h: &rigid_problem) -> PoseGraph {
    let mut g = PoseGraph::default();
    for k in 0..h.problem.variable_count() {
        if let Some(Variable::Pose(x)) = h.problem.variable(k) {
            g.vertices.push(Vertex { id: h.ids[k], pose: *x });
            if h.problem.is_fixed(k) == Some(true) {
                g.fixed.push(h.ids[k]);
            }
        }
    }
    for (from, to, z, info) in h.problem.between_factors() {
        g.edges.push(Edge { from: h.ids[from], to: h.ids[to], measurement: *z, information: *info });
    }
    for (pose, z, info) in h.problem.prior_factors() {
        g.priors.push(g2o::Prior { id: h.ids[pose], measurement: *z, information: *info });
    }
    g
}

fn estimation_status(e: crate::estimation::EstimationError) -> rigid_status {
    use crate::estimation::EstimationError as E;
    match e {
        E::TooFew => RIGID_STATUS_INVALID_ARGUMENT,
        E::Degenerate => RIGID_STATUS_SINGULAR,
        E::NonFinite => RIGID_STATUS_NON_FINITE,
        E::BehindCamera => RIGID_STATUS_BEHIND_CAMERA,
        E::Solver(e) => status_of(e),
    }
}

/// `n` points of `n` x `k` doubles at `p` (NULL: NULL_ARGUMENT; n beyond
/// the address space: INVALID_ARGUMENT).
unsafe fn points_in<const K: usize>(p: *const f64, n: size_t) -> FfiResult<Vec<nalgebra::SVector<f64, K>>> {
    if p.is_null() {
        return Err(RIGID_STATUS_NULL_ARGUMENT);
    }
    array_bytes::<[f64; K]>(n)?;
    let values = input!(std::slice::from_raw_parts(p, n * K));
    let mut out = Vec::new();
    out.try_reserve_exact(n).map_err(|_| RIGID_STATUS_OUT_OF_MEMORY)?;
    out.extend(values.chunks_exact(K).map(fixed::from_cols::<K, 1>));
    Ok(out)
}

unsafe fn estimate_out(
    e: &crate::estimation::Estimate,
    out: *mut rigid_pose3d,
    out_cov: *mut f64,
    summary: *mut rigid_solver_summary,
) -> FfiResult<()> {
    let pose = rigid_pose3d::checked_from_core(&e.pose)?;
    if !e.covariance.iter().all(|v| v.is_finite()) {
        return Err(RIGID_STATUS_NOT_REPRESENTABLE);
    }
    // SAFETY: `out` is not NULL (checked by the caller) and valid for writes (ffi contract 1).
    unsafe { write(out, pose) };
    // SAFETY: `out_cov` is NULL (skipped) or valid for writes of 36 doubles (ffi contract 1).
    unsafe { super::guard::write_optional(out_cov, &e.covariance) };
    // SAFETY: `summary` is NULL (skipped) or valid for writes (ffi contract 1).
    unsafe { write_if(summary, summary_out(&e.summary)) };
    Ok(())
}

/// PnP (tutorial §11): the camera pose `out` (the camera's pose in the
/// world) from `n` pixels `uv` (n x 2) of the world points `xyz` (n x 3)
/// seen by `camera`, minimizing Σ‖h(p ⊖ X) − uv‖²/σ² with the solver's
/// defaults from `initial`, or when it is NULL from the DLT of the matches (6 or more
/// points, not all on one plane). `out_cov` (optional, 6x6 row-major over
/// the left increment, (t, ω)) is the covariance for pixels of standard
/// deviation `sigma` px; `summary` (optional) the refinement's. Allocates
/// while it runs (the solver), keeps nothing. Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT (n < 3, or n < 6 without a
/// start; n beyond the address space; σ ≤ 0; record), SINGULAR (degenerate
/// matches), BEHIND_CAMERA (a point behind the camera at the start),
/// NOT_REPRESENTABLE, OUT_OF_MEMORY (the copies of the matches).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_solver_pnp(
    uv: *const f64,
    xyz: *const f64,
    n: size_t,
    camera: *const rigid_pinhole,
    sigma: f64,
    initial: *const rigid_pose3d,
    out: *mut rigid_pose3d,
    out_cov: *mut f64,
    summary: *mut rigid_solver_summary,
) -> rigid_status {
    guard(|| {
        required(out)?;
        // Both sizes are checked before either array is copied.
        array_bytes::<[f64; 3]>(n)?;
        // SAFETY: each pointer is NULL (rejected or, for `initial`, absent) or valid for reads (ffi contract 1, 3).
        let (pixels, points, cam) = unsafe { (points_in::<2>(uv, n)?, points_in::<3>(xyz, n)?, camera_in(camera)?) };
        let start = if initial.is_null() { None } else { Some(input!(read(initial)?).to_core()?) };
        let e = crate::estimation::pnp(&pixels, &points, &cam, sigma, start.as_ref(), &Options::default())
            .map_err(estimation_status)?;
        pass!(estimate_out(&e, out, out_cov, summary))
    })
}

/// Registration: the pose `out` with `world ≈ out ⊕ local` for `n` matched
/// points (n x 3 each), minimizing Σ‖(w ⊖ X) − l‖²/σ² (tutorial eq. 10.25)
/// from Horn's closed form (the SVD of the cross-covariance), refined with
/// the solver's defaults. `out_cov` (optional, 6x6) is the covariance for
/// coordinates of standard deviation `sigma`; `summary` (optional) the
/// refinement's. Allocates while it runs, keeps nothing. Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE, INVALID_ARGUMENT (n < 3, n beyond the address
/// space, σ ≤ 0), SINGULAR (collinear points), NOT_REPRESENTABLE,
/// OUT_OF_MEMORY (the copies of the matches).
///
/// \ingroup solver
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_solver_register(
    local: *const f64,
    world: *const f64,
    n: size_t,
    sigma: f64,
    out: *mut rigid_pose3d,
    out_cov: *mut f64,
    summary: *mut rigid_solver_summary,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (l, w) = input!((points_in::<3>(local, n)?, points_in::<3>(world, n)?));
        let e = crate::estimation::register(&l, &w, sigma, &Options::default()).map_err(estimation_status)?;
        pass!(estimate_out(&e, out, out_cov, summary))
    })
}

"""The least-squares solver of tutorial §10 (rigid's C handle `rigid_problem`):
`Problem` holds poses, points and vectors and the factors between them,
`optimize` minimizes in place with the GIL released, `marginals` reads
covariances from one factorization. `read_g2o` / `read_toro` load the
public benchmark files. Every status other than OK raises its RigidError."""
from __future__ import annotations

import os
from typing import Any, Callable, Dict, Iterable, List, Optional, Tuple, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._core import Pinhole, Pose3D
from ._errors import ParseError, raise_status
from ._ffi import ffi, lib
from ._util import check, f64, ptr, real

__all__ = ["Problem", "Summary", "ITERATION_DTYPE", "read_g2o", "read_toro", "read_bal", "information_from_sigmas",
           "information_from_covariance", "pnp",
           "register"]

_METHODS = {"lm": lib.RIGID_SOLVER_LM, "gn": lib.RIGID_SOLVER_GN, "dogleg": lib.RIGID_SOLVER_DOGLEG}
_KERNELS = {None: lib.RIGID_ROBUST_NONE, "none": lib.RIGID_ROBUST_NONE, "huber": lib.RIGID_ROBUST_HUBER,
            "cauchy": lib.RIGID_ROBUST_CAUCHY}
_INCREMENTS = {"left": lib.RIGID_INCREMENT_LEFT, "right": lib.RIGID_INCREMENT_RIGHT}
_INITS = {None: lib.RIGID_INITIALIZE_NONE, "none": lib.RIGID_INITIALIZE_NONE,
          "chordal": lib.RIGID_INITIALIZE_CHORDAL, "auto": lib.RIGID_INITIALIZE_AUTO}
_DAMPINGS = {"marquardt": lib.RIGID_DAMPING_MARQUARDT, "identity": lib.RIGID_DAMPING_IDENTITY}
_ELIMINATIONS = {"auto": lib.RIGID_ELIMINATE_AUTO, "none": lib.RIGID_ELIMINATE_NONE,
                 "points": lib.RIGID_ELIMINATE_POINTS}
_REDUCED = {"cholesky": lib.RIGID_REDUCED_CHOLESKY, "cg": lib.RIGID_REDUCED_CG}
_STOPS = {lib.RIGID_STOP_GRADIENT: "gradient", lib.RIGID_STOP_STEP: "step", lib.RIGID_STOP_COST: "cost",
          lib.RIGID_STOP_MAX_ITERATIONS: "max iterations", lib.RIGID_STOP_NOTHING_TO_DO: "nothing to do",
          lib.RIGID_STOP_SINGULAR: "singular", lib.RIGID_STOP_INTERRUPTED: "interrupted",
          lib.RIGID_STOP_NO_DECREASE: "no decrease"}
_ENUMS: Dict[str, Dict[Any, int]] = {"method": _METHODS, "robust": _KERNELS, "increment": _INCREMENTS, "initialization": _INITS,
          "damping": _DAMPINGS, "elimination": _ELIMINATIONS, "reduced_solver": _REDUCED}
_SUMMARY_FIELDS = ("initial_cost", "final_cost", "start_cost", "iterations", "accepted", "stop", "initialization",
                   "rank_deficient", "start_fit", "unknowns", "factor_entries", "factorizations", "time_initialize",
                   "time_symbolic", "time_linearize", "time_factorize", "time_evaluate", "time_total")
_RECORD_FIELDS = ("index", "cost", "gradient_norm", "step_norm", "damping", "seconds", "accepted")
_SIZE_MAX = (1 << (8 * ffi.sizeof("size_t"))) - 1
_Array = NDArray[np.float64]
_Path = Union[str, "os.PathLike[str]"]
ITERATION_DTYPE = np.dtype([("index", np.int32), ("cost", np.float64), ("gradient_norm", np.float64),
                            ("step_norm", np.float64), ("damping", np.float64), ("seconds", np.float64),
                            ("accepted", np.bool_)])


def _options(options: Optional[Dict[str, Any]]) -> Any:
    """A `rigid_solver_options *` with the defaults and `options` over them:
    the C fields by name, the enumerations also by word ("lm", "gn",
    "dogleg"; "huber", "cauchy"; "left", "right"; "auto", "chordal", "none"; the
    elimination "auto", "none", "points"; the reduced solver "cholesky",
    "cg")."""
    o = ffi.new("rigid_solver_options *")
    check("rigid_solver_options_default", lib.rigid_solver_options_default(o))
    for key, value in (options or {}).items():
        if key == "size" or not hasattr(o, key):
            raise TypeError(f"unknown solver option {key!r}")
        if key in _ENUMS and (isinstance(value, str) or value is None):
            try:
                value = _ENUMS[key][value if value is None else value.lower()]
            except KeyError:
                raise ValueError(f"{key}: one of {sorted(k for k in _ENUMS[key] if k)}") from None
        setattr(o, key, value)
    return o


class Summary:
    """What a solve did: the fields of `rigid_solver_summary` (`initial_cost`,
    `final_cost`, `iterations`, `accepted`, `stop`, the times, …), `stop_reason`
    as a word, and `records`, one ITERATION_DTYPE row per iteration."""

    initial_cost: float
    final_cost: float
    start_cost: float
    iterations: int
    accepted: int
    stop: int
    initialization: int
    rank_deficient: int
    start_fit: int
    unknowns: int
    factor_entries: int
    factorizations: int
    time_initialize: float
    time_symbolic: float
    time_linearize: float
    time_factorize: float
    time_evaluate: float
    time_total: float
    stop_reason: str
    records: NDArray[Any]

    def __init__(self, c: Any, records: List[Tuple[Any, ...]]) -> None:
        """From a `rigid_solver_summary` and its per-iteration records."""
        for name in _SUMMARY_FIELDS:
            setattr(self, name, getattr(c, name))
        self.stop_reason = _STOPS.get(c.stop, "unknown")
        self.records = np.array(records, dtype=ITERATION_DTYPE)

    @property
    def converged(self) -> bool:
        """The stop is a convergence test (gradient, step or cost)."""
        return self.stop in (lib.RIGID_STOP_GRADIENT, lib.RIGID_STOP_STEP, lib.RIGID_STOP_COST)

    def __repr__(self) -> str:
        return (f"Summary(cost {self.initial_cost:.6g} -> {self.final_cost:.6g}, {self.iterations} iterations, "
                f"stop: {self.stop_reason}, {self.time_total:.3g} s)")


def information_from_sigmas(*sigmas: float) -> _Array:
    """diag(1/σᵢ²) of 1 to 6 σ's (`rigid_information_from_sigmas`);
    `information_from_sigmas(σ_t, σ_r)` is the 6x6 of a relative pose (σ_t for
    x, y, z in m, σ_r for the rotation in rad)."""
    s = real(sigmas, "sigmas").ravel()
    if s.shape[0] == 2:
        s = np.repeat(s, 3)
    out = np.empty((s.shape[0], s.shape[0]))
    check("rigid_information_from_sigmas", lib.rigid_information_from_sigmas(ptr(s), s.shape[0], ptr(out)))
    return out


def information_from_covariance(cov: ArrayLike) -> _Array:
    """C⁻¹ of a symmetric positive-definite covariance of 1 to 6 rows
    (`rigid_information_from_covariance`)."""
    c = real(cov, "cov")
    if c.ndim != 2 or c.shape[0] != c.shape[1]:
        raise ValueError("cov: expected a square matrix")
    out = np.empty(c.shape)
    check("rigid_information_from_covariance", lib.rigid_information_from_covariance(ptr(c), c.shape[0], ptr(out)))
    return out


class Problem:
    """A least-squares problem over poses, points and vectors (`rigid_problem`).
    Variables and factors are numbered from 0 in the order they are added; the
    `add_*` factor methods return the factor's id (for `set_robust`)."""

    def __init__(self, _handle: Any = None) -> None:
        """An empty problem (`rigid_problem_new`); freed with the object."""
        if _handle is None:
            p = ffi.new("rigid_problem **")
            check("rigid_problem_new", lib.rigid_problem_new(p))
            _handle = p[0]
        self._p = ffi.gc(_handle, lib.rigid_problem_free)

    # -- files ---------------------------------------------------------------
    @classmethod
    def read(cls, text: Union[str, bytes], format: int = lib.RIGID_FORMAT_G2O_LOG) -> Problem:
        """The problem of a g2o, TORO or BAL text (`RIGID_FORMAT_*`; `rigid_problem_read`).
        A malformed text raises ParseError with its line (`.line`)."""
        data = text.encode() if isinstance(text, str) else bytes(text)
        out, err = ffi.new("rigid_problem **"), ffi.new("rigid_read_error *")
        st = lib.rigid_problem_read(data, len(data), format, out, err)
        if st:
            try:
                raise_status("rigid_problem_read", st)
            except ParseError as e:
                setattr(e, "line", err.line)
                e.args = (f"line {err.line}: {ffi.string(err.message).decode(errors='replace')}",)
                raise
        return cls(out[0])

    def write(self, format: int = lib.RIGID_FORMAT_G2O_LOG) -> str:
        """The poses and relative-pose factors as a g2o or TORO text, or a problem of Bundler
        pixels as a BAL text (`rigid_problem_write`)."""
        n = ffi.new("size_t *")
        check("rigid_problem_write", lib.rigid_problem_write(self._p, format, ffi.NULL, 0, n))
        buf = ffi.new("char[]", n[0] + 1)
        check("rigid_problem_write", lib.rigid_problem_write(self._p, format, buf, n[0] + 1, n))
        return str(ffi.string(buf, n[0]).decode())

    # -- variables -----------------------------------------------------------
    def add_pose(self, initial: Pose3D, fixed: bool = False) -> int:
        """A pose variable; its id (`rigid_problem_add_pose`)."""
        out = ffi.new("size_t *")
        check("rigid_problem_add_pose", lib.rigid_problem_add_pose(self._p, _pose_ptr(initial), int(fixed), out))
        v: int = out[0]
        return v

    def add_point(self, xyz: ArrayLike, fixed: bool = False) -> int:
        """A 3D point variable; its id (`rigid_problem_add_point`)."""
        v = f64(xyz, (3,), "xyz")
        out = ffi.new("size_t *")
        check("rigid_problem_add_point", lib.rigid_problem_add_point(self._p, ptr(v), int(fixed), out))
        k: int = out[0]
        return k

    def add_vector(self, values: ArrayLike, fixed: bool = False) -> int:
        """A vector variable (intrinsics, biases: 1 to 6 entries); its id (`rigid_problem_add_vector`)."""
        v = real(values, "values").ravel()
        out = ffi.new("size_t *")
        check("rigid_problem_add_vector", lib.rigid_problem_add_vector(self._p, ptr(v), v.shape[0], int(fixed), out))
        k: int = out[0]
        return k

    def set_fixed(self, id: int, fixed: bool = True) -> None:
        """Fixes or frees variable `id` (`rigid_problem_set_fixed`)."""
        check("rigid_problem_set_fixed", lib.rigid_problem_set_fixed(self._p, id, int(fixed)))

    # -- factors -------------------------------------------------------------
    def add_between(self, i: int, j: int, z: Pose3D, information: ArrayLike) -> int:
        """The relative pose `X_i⁻¹·X_j = z`, 6x6 information over (t, ω) (`rigid_problem_add_between`)."""
        info = f64(information, (6, 6), "information")
        check("rigid_problem_add_between", lib.rigid_problem_add_between(self._p, i, j, _pose_ptr(z), ptr(info)))
        return self.num_factors - 1

    def add_prior(self, i: int, z: Pose3D, information: ArrayLike) -> int:
        """A prior `X_i = z` (`rigid_problem_add_prior`)."""
        info = f64(information, (6, 6), "information")
        check("rigid_problem_add_prior", lib.rigid_problem_add_prior(self._p, i, _pose_ptr(z), ptr(info)))
        return self.num_factors - 1

    def add_point_observation(self, pose: int, point: int, z: ArrayLike, information: ArrayLike) -> int:
        """Point `point` seen at `z` in the frame of `pose` (`rigid_problem_add_point_observation`)."""
        zz, info = f64(z, (3,), "z"), f64(information, (3, 3), "information")
        check("rigid_problem_add_point_observation",
              lib.rigid_problem_add_point_observation(self._p, pose, point, ptr(zz), ptr(info)))
        return self.num_factors - 1

    def add_projection(self, pose: int, point: int, camera: Pinhole, uv: ArrayLike, information: ArrayLike) -> int:
        """Point `point` projected by `camera` at `pose` (its pose in the world) to pixel `uv`
        (`rigid_problem_add_projection`)."""
        px, info = f64(uv, (2,), "uv"), f64(information, (2, 2), "information")
        check("rigid_problem_add_projection",
              lib.rigid_problem_add_projection(self._p, pose, point, camera._c, ptr(px), ptr(info)))
        return self.num_factors - 1

    def add_anchored_projection(self, anchor: int, pose: int, point: int, camera: Pinhole, uv: ArrayLike,
                                information: ArrayLike) -> int:
        """Point `point`, held in the frame of pose `anchor` (relative bundle adjustment),
        projected by `camera` at `pose` (which may be the anchor) to pixel `uv`
        (`rigid_problem_add_anchored_projection`)."""
        px, info = f64(uv, (2,), "uv"), f64(information, (2, 2), "information")
        check("rigid_problem_add_anchored_projection",
              lib.rigid_problem_add_anchored_projection(self._p, anchor, pose, point, camera._c, ptr(px),
                                                        ptr(info)))
        return self.num_factors - 1

    def add_bundler_projection(self, pose: int, point: int, intrinsics: int, uv: ArrayLike,
                               information: Optional[ArrayLike] = None) -> int:
        """Point `point` seen by a Bundler camera (BAL's model: it looks down −z) at `pose`
        (its pose in the world), its intrinsics [f, k1, k2] the vector variable
        `intrinsics`, at pixel `uv` from the image centre; `information` 2x2 (default I)
        (`rigid_problem_add_bundler_projection`)."""
        px = f64(uv, (2,), "uv")
        info = f64(np.eye(2) if information is None else information, (2, 2), "information")
        check("rigid_problem_add_bundler_projection",
              lib.rigid_problem_add_bundler_projection(self._p, pose, point, intrinsics, ptr(px), ptr(info)))
        return self.num_factors - 1

    def add_point_on_plane(self, pose: int, point: int, normal: ArrayLike, offset: float, information: float) -> int:
        """Point `point` on the plane n·p = offset of `pose`'s frame (`rigid_problem_add_point_on_plane`)."""
        n = f64(normal, (3,), "normal")
        info = ffi.new("double *", float(information))
        check("rigid_problem_add_point_on_plane",
              lib.rigid_problem_add_point_on_plane(self._p, pose, point, ptr(n), float(offset), info))
        return self.num_factors - 1

    def add_vector_prior(self, id: int, z: ArrayLike, information: ArrayLike) -> int:
        """A prior `v_id = z` (`rigid_problem_add_vector_prior`)."""
        zz = real(z, "z").ravel()
        info = f64(information, (zz.shape[0], zz.shape[0]), "information")
        check("rigid_problem_add_vector_prior",
              lib.rigid_problem_add_vector_prior(self._p, id, ptr(zz), zz.shape[0], ptr(info)))
        return self.num_factors - 1

    def set_robust(self, factor: int, kernel: Optional[str], width: float = 0.0) -> None:
        """The robust kernel of a factor: "huber", "cauchy" or None; width 0 takes
        the factor's χ² 95 % quantile (`rigid_problem_set_robust`)."""
        try:
            k = _KERNELS[kernel if kernel is None else kernel.lower()]
        except KeyError:
            raise ValueError("kernel: 'huber', 'cauchy' or None") from None
        check("rigid_problem_set_robust", lib.rigid_problem_set_robust(self._p, factor, k, float(width)))

    # -- values --------------------------------------------------------------
    @property
    def num_variables(self) -> int:
        """The number of variables (poses, points, vectors)."""
        return self._counts()[0]

    @property
    def num_factors(self) -> int:
        """The number of factors."""
        return self._counts()[1]

    def pose(self, id: int) -> Pose3D:
        """The current value of pose `id`."""
        out = ffi.new("rigid_pose3d *")
        check("rigid_problem_pose", lib.rigid_problem_pose(self._p, id, out))
        return Pose3D._wrap(out)

    def set_pose(self, id: int, value: Pose3D) -> None:
        """Sets the value of pose `id` (`rigid_problem_set_pose`)."""
        check("rigid_problem_set_pose", lib.rigid_problem_set_pose(self._p, id, _pose_ptr(value)))

    def point(self, id: int) -> _Array:
        """The current value of point `id`, (3,)."""
        out = np.empty(3)
        check("rigid_problem_point", lib.rigid_problem_point(self._p, id, ptr(out)))
        return out

    def set_point(self, id: int, xyz: ArrayLike) -> None:
        """Sets the value of point `id` to `xyz` (3,) (`rigid_problem_set_point`)."""
        v = f64(xyz, (3,), "xyz")
        check("rigid_problem_set_point", lib.rigid_problem_set_point(self._p, id, ptr(v)))

    def vector(self, id: int) -> _Array:
        """The current value of vector `id`."""
        out = np.empty(self._dim(id))
        check("rigid_problem_vector", lib.rigid_problem_vector(self._p, id, ptr(out), out.shape[0]))
        return out

    def poses(self) -> List[Pose3D]:
        """Every pose variable's current value, in id order."""
        kind = ffi.new("int32_t *")
        fixed, file_id = ffi.new("int32_t *"), ffi.new("uint64_t *")
        out = []
        for i in range(self.num_variables):
            check("rigid_problem_variable", lib.rigid_problem_variable(self._p, i, kind, fixed, file_id))
            if kind[0] == lib.RIGID_VARIABLE_POSE:
                out.append(self.pose(i))
        return out

    def unconstrained(self) -> Optional[int]:
        """A free variable nothing holds (what makes `optimize` raise UnconstrainedError), or None."""
        out = ffi.new("size_t *")
        check("rigid_problem_unconstrained", lib.rigid_problem_unconstrained(self._p, out))
        v: int = out[0]
        return None if v == _SIZE_MAX else v

    # -- solving -------------------------------------------------------------
    def cost(self, **options: Any) -> float:
        """F = ½Σρ(rᵀΩr) at the current values (`rigid_problem_cost`)."""
        out = ffi.new("double *")
        check("rigid_problem_cost", lib.rigid_problem_cost(self._p, _options(options), out))
        v: float = out[0]
        return v

    def optimize(self, callback: Optional[Callable[[np.void], Optional[bool]]] = None, **options: Any) -> Summary:
        """Minimizes the cost in place (`rigid_problem_optimize`), the GIL released
        during the solve (taken back for the callback). `options` are the fields of `rigid_solver_options`
        (`method="lm"`, `max_iterations=50`, `robust="cauchy"`, …). `callback`,
        if given, receives each iteration's record (ITERATION_DTYPE); returning
        False stops the solve (stop "interrupted"); an exception it raises stops
        the solve and is raised here, the problem keeping the last accepted estimate."""
        o = _options(options)
        summary = ffi.new("rigid_solver_summary *")
        records: List[Tuple[Any, ...]] = []
        failure: List[BaseException] = []

        @ffi.callback("rigid_solver_callback")  # type: ignore[untyped-decorator]
        def progress(it: Any, _user: Any) -> int:
            try:
                rec = tuple(getattr(it, f) for f in _RECORD_FIELDS)
                records.append(rec)
                row: Any = np.array(rec, dtype=ITERATION_DTYPE)[()]
                if callback is not None and callback(row) is False:
                    return 1
                return 0
            except BaseException as e:  # nothing may unwind through the C frames
                failure.append(e)
                return 1

        st = lib.rigid_problem_optimize(self._p, o, summary, ffi.NULL, 0, progress, ffi.NULL)
        if failure:
            raise failure[0]
        check("rigid_problem_optimize", st)
        return Summary(summary, records)

    def marginal(self, id: int, **options: Any) -> _Array:
        """The marginal covariance of variable `id` over its increment (6x6 for a
        pose in (t, ω) order, 3x3 for a point) (`rigid_problem_marginal`)."""
        return self.marginals([id], **options)[id]

    def marginals(self, ids: Iterable[int], **options: Any) -> Dict[int, _Array]:
        """The marginal covariances of `ids` from one factorization (`rigid_problem_marginals`)."""
        idl = [int(i) for i in ids]
        dims = [self._dim(i) for i in idl]
        out = np.empty(sum(d * d for d in dims))
        idv = ffi.new("size_t[]", idl)
        check("rigid_problem_marginals", lib.rigid_problem_marginals(
            self._p, _options(options), idv, len(idl), ptr(out), out.shape[0]))
        res: Dict[int, _Array] = {}
        at = 0
        for i, d in zip(idl, dims):
            res[i] = out[at:at + d * d].reshape(d, d).copy()
            at += d * d
        return res

    # -- internals -----------------------------------------------------------
    def _any_fixed(self) -> bool:
        fixed = ffi.new("int32_t *")
        for i in range(self.num_variables):
            check("rigid_problem_variable", lib.rigid_problem_variable(self._p, i, ffi.NULL, fixed, ffi.NULL))
            if fixed[0]:
                return True
        return False

    def _counts(self) -> Tuple[int, int]:
        v, f = ffi.new("size_t *"), ffi.new("size_t *")
        check("rigid_problem_counts", lib.rigid_problem_counts(self._p, v, f))
        return int(v[0]), int(f[0])

    def _dim(self, id: int) -> int:
        kind, fixed, file_id = ffi.new("int32_t *"), ffi.new("int32_t *"), ffi.new("uint64_t *")
        check("rigid_problem_variable", lib.rigid_problem_variable(self._p, id, kind, fixed, file_id))
        if kind[0] == lib.RIGID_VARIABLE_POSE:
            return 6
        if kind[0] == lib.RIGID_VARIABLE_POINT:
            return 3
        probe = np.empty(6)  # a vector (1 to 6 entries): the length rigid_problem_vector accepts
        for d in range(1, 7):
            if lib.rigid_problem_vector(self._p, id, ptr(probe), d) == 0:
                return d
        raise ValueError(f"variable {id}: a vector of unknown length")


def _pose_ptr(p: Pose3D) -> Any:
    if not isinstance(p, Pose3D):
        raise TypeError("expected a Pose3D")
    return ffi.addressof(p._c)


def _read_file(path: _Path, format: int, fix_first: bool) -> Problem:
    with open(os.fspath(path), "rb") as f:
        p = Problem.read(f.read(), format)
    if fix_first and p.num_variables and not p._any_fixed():
        p.set_fixed(0)  # the gauge, as rigid-optimize holds it
    return p


def read_g2o(path: _Path, information: str = "log", fix_first: bool = True) -> Problem:
    """A g2o 3D pose-graph file. `information="log"` reads the information on the
    rotation's log, as GTSAM, Ceres and SE-Sync do with the public benchmarks;
    `"g2o"` on g2o's own [t; q_v] (files written by g2o). Where the file fixes
    no vertex (no `FIX` line), `fix_first` fixes the first, as rigid-optimize does."""
    formats = {"log": lib.RIGID_FORMAT_G2O_LOG, "g2o": lib.RIGID_FORMAT_G2O}
    if information not in formats:
        raise ValueError("information: 'log' or 'g2o'")
    return _read_file(path, formats[information], fix_first)


def read_bal(path: _Path) -> Problem:
    """A BAL bundle-adjustment file (Agarwal et al., ECCV 2010): the points first, then
    per camera its pose (the camera in the world) and its intrinsics vector [f, k1, k2],
    a Bundler pixel factor per observation; camera 0's pose fixed. Its cost is BAL's
    ½Σ‖r‖²; `write(lib.RIGID_FORMAT_BAL)` gives the file back."""
    return _read_file(path, lib.RIGID_FORMAT_BAL, False)


def read_toro(path: _Path, rotation_first: bool = False, fix_first: bool = True) -> Problem:
    """A TORO 3D file (`EDGE3`), the information's rotation block last, or first;
    the first vertex fixed as in `read_g2o`."""
    fmt = lib.RIGID_FORMAT_TORO_ROTATION_FIRST if rotation_first else lib.RIGID_FORMAT_TORO
    return _read_file(path, fmt, fix_first)


def _matches(a: ArrayLike, cols: int, name: str) -> _Array:
    m = real(a, name)
    if m.ndim != 2 or m.shape[1] != cols:
        raise ValueError(f"{name}: expected an (N, {cols}) array")
    return m


def pnp(uv: ArrayLike, xyz: ArrayLike, camera: Pinhole, sigma: float = 1.0,
        initial: Optional[Pose3D] = None) -> Tuple[Pose3D, _Array, Summary]:
    """The camera's pose in the world from N pixels `uv` (N, 2) of the world
    points `xyz` (N, 3) (tutorial §11; `rigid_solver_pnp`): from `initial`, or
    from the DLT of the matches (6 or more, not all on one plane). Returns
    (pose, covariance 6x6 over the left increment (t, ω) for pixels of standard
    deviation `sigma`, Summary of the refinement)."""
    px, pts = _matches(uv, 2, "uv"), _matches(xyz, 3, "xyz")
    if px.shape[0] != pts.shape[0]:
        raise ValueError("uv and xyz differ in length")
    out, cov, summary = ffi.new("rigid_pose3d *"), np.empty((6, 6)), ffi.new("rigid_solver_summary *")
    start = _pose_ptr(initial) if initial is not None else ffi.NULL
    check("rigid_solver_pnp", lib.rigid_solver_pnp(ptr(px), ptr(pts), px.shape[0], camera._c, float(sigma), start,
                                                   out, ptr(cov), summary))
    return Pose3D._wrap(out), cov, Summary(summary, [])


def register(local: ArrayLike, world: ArrayLike, sigma: float = 1.0) -> Tuple[Pose3D, _Array, Summary]:
    """The pose X with `world ≈ X ⊕ local` for N matched points, (N, 3) each
    (Horn's closed form refined by the solver; `rigid_solver_register`).
    Returns (pose, covariance 6x6 for coordinates of standard deviation
    `sigma`, Summary of the refinement)."""
    a, b = _matches(local, 3, "local"), _matches(world, 3, "world")
    if a.shape[0] != b.shape[0]:
        raise ValueError("local and world differ in length")
    out, cov, summary = ffi.new("rigid_pose3d *"), np.empty((6, 6)), ffi.new("rigid_solver_summary *")
    check("rigid_solver_register", lib.rigid_solver_register(ptr(a), ptr(b), a.shape[0], float(sigma), out, ptr(cov),
                                                             summary))
    return Pose3D._wrap(out), cov, Summary(summary, [])

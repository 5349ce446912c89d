"""rigid's statuses as exceptions: one subclass of RigidError per `rigid_status`."""
from typing import NoReturn

from ._ffi import ffi, lib


class RigidError(ValueError):
    """A call into rigid returned a status other than OK.

    ``status`` is the `rigid_status` code, ``function`` the C function and
    ``message`` the library's own text for the code (`rigid_status_str`).
    Nothing was written on error: rigid leaves every output untouched.
    """

    status = -1

    def __init__(self, function: str, status: int):
        """The error of `function`, which returned `status`."""
        self.function = function
        self.message = ffi.string(lib.rigid_status_str(status)).decode()
        super().__init__(f"{function}: {self.message}")
        self.status = status


class NullArgumentError(RigidError):
    """RIGID_STATUS_NULL_ARGUMENT: a required pointer was NULL (a binding bug)."""

    status = lib.RIGID_STATUS_NULL_ARGUMENT


class NonFiniteError(RigidError):
    """RIGID_STATUS_NON_FINITE: an input contained NaN or an infinity."""

    status = lib.RIGID_STATUS_NON_FINITE


class ZeroQuaternionError(RigidError):
    """RIGID_STATUS_ZERO_QUATERNION: a quaternion was (0, 0, 0, 0)."""

    status = lib.RIGID_STATUS_ZERO_QUATERNION


class NotARotationError(RigidError):
    """RIGID_STATUS_NOT_A_ROTATION: RᵀR − I or det R − 1 beyond 1e-9."""

    status = lib.RIGID_STATUS_NOT_A_ROTATION


class NotSymmetricPSDError(RigidError):
    """RIGID_STATUS_NOT_SYMMETRIC_PSD: a covariance is not symmetric PSD."""

    status = lib.RIGID_STATUS_NOT_SYMMETRIC_PSD


class InvalidArgumentError(RigidError):
    """RIGID_STATUS_INVALID_ARGUMENT: an argument outside its documented range."""

    status = lib.RIGID_STATUS_INVALID_ARGUMENT


class PanicError(RigidError):
    """RIGID_STATUS_PANIC: a bug in rigid, caught at the ABI boundary."""

    status = lib.RIGID_STATUS_PANIC


class BehindCameraError(RigidError):
    """RIGID_STATUS_BEHIND_CAMERA: a point to project has z ≤ 0."""

    status = lib.RIGID_STATUS_BEHIND_CAMERA


class SingularError(RigidError):
    """RIGID_STATUS_SINGULAR: a matrix that must be inverted is singular."""

    status = lib.RIGID_STATUS_SINGULAR


class NotRepresentableError(RigidError):
    """RIGID_STATUS_NOT_REPRESENTABLE: the result overflows the double range."""

    status = lib.RIGID_STATUS_NOT_REPRESENTABLE


class ParseError(RigidError):
    """RIGID_STATUS_PARSE_ERROR: a text is not in the documented form."""

    status = lib.RIGID_STATUS_PARSE_ERROR


class BufferTooSmallError(RigidError):
    """RIGID_STATUS_BUFFER_TOO_SMALL: a text buffer was too short."""

    status = lib.RIGID_STATUS_BUFFER_TOO_SMALL


class UnknownVariableError(RigidError):
    """RIGID_STATUS_UNKNOWN_VARIABLE: a least-squares call named no variable."""

    status = lib.RIGID_STATUS_UNKNOWN_VARIABLE


class UnconstrainedError(RigidError):
    """RIGID_STATUS_UNCONSTRAINED: a least-squares problem leaves a direction free."""

    status = lib.RIGID_STATUS_UNCONSTRAINED


class OutOfMemoryError(RigidError, MemoryError):
    """RIGID_STATUS_OUT_OF_MEMORY: a problem's factorization does not fit in memory."""

    status = lib.RIGID_STATUS_OUT_OF_MEMORY


ERRORS = {
    cls.status: cls
    for cls in (
        NullArgumentError, NonFiniteError, ZeroQuaternionError, NotARotationError,
        NotSymmetricPSDError, InvalidArgumentError, PanicError, BehindCameraError,
        SingularError, NotRepresentableError, ParseError, BufferTooSmallError,
        UnknownVariableError, UnconstrainedError, OutOfMemoryError,
    )
}


def raise_status(function: str, status: int) -> NoReturn:
    """Raises the RigidError subclass of `status` (called only when status != 0)."""
    raise ERRORS.get(status, RigidError)(function, status)

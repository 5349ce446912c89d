"""rigid: SE(3) rigid-body transforms mirroring MRPT's CPose3D / CPose3DQuat.

A binding of rigid's C ABI (`include/rigid.h`) with cffi: every call is one
C function, every status other than OK raises a `RigidError` subclass, and
nothing is written on error.

    >>> import rigid
    >>> a = rigid.Pose3D(1, 2, 3, 0.1, 0.2, 0.3)
    >>> a + rigid.Pose3D(0, 0, 1)   # a ⊕ b, MRPT's text form
"""
from . import se3, so3
from ._core import (
    INTERPOLATION_METHODS,
    POSE3D_DTYPE,
    STAMPED_POSE_DTYPE,
    Pinhole,
    Pose3D,
    Pose3DQuat,
    PoseArray,
    PoseInterpolator,
    Quaternion,
    average,
    compose_n,
    pose_array,
    pose_at,
    poses_from_matrices,
    poses_from_xyzq,
    poses_to_matrices,
    poses_to_xyzq,
)
from ._errors import (
    BehindCameraError,
    BufferTooSmallError,
    UnconstrainedError,
    OutOfMemoryError,
    UnknownVariableError,
    InvalidArgumentError,
    NonFiniteError,
    NotARotationError,
    NotRepresentableError,
    NotSymmetricPSDError,
    NullArgumentError,
    PanicError,
    ParseError,
    RigidError,
    SingularError,
    ZeroQuaternionError,
)
from ._ffi import ffi, lib
from .solver import (
    ITERATION_DTYPE,
    Problem,
    Summary,
    information_from_covariance,
    information_from_sigmas,
    pnp,
    read_bal,
    read_g2o,
    read_toro,
    register,
)
from .gaussian import (
    Point3DPDFGaussian,
    Pose3DPDFGaussian,
    Pose3DPDFGaussianInf,
    Pose3DQuatPDFGaussian,
    Pose3DQuatPDFGaussianInf,
)

__version__ = ffi.string(lib.rigid_version()).decode()

__all__ = [
    "se3", "so3", "Quaternion", "Pose3D", "Pose3DQuat", "Pinhole", "PoseArray", "PoseInterpolator",
    "Pose3DPDFGaussian", "Pose3DQuatPDFGaussian", "Pose3DPDFGaussianInf", "Pose3DQuatPDFGaussianInf",
    "Point3DPDFGaussian",
    "Problem", "Summary", "ITERATION_DTYPE", "read_g2o", "read_toro", "read_bal", "information_from_sigmas", "information_from_covariance",
    "pnp", "register",
    "POSE3D_DTYPE", "STAMPED_POSE_DTYPE", "INTERPOLATION_METHODS",
    "average", "compose_n", "pose_array", "pose_at", "poses_from_matrices", "poses_to_matrices",
    "poses_from_xyzq", "poses_to_xyzq",
    "RigidError", "NullArgumentError", "NonFiniteError", "ZeroQuaternionError", "NotARotationError",
    "NotSymmetricPSDError", "InvalidArgumentError", "PanicError", "BehindCameraError",
    "SingularError", "NotRepresentableError", "ParseError", "BufferTooSmallError",
    "UnknownVariableError", "UnconstrainedError", "OutOfMemoryError",
    "ffi", "lib",
]

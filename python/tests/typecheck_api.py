"""The public API's static types, checked by `mypy --strict` (scripts/python.sh),
not run: each `assert_type` fails the check where an expression is `Any` or
another type than the one a user is promised."""
from __future__ import annotations

from typing import List, Tuple, assert_type

import numpy as np
from numpy.typing import NDArray

import rigid
from rigid import se3, so3

a = rigid.Pose3D(1.0, 2.0, 3.0, 0.1, 0.2, 0.3)
b = rigid.Pose3D.from_matrix(np.eye(4))
assert_type(a + b, rigid.Pose3D)
assert_type(a @ b, rigid.Pose3D)
assert_type(a - b, rigid.Pose3D)
assert_type(-a, rigid.Pose3D)
assert_type(a + [1.0, 2.0, 3.0], NDArray[np.float64])
assert_type(a + np.zeros((5, 3)), NDArray[np.float64])
assert_type(a.compose(b), rigid.Pose3D)
assert_type(a.compose(b, jacobians=True), Tuple[rigid.Pose3D, NDArray[np.float64], NDArray[np.float64]])
assert_type(a.compose_point([1.0, 2.0, 3.0]), NDArray[np.float64])
assert_type(a.compose_points(np.zeros((4, 3))), NDArray[np.float64])
assert_type(a.x, float)
assert_type(a.yaw, float)
assert_type(a.ypr(), Tuple[float, float, float])
assert_type(a.as_quaternion(), rigid.Quaternion)
assert_type(a.distance_to(b), float)

q = a.to_quat()
assert_type(q + q, rigid.Pose3DQuat)
assert_type(q + a, rigid.Pose3DQuat)
assert_type(q.compose_point((0.0, 0.0, 1.0), jacobians=True),
            Tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]])
assert_type(q.quat * q.quat, rigid.Quaternion)
assert_type(q.quat.qr, float)

g = rigid.Pose3DPDFGaussian(a, np.eye(6))
assert_type(g + g, rigid.Pose3DPDFGaussian)
assert_type(g + a, rigid.Pose3DPDFGaussian)
assert_type(g + rigid.Point3DPDFGaussian([0.0, 0.0, 1.0], np.eye(3)), rigid.Point3DPDFGaussian)
assert_type(g.compose(g), rigid.Pose3DPDFGaussian)
assert_type(g.inverse(), rigid.Pose3DPDFGaussian)
assert_type(g.mean, rigid.Pose3D)
assert_type(g.to_quat().mean, rigid.Pose3DQuat)
assert_type(g.draw(np.random.default_rng(0)), rigid.Pose3D)
assert_type(g.draw(np.random.default_rng(0), 3), List[rigid.Pose3D])

arr = rigid.PoseArray([a, b])
assert_type(arr[0], rigid.Pose3D)
assert_type(arr[0:1], rigid.PoseArray)
assert_type(arr @ a, rigid.PoseArray)

assert_type(se3.log(a), NDArray[np.float64])
assert_type(se3.exp(np.zeros(6)), rigid.Pose3D)
assert_type(so3.exp([0.0, 0.0, 0.1]), NDArray[np.float64])

problem = rigid.Problem()
assert_type(problem.add_pose(a), int)
assert_type(problem.optimize(), rigid.Summary)
assert_type(problem.optimize().final_cost, float)
assert_type(problem.marginals([0]), dict[int, NDArray[np.float64]])
assert_type(rigid.pnp(np.zeros((6, 2)), np.zeros((6, 3)), rigid.Pinhole(1.0, 1.0, 0.0, 0.0)),
            Tuple[rigid.Pose3D, NDArray[np.float64], rigid.Summary])

"""Shared strategies and helpers for the rigid Python tests."""
import math

import numpy as np
from hypothesis import strategies as st

import rigid

coord = st.floats(-10.0, 10.0, allow_nan=False)
angle = st.floats(-math.pi, math.pi, allow_nan=False)
pitch = st.floats(-math.pi / 2, math.pi / 2, allow_nan=False)
small = st.floats(-3.0, 3.0, allow_nan=False)


@st.composite
def poses(draw):
    return rigid.Pose3D(draw(coord), draw(coord), draw(coord), draw(angle), draw(pitch), draw(angle))


@st.composite
def points(draw):
    return np.array([draw(coord), draw(coord), draw(coord)])


@st.composite
def rotvecs(draw, max_angle=math.pi - 1e-3):
    """Rotation vectors with angles in [0, max_angle]."""
    axis = np.array([draw(st.floats(-1, 1)), draw(st.floats(-1, 1)), draw(st.floats(-1, 1))])
    n = np.linalg.norm(axis)
    if n < 1e-3:
        axis, n = np.array([0.0, 0.0, 1.0]), 1.0
    return axis / n * draw(st.floats(0.0, max_angle))


@st.composite
def tangents(draw):
    return np.concatenate([[draw(small), draw(small), draw(small)], draw(rotvecs())])


def central_difference(f, x, h=1e-6):
    """∂f/∂x at x by central differences, f: R^n -> R^m (arrays)."""
    x = np.asarray(x, dtype=float)
    cols = []
    for i in range(x.size):
        e = np.zeros_like(x)
        e[i] = h
        cols.append((np.asarray(f(x + e)) - np.asarray(f(x - e))) / (2 * h))
    return np.stack(cols, axis=-1)


def random_poses(rng, n):
    out = []
    for _ in range(n):
        x, y, z = rng.uniform(-10, 10, 3)
        yaw, roll = rng.uniform(-math.pi, math.pi, 2)
        p = rng.uniform(-math.pi / 2, math.pi / 2)
        out.append(rigid.Pose3D(x, y, z, yaw, p, roll))
    return out


def random_cov(rng, n, scale=1e-2):
    a = rng.standard_normal((n, n)) * math.sqrt(scale)
    return a @ a.T + np.eye(n) * 1e-6

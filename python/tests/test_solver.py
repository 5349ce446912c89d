"""rigid.Problem, the solver's Python face: a ring of poses solved from a
drifting start, the summary and its per-iteration records, marginals from one
factorization against the single call, the g2o round trip and its line-numbered
errors, the callback (a stop, an exception through the C frames), points and
vectors, and bad input as the statuses' exceptions."""
import math
import threading

import numpy as np
import pytest

import rigid


def ring(n=8, noise=True):
    p = rigid.Problem()
    info = rigid.information_from_sigmas(0.1, 0.01)
    truth = [rigid.Pose3D(10 * math.cos(2 * math.pi * i / n), 10 * math.sin(2 * math.pi * i / n), 0.1 * i,
                          2 * math.pi * i / n + math.pi / 2, 0, 0) for i in range(n)]
    for i, t in enumerate(truth):
        start = t + rigid.Pose3D(0.3 * math.sin(3 * i), 0.2, -0.1, 0.05 * math.cos(i), 0.02, -0.01)
        p.add_pose(t if i == 0 else start, fixed=(i == 0))
    for i in range(n):
        j = (i + 1) % n
        z = (truth[j] - truth[i]) + (rigid.Pose3D(0.01 * math.sin(i), 0, 0, 0.001 * math.cos(i), 0, 0)
                                     if noise else rigid.Pose3D())
        p.add_between(i, j, z, info)
    return p


def test_a_ring_is_solved():
    p = ring()
    assert (p.num_variables, p.num_factors) == (8, 8)
    assert p.unconstrained() is None
    before = p.cost()
    s = p.optimize()
    assert s.converged and s.final_cost < 1e-3 * before
    assert s.final_cost == pytest.approx(p.cost(), rel=1e-12)
    assert len(s.records) == s.iterations and s.records.dtype == rigid.ITERATION_DTYPE
    assert "iterations" in repr(s)
    assert p.pose(0).as_vector().tolist() == ring().pose(0).as_vector().tolist()  # fixed
    assert len(p.poses()) == 8


def test_the_start_by_name():
    # The ring's start is far from fitting: "auto", the default, relaxes it.
    runs = {name: ring().optimize(initialization=name) for name in ("auto", "chordal", "none")}
    assert ring().optimize().initialization == rigid.lib.RIGID_INITIALIZE_CHORDAL
    assert runs["auto"].initialization == rigid.lib.RIGID_INITIALIZE_CHORDAL
    assert runs["auto"].final_cost == runs["chordal"].final_cost
    assert runs["none"].initialization == rigid.lib.RIGID_INITIALIZE_NONE
    # Started at its own optimum it fits: "auto" starts there.
    p = ring()
    p.optimize()
    kept = p.optimize(initialization="auto")
    assert kept.initialization == rigid.lib.RIGID_INITIALIZE_NONE and kept.start_fit == 1
    assert runs["auto"].start_fit == 0 and runs["none"].start_fit == 0
    with pytest.raises(ValueError):
        ring().optimize(initialization="spanning")


def test_marginals_from_one_factorization():
    p = ring()
    p.optimize()
    m = p.marginals([2, 5, 7])
    for i in (2, 5, 7):
        one = p.marginal(i)
        assert one.shape == (6, 6) and np.allclose(one, one.T) and np.all(np.linalg.eigvalsh(one) > 0)
        assert np.allclose(m[i], one, rtol=1e-12, atol=0)
    with pytest.raises(rigid.InvalidArgumentError):
        p.marginal(0)  # a fixed variable


def test_g2o_round_trip_and_errors():
    p = ring()
    text = p.write()
    q = rigid.Problem.read(text)
    assert (q.num_variables, q.num_factors) == (8, 8)
    assert q.cost() == pytest.approx(p.cost(), rel=1e-9)
    with pytest.raises(rigid.ParseError) as e:
        rigid.Problem.read("VERTEX_SE3:QUAT 0 1 2\n")
    assert e.value.line == 1 and "line 1" in str(e.value)


def test_read_g2o_file(tmp_path):
    f = tmp_path / "ring.g2o"
    f.write_text(ring().write(rigid.lib.RIGID_FORMAT_G2O), encoding="ascii")
    a, b = rigid.read_g2o(f, information="g2o"), ring()
    assert a.cost() == pytest.approx(b.cost(), rel=1e-9)
    assert rigid.read_g2o(f).num_factors == 8
    # A file that fixes no vertex: the first is fixed, as rigid-optimize does.
    free = tmp_path / "free.g2o"
    free.write_text("\n".join(l for l in f.read_text().splitlines() if not l.startswith("FIX")) + "\n")
    assert rigid.read_g2o(free).unconstrained() is None
    assert rigid.read_g2o(free, fix_first=False).unconstrained() is not None
    with pytest.raises(ValueError):
        rigid.read_g2o(f, information="other")


def test_callback_stops_and_exceptions_pass_through():
    calls = []
    s = ring().optimize(lambda rec: calls.append(rec) or len(calls) < 2, method="lm", initialization=None)
    assert len(calls) == 2 and s.stop_reason == "interrupted"
    assert isinstance(calls[0]["cost"], (float, np.floating))
    p = ring()
    start = p.cost()

    def boom(rec):
        raise KeyError("user")

    with pytest.raises(KeyError):
        p.optimize(boom, method="lm", initialization=None)
    assert p.cost() < start  # the last accepted estimate is kept


def test_options_by_name_and_word():
    p = ring()
    s = p.optimize(method="gn", increment="right", max_iterations=30, cost_tolerance=1e-9)
    assert s.iterations <= 30
    with pytest.raises(TypeError):
        ring().optimize(no_such_option=1)
    with pytest.raises(ValueError):
        ring().optimize(method="newton")
    with pytest.raises(rigid.InvalidArgumentError):
        ring().optimize(max_iterations=-1)


def test_points_vectors_and_robust_kernels():
    p = rigid.Problem()
    cam = p.add_pose(rigid.Pose3D(), fixed=True)
    pt = p.add_point([1.0, 2.0, 3.0])
    f = p.add_point_observation(cam, pt, [1.1, 1.9, 3.05], np.eye(3) * 100)
    p.set_robust(f, "huber")
    v = p.add_vector([0.5, -0.5])
    p.add_vector_prior(v, [1.0, 2.0], np.eye(2))
    p.optimize()
    assert np.allclose(p.point(pt), [1.1, 1.9, 3.05], atol=1e-6)
    assert np.allclose(p.vector(v), [1.0, 2.0], atol=1e-6)
    assert p.marginal(v).shape == (2, 2)
    with pytest.raises(ValueError):
        p.set_robust(f, "tukey")
    with pytest.raises(rigid.UnknownVariableError):
        p.pose(99)


def test_bad_input_raises_its_status():
    p = rigid.Problem()
    a = p.add_pose(rigid.Pose3D())
    b = p.add_pose(rigid.Pose3D(1, 0, 0))
    with pytest.raises(rigid.NonFiniteError):
        p.add_between(a, b, rigid.Pose3D(1, 0, 0), np.full((6, 6), np.nan))
    with pytest.raises(rigid.NotSymmetricPSDError):
        p.add_between(a, b, rigid.Pose3D(1, 0, 0), -np.eye(6))
    with pytest.raises(ValueError):
        p.add_between(a, b, rigid.Pose3D(1, 0, 0), np.eye(5))
    with pytest.raises(TypeError):
        p.add_pose([0, 0, 0])
    p.add_between(a, b, rigid.Pose3D(1, 0, 0), np.eye(6))
    assert p.unconstrained() is not None
    with pytest.raises(rigid.UnconstrainedError):
        p.optimize()
    with pytest.raises(rigid.InvalidArgumentError):
        rigid.information_from_sigmas(0.1, 0.0)
    with pytest.raises(rigid.NotRepresentableError):
        rigid.information_from_sigmas(1e-200)
    cov = np.array([[4.0, 1.0], [1.0, 1.0]])
    assert np.allclose(rigid.information_from_covariance(cov) @ cov, np.eye(2), atol=1e-15)
    with pytest.raises(rigid.NotSymmetricPSDError):
        rigid.information_from_covariance(-np.eye(3))
    assert np.array_equal(rigid.information_from_sigmas(0.5, 2.0), np.diag([4, 4, 4, 0.25, 0.25, 0.25]))


def test_the_gil_is_released_during_a_solve():
    # Another thread runs while optimize is in C: a large ring keeps it busy.
    p = ring(2000)
    ticks = []
    stop = threading.Event()

    def counter():
        while not stop.is_set():
            ticks.append(1)

    t = threading.Thread(target=counter)
    t.start()
    try:
        before = len(ticks)
        p.optimize(method="lm", initialization=None, max_iterations=5)
        during = len(ticks) - before
    finally:
        stop.set()
        t.join()
    assert during > 0


def test_pnp_and_register_take_arrays():
    rng = np.random.default_rng(5)
    truth = rigid.Pose3D(0.3, -0.2, -4.0, 0.2, -0.1, 0.05)  # the camera in the world
    xyz = np.column_stack([rng.uniform(-1, 1, 30), rng.uniform(-1, 1, 30), rng.uniform(-0.5, 0.5, 30)])
    cam = rigid.Pinhole(500, 500, 320, 240)
    uv = np.array([cam.project(truth.inverse_compose_point(p)) for p in xyz])
    pose, cov, s = rigid.pnp(uv, xyz, cam)
    assert np.allclose(pose.as_vector(), truth.as_vector(), atol=1e-6)
    assert cov.shape == (6, 6) and np.all(np.linalg.eigvalsh(cov) > 0)
    world = truth.compose_points(xyz)
    reg, rcov, _ = rigid.register(xyz, world, sigma=0.01)
    assert np.allclose(reg.as_vector(), truth.as_vector(), atol=1e-9)
    assert rcov.shape == (6, 6)
    with pytest.raises(ValueError):
        rigid.pnp(uv[:, :1], xyz, cam)
    with pytest.raises(ValueError):
        rigid.register(xyz, world[:5])
    with pytest.raises(rigid.InvalidArgumentError):
        rigid.register(xyz[:2], world[:2])
    with pytest.raises(rigid.NonFiniteError):
        bad = xyz.copy()
        bad[0, 0] = np.nan
        rigid.register(bad, world)


BAL = ("2 3 6\n0 0 -10.5 3.25\n0 1 20 -4.5\n0 2 3 30\n1 0 -30 5\n1 1 4 -6\n1 2 -12 25\n"
       + "\n".join(["0.01", "0.02", "0.03", "0.1", "-0.2", "-10", "500", "0.05", "-0.01",
                    "0.2", "-0.3", "0.05", "1.5", "0.1", "-9", "480", "-0.02", "0.001",
                    "-0.1", "0.05", "0.2", "0.2", "-0.1", "-0.3", "0.05", "0.3", "0.1"]) + "\n")


def bal_cost(text):
    """½Σ‖u − z‖² by the BAL format's definition (Rodrigues, p = −P/P_z, radial f)."""
    values = text.split()
    nc, np_, no = map(int, values[:3])
    obs = [(int(values[3 + 4 * k]), int(values[4 + 4 * k]), float(values[5 + 4 * k]), float(values[6 + 4 * k]))
           for k in range(no)]
    rest = list(map(float, values[3 + 4 * no:]))
    cams = [rest[9 * c:9 * c + 9] for c in range(nc)]
    pts = [rest[9 * nc + 3 * j:9 * nc + 3 * j + 3] for j in range(np_)]
    total = 0.0
    for c, j, u, v in obs:
        w, t, (f, k1, k2) = np.array(cams[c][:3]), np.array(cams[c][3:6]), cams[c][6:]
        th = np.linalg.norm(w)
        a, x = w / th, np.array(pts[j])
        p = x * np.cos(th) + np.cross(a, x) * np.sin(th) + a * a.dot(x) * (1 - np.cos(th)) + t
        q = -p[:2] / p[2]
        s = q.dot(q)
        total += 0.5 * np.sum((f * (1 + k1 * s + k2 * s * s) * q - [u, v]) ** 2)
    return total


def test_read_bal_solve_and_write(tmp_path):
    path = tmp_path / "scene.bal"
    path.write_text(BAL)
    p = rigid.read_bal(path)
    assert (p.num_variables, p.num_factors) == (3 + 2 * 2, 6)
    assert p.cost() == pytest.approx(bal_cost(BAL), rel=1e-12)
    s = p.optimize(method="lm", elimination="points")
    assert s.final_cost < 1e-3 * bal_cost(BAL)
    out = p.write(rigid.lib.RIGID_FORMAT_BAL)
    assert bal_cost(out) == pytest.approx(s.final_cost, rel=1e-9)
    with pytest.raises(ValueError):
        p.optimize(elimination="schur")
    q = rigid.read_bal(path)
    assert q.optimize(method="lm", elimination="points", threads=2).final_cost == pytest.approx(s.final_cost,
                                                                                                  rel=1e-9)
    with pytest.raises(rigid.RigidError):
        q.optimize(threads=0)
    r = rigid.read_bal(path)
    assert r.optimize(method="lm", elimination="points", reduced_solver="cg").final_cost < 1e-3 * bal_cost(BAL)
    with pytest.raises(ValueError):
        r.optimize(reduced_solver="qr")
    bad = tmp_path / "bad.bal"
    bad.write_text("2 3 1\n0 5 1 1\n")
    with pytest.raises(rigid.ParseError) as e:
        rigid.read_bal(bad)
    assert e.value.line == 2


def test_bundler_projection_factor():
    p = rigid.Problem()
    pose = p.add_pose(rigid.Pose3D(), fixed=True)
    point = p.add_point([0.1, -0.2, -5.0])
    k = p.add_vector([500.0, 0.0, 0.0], fixed=True)
    uv = 500.0 * np.array([0.1, -0.2]) / 5.0
    assert p.add_bundler_projection(pose, point, k, uv) == 0
    assert p.cost() == pytest.approx(0.0, abs=1e-20)
    with pytest.raises(rigid.RigidError):
        p.add_bundler_projection(pose, point, pose, uv)
    with pytest.raises(rigid.NonFiniteError):
        p.add_bundler_projection(pose, point, k, [np.nan, 0.0])


def test_anchored_projection_factor():
    p = rigid.Problem()
    cam = rigid.Pinhole(500, 500, 320, 240)
    anchor = p.add_pose(rigid.Pose3D(), fixed=True)
    other = p.add_pose(rigid.Pose3D(1.0, 0.0, 0.0, 0.0, 0.0, 0.0), fixed=True)
    q = p.add_point([0.5, -0.2, 4.0])
    # Seen from the anchor at q's own projection, and from the other pose
    # (1 m along x) at q − (1, 0, 0)'s: a zero cost.
    assert p.add_anchored_projection(anchor, anchor, q, cam, [320 + 500 * 0.5 / 4, 240 - 500 * 0.2 / 4], np.eye(2)) == 0
    p.add_anchored_projection(anchor, other, q, cam, [320 - 500 * 0.5 / 4, 240 - 500 * 0.2 / 4], np.eye(2))
    assert p.cost() == pytest.approx(0.0, abs=1e-18)
    with pytest.raises(rigid.RigidError):
        p.add_anchored_projection(q, other, q, cam, [320, 240], np.eye(2))
    assert p.num_factors == 2

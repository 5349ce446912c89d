// One pose-graph solve by one solver, for scripts/solver_bench.sh and
// scripts/pose_graph_bench.sh: rigid (its defaults, or LM, GN, the dogleg
// from the file's start, over the C ABI), MRPT 2.5.8's
// optimize_graph_spa_levmarq, or Ceres 2.1 with the formulation of its
// pose_graph_3d example. Prints one line: solver, final chi² of the
// solution under rigid's cost (the same metric for every solver), the
// solver's own iterations, wall seconds of the solve (file reading
// excluded), and the peak RSS of the process in KiB. `eval` scores another
// program's solution (a g2o file of vertices) the same way.
//
//   pose_graph_peers FILE.g2o SOLVER [log|g2o] [postorder]
//     SOLVER: rigid | rigid-lm | rigid-gn | rigid-file (dogleg, no chordal
//             start) | rigid-chordal (dogleg, always the chordal start) |
//             rigid-tight (from the chordal start to cost tolerance 1e-15:
//             the reference minimum) | mrpt | ceres
//   pose_graph_peers FILE.g2o eval SOLUTION.g2o [log|g2o]
//   pose_graph_peers pnp|register [N [REPS]]
//
// log|g2o: what FILE's rotation information is for (RIGID_FORMAT_G2O_LOG,
// the default, or RIGID_FORMAT_G2O).
//
// Ceres: quaternion manifold (EigenQuaternionManifold), the relative-pose
// cost of its example (residual [p_ab − p̂; 2·vec(q̂·q_ab⁻¹)], autodiff),
// the first pose constant, SPARSE_NORMAL_CHOLESKY with SuiteSparse, one
// thread, LM, the example's 200 iterations and Ceres's default tolerances
// (function 1e-6, gradient 1e-10, parameter 1e-8), CHOLMOD's own choice of
// ordering (Ceres 2.1 has no ordering option for it), and postordering as
// named. Its residual's rotation part, 2·q_v, is ω to first order: a file
// on the log is given to it as it is; a file in g2o's convention (for
// q_v ≈ ω/2) is given S·Ω·S, S = diag(1,1,1,½,½,½), so that Ceres
// minimizes the cost the file means, as rigid does. MRPT reads the file
// itself (g2o's convention).
#include <rigid.h>

#include "peers.hpp"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <mrpt/graphs/CNetworkOfPoses.h>
#include <mrpt/graphslam/levmarq.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using peers::check;
using peers::now;
using peers::peak_kib;
using peers::slurp;

// The estimate of a peer: file id → (R row-major, t).
struct Pose {
  double rot[9];
  double t[3];
};

// The file's information convention (RIGID_FORMAT_G2O_LOG or _G2O).
int g_format = RIGID_FORMAT_G2O_LOG;

// χ² under rigid's cost of the file with the poses `est` (by file id).
double rigid_chi2(const std::string& text, const std::map<long, Pose>& est) {
  rigid_problem* p = nullptr;
  check(rigid_problem_read(text.data(), text.size(), g_format, &p, nullptr), "read");
  size_t n = 0;
  check(rigid_problem_counts(p, &n, nullptr), "counts");
  for (size_t k = 0; k < n; k++) {
    uint64_t id = 0;
    check(rigid_problem_variable(p, k, nullptr, nullptr, &id), "variable");
    const Pose& e = est.at(long(id));
    rigid_pose3d x;
    check(rigid_pose3d_from_rotation_and_translation(e.rot, e.t, &x), "pose");
    check(rigid_problem_set_pose(p, k, &x), "set_pose");
  }
  double f = 0;
  check(rigid_problem_cost(p, nullptr, &f), "cost");
  rigid_problem_free(p);
  return 2 * f;
}

struct Result {
  int iterations;
  double seconds;
  long kib;
  std::map<long, Pose> est;
};

// The poses of a problem by file id.
std::map<long, Pose> poses_of(const rigid_problem* p) {
  std::map<long, Pose> est;
  size_t n = 0;
  check(rigid_problem_counts(p, &n, nullptr), "counts");
  for (size_t k = 0; k < n; k++) {
    uint64_t id = 0;
    rigid_pose3d x;
    check(rigid_problem_variable(p, k, nullptr, nullptr, &id), "variable");
    check(rigid_problem_pose(p, k, &x), "pose");
    Pose e;
    std::memcpy(e.rot, x.rot, sizeof e.rot);
    e.t[0] = x.x, e.t[1] = x.y, e.t[2] = x.z;
    est[long(id)] = e;
  }
  return est;
}

// rigid with its defaults, or with `method` (no chordal start for
// rigid-file, always the chordal start for rigid-chordal and rigid-tight).
// The first vertex is fixed when the file fixes none, as rigid-optimize
// and Ceres's example do.
Result run_rigid(const std::string& text, const std::string& who) {
  Result r{};
  rigid_problem* p = nullptr;
  check(rigid_problem_read(text.data(), text.size(), g_format, &p, nullptr), "read");
  int any_fixed = 0;
  size_t n = 0;
  check(rigid_problem_counts(p, &n, nullptr), "counts");
  for (size_t k = 0; k < n && !any_fixed; k++) check(rigid_problem_variable(p, k, nullptr, &any_fixed, nullptr), "var");
  if (!any_fixed) check(rigid_problem_set_fixed(p, 0, 1), "fix");
  rigid_solver_options o;
  check(rigid_solver_options_default(&o), "options");
  if (who == "rigid-lm") o.method = RIGID_SOLVER_LM;
  if (who == "rigid-gn") o.method = RIGID_SOLVER_GN;
  if (who == "rigid-file") o.initialization = RIGID_INITIALIZE_NONE;
  if (who == "rigid-chordal" || who == "rigid-tight") o.initialization = RIGID_INITIALIZE_CHORDAL;
  if (who == "rigid-tight") {
    o.max_iterations = 1000;
    o.cost_tolerance = 1e-15;
    o.gradient_tolerance = 1e-12;
  }
  rigid_solver_summary s;
  double t1 = now();
  check(rigid_problem_optimize(p, &o, &s, nullptr, 0, nullptr, nullptr), "optimize");
  r.seconds = now() - t1;
  r.kib = peak_kib();
  r.iterations = s.iterations;
  r.est = poses_of(p);
  std::fprintf(stderr,
               "%s: stop %d, %d iterations (%d accepted, %zu factorizations), initialize %.4f symbolic %.4f "
               "linearize %.4f factorize %.4f evaluate %.4f total %.4f s\n",
               who.c_str(), s.stop, s.iterations, s.accepted, s.factorizations, s.time_initialize, s.time_symbolic,
               s.time_linearize, s.time_factorize, s.time_evaluate, s.time_total);
  rigid_problem_free(p);
  return r;
}

// Another program's solution: the vertices of a g2o file.
Result read_solution(const char* path) {
  Result r{};
  const std::string text = slurp(path);
  rigid_problem* p = nullptr;
  check(rigid_problem_read(text.data(), text.size(), RIGID_FORMAT_G2O_LOG, &p, nullptr), "read solution");
  r.est = poses_of(p);
  rigid_problem_free(p);
  return r;
}

Result run_mrpt(const char* path) {
  Result r{};
  mrpt::graphs::CNetworkOfPoses3DInf graph;
  graph.loadFromTextFile(path);
  mrpt::graphslam::TResultInfoSpaLevMarq info;
  mrpt::containers::yaml params;
  params["max_iterations"] = 100;
  double t1 = now();
  mrpt::graphslam::optimize_graph_spa_levmarq(graph, info, nullptr, params);
  r.seconds = now() - t1;
  r.kib = peak_kib();
  r.iterations = int(info.num_iters);
  for (const auto& [id, x] : graph.nodes) {
    Pose e;
    const auto R = x.getRotationMatrix();
    for (int i = 0; i < 9; i++) e.rot[i] = R(i / 3, i % 3);
    e.t[0] = x.x(), e.t[1] = x.y(), e.t[2] = x.z();
    r.est[long(id)] = e;
  }
  return r;
}

// Ceres's pose_graph_3d example: the relative-pose error term.
struct RelativePoseError {
  Eigen::Vector3d p_ab;
  Eigen::Quaterniond q_ab;
  Eigen::Matrix<double, 6, 6> sqrt_info;
  template <typename T>
  bool operator()(const T* pa, const T* qa, const T* pb, const T* qb, T* res) const {
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> p_a(pa), p_b(pb);
    Eigen::Map<const Eigen::Quaternion<T>> q_a(qa), q_b(qb);
    Eigen::Quaternion<T> q_a_inv = q_a.conjugate();
    Eigen::Quaternion<T> q_ab_est = q_a_inv * q_b;
    Eigen::Matrix<T, 3, 1> p_ab_est = q_a_inv * (p_b - p_a);
    Eigen::Quaternion<T> dq = q_ab.template cast<T>() * q_ab_est.conjugate();
    Eigen::Map<Eigen::Matrix<T, 6, 1>> r(res);
    r.template head<3>() = p_ab_est - p_ab.template cast<T>();
    r.template tail<3>() = T(2.0) * dq.vec();
    r.applyOnTheLeft(sqrt_info.template cast<T>());
    return true;
  }
};

Result run_ceres(const std::string& text, const char* ordering) {
  Result r{};
  struct Node {
    Eigen::Vector3d p;
    Eigen::Quaterniond q;
  };
  std::map<long, Node> nodes;
  struct EdgeIn {
    long a, b;
    RelativePoseError e;
  };
  std::vector<EdgeIn> edges;
  long first = -1;
  std::istringstream in(text);
  std::string tag;
  while (in >> tag) {
    if (tag == "VERTEX_SE3:QUAT") {
      long id;
      double v[7];
      in >> id;
      for (double& x : v) in >> x;
      nodes[id] = {Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Quaterniond(v[6], v[3], v[4], v[5]).normalized()};
      if (first < 0) first = id;
    } else if (tag == "EDGE_SE3:QUAT") {
      EdgeIn e;
      double v[7];
      in >> e.a >> e.b;
      for (double& x : v) in >> x;
      e.e.p_ab = Eigen::Vector3d(v[0], v[1], v[2]);
      e.e.q_ab = Eigen::Quaterniond(v[6], v[3], v[4], v[5]).normalized();
      Eigen::Matrix<double, 6, 6> info;
      for (int i = 0; i < 6; i++)
        for (int j = i; j < 6; j++) {
          double x;
          in >> x;
          const double half = g_format == RIGID_FORMAT_G2O ? 0.5 : 1.0;
          double s = (i >= 3 ? half : 1.0) * (j >= 3 ? half : 1.0);
          info(i, j) = info(j, i) = x * s;
        }
      e.e.sqrt_info = info.llt().matrixL().transpose();
      edges.push_back(e);
    } else {
      std::string rest;
      std::getline(in, rest);
    }
  }
  ceres::Problem problem;
  ceres::Manifold* quat = new ceres::EigenQuaternionManifold;
  for (const auto& e : edges) {
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseError, 6, 3, 4, 3, 4>(new RelativePoseError(e.e));
    Node &a = nodes.at(e.a), &b = nodes.at(e.b);
    problem.AddResidualBlock(cost, nullptr, a.p.data(), a.q.coeffs().data(), b.p.data(), b.q.coeffs().data());
    problem.SetManifold(a.q.coeffs().data(), quat);
    problem.SetManifold(b.q.coeffs().data(), quat);
  }
  problem.SetParameterBlockConstant(nodes.at(first).p.data());
  problem.SetParameterBlockConstant(nodes.at(first).q.coeffs().data());
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  o.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  // Ceres 2.1 leaves the fill-reducing ordering to CHOLMOD, which tries
  // AMD and (when built with METIS) nested dissection and keeps the best.
  o.use_postordering = std::strcmp(ordering, "postorder") == 0;
  o.num_threads = 1;
  o.max_num_iterations = 200;
  ceres::Solver::Summary s;
  double t1 = now();
  ceres::Solve(o, &problem, &s);
  r.seconds = now() - t1;
  r.kib = peak_kib();
  r.iterations = int(s.iterations.size()) - 1;
  for (const auto& [id, n] : nodes) {
    Pose e;
    const Eigen::Matrix3d R = n.q.toRotationMatrix();
    for (int i = 0; i < 9; i++) e.rot[i] = R(i / 3, i % 3);
    e.t[0] = n.p.x(), e.t[1] = n.p.y(), e.t[2] = n.p.z();
    r.est[id] = e;
  }
  std::fprintf(stderr, "ceres: %s, %d iterations, linear solver %.3f s, jacobians %.3f s\n",
               s.termination_type == ceres::CONVERGENCE ? "converged" : "stopped", r.iterations,
               s.linear_solver_time_in_seconds, s.jacobian_evaluation_time_in_seconds);
  return r;
}

// PnP and registration beside Ceres: the same matches, the same residuals
// (pixels for PnP; world − (R·local + t) for registration), time per solve
// over `reps` problems of fixed seeds. rigid's call includes its closed-form
// start (DLT, Horn) and the covariance; Ceres starts 5 cm and ~1° from the
// truth (near what a closed form gives), DENSE_QR, one thread, its default
// tolerances, no covariance.
struct ReprojectionError {
  double u, v, X, Y, Z, fx, fy, cx, cy;
  template <typename T>
  bool operator()(const T* cam, T* r) const {
    T p[3] = {T(X), T(Y), T(Z)}, q[3];
    ceres::AngleAxisRotatePoint(cam, p, q);
    for (int k = 0; k < 3; k++) q[k] += cam[3 + k];
    r[0] = T(fx) * q[0] / q[2] + T(cx) - T(u);
    r[1] = T(fy) * q[1] / q[2] + T(cy) - T(v);
    return true;
  }
};

struct PointError {
  double l[3], w[3];
  template <typename T>
  bool operator()(const T* x, T* r) const {
    T p[3] = {T(l[0]), T(l[1]), T(l[2])}, q[3];
    ceres::AngleAxisRotatePoint(x, p, q);
    for (int k = 0; k < 3; k++) r[k] = T(w[k]) - (q[k] + x[3 + k]);
    return true;
  }
};

unsigned long long rng_state = 0x9E3779B97F4A7C15ull;
double uniform() {
  rng_state ^= rng_state << 13;
  rng_state ^= rng_state >> 7;
  rng_state ^= rng_state << 17;
  return double(rng_state >> 11) / 9007199254740992.0;
}
double normal() {
  return std::sqrt(-2 * std::log(uniform() + 1e-300)) * std::cos(6.283185307179586 * uniform());
}

int single_pose(const std::string& what, int n, int reps) {
  rigid_pinhole cam = {520, 510, 320, 240};
  double t_rigid = 0, t_ceres = 0, e_rigid = 0, e_ceres = 0;
  for (int rep = 0; rep < reps; rep++) {
    rigid_pose3d x;
    check(rigid_pose3d_from_xyz_yaw_pitch_roll(uniform(), uniform(), uniform(), uniform() * 3, uniform() - 0.5,
                                               uniform() - 0.5, &x),
          "pose");
    std::vector<double> uv(2 * n), world(3 * n), local(3 * n);
    for (int k = 0; k < n; k++) {
      rigid_point3d l = {uniform() * 4 - 2, uniform() * 3 - 1.5, 2 + uniform() * 8}, w;
      check(rigid_pose3d_compose_point(&x, &l, &w, nullptr, nullptr, nullptr, 0), "point");
      world[3 * k] = w.x, world[3 * k + 1] = w.y, world[3 * k + 2] = w.z;
      local[3 * k] = l.x + 0.01 * normal(), local[3 * k + 1] = l.y + 0.01 * normal();
      local[3 * k + 2] = l.z + 0.01 * normal();
      uv[2 * k] = cam.fx * l.x / l.z + cam.cx + 0.5 * normal();
      uv[2 * k + 1] = cam.fy * l.y / l.z + cam.cy + 0.5 * normal();
    }
    rigid_pose3d est;
    double cov[36];
    double t0 = now();
    if (what == "pnp")
      check(rigid_solver_pnp(uv.data(), world.data(), n, &cam, 0.5, nullptr, &est, cov, nullptr), "pnp");
    else
      check(rigid_solver_register(local.data(), world.data(), n, 0.01, &est, cov, nullptr), "register");
    t_rigid += now() - t0;
    double xi[6];
    rigid_pose3d d;
    check(rigid_pose3d_inverse_compose_from(&est, &x, &d), "d");
    check(rigid_se3_log(&d, xi), "log");
    e_rigid += std::sqrt(xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
    // Ceres: the camera-from-world transform for PnP (angle-axis, t), the
    // world-from-local transform for registration; started off the truth.
    Eigen::Matrix3d R;
    for (int i = 0; i < 9; i++) R(i / 3, i % 3) = x.rot[i];
    Eigen::Vector3d t(x.x, x.y, x.z);
    if (what == "pnp") {
      t = -(R.transpose() * t);
      R = R.transpose().eval();
    }
    Eigen::AngleAxisd aa(Eigen::AngleAxisd(0.02, Eigen::Vector3d(1, 1, 1).normalized()) * Eigen::Quaterniond(R));
    double param[6];
    Eigen::Vector3d v = aa.angle() * aa.axis();
    for (int k = 0; k < 3; k++) param[k] = v[k], param[3 + k] = t[k] + 0.03;
    t0 = now();
    ceres::Problem problem;
    for (int k = 0; k < n; k++) {
      if (what == "pnp") {
        auto* c = new ceres::AutoDiffCostFunction<ReprojectionError, 2, 6>(new ReprojectionError{
            uv[2 * k], uv[2 * k + 1], world[3 * k], world[3 * k + 1], world[3 * k + 2], cam.fx, cam.fy, cam.cx, cam.cy});
        problem.AddResidualBlock(c, nullptr, param);
      } else {
        auto* c = new ceres::AutoDiffCostFunction<PointError, 3, 6>(new PointError{
            {local[3 * k], local[3 * k + 1], local[3 * k + 2]}, {world[3 * k], world[3 * k + 1], world[3 * k + 2]}});
        problem.AddResidualBlock(c, nullptr, param);
      }
    }
    ceres::Solver::Options o;
    o.linear_solver_type = ceres::DENSE_QR;
    o.num_threads = 1;
    ceres::Solver::Summary s;
    ceres::Solve(o, &problem, &s);
    t_ceres += now() - t0;
    Eigen::Vector3d w(param[0], param[1], param[2]);
    Eigen::Vector3d tc(param[3], param[4], param[5]);
    Eigen::Vector3d te = (what == "pnp") ? Eigen::Vector3d(-(Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix().transpose() * tc)) : tc;
    e_ceres += (te - Eigen::Vector3d(x.x, x.y, x.z)).norm();
  }
  std::printf("%s %d points: rigid %.1f us (translation error %.2e m), ceres %.1f us (%.2e m), ratio %.2f\n",
              what.c_str(), n, 1e6 * t_rigid / reps, e_rigid / reps, 1e6 * t_ceres / reps, e_ceres / reps,
              t_rigid / t_ceres);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && (std::string(argv[1]) == "pnp" || std::string(argv[1]) == "register"))
    return single_pose(argv[1], argc > 2 ? std::atoi(argv[2]) : 100, argc > 3 ? std::atoi(argv[3]) : 200);
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: pose_graph_peers FILE.g2o rigid|rigid-lm|rigid-gn|rigid-file|rigid-chordal|rigid-tight|mrpt|ceres\n"
                 "       [log|g2o] [postorder]\n"
                 "       pose_graph_peers FILE.g2o eval SOLUTION.g2o [log|g2o]\n"
                 "       pose_graph_peers pnp|register [N [REPS]]\n");
    return 2;
  }
  const std::string text = slurp(argv[1]);
  const std::string who = argv[2];
  const int conv = who == "eval" ? 4 : 3;
  if (argc > conv) g_format = std::strcmp(argv[conv], "g2o") == 0 ? RIGID_FORMAT_G2O : RIGID_FORMAT_G2O_LOG;
  Result r;
  if (who.rfind("rigid", 0) == 0) r = run_rigid(text, who);
  else if (who == "mrpt") r = run_mrpt(argv[1]);
  else if (who == "ceres") r = run_ceres(text, argc > conv + 1 ? argv[conv + 1] : "amd");
  else if (who == "eval" && argc > 3) r = read_solution(argv[3]);
  else return 2;
  std::printf("%s %.12g %d %.6f %ld\n", who.c_str(), rigid_chi2(text, r.est), r.iterations, r.seconds, r.kib);
  return 0;
}

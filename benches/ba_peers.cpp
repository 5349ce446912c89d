// rigid beside Ceres 2.1 on a BAL bundle-adjustment file, one solver per
// process (the script runs each in its own, for its time and peak RSS):
//
//   ba_peers FILE SOLVER [OUT]
//     SOLVER: rigid (its defaults: dogleg) | rigid-2threads (the same on 2
//             threads) | rigid-cg (the reduced system by conjugate
//             gradients) | rigid-lm | rigid-lm-cg | rigid-tight (the
//             reference minimum: far tighter tolerances) | ceres-sparse-schur
//             | ceres-iterative-schur
//
// Both minimize BAL's ½Σ‖r‖² over the same variables: every camera's 9
// parameters and every point, camera 0's rotation and translation held
// (rigid's BAL reader fixes that pose; Ceres holds them by a subset
// manifold), one thread (rigid-2threads: two), stopping on a relative
// cost decrease of 2e-7 (rigid's cost tolerance; Ceres's
// function_tolerance), |g|∞ ≤ 1e-10, at
// most 100 iterations; Ceres by its default LM, rigid by its defaults
// (dogleg) or LM. Ceres's setup follows its examples/bundle_adjuster
// (the Snavely reprojection error by automatic differentiation, points
// eliminated first), written here from its description. Prints
// `SOLVER cost iterations seconds peak_kib`, the cost of the solution by
// this program's own evaluator of the format (ba_cost), and writes the
// solution as a BAL file to OUT.

#include <rigid.h>

#include "peers.hpp"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace {

using peers::check;
using peers::now;
using peers::peak_kib;
using peers::slurp;

// A BAL file's numbers (the reader trusts the file: rigid's reader is the
// strict one, and it reads every file first).
struct Bal {
  std::vector<int> camera, point;
  std::vector<double> pixels, cameras, points;
};

Bal parse(const std::string& text) {
  std::istringstream in(text);
  Bal b;
  size_t nc = 0, np = 0, no = 0;
  in >> nc >> np >> no;
  b.camera.resize(no), b.point.resize(no), b.pixels.resize(2 * no);
  for (size_t k = 0; k < no; k++) in >> b.camera[k] >> b.point[k] >> b.pixels[2 * k] >> b.pixels[2 * k + 1];
  b.cameras.resize(9 * nc), b.points.resize(3 * np);
  for (double& v : b.cameras) in >> v;
  for (double& v : b.points) in >> v;
  if (!in) {
    std::fprintf(stderr, "a malformed BAL file\n");
    std::exit(1);
  }
  return b;
}

// The format's definition: P = R(ω)X + t, p = −P/P_z, u = f(1 + k1|p|² + k2|p|⁴)p.
template <typename T>
bool project(const T* cam, const T* x, T* u) {
  T p[3];
  ceres::AngleAxisRotatePoint(cam, x, p);
  for (int i = 0; i < 3; i++) p[i] += cam[3 + i];
  const T qx = -p[0] / p[2], qy = -p[1] / p[2];
  const T s = qx * qx + qy * qy;
  const T g = cam[6] * (T(1) + s * (cam[7] + cam[8] * s));
  u[0] = g * qx, u[1] = g * qy;
  return true;
}

// ½Σ‖u − z‖²: the one evaluator of both solutions.
double ba_cost(const Bal& b) {
  double sum = 0;
  for (size_t k = 0; k < b.camera.size(); k++) {
    double u[2];
    project(&b.cameras[9 * b.camera[k]], &b.points[3 * b.point[k]], u);
    const double dx = u[0] - b.pixels[2 * k], dy = u[1] - b.pixels[2 * k + 1];
    sum += 0.5 * (dx * dx + dy * dy);
  }
  return sum;
}

struct Reprojection {
  double u, v;
  template <typename T>
  bool operator()(const T* cam, const T* x, T* r) const {
    T p[2];
    project(cam, x, p);
    r[0] = p[0] - T(u), r[1] = p[1] - T(v);
    return true;
  }
};

struct Result {
  Bal solution;
  int iterations;
  double seconds;
};

Result run_ceres(const Bal& file, bool iterative) {
  Result r{file, 0, 0};
  Bal& b = r.solution;
  ceres::Problem problem;
  for (size_t k = 0; k < b.camera.size(); k++) {
    auto* cost = new ceres::AutoDiffCostFunction<Reprojection, 2, 9, 3>(
        new Reprojection{b.pixels[2 * k], b.pixels[2 * k + 1]});
    problem.AddResidualBlock(cost, nullptr, &b.cameras[9 * b.camera[k]], &b.points[3 * b.point[k]]);
  }
  // Camera 0's rotation and translation held, as rigid's reader fixes its pose.
  if (!b.cameras.empty() && problem.HasParameterBlock(&b.cameras[0]))
    problem.SetManifold(&b.cameras[0], new ceres::SubsetManifold(9, {0, 1, 2, 3, 4, 5}));
  ceres::Solver::Options o;
  o.linear_solver_type = iterative ? ceres::ITERATIVE_SCHUR : ceres::SPARSE_SCHUR;
  if (iterative) o.preconditioner_type = ceres::SCHUR_JACOBI;
  o.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  auto* ordering = new ceres::ParameterBlockOrdering;
  for (size_t j = 0; j < b.points.size() / 3; j++) ordering->AddElementToGroup(&b.points[3 * j], 0);
  for (size_t c = 0; c < b.cameras.size() / 9; c++) ordering->AddElementToGroup(&b.cameras[9 * c], 1);
  o.linear_solver_ordering.reset(ordering);
  o.num_threads = 1;
  o.max_num_iterations = 100;
  o.function_tolerance = 2e-7;
  o.gradient_tolerance = 1e-10;
  o.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary s;
  const double t0 = now();
  ceres::Solve(o, &problem, &s);
  r.seconds = now() - t0;
  r.iterations = int(s.iterations.size()) - 1;
  std::fprintf(stderr, "%s: %s, %d iterations (%d successful), linear solver %.3f s, jacobians %.3f s\n",
               iterative ? "ceres-iterative-schur" : "ceres-sparse-schur", s.termination_type == ceres::CONVERGENCE
               ? "converged" : "stopped", r.iterations, s.num_successful_steps, s.linear_solver_time_in_seconds,
               s.jacobian_evaluation_time_in_seconds);
  return r;
}

Result run_rigid(const std::string& text, const std::string& who) {
  Result r{};
  rigid_problem* p = nullptr;
  check(rigid_problem_read(text.data(), text.size(), RIGID_FORMAT_BAL, &p, nullptr), "read");
  rigid_solver_options o;
  check(rigid_solver_options_default(&o), "options");
  if (who == "rigid-2threads") o.threads = 2;
  if (who == "rigid-cg" || who == "rigid-lm-cg") o.reduced_solver = RIGID_REDUCED_CG;
  if (who == "rigid-lm" || who == "rigid-lm-cg") o.method = RIGID_SOLVER_LM;
  if (who == "rigid-tight") {
    o.max_iterations = 500;
    o.cost_tolerance = 1e-15;
    o.gradient_tolerance = 1e-14;
  }
  rigid_solver_summary s;
  const double t0 = now();
  check(rigid_problem_optimize(p, &o, &s, nullptr, 0, nullptr, nullptr), "optimize");
  r.seconds = now() - t0;
  r.iterations = s.iterations;
  size_t need = 0;
  check(rigid_problem_write(p, RIGID_FORMAT_BAL, nullptr, 0, &need), "write");
  std::string out(need + 1, '\0');
  check(rigid_problem_write(p, RIGID_FORMAT_BAL, out.data(), out.size(), nullptr), "write");
  out.resize(need);
  r.solution = parse(out);
  std::fprintf(stderr,
               "%s: stop %d, %d iterations (%d accepted, %zu factorizations), symbolic %.3f linearize %.3f "
               "factorize %.3f evaluate %.3f total %.3f s\n",
               who.c_str(), s.stop, s.iterations, s.accepted, s.factorizations,
               s.time_symbolic, s.time_linearize, s.time_factorize, s.time_evaluate, s.time_total);
  rigid_problem_free(p);
  return r;
}

void write_bal(const Bal& b, const char* path) {
  FILE* f = std::fopen(path, "w");
  if (!f) return;
  std::fprintf(f, "%zu %zu %zu\n", b.cameras.size() / 9, b.points.size() / 3, b.camera.size());
  for (size_t k = 0; k < b.camera.size(); k++)
    std::fprintf(f, "%d %d %.17g %.17g\n", b.camera[k], b.point[k], b.pixels[2 * k], b.pixels[2 * k + 1]);
  for (double v : b.cameras) std::fprintf(f, "%.17g\n", v);
  for (double v : b.points) std::fprintf(f, "%.17g\n", v);
  std::fclose(f);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: ba_peers FILE rigid|rigid-2threads|rigid-cg|rigid-lm|rigid-lm-cg|rigid-tight|ceres-sparse-schur|"
                 "ceres-iterative-schur [OUT]\n");
    return 2;
  }
  const std::string text = slurp(argv[1]), who = argv[2];
  // rigid's strict reader first: a file it refuses is not compared.
  rigid_problem* p = nullptr;
  rigid_read_error e;
  if (rigid_problem_read(text.data(), text.size(), RIGID_FORMAT_BAL, &p, &e) != RIGID_STATUS_OK) {
    std::fprintf(stderr, "%s:%zu: %s\n", argv[1], e.line, e.message);
    return 1;
  }
  rigid_problem_free(p);
  const Bal file = parse(text);
  Result r;
  if (who == "rigid" || who == "rigid-2threads" || who == "rigid-cg" || who == "rigid-lm" || who == "rigid-lm-cg" ||
      who == "rigid-tight")
    r = run_rigid(text, who);
  else if (who == "ceres-sparse-schur" || who == "ceres-iterative-schur")
    r = run_ceres(file, who == "ceres-iterative-schur");
  else return 2;
  std::printf("%s %.12g %d %.6f %ld\n", who.c_str(), ba_cost(r.solution), r.iterations, r.seconds, peak_kib());
  if (argc > 3) write_bal(r.solution, argv[3]);
  return 0;
}

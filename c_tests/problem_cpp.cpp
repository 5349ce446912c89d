// rigid::Problem, the C++ face of the least-squares handle: a ring of poses
// solved from noisy odometry, the marginals from one factorization against
// the single-variable call, a g2o round trip, the progress callback (a stop
// and an exception through the C frames), move semantics and the statuses
// as exceptions. The exit status is the number of failures.
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "rigid.hpp"

#include "check.hpp"


using rigid::poses::CPose3D;

// A ring of n poses around the origin, odometry with small errors, the first fixed.
static rigid::Problem ring(int n) {
  rigid::Problem p;
  const auto info = rigid::solver::information_from_sigmas(0.1, 0.01);
  std::vector<CPose3D> truth;
  for (int i = 0; i < n; i++) {
    const double a = 2 * M_PI * i / n;
    truth.emplace_back(10 * std::cos(a), 10 * std::sin(a), 0.1 * i, a + M_PI / 2, 0, 0);
    const CPose3D start = truth.back() + CPose3D(0.3 * std::sin(3.0 * i), 0.2, -0.1, 0.05 * std::cos(i), 0.02, -0.01);
    p.add_pose(i == 0 ? truth[0] : start, i == 0);
  }
  for (int i = 0; i < n; i++) {
    const int j = (i + 1) % n;
    const CPose3D z = (truth[j] - truth[i]) + CPose3D(0.01 * std::sin(i), 0, 0, 0.001 * std::cos(i), 0, 0);
    p.add_between(i, j, z, info);
  }
  return p;
}

int main() {
  // A solve: the cost falls to the noise floor; the records are the iterations.
  rigid::Problem p = ring(8);
  CHECK(p.num_variables() == 8 && p.num_factors() == 8);
  CHECK(!p.unconstrained());
  const double before = p.cost();
  const rigid::solver::Summary s = p.optimize();
  CHECK(s.final_cost < 1e-3 * before && s.final_cost == p.cost());
  CHECK(s.iterations > 0 && std::size_t(s.iterations) == s.records.size());
  CHECK(std::string(s.stop_reason()) != "unknown");
  CHECK(p.pose(0) == ring(8).pose(0));  // the fixed pose did not move

  // Marginals from one factorization equal the single-variable call.
  const rigid::solver::Marginals m = p.marginals({3, 5, 7});
  for (std::size_t id : {3u, 5u, 7u}) {
    const rigid::math::CMatrixDouble one = p.marginal(id);
    CHECK(one.rows() == 6 && one.cols() == 6);
    CHECK((one.asEigen() - m.at(id).asEigen()).cwiseAbs().maxCoeff() <= 1e-12 * one.asEigen().cwiseAbs().maxCoeff());
    CHECK(one(0, 0) > 0);
  }
  bool unknown = false;
  try {
    (void)m.at(4);
  } catch (const rigid::status_error& e) {
    unknown = e.status() == RIGID_STATUS_UNKNOWN_VARIABLE;
  }
  CHECK(unknown);

  // g2o round trip: the same problem, the same cost.
  const std::string text = p.write(RIGID_FORMAT_G2O);
  rigid::Problem q = rigid::Problem::read(text, RIGID_FORMAT_G2O);
  CHECK(q.num_variables() == 8 && q.num_factors() == 8);
  CHECK(std::fabs(q.cost() - p.cost()) <= 1e-9 * (1 + p.cost()));
  bool parse = false;
  try {
    rigid::Problem::read("VERTEX_SE3:QUAT 0 1 2\n", RIGID_FORMAT_G2O);
  } catch (const rigid::solver::read_error& e) {
    parse = e.line() == 1 && !e.message().empty() && std::string(e.what()).find("line 1") == 0;
  }
  CHECK(parse);

  // The callback: false stops; an exception stops and is rethrown after the C frames.
  // (LM from the file's start: several iterations.)
  rigid::solver::Options lm;
  lm.method = RIGID_SOLVER_LM;
  lm.initialization = RIGID_INITIALIZE_NONE;
  rigid::Problem r = ring(8);
  int calls = 0;
  const auto stopped = r.optimize(lm, [&](const rigid_solver_iteration&) { return ++calls < 2; });
  CHECK(calls == 2 && stopped.stop == RIGID_STOP_INTERRUPTED && stopped.records.size() == 2);
  rigid::Problem t = ring(8);
  bool rethrown = false;
  try {
    t.optimize(lm, [](const rigid_solver_iteration&) -> bool { throw std::runtime_error("user"); });
  } catch (const std::runtime_error& e) {
    rethrown = std::string(e.what()) == "user";
  }
  CHECK(rethrown && t.cost() < ring(8).cost());  // the last accepted estimate is kept

  // Options: a bad value is a status, as the C call returns it.
  rigid::solver::Options bad;
  bad.max_iterations = -1;
  bool invalid = false;
  try {
    r.optimize(bad);
  } catch (const rigid::status_error& e) {
    invalid = e.status() == RIGID_STATUS_INVALID_ARGUMENT;
  }
  CHECK(invalid);

  // Move: the handle goes with the object; the moved-from one reports NULL_ARGUMENT.
  rigid::Problem moved = std::move(r);
  CHECK(moved.num_variables() == 8);
  bool null_arg = false;
  try {
    (void)r.num_variables();
  } catch (const rigid::status_error& e) {
    null_arg = e.status() == RIGID_STATUS_NULL_ARGUMENT;
  }
  CHECK(null_arg);

  // An unanchored problem names a vertex of the free group.
  rigid::Problem u;
  u.add_pose(CPose3D(), false);
  u.add_pose(CPose3D(1, 0, 0), false);
  u.add_between(0, 1, CPose3D(1, 0, 0), rigid::solver::information_from_sigmas(0.1, 0.1));
  CHECK(u.unconstrained().has_value());
  bool unconstrained = false;
  try {
    u.optimize();
  } catch (const rigid::status_error& e) {
    unconstrained = e.status() == RIGID_STATUS_UNCONSTRAINED;
  }
  CHECK(unconstrained);

  // Information helpers: σ's and a covariance.
  rigid::math::CMatrixDouble33 cov;
  cov.setZero();
  cov(0, 0) = 4, cov(1, 1) = 1, cov(2, 2) = 0.25, cov(0, 1) = cov(1, 0) = 1;
  const auto info = rigid::solver::information_from_covariance(cov);
  CHECK((info.asEigen() * cov.asEigen() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-14);
  bool singular = false;
  try {
    rigid::math::CMatrixDouble33 z;
    (void)rigid::solver::information_from_covariance(z);
  } catch (const rigid::status_error& e) {
    singular = e.status() == RIGID_STATUS_SINGULAR;
  }
  CHECK(singular);

  std::printf("%s: %d failures\n", failures ? "FAIL" : "ok", failures);
  return failures;
}

// rigid.hpp's MRPT face where no MRPT output can be compared: its checks
// (templated outputs too short, malformed text, indices past the end), the
// random generator's moments, and the switch header rigid_mrpt.hpp. Each
// CHECK prints what failed; the exit status is the number of failures.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rigid_mrpt.hpp"

#include "../check.hpp"


template <class E, class F>
static bool throws(F f) {
  try {
    f();
  } catch (const E&) {
    return true;
  }
  return false;
}

int main() {
  using namespace mrpt::math;
  using namespace mrpt::poses;

  // Templated outputs: resized where they can be, else checked.
  const CQuaternionDouble q = CQuaternionDouble::exp(std::vector<double>{0.1, -0.2, 0.3});
  std::vector<double> v;
  q.ln(v);
  CHECK(v.size() == 3 && std::fabs(v[2] - 0.3) < 1e-15);
  std::vector<double> shortv(2);
  CHECK(throws<std::length_error>([&] { q.ln_noresize(shortv); }));
  CVectorFixedDouble<2> fixed2;
  CHECK(throws<std::logic_error>([&] { q.ln(fixed2); }));
  std::vector<double> v12;
  CPose3D(1, 2, 3, 0.1, 0.2, 0.3).getAs12Vector(v12);
  CHECK(v12.size() == 12 && v12[9] == 1 && v12[11] == 3);
  CMatrixDouble J;
  q.normalizationJacobian(J);
  CHECK(J.rows() == 4 && J.cols() == 4);
  CMatrixDouble22 small;
  CHECK(throws<std::length_error>([&] { q.rotationMatrixNoResize(small); }));

  // setFrom12Vector trusts R but not NaN.
  CVectorFixedDouble<12> p12;
  CPose3D().getAs12Vector(p12);
  p12[0] = NAN;
  CPose3D p;
  CHECK(throws<rigid::status_error>([&] { p.setFrom12Vector(p12); }));

  // Matrices: blocks out of range, malformed text, size checks.
  CMatrixDouble33 m;
  CHECK(throws<std::logic_error>([&] { m.insertMatrix(2, 2, CMatrixDouble22::Identity()); }));
  CHECK(throws<std::logic_error>([&] { (void)m.extractMatrix<2, 2>(2, 0); }));
  CHECK(!m.fromMatlabStringFormat("[1 2 3; 4 5 6]"));
  CHECK(!m.fromMatlabStringFormat("[1 2 x; 4 5 6; 7 8 9]"));
  CHECK(!m.fromMatlabStringFormat("1 2 3"));
  CHECK(m.sum_abs() == 0);  // untouched by the failures
  CMatrixDouble d;
  CHECK(d.fromMatlabStringFormat("[1, 2; 3, 4; 5, 6]") && d.rows() == 3 && d.cols() == 2 && d(2, 1) == 6);
  CHECK(throws<std::logic_error>([&] { m.resize(4, 4); }));
  auto view = m.asEigen();
  view(1, 2) = 7;
  CHECK(m(1, 2) == 7);

  // Points and poses: indices past the end throw.
  CPoint3D pt(1, 2, 3);
  CHECK(throws<std::out_of_range>([&] { (void)pt[3]; }));
  TPose3D tp(1, 2, 3, 0.1, 0.2, 0.3);
  CHECK(throws<std::out_of_range>([&] { (void)tp[6]; }));
  CHECK(tp[5] == 0.3);
  TPoint3D tpt(1, 2, 3);
  CHECK(throws<std::out_of_range>([&] { (void)tpt[3]; }));
  CHECK(throws<std::logic_error>([&] { tp.fromString("[1 2 3]"); }));
  CHECK(TPose3D::FromString("[1 2 3 90 0 0]").yaw == M_PI / 2);

  // The random generator: moments of N(m, Σ) from drawGaussianMultivariate.
  auto& g = mrpt::random::getRandomGenerator();
  g.randomize(7);
  CMatrixDouble33 cov;
  cov.setZero();
  cov(0, 0) = 4, cov(1, 1) = 1, cov(2, 2) = 0.25, cov(0, 1) = cov(1, 0) = 1.2;
  const CVectorFixedDouble<3> mean(std::array<double, 3>{1, -2, 3}.data());
  const int n = 200000;
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  Eigen::Matrix3d ss = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; i++) {
    CVectorFixedDouble<3> x;
    g.drawGaussianMultivariate(x, cov, &mean);
    s += x.asEigen();
    ss += x.asEigen() * x.asEigen().transpose();
  }
  const Eigen::Vector3d mu = s / n;
  const Eigen::Matrix3d c = ss / n - mu * mu.transpose();
  CHECK((mu - mean.asEigen()).cwiseAbs().maxCoeff() < 0.02);    // 4.5σ of the mean of x₀
  CHECK((c - cov.asEigen()).cwiseAbs().maxCoeff() < 0.06);      // 4.5σ of var(x₀)
  double u = 0;
  for (int i = 0; i < n; i++) u += g.drawUniform(2.0, 4.0);
  CHECK(std::fabs(u / n - 3) < 0.006);
  CMatrixDouble33 singular;  // rank 1: positive semi-definite, drawn along it
  singular.setConstant(1);
  CVectorFixedDouble<3> x;
  g.drawGaussianMultivariate(x, singular);
  CHECK(std::fabs(x[0] - x[1]) < 1e-9 && std::fabs(x[1] - x[2]) < 1e-9);
  CMatrixDouble33 indefinite = CMatrixDouble33::Identity();
  indefinite(2, 2) = -1;
  CHECK(throws<std::logic_error>([&] { g.drawGaussianMultivariate(x, indefinite); }));

  // The members inline as MRPT's equal their C functions bit for bit, or
  // throw the status the C function returns.
  {
    uint64_t st = 0x9E3779B97F4A7C15u;
    auto uni = [&](double a, double b) {
      st = st * 6364136223846793005u + 1442695040888963407u;
      return a + (b - a) * double(st >> 11) * (1.0 / 9007199254740992.0);
    };
    const double scales[] = {1, 1e-160, 1e-300, 1e150, 1e200, 1e307, 1.1e-150, 9e-151};
    int compared = 0;
    for (int i = 0; i < 6000; i++) {
      const double sc = scales[i % 8];
      const double ang[3] = {uni(-M_PI, M_PI), i % 7 == 0 ? 0.0 : uni(-1.5, 1.5), i % 5 == 0 ? M_PI : uni(-M_PI, M_PI)};
      CPose3D a(sc * uni(-1, 1), sc * uni(-1, 1), sc * uni(-1, 1), ang[0], ang[1], ang[2]);
      CPose3D b = i % 11 == 0 ? a : CPose3D(sc * uni(-1, 1), sc * uni(-1, 1), sc * uni(-1, 1), ang[0], ang[1] + 1e-9 * (i % 3), ang[2]);
      if (i % 13 == 0) b = CPose3D::from_c([&] { rigid_pose3d r = a.c(); r.ypr_cached = 0; return r; }());
      const double ax = sc * uni(-1, 1), ay = sc * uni(-1, 1), az = sc * uni(-1, 1);
      auto same = [&](double inl, rigid_status (*f)(const rigid_pose3d*, const rigid_pose3d*, double*)) {
        double d = 0;
        const rigid_status s = f(&a.c(), &b.c(), &d);
        return s == RIGID_STATUS_OK ? inl == d : false;
      };
      auto call = [&](auto fn) -> std::pair<bool, double> {
        try {
          return {true, fn()};
        } catch (const rigid::status_error&) {
          return {false, 0};
        }
      };
      // sqrDistanceTo overflows at 1e200 and 1e307: both then report NOT_REPRESENTABLE.
      const auto sq = call([&] { return a.sqrDistanceTo(b); });
      double d = 0;
      const bool sq_ok = rigid_pose3d_sqr_distance_to(&a.c(), &b.c(), &d) == RIGID_STATUS_OK;
      CHECK(sq.first == sq_ok && (!sq_ok || sq.second == d));
      CHECK(same(a.distanceTo(b), rigid_pose3d_distance_to));
      CHECK(same(a.distanceEuclidean6D(b), rigid_pose3d_distance_euclidean_6d));
      CHECK(rigid_pose3d_distance3d_to(&a.c(), ax, ay, az, &d) == RIGID_STATUS_OK && a.distance3DTo(ax, ay, az) == d);
      CHECK(rigid_pose3d_norm(&a.c(), &d) == RIGID_STATUS_OK && a.norm() == d);
      const CPose3DQuat qa(a), qb(b);
      const rigid_pose3d_quat cqa = qa.c(), cqb = qb.c();
      CHECK(rigid_pose3d_quat_distance_to(&cqa, &cqb, &d) == RIGID_STATUS_OK && qa.distanceTo(qb) == d);
      CHECK(rigid_pose3d_quat_distance3d_to(&cqa, ax, ay, az, &d) == RIGID_STATUS_OK && qa.distance3DTo(ax, ay, az) == d);
      CHECK(rigid_pose3d_quat_norm(&cqa, &d) == RIGID_STATUS_OK && qa.norm() == d);
      {
        // conj: the C function's numbers, in place too; a sum beyond DBL_MAX
        // (1e307) takes the C path.
        CQuaternionDouble q;
        q[0] = sc * cqa.qr, q[1] = sc * cqa.qx, q[2] = sc * cqa.qy, q[3] = sc * cqa.qz;
        const rigid_quaternion cq = q.c();
        rigid_quaternion co;
        CQuaternionDouble out, self = q;
        static_cast<const CQuaternionDouble&>(q).conj(out);
        self.conj(self);
        CHECK(rigid_quaternion_conj(&cq, &co) == RIGID_STATUS_OK);
        for (const CQuaternionDouble* r : {&out, &self})
          CHECK(r->r() == co.qr && r->x() == co.qx && r->y() == co.qy && r->z() == co.qz);
      }
      {
        // == on equal records, on each of the 7 numbers changed, and beyond the fast test's range.
        CPose3DQuat qc = qa;
        const CPose3DQuat& kc = qc;
        double* f = &qc.cp()->x;
        if (i % 8 < 7) f[i % 8] = std::nextafter(f[i % 8], 2.0);
        if (i % 97 == 0) qc.cp()->qr = qc.cp()->qx = qc.cp()->qy = qc.cp()->qz = 1e-160;
        const rigid_pose3d_quat cqc = qc.c();
        int32_t e = -1;
        for (const auto& pr : {std::make_pair(&qa, &qb), std::make_pair(&qa, &kc), std::make_pair(&kc, &qa)}) {
          const rigid_pose3d_quat ca = pr.first->c(), cb = pr.second->c();
          CHECK(rigid_pose3d_quat_equal(&ca, &cb, 0, &e) == RIGID_STATUS_OK && (*pr.first == *pr.second) == (e != 0));
        }
        CHECK(rigid_pose3d_quat_equal(&cqa, &cqc, 0, &e) == RIGID_STATUS_OK && (qa == qc) == (i % 8 == 7 && i % 97));
      }
      int32_t e = -1;
      CHECK(rigid_pose3d_equal(&a.c(), &b.c(), 0, 1e-6, &e) == RIGID_STATUS_OK && (a == b) == (e != 0));
      double v[12];
      std::vector<double> w;
      CHECK(rigid_pose3d_get_as_12_vector(&a.c(), v) == RIGID_STATUS_OK);
      a.getAs12Vector(w);
      CHECK(std::equal(v, v + 12, w.begin()));
      for (double tol : {0.0, 1e-12, 1e-9, 0.05, 0.5, 1.6, 3.2}) {
        for (const CPose3D* p : {&a, &b}) {
          int32_t h = -1;
          CHECK(rigid_pose3d_is_horizontal(&p->c(), tol, &h) == RIGID_STATUS_OK && p->isHorizontal(tol) == (h != 0));
        }
      }
      double yaw, pitch, roll;
      CHECK(rigid_pose3d_get_yaw_pitch_roll(&b.c(), &yaw, &pitch, &roll) == RIGID_STATUS_OK);
      CHECK(b.yaw() == yaw && b.pitch() == pitch && b.roll() == roll && b[3] == yaw && b[5] == roll);
      compared++;
    }
    CHECK(compared == 6000);
    // distanceEuclidean6D on poses whose angles differ, across the wrap at ±π.
    for (int i = 0; i < 6000; i++) {
      const double sc = scales[i % 8];
      const double near = i % 4 == 0 ? M_PI - 1e-12 * (i % 3) : uni(-M_PI, M_PI);
      const CPose3D a(sc * uni(-1, 1), sc * uni(-1, 1), sc * uni(-1, 1), near, uni(-1.5, 1.5), uni(-M_PI, M_PI));
      const CPose3D b(sc * uni(-1, 1), sc * uni(-1, 1), sc * uni(-1, 1), i % 4 == 0 ? -near : uni(-M_PI, M_PI),
                      uni(-1.5, 1.5), i % 3 == 0 ? -a.roll() : uni(-M_PI, M_PI));
      double d = 0;
      CHECK(rigid_pose3d_distance_euclidean_6d(&a.c(), &b.c(), &d) == RIGID_STATUS_OK && a.distanceEuclidean6D(b) == d);
    }
    CPose3D nan_t;
    nan_t.x() = NAN;
    CHECK(throws<rigid::status_error>([&] { (void)nan_t.distanceTo(CPose3D()); }));
    CHECK(throws<rigid::status_error>([&] { (void)nan_t.distanceEuclidean6D(CPose3D()); }));
    CHECK(throws<rigid::status_error>([&] { (void)(nan_t == CPose3D()); }));
    CPose3DQuat nan_q, zero_q;
    nan_q.cp()->qx = NAN;
    zero_q.cp()->qr = 0;
    CHECK(throws<rigid::status_error>([&] { (void)(nan_q == CPose3DQuat()); }));
    CHECK(throws<rigid::status_error>([&] { (void)(CPose3DQuat() == zero_q); }));
    CHECK(throws<rigid::status_error>([&] { (void)(zero_q == CPose3DQuat()); }));
    for (double bad : {double(NAN), double(INFINITY), -double(INFINITY)})
      for (int k = 0; k < 4; k++) {
        CQuaternionDouble q(1, 0, 0, 0), out(0.5, 0.5, 0.5, 0.5);
        q[k] = bad;
        CHECK(throws<rigid::status_error>([&] { q.conj(out); }));
        CHECK(out.r() == 0.5 && out.x() == 0.5 && out.y() == 0.5 && out.z() == 0.5);
      }
  }

  // The helpers.
  using namespace mrpt::literals;
  CHECK(90.0_deg == M_PI / 2 && mrpt::DEG2RAD(180.0) == M_PI && mrpt::square(3) == 9);
  CHECK(wrapToPi(M_PI) == -M_PI && wrapToPi(3 * M_PI) == -M_PI);

  std::printf("%s: %d failures\n", failures ? "FAIL" : "ok", failures);
  return failures;
}

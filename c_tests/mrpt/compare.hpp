// Shared harness of the C++ programs that compare rigid with MRPT 2.5.8:
// a fixed-seed generator, input lists (MRPT's unit-test inputs and the edge
// list), error statistics per output, and named deviations.
#pragma once

#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DQuat.h>
#include <mrpt/math/CQuaternion.h>

#include <quadmath.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

extern "C" {
#include "rigid.h"
}

namespace cmp {

// High-precision references are computed in __float128 (113-bit, in software):
// long double would not do, valgrind runs x87 arithmetic at 64 bits.
using hp = __float128;
inline hp hp_sqrt(hp x) { return sqrtq(x); }
inline hp hp_atan2(hp y, hp x) { return atan2q(y, x); }
inline hp hp_hypot(hp x, hp y) { return hypotq(x, y); }
inline hp hp_asin(hp x) { return asinq(x); }
inline hp hp_sin(hp x) { return sinq(x); }
inline hp hp_cos(hp x) { return cosq(x); }
inline hp hp_abs(hp x) { return fabsq(x); }

constexpr double TOL = 1e-12;  // |rigid − MRPT| ≤ TOL·max(1, |MRPT|)
// Random cases per comparison: 10,000, or RIGID_TEST_CASES when set (the
// valgrind runs take 500: they look for memory errors; the plain runs
// check the numbers on all 10,000).
inline const int N_RANDOM = [] {
  const char* s = std::getenv("RIGID_TEST_CASES");
  const int n = s ? std::atoi(s) : 0;
  return n > 0 ? n : 10000;
}();
const double DEG = M_PI / 180.0;

struct Rng {
  uint64_t s;
  explicit Rng(uint64_t seed) : s(seed) {}
  uint64_t next() {
    uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * ((next() >> 11) * 0x1.0p-53); }
};

struct Ypr6 {
  double x, y, z, yaw, pitch, roll;
};

// MRPT's CPose3D unit-test list (libs/poses/src/CPose3D_unittest.cpp), degrees.
inline std::vector<Ypr6> mrpt_pose_list() {
  const double v[][6] = {{0, 0, 0, 0, 0, 0},    {1, 2, 3, 0, 0, 0},      {1, 2, 3, 10, 0, 0},
                         {1, 2, 3, 0, 1, 0},    {1, 2, 3, 0, 0, 1},      {1, 2, 3, 80, 5, 5},
                         {1, 2, 3, -20, -30, -40}, {1, 2, 3, -45, 10, 70}, {1, 2, 3, 40, -5, 25},
                         {1, 2, 3, 40, 20, -15}, {-6, 2, 3, 40, 20, 15},  {6, -5, 3, 40, 20, 15},
                         {6, 2, -9, 40, 20, 15}, {0, 8, 5, -45, 10, 70},  {1, 0, 5, -45, 10, 70},
                         {1, 8, 0, -45, 10, 70},
                         // CPose3DQuat tests (§3.2)
                         {1, 2, 3, 90, 0, 0}, {1, 2, 3, -30, 10, 60}, {1, 2, 3, 179, 0, 60},
                         {1, 2, 3, -179, 0, 60}, {1, 2, 3, 30, 89, 0}, {1, 2, 3, 30, -89, 0},
                         {2, -5, 8, 40, -5, 25}, {25, 2, 3, -30, 90, 0}, {-10, 4, -8, 20, 9, 0},
                         {1, 2, 3, 0, 10, 0}, {1, 2, 3, 0, 0, 10}, {1, 2, 3, 10, -50, -40},
                         // CQuaternion tests (§3.5)
                         {0, 0, 0, 10, 30, -20}, {0, 0, 0, 30, -20, 10}, {0, 0, 0, 20, 90, 0},
                         {0, 0, 0, 20, -90, 0}, {0, 0, 0, 20, 30, 40}, {0, 0, 0, 30, 90, 0},
                         {0, 0, 0, -30, 90, 0}, {0, 0, 0, -30, 88, 60}, {0, 0, 0, -30, 10, 60},
                         // Quat_vs_YPR and the pose_cov_ops#7 regression
                         {0, 0, 0, -10, -20, -30}, {0, 0, 0, -179.9995949, -90, 0}};
  std::vector<Ypr6> out;
  for (auto& r : v) out.push_back({r[0], r[1], r[2], r[3] * DEG, r[4] * DEG, r[5] * DEG});
  return out;
}

// Identity, 180° turns, pitch = ±(π/2 − 10⁻ᵏ) for k = 1..12 and exactly ±π/2.
inline std::vector<Ypr6> edge_list() {
  std::vector<Ypr6> v = {{0, 0, 0, 0, 0, 0},          {1, 2, 3, M_PI, 0, 0},
                         {1, 2, 3, -M_PI, 0, 0},      {1, 2, 3, 0, 0, M_PI},
                         {1, 2, 3, M_PI, 0, M_PI},    {1, 2, 3, M_PI / 2, 0, M_PI},
                         {1, 2, 3, 0.3, M_PI / 2, -0.2}, {1, 2, 3, 0.3, -M_PI / 2, -0.2},
                         {1, 2, 3, 0, M_PI / 2, 0},   {1, 2, 3, 0, -M_PI / 2, 0}};
  for (int k = 1; k <= 12; k++) {
    double d = std::pow(10.0, -k);
    v.push_back({1, 2, 3, 0.3, M_PI / 2 - d, -0.2});
    v.push_back({-1, 5, 2, -2.5, -(M_PI / 2 - d), 1.9});
  }
  return v;
}

inline std::vector<Ypr6> all_poses(uint64_t seed) {
  std::vector<Ypr6> v = mrpt_pose_list();
  for (auto& e : edge_list()) v.push_back(e);
  Rng rng(seed);
  for (int i = 0; i < N_RANDOM; i++)
    v.push_back({rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-M_PI, M_PI),
                 rng.uniform(-M_PI / 2, M_PI / 2), rng.uniform(-M_PI, M_PI)});
  return v;
}

// The quaternion of (yaw, pitch, roll) by rigid's eq. 2.3-2.6 (qr of either sign).
inline rigid_quaternion quaternion_of(double yaw, double pitch, double roll) {
  rigid_pose3d p;
  rigid_quaternion q;
  if (rigid_pose3d_from_xyz_yaw_pitch_roll(0, 0, 0, yaw, pitch, roll, &p) != RIGID_STATUS_OK ||
      rigid_pose3d_get_as_quaternion(&p, &q, nullptr) != RIGID_STATUS_OK)
    std::abort();
  return q;
}

// A uniformly random unit quaternion, qr of either sign; edge quaternions after.
inline rigid_quaternion random_unit_quaternion(Rng& rng) {
  double v[4], n = 0;
  for (double& x : v) {
    x = rng.uniform(-1, 1);
    n += x * x;
  }
  n = std::sqrt(n);
  return {v[0] / n, v[1] / n, v[2] / n, v[3] / n};
}

// Identity (both signs), 180° turns about axes and a diagonal, the exact locks.
inline std::vector<rigid_quaternion> edge_quaternions() {
  const double h = std::sqrt(0.5);
  return {{1, 0, 0, 0}, {-1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0},        {0, 0, 0, 1},
          {0, h, h, 0}, {h, 0, h, 0},  {h, 0, -h, 0}, {-0.5, 0.5, -0.5, 0.5}, {0.5, 0.5, 0.5, -0.5}};
}

inline std::vector<rigid_point3d> mrpt_points() {
  return {{10, 11, 12}, {-5, 1, 2}, {5, -1, 2}, {5, 1, -2}, {0, 0, 0}, {-5, -15, 8}, {10, 20, 30}, {1, 2, 3}};
}

inline double wrap(double a) {
  a = std::fmod(a, 2 * M_PI);
  if (a > M_PI) a -= 2 * M_PI;
  if (a <= -M_PI) a += 2 * M_PI;
  return a;
}

// The angle of R_aᵀ R_b, rad.
inline double rotation_distance(const double* a, const double* b) {
  double d[9];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      d[3 * i + j] = 0;
      for (int k = 0; k < 3; k++) d[3 * i + j] += a[3 * k + i] * b[3 * k + j];
    }
  double vx = d[7] - d[5], vy = d[2] - d[6], vz = d[3] - d[1];
  double s = 0.5 * std::sqrt(vx * vx + vy * vy + vz * vz), c = 0.5 * (d[0] + d[4] + d[8] - 1);
  return std::atan2(s, c);
}

inline void ypr_matrix(double yaw, double pitch, double roll, double* m) {
  auto R = mrpt::poses::CPose3D(0, 0, 0, yaw, pitch, roll).getRotationMatrix();
  for (int i = 0; i < 9; i++) m[i] = R(i / 3, i % 3);
}

template <class M>
void to_array(const M& m, double* out) {
  for (int r = 0; r < int(m.rows()); r++)
    for (int c = 0; c < int(m.cols()); c++) out[r * m.cols() + c] = m(r, c);
}

class Report {
 public:
  explicit Report(std::string family) : family_(std::move(family)) {}

  // rigid's `a` against MRPT's `b`, n values.
  void values(const std::string& name, const double* a, const double* b, int n, double tol = TOL) {
    Stat& s = stat(name);
    for (int i = 0; i < n; i++) {
      double e = std::fabs(a[i] - b[i]);
      if (!(e <= tol * std::fmax(1.0, std::fabs(b[i])))) {
        if (s.bad == 0)
          std::fprintf(stderr, "%s: %s[%d] rigid %.17g MRPT %.17g (case %zu)\n", family_.c_str(), name.c_str(), i, a[i],
                       b[i], s.cases);
        s.bad++;
      }
      s.max_abs = std::isnan(e) ? INFINITY : std::fmax(s.max_abs, e);
      if (std::fabs(b[i]) >= 1e-8) s.max_rel = std::fmax(s.max_rel, e / std::fabs(b[i]));
      s.n++;
    }
    s.cases++;
  }
  void value(const std::string& name, double a, double b) { values(name, &a, &b, 1); }
  // Matrices compared relative to their largest MRPT entry: |a − b| ≤ tol·max|b|.
  void matrix(const std::string& name, const double* a, const double* b, int n, double tol) {
    double scale = 0;
    for (int i = 0; i < n; i++) scale = std::fmax(scale, std::fabs(b[i]));
    if (scale == 0) scale = 1;
    std::vector<double> as(a, a + n), bs(b, b + n);
    for (int i = 0; i < n; i++) {
      as[i] /= scale;
      bs[i] /= scale;
    }
    values(name, as.data(), bs.data(), n, tol);
  }
  // Angles compared modulo 2π.
  void angle(const std::string& name, double a, double b) {
    double d = wrap(a - b);
    double z = 0;
    values(name, &d, &z, 1);
  }
  // Quaternions compared up to sign.
  void quaternion(const std::string& name, const double* a, const double* b) {
    double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    double s[4];
    for (int i = 0; i < 4; i++) s[i] = dot < 0 ? -a[i] : a[i];
    values(name + " (up to sign)", s, b, 4);
  }
  // Where MRPT is within TOL of a high-precision (__float128) reference `ref`, rigid is
  // compared with MRPT as in `values`; elsewhere MRPT has lost digits and rigid
  // is checked against `ref` instead, as deviation `dev`.
  void with_reference(const std::string& name, const std::string& dev, const double* a, const double* b,
                      const hp* ref, int n) {
    double ea = 0, eb = 0;
    for (int i = 0; i < n; i++) {
      double s = std::fmax(1.0, double(hp_abs(ref[i])));
      double da = double(hp_abs(a[i] - ref[i])) / s, db = double(hp_abs(b[i] - ref[i])) / s;
      ea = da <= ea ? ea : (std::isnan(da) ? INFINITY : da);  // NaN counts as an infinite error
      eb = db <= eb ? eb : (std::isnan(db) ? INFINITY : db);
    }
    if (eb <= TOL)
      values(name, a, b, n);
    else
      deviation(dev, "float128 reference", ea, TOL, eb);
  }
  // rigid returned OK.
  void ok(const std::string& what, rigid_status st) {
    if (st != RIGID_STATUS_OK) {
      std::fprintf(stderr, "%s: %s returned %s\n", family_.c_str(), what.c_str(), rigid_status_str(st));
      call_failures_++;
    }
  }
  // A case where MRPT 2.5.8 is wrong: rigid is checked against the exact value
  // (`rigid_error` ≤ `bound`); `mrpt_error` is how far MRPT is from it.
  void deviation(const std::string& name, const std::string& check, double rigid_error, double bound,
                 double mrpt_error) {
    Dev& d = devs_[name];
    if (d.count == 0) order_dev_.push_back(name);
    d.check = check;
    d.count++;
    d.rigid = std::fmax(d.rigid, rigid_error);
    d.mrpt = std::fmax(d.mrpt, mrpt_error);
    if (!(rigid_error <= bound)) {
      if (d.bad == 0)
        std::fprintf(stderr, "%s: deviation '%s': rigid error %.3g > %.3g\n", family_.c_str(), name.c_str(),
                     rigid_error, bound);
      d.bad++;
    }
  }

  int finish() const {
    size_t passed = 0, failed = call_failures_ ? 1 : 0;
    std::printf("\n== %s: rigid vs MRPT 2.5.8 (pass: |rigid - MRPT| <= %.0e * max(1, |MRPT|)) ==\n", family_.c_str(),
                TOL);
    std::printf("%-62s %7s %8s %11s %11s\n", "output", "cases", "values", "max abs", "max rel");
    std::printf("%-62s %7s %8s %11s %11s\n", "", "", "", "", "(|MRPT|>=1e-8)");
    for (auto& name : order_) {
      const Stat& s = stats_.at(name);
      std::printf("%-62s %7zu %8zu %11.3e %11.3e %s\n", name.c_str(), s.cases, s.n, s.max_abs, s.max_rel,
                  s.bad ? "FAIL" : "ok");
      (s.bad ? failed : passed)++;
    }
    if (!order_dev_.empty()) {
      std::printf("\n-- %s: named deviations (not compared with MRPT number for number; rigid checked against the exact value) --\n",
                  family_.c_str());
      std::printf("%-62s %7s %11s %11s  %s\n", "deviation", "cases", "rigid err", "MRPT err", "rigid checked by");
      for (auto& name : order_dev_) {
        const Dev& d = devs_.at(name);
        std::printf("%-62s %7zu %11.3e %11.3e  %s %s\n", name.c_str(), d.count, d.rigid, d.mrpt, d.check.c_str(),
                    d.bad ? "FAIL" : "ok");
        (d.bad ? failed : passed)++;
      }
    }
    std::printf("%s: %zu passed, %zu failed\n", family_.c_str(), passed, failed);
    return failed ? 1 : 0;
  }

 private:
  struct Stat {
    size_t n = 0, cases = 0, bad = 0;
    double max_abs = 0, max_rel = 0;
  };
  struct Dev {
    size_t count = 0, bad = 0;
    double rigid = 0, mrpt = 0;
    std::string check;
  };
  Stat& stat(const std::string& name) {
    auto it = stats_.find(name);
    if (it == stats_.end()) {
      order_.push_back(name);
      it = stats_.emplace(name, Stat{}).first;
    }
    return it->second;
  }
  std::string family_;
  std::map<std::string, Stat> stats_;
  std::vector<std::string> order_;
  std::map<std::string, Dev> devs_;
  std::vector<std::string> order_dev_;
  size_t call_failures_ = 0;
};

}  // namespace cmp

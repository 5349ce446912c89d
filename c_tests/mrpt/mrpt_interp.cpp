// rigid's SLERP and path interpolation against MRPT 2.5.8's
// mrpt::math::slerp (quaternions, TPose3D), slerp_ypr and
// CPose3DInterpolator::interpolate with each TInterpolatorMethod: fixed-seed
// random inputs plus the edges (t = 0 and 1, equal and opposite quaternions,
// 180° apart, MRPT's linear band below 0.001 rad, unnormalized q; path ends,
// exact stored times, gaps beyond the max time step). Where MRPT is wrong the
// deviation is named and rigid checked against a float128 reference.
#include "compare.hpp"

#include <mrpt/math/slerp.h>
#include <mrpt/poses/CPose3DInterpolator.h>

#include <cstring>

using namespace cmp;
using mrpt::math::CQuaternionDouble;
using mrpt::math::UNINITIALIZED_QUATERNION;
using mrpt::math::TPose3D;
using mrpt::poses::CPose3D;

namespace {

Report rep("interp");

// SLERP in float128 of the unit quaternions of q0, q1 along the shorter arc.
void slerp_reference(const double* q0, const double* q1, double t, hp* out) {
  hp a[4], b[4], na = 0, nb = 0, dot = 0;
  for (int i = 0; i < 4; i++) na += hp(q0[i]) * q0[i], nb += hp(q1[i]) * q1[i];
  na = hp_sqrt(na), nb = hp_sqrt(nb);
  for (int i = 0; i < 4; i++) a[i] = q0[i] / na, b[i] = q1[i] / nb, dot += a[i] * b[i];
  if (dot < 0)
    for (hp& v : b) v = -v;
  hp d = 0, s = 0;
  for (int i = 0; i < 4; i++) d += (a[i] - b[i]) * (a[i] - b[i]), s += (a[i] + b[i]) * (a[i] + b[i]);
  hp h = 2 * hp_atan2(hp_sqrt(d), hp_sqrt(s));
  for (int i = 0; i < 4; i++)
    out[i] = h == 0 ? a[i] : (hp_sin((1 - hp(t)) * h) * a[i] + hp_sin(hp(t) * h) * b[i]) / hp_sin(h);
}

void quaternion_case(const double* q0, const double* q1, double t) {
  rigid_quaternion a = {q0[0], q0[1], q0[2], q0[3]}, b = {q1[0], q1[1], q1[2], q1[3]}, r;
  rep.ok("quaternion_slerp", rigid_quaternion_slerp(&a, &b, t, &r));
  double got[4] = {r.qr, r.qx, r.qy, r.qz};
  CQuaternionDouble m0(UNINITIALIZED_QUATERNION), m1(UNINITIALIZED_QUATERNION), m(UNINITIALIZED_QUATERNION);
  for (int i = 0; i < 4; i++) m0[i] = q0[i], m1[i] = q1[i];
  mrpt::math::slerp(m0, m1, t, m);
  double want[4] = {m[0], m[1], m[2], m[3]};
  hp ref[4];
  slerp_reference(q0, q1, t, ref);
  double na = 0, nb = 0, dot = 0;
  for (int i = 0; i < 4; i++) na += q0[i] * q0[i], nb += q1[i] * q1[i], dot += q0[i] * q1[i];
  bool unit = std::fabs(na - 1) < 1e-15 && std::fabs(nb - 1) < 1e-15;
  double c = std::fabs(dot), sin_half = std::sqrt(std::fmax(0, 1 - c * c));
  double err = 0, mrpt_err = 0;
  for (int i = 0; i < 4; i++) {
    err = std::fmax(err, double(hp_abs(got[i] - ref[i])));
    mrpt_err = std::fmax(mrpt_err, double(hp_abs(want[i] - ref[i])));
  }
  if (!unit)
    rep.deviation("slerp of unnormalized quaternions (MRPT: not a slerp)", "float128 slerp of q/|q|", err, 6e-16,
                  mrpt_err);
  else if (c < 1 && sin_half < 0.001)
    rep.deviation("slerp below 0.001 rad (MRPT: unnormalized linear blend)", "float128 slerp", err, 6e-16, mrpt_err);
  else if (mrpt_err > TOL)
    rep.deviation("slerp where MRPT's acos loses digits", "float128 slerp", err, 6e-16, mrpt_err);
  else
    rep.values("quaternion_slerp = slerp(CQuaternion)", got, want, 4);
  rep.deviation("quaternion_slerp against float128 (every case)", "float128 slerp", err, 6e-16, mrpt_err);
}

// The rotation of (yaw, pitch, roll), row-major.
void rot(double yaw, double pitch, double roll, double* m) {
  rigid_pose3d p;
  if (rigid_pose3d_from_xyz_yaw_pitch_roll(0, 0, 0, yaw, pitch, roll, &p) != RIGID_STATUS_OK) std::abort();
  std::memcpy(m, p.rot, sizeof p.rot);
}

// The rotation matrix of the float128 quaternion q (normalized), row-major,
// its largest difference from a and from b.
void rot_error(const hp* q, const double* a, const double* b, double* ea, double* eb) {
  hp n = hp_sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  hp r = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  hp m[9] = {1 - 2 * (y * y + z * z), 2 * (x * y - r * z),     2 * (x * z + r * y),
             2 * (x * y + r * z),     1 - 2 * (x * x + z * z), 2 * (y * z - r * x),
             2 * (x * z - r * y),     2 * (y * z + r * x),     1 - 2 * (x * x + y * y)};
  *ea = *eb = 0;
  for (int i = 0; i < 9; i++) {
    *ea = std::fmax(*ea, double(hp_abs(a[i] - m[i])));
    *eb = std::fmax(*eb, double(hp_abs(b[i] - m[i])));
  }
}

// Angles near gimbal lock, where MRPT's rpy snaps (docs/deviations.md).
bool in_rpy_band(double pitch) { return std::fabs(std::fabs(pitch) - M_PI / 2) < 0.0064; }

void pose_slerp_case(const Ypr6& a, const Ypr6& b, double t) {
  rigid_pose3d p0, p1, r, ry;
  rep.ok("from_xyz_ypr", rigid_pose3d_from_xyz_yaw_pitch_roll(a.x, a.y, a.z, a.yaw, a.pitch, a.roll, &p0));
  rep.ok("from_xyz_ypr", rigid_pose3d_from_xyz_yaw_pitch_roll(b.x, b.y, b.z, b.yaw, b.pitch, b.roll, &p1));
  rep.ok("pose3d_slerp", rigid_pose3d_slerp(&p0, &p1, t, &r));
  rep.ok("pose3d_slerp_ypr", rigid_pose3d_slerp_ypr(&p0, &p1, t, &ry));
  TPose3D m, my;
  mrpt::math::slerp(TPose3D(a.x, a.y, a.z, p0.yaw, p0.pitch, p0.roll), TPose3D(b.x, b.y, b.z, p1.yaw, p1.pitch, p1.roll),
                    t, m);
  mrpt::math::slerp_ypr(TPose3D(0, 0, 0, p0.yaw, p0.pitch, p0.roll), TPose3D(0, 0, 0, p1.yaw, p1.pitch, p1.roll), t,
                        my);
  double tr[3] = {r.x, r.y, r.z}, tm[3] = {m.x, m.y, m.z};
  rep.values("pose3d_slerp x y z = slerp(TPose3D)", tr, tm, 3);
  double z3[3] = {0, 0, 0}, ty[3] = {ry.x, ry.y, ry.z}, tmy[3] = {my.x, my.y, my.z};
  rep.values("pose3d_slerp_ypr x y z = 0 = slerp_ypr", ty, tmy, 3);
  rep.values("pose3d_slerp_ypr x y z are 0", ty, z3, 3, 0);
  double rm[9], rmy[9];
  rot(m.yaw, m.pitch, m.roll, rm);
  rot(my.yaw, my.pitch, my.roll, rmy);
  if (in_rpy_band(m.pitch)) {
    rigid_quaternion q0 = quaternion_of(p0.yaw, p0.pitch, p0.roll), q1 = quaternion_of(p1.yaw, p1.pitch, p1.roll);
    double a0[4] = {q0.qr, q0.qx, q0.qy, q0.qz}, a1[4] = {q1.qr, q1.qx, q1.qy, q1.qz}, er, em, ery, emy;
    hp ref[4];
    slerp_reference(a0, a1, t, ref);
    rot_error(ref, r.rot, rm, &er, &em);
    rot_error(ref, ry.rot, rmy, &ery, &emy);
    rep.deviation("slerp(TPose3D), slerp_ypr near gimbal lock (MRPT's rpy snaps)", "R within 2e-15 of float128",
                  std::fmax(er, ery), 2e-15, std::fmax(em, emy));
  } else {
    rep.values("pose3d_slerp R = R(slerp(TPose3D) angles)", r.rot, rm, 9);
    rep.values("pose3d_slerp_ypr R = R(slerp_ypr angles)", ry.rot, rmy, 9);
  }
}

struct Path {
  std::vector<int64_t> ticks;  // 100 ns, MRPT's Clock
  std::vector<rigid_stamped_pose> poses;
};

Path random_path(Rng& rng, int n) {
  Path p;
  int64_t t = 10000000;  // 1 s after the epoch
  double yaw = 0, pitch = 0, roll = 0, x = 0, y = 0, z = 0;
  for (int i = 0; i < n; i++) {
    // Steps of 0.05–0.5 s in whole milliseconds, one in 50 a gap of 2–3 s.
    t += 10000 * (int64_t)(rng.next() % 450 + 50) + (i % 50 == 49 ? 20000000 + 10000 * (int64_t)(rng.next() % 1000) : 0);
    x += rng.uniform(-1, 1), y += rng.uniform(-1, 1), z += rng.uniform(-0.2, 0.2);
    yaw = wrap(yaw + rng.uniform(-0.8, 0.8));
    pitch = std::fmax(-1.5, std::fmin(1.5, pitch + rng.uniform(-0.3, 0.3)));
    roll = wrap(roll + rng.uniform(-0.8, 0.8));
    if (i % 97 == 0) yaw = M_PI;  // an angle at the wrap
    p.ticks.push_back(t);
    p.poses.push_back({double(t) / 1e7, x, y, z, yaw, pitch, roll});
  }
  return p;
}

const char* const METHOD_NAMES[] = {"imSpline", "imLinear2Neig", "imLinear4Neig", "imSSLLLL",
                                    "imSSLSLL", "imLinearSlerp", "imSplineSlerp"};

void path_cases(Rng& rng) {
  Path path = random_path(rng, 2000);
  const int64_t max_ticks[] = {0, 15000500};  // no limit; 1.50005 s (no gap equals it)
  for (int method = 0; method < 7; method++)
    for (int64_t maxt : max_ticks) {
      mrpt::poses::CPose3DInterpolator mi;
      mi.setInterpolationMethod(mrpt::poses::TInterpolatorMethod(method));
      if (maxt > 0) mi.setMaxTimeInterpolation(mrpt::Clock::duration(maxt));
      for (size_t i = 0; i < path.ticks.size(); i++) {
        const auto& s = path.poses[i];
        mi.insert(mrpt::Clock::time_point(mrpt::Clock::duration(path.ticks[i])),
                  TPose3D(s.x, s.y, s.z, s.yaw, s.pitch, s.roll));
      }
      std::vector<int64_t> queries;
      int64_t t0 = path.ticks.front(), t1 = path.ticks.back();
      for (int k = 0; k < N_RANDOM; k++) queries.push_back(t0 - 20000000 + int64_t(rng.next() % uint64_t(t1 - t0 + 40000000)));
      for (int k = 0; k < 6; k++) queries.push_back(path.ticks[rng.next() % path.ticks.size()]);  // stored times
      for (int64_t d : {-1, 0, 1, 5000}) queries.push_back(t0 + d), queries.push_back(t1 - d);
      for (size_t k = 0; k < 4; k++) queries.push_back((path.ticks[k] + path.ticks[k + 1]) / 2);  // first segments
      for (size_t k = path.ticks.size() - 4; k + 1 < path.ticks.size(); k++) queries.push_back((path.ticks[k] + path.ticks[k + 1]) / 2);
      std::string name = std::string("interpolate ") + METHOD_NAMES[method] + (maxt ? " (max dt)" : "");
      size_t valid_count = 0;
      for (int64_t q : queries) {
        double tq = double(q) / 1e7;
        rigid_pose3d r;
        int32_t valid = -1;
        rep.ok("pose3d_interpolate", rigid_pose3d_interpolate(path.poses.data(), path.poses.size(), tq, method,
                                                              maxt ? double(maxt) / 1e7 : 0.0, &r, &valid));
        // Where imSplineSlerp lacks a point beyond a neighbour MRPT splines
        // through a phantom (time 0, pose 0) or throws; rigid is linear.
        size_t i3 = std::lower_bound(path.ticks.begin(), path.ticks.end(), q) - path.ticks.begin();
        bool edge = method == 6 && i3 < path.ticks.size() && path.ticks[i3] != q && (i3 < 2 || i3 + 1 == path.ticks.size());
        if (edge) {
          if (i3 == 0) continue;
          rigid_pose3d lin;
          int32_t lv;
          rep.ok("pose3d_interpolate", rigid_pose3d_interpolate(path.poses.data(), path.poses.size(), tq, 5,
                                                                maxt ? double(maxt) / 1e7 : 0.0, &lin, &lv));
          double d = std::fabs(lin.x - r.x) + std::fabs(lin.y - r.y) + std::fabs(lin.z - r.z);
          rep.deviation("imSplineSlerp at the path's ends (MRPT: phantom point or throws)", "= imLinearSlerp",
                        d + (lv != valid), 0, 0);
          continue;
        }
        TPose3D m;
        bool mvalid = false;
        mi.interpolate(mrpt::Clock::time_point(mrpt::Clock::duration(q)), m, mvalid);
        double flags[2] = {double(valid), double(mvalid)};
        rep.values(name + ": valid flag", &flags[0], &flags[1], 1, 0);
        if (!valid || !mvalid) continue;
        valid_count++;
        double a[3] = {r.x, r.y, r.z}, b[3] = {m.x, m.y, m.z};
        rep.values(name + ": x y z", a, b, 3);
        double rm[9];
        rot(m.yaw, m.pitch, m.roll, rm);
        if ((method == 5 || method == 6) && path.ticks[i3] != q) {
          // The slerp methods: rigid and MRPT against a float128 slerp.
          const auto &s2 = path.poses[i3 - 1], &s3 = path.poses[i3];
          rigid_quaternion q2 = quaternion_of(s2.yaw, s2.pitch, s2.roll), q3 = quaternion_of(s3.yaw, s3.pitch, s3.roll);
          double a2[4] = {q2.qr, q2.qx, q2.qy, q2.qz}, a3[4] = {q3.qr, q3.qx, q3.qy, q3.qz};
          hp ref[4];
          slerp_reference(a2, a3, (tq - s2.t) / (s3.t - s2.t), ref);
          double er, em;
          rot_error(ref, r.rot, rm, &er, &em);
          if (em > TOL)
            rep.deviation("interpolate, slerp methods: MRPT's slerp or rpy loses digits", "R within 2e-15 of float128",
                          er, 2e-15, em);
          else
            rep.values(name + ": R of the angles", r.rot, rm, 9);
        } else {
          rep.values(name + ": R of the angles", r.rot, rm, 9);
        }
      }
      if (valid_count < size_t(N_RANDOM) / 10) {  // 1,000 of the default 10,000
        std::fprintf(stderr, "%s: only %zu valid queries\n", name.c_str(), valid_count);
        std::abort();
      }
    }
}

}  // namespace

int main() {
  Rng rng(41);
  // 1. Quaternions: random unit pairs of either sign, then the edges.
  for (int i = 0; i < N_RANDOM; i++) {
    rigid_quaternion a = random_unit_quaternion(rng), b = random_unit_quaternion(rng);
    double q0[4] = {a.qr, a.qx, a.qy, a.qz}, q1[4] = {b.qr, b.qx, b.qy, b.qz};
    quaternion_case(q0, q1, rng.uniform(0, 1));
  }
  for (auto& e : edge_quaternions())
    for (auto& f : edge_quaternions())
      for (double t : {0.0, 1.0, 0.5, 0.25}) {
        double q0[4] = {e.qr, e.qx, e.qy, e.qz}, q1[4] = {f.qr, f.qx, f.qy, f.qz};
        quaternion_case(q0, q1, t);
      }
  for (int k = 1; k <= 16; k++) {  // relative angles 10^-k rad, into MRPT's linear band
    rigid_quaternion a = random_unit_quaternion(rng);
    double w[3] = {std::pow(10.0, -k), -0.5 * std::pow(10.0, -k), 0.3 * std::pow(10.0, -k)};
    rigid_quaternion d, b;
    rep.ok("quaternion_exp", rigid_quaternion_exp(w, &d));
    rep.ok("cross_product", rigid_quaternion_cross_product(&a, &d, &b));
    double q0[4] = {a.qr, a.qx, a.qy, a.qz}, q1[4] = {b.qr, b.qx, b.qy, b.qz}, q1n[4] = {-b.qr, -b.qx, -b.qy, -b.qz};
    for (double t : {0.0, 0.3, 0.5, 1.0}) quaternion_case(q0, q1, t), quaternion_case(q0, q1n, t);
  }
  for (int i = 0; i < 100; i++) {  // unnormalized
    rigid_quaternion a = random_unit_quaternion(rng), b = random_unit_quaternion(rng);
    double s = i % 2 ? 2.5 : 1e-3;
    double q0[4] = {s * a.qr, s * a.qx, s * a.qy, s * a.qz}, q1[4] = {b.qr, b.qx, b.qy, b.qz};
    quaternion_case(q0, q1, rng.uniform(0, 1));
  }
  {
    rigid_quaternion a = {1, 0, 0, 0}, r;
    double bad[] = {-0.1, 1.1, NAN};
    for (double t : bad) {
      std::memset(&r, 0x5A, sizeof r);
      rigid_status st = rigid_quaternion_slerp(&a, &a, t, &r);
      double ok = st == (std::isnan(t) ? RIGID_STATUS_NON_FINITE : RIGID_STATUS_INVALID_ARGUMENT), one = 1;
      rep.values("quaternion_slerp rejects t outside [0, 1]", &ok, &one, 1, 0);
    }
  }

  // 2. Poses: MRPT's unit-test poses, the edges and random ones.
  auto poses = all_poses(43);
  for (size_t i = 0; i < poses.size(); i++) {
    const Ypr6& a = poses[i];
    const Ypr6& b = poses[(i * 7 + 3) % poses.size()];
    for (double t : {0.0, 1.0, rng.uniform(0, 1)}) pose_slerp_case(a, b, t);
  }

  // 3. CPose3DInterpolator, every method, with and without a max time step.
  path_cases(rng);
  return rep.finish();
}

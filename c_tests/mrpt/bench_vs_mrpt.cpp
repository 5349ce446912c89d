// Side-by-side timing of rigid (through its C ABI) and MRPT 2.5.8 on the same
// inputs in one run: a ring of 256 poses/points from a fixed seed, each
// operation looped 1e6 times per round, 21 alternating rounds per side, best
// round (fewer calls for the slow rows; ns per operation). Not a test: run it
// with scripts/bench.sh. Prints `operation | MRPT ns | rigid ns | ratio`.
// Built with RIGID_BENCH_AB (the bench_ab target, scripts/bench_regress.sh) the
// first column is an earlier build of rigid instead of MRPT, both called through
// pointers into two shared libraries (scripts/gen_bench_ab.py). Run under
// callgrind with RIGID_BENCH_COUNT=<calls> it counts instructions instead
// (scripts/bench_count.sh).
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/poses/CPose3DQuatPDFGaussian.h>
#include <mrpt/poses/CPose3DPDFGaussianInf.h>
#include <mrpt/poses/CPose3DQuatPDFGaussianInf.h>
#include <mrpt/poses/Lie/SE.h>
#include <mrpt/poses/Lie/SO.h>
#include <mrpt/math/slerp.h>
#include <mrpt/poses/CPose3DInterpolator.h>
#include <mrpt/poses/SO_SE_average.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <functional>
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_ZERO_STATS
#define CALLGRIND_DUMP_STATS_AT(name) (void)(name)
#endif

#ifndef RIGID_BENCH_AB
#include "../../include/rigid.hpp"
#endif
#include "../bench_common.hpp"
#include "compare.hpp"
#ifdef RIGID_BENCH_AB
#include "rigid_ab_table.h"
#endif

using mrpt::poses::CPose3D;
using mrpt::poses::CPose3DQuat;
using SE3 = mrpt::poses::Lie::SE<3>;
using SO3 = mrpt::poses::Lie::SO<3>;
using namespace bench;
using namespace cmp;

constexpr int ITERS = 1000000;

// MRPT's header-inline code (quaternion templates, constructors) would be
// trimmed to the one value the lambda returns; `kept` makes the whole result
// live in memory, as rigid's is behind its pointer.
template <class T>
static inline double kept(const T& v, double r) {
  asm volatile("" : : "r"(&v) : "memory");
  return r;
}

struct Row {
  std::string op;
  double mrpt, rigid;
};

int main() {
  Rng rng(20261214);
  std::vector<CPose3D> mp;
  std::vector<CPose3DQuat> mq;
  std::vector<rigid_pose3d> rp, rpm;
  std::vector<rigid_pose3d_quat> rq;
  std::vector<rigid_point3d> pts;
  std::vector<mrpt::math::CVectorFixedDouble<6>> mxi;
  std::vector<std::array<double, 6>> xi;
  for (int i = 0; i < RING; i++) {
    double v[6] = {rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-3, 3),
                   rng.uniform(-1.5, 1.5), rng.uniform(-3, 3)};
    mp.emplace_back(v[0], v[1], v[2], v[3], v[4], v[5]);
    mq.emplace_back(mp.back());
    rigid_pose3d p, pm;
    rigid_pose3d_quat q;
    if (rigid_pose3d_from_xyz_yaw_pitch_roll(v[0], v[1], v[2], v[3], v[4], v[5], &p) ||
        rigid_pose3d_quat_from_pose3d(&p, &q))
      return 1;
    pm = p;
    pm.ypr_cached = 0;
    rp.push_back(p);
    rpm.push_back(pm);
    rq.push_back(q);
    pts.push_back({rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)});
    mxi.push_back(SE3::log(mp.back()));
    xi.push_back({mxi.back()[0], mxi.back()[1], mxi.back()[2], mxi.back()[3], mxi.back()[4], mxi.back()[5]});
  }
  auto n = [](int i) { return (i + 1) & (RING - 1); };
  std::vector<Row> rows;
  // MRPT and rigid rounds alternate, so a slow spell of this shared machine hits
  // both sides; each keeps its best round.
  // RIGID_BENCH_ONLY=<substring> times only the matching rows.
  const char* only = std::getenv("RIGID_BENCH_ONLY");
  auto wanted = [&](const std::string& op) { return !only || op.find(only) != std::string::npos; };
  // RIGID_BENCH_COUNT=<calls>, run under callgrind (scripts/bench_count.sh):
  // each side's loop once, its instruction count dumped with the side, the
  // number of operations and the row; no timing, no batch rows.
  const char* count_env = std::getenv("RIGID_BENCH_COUNT");
  const int count_calls = count_env ? std::atoi(count_env) : 0;
  // `iters` calls per round (fewer for the slow operations); `per` operations
  // per call (the batch rows), so the table is in ns per operation.
  auto add = [&](const std::string& op, const std::function<double(int)>& m, const std::function<double(int)>& r,
                 int iters = ITERS, int per = 1) {
    if (!wanted(op)) return;
    if (count_calls > 0) {
      // The slow rows (fewer iters) make fewer calls, one at least.
      const int calls = std::max(1, int(double(count_calls) * iters / ITERS));
      for (int side = 0; side < 2; side++) {
#ifdef RIGID_BENCH_AB
        // bench_ab: the base build, then the new one, both through `r`.
        rigid_ab_select(side);
        const std::function<double(int)>& f = r;
        const char* label = side ? "new:" : "base:";
#else
        const std::function<double(int)>& f = side ? r : m;
        const char* label = side ? "rigid:" : "mrpt:";
#endif
        // "<side>:<operations>:<op>"; the request takes a pointer: a live string.
        const std::string name = label + std::to_string(double(calls) * per) + ":" + op;
        double acc = 0;
        CALLGRIND_ZERO_STATS;
        for (int i = 0; i < calls; i++) acc += f(i & (RING - 1));
        CALLGRIND_DUMP_STATS_AT(name.c_str());
        sink = acc;
      }
      return;
    }
    double bm = 1e300, br = 1e300;
    int rounds = ROUNDS;
#ifdef RIGID_BENCH_AB
    // Shorter rounds, more of them: the best round of each side is then far
    // more often a quiet one (RIGID_AB_SPLIT rounds per normal round).
    static const int split = std::getenv("RIGID_AB_SPLIT") ? std::atoi(std::getenv("RIGID_AB_SPLIT")) : 20;
    rounds *= split;
    iters = std::max(1, iters / split);
#endif
    for (int k = 0; k < rounds; k++) {
#ifdef RIGID_BENCH_AB
      // bench_ab: the base build of rigid in the first column, not MRPT.
      (void)m;
      rigid_ab_select(0);
      bm = std::fmin(bm, round_ns(r, iters));
      rigid_ab_select(1);
#else
      bm = std::fmin(bm, round_ns(m, iters));
#endif
      br = std::fmin(br, round_ns(r, iters));
    }
    rows.push_back({op, bm / per, br / per});
  };

  add("CPose3D a+b / rigid_pose3d_compose_from", [&](int i) { CPose3D c = mp[i] + mp[n(i)]; return kept(c, c.x()); },
      [&](int i) { rigid_pose3d c; chk(rigid_pose3d_compose_from(&rp[i], &rp[n(i)], &c)); return c.x; });
  add("CPose3D a-b / rigid_pose3d_inverse_compose_from", [&](int i) { CPose3D c = mp[i] - mp[n(i)]; return kept(c, c.x()); },
      [&](int i) { rigid_pose3d c; chk(rigid_pose3d_inverse_compose_from(&rp[i], &rp[n(i)], &c)); return c.x; });
  add("CPose3D::inverse / rigid_pose3d_inverse", [&](int i) { CPose3D c = mp[i]; c.inverse(); return kept(c, c.x()); },
      [&](int i) { rigid_pose3d c; chk(rigid_pose3d_inverse(&rp[i], &c)); return c.x; });
  add("CPose3D::composePoint", [&](int i) { double g[3]; mp[i].composePoint(pts[i].x, pts[i].y, pts[i].z, g[0], g[1], g[2]); return kept(g, g[0]); },
      [&](int i) { rigid_point3d g; chk(rigid_pose3d_compose_point(&rp[i], &pts[i], &g, nullptr, nullptr, nullptr, 0)); return g.x; });
  add("CPose3D::composePoint + 3 Jacobians",
      [&](int i) {
        double x, y, z;
        mrpt::math::CMatrixDouble33 a;
        mrpt::math::CMatrixDouble36 b, c;
        mp[i].composePoint(pts[i].x, pts[i].y, pts[i].z, x, y, z, a, b, c);
        return x + b(0, 3);
      },
      [&](int i) {
        rigid_point3d g;
        double a[9], b[18], c[18];
        chk(rigid_pose3d_compose_point(&rp[i], &pts[i], &g, a, b, c, 0));
        return g.x + b[3];
      });
  add("CPose3D::inverseComposePoint", [&](int i) { double g[3]; mp[i].inverseComposePoint(pts[i].x, pts[i].y, pts[i].z, g[0], g[1], g[2]); return kept(g, g[0]); },
      [&](int i) { rigid_point3d g; chk(rigid_pose3d_inverse_compose_point(&rp[i], &pts[i], &g, nullptr, nullptr, nullptr)); return g.x; });
  add("CPose3DQuat a+b", [&](int i) { CPose3DQuat c = mq[i] + mq[n(i)]; return kept(c, c.x()); },
      [&](int i) { rigid_pose3d_quat c; chk(rigid_pose3d_quat_compose_from(&rq[i], &rq[n(i)], &c)); return c.x; });
  add("CPose3DQuat::composePoint", [&](int i) { double g[3]; mq[i].composePoint(pts[i].x, pts[i].y, pts[i].z, g[0], g[1], g[2]); return kept(g, g[0]); },
      [&](int i) { rigid_point3d g; chk(rigid_pose3d_quat_compose_point(&rq[i], &pts[i], &g, nullptr, nullptr)); return g.x; });
  add("CPose3DQuat::inverseComposePoint", [&](int i) { double g[3]; mq[i].inverseComposePoint(pts[i].x, pts[i].y, pts[i].z, g[0], g[1], g[2]); return kept(g, g[0]); },
      [&](int i) { rigid_point3d g; chk(rigid_pose3d_quat_inverse_compose_point(&rq[i], &pts[i], &g, nullptr, nullptr)); return g.x; });
  add("CPose3DQuat(CPose3D) / rigid_pose3d_quat_from_pose3d", [&](int i) { CPose3DQuat q(mp[i]); return kept(q, q.x()); },
      [&](int i) { rigid_pose3d_quat q; chk(rigid_pose3d_quat_from_pose3d(&rp[i], &q)); return q.qr; });
  add("CPose3D(CPose3DQuat) / rigid_pose3d_from_pose3d_quat", [&](int i) { CPose3D p(mq[i]); return kept(p, p.x()); },
      [&](int i) { rigid_pose3d p; chk(rigid_pose3d_from_pose3d_quat(&rq[i], &p)); return p.rot[0]; });
  add("setFromValues / rigid_pose3d_from_xyz_yaw_pitch_roll",
      [&](int i) { CPose3D p; p.setFromValues(pts[i].x, pts[i].y, pts[i].z, xi[i][3], xi[i][4], xi[i][5]); return kept(p, p.x()); },
      [&](int i) { rigid_pose3d p; chk(rigid_pose3d_from_xyz_yaw_pitch_roll(pts[i].x, pts[i].y, pts[i].z, xi[i][3], xi[i][4], xi[i][5], &p)); return p.rot[0]; });
  add("getYawPitchRoll (from R) / rigid_pose3d_get_yaw_pitch_roll",
      [&](int i) { double a[3]; mp[i].getYawPitchRoll(a[0], a[1], a[2]); return kept(a, a[0]); },
      [&](int i) { double y, p, r; chk(rigid_pose3d_get_yaw_pitch_roll(&rpm[i], &y, &p, &r)); return y; });
  add("Lie::SO<3>::exp / rigid_so3_exp",
      [&](int i) { mrpt::math::CVectorFixedDouble<3> w; w[0] = xi[i][3]; w[1] = xi[i][4]; w[2] = xi[i][5]; auto r = SO3::exp(w); return kept(r, r(0, 0)); },
      [&](int i) { double r[9]; chk(rigid_so3_exp(&xi[i][3], r)); return r[0]; });
  add("Lie::SO<3>::log / rigid_so3_log", [&](int i) { return SO3::log(mp[i].getRotationMatrix())[0]; },
      [&](int i) { double w[3]; chk(rigid_so3_log(rp[i].rot, w)); return w[0]; });
  add("CPose3D::distanceTo / rigid_pose3d_distance_to", [&](int i) { return mp[i].distanceTo(mp[n(i)]); },
      [&](int i) { double d; chk(rigid_pose3d_distance_to(&rp[i], &rp[n(i)], &d)); return d; });
  add("CPose3D::distanceEuclidean6D / rigid_pose3d_distance_euclidean_6d",
      [&](int i) { return mp[i].distanceEuclidean6D(mp[n(i)]); },
      [&](int i) { double d; chk(rigid_pose3d_distance_euclidean_6d(&rp[i], &rp[n(i)], &d)); return d; });
  add("Lie::SO<3>::vee_RmRt / rigid_so3_vee_rmrt", [&](int i) { return SO3::vee_RmRt(mp[i].getRotationMatrix())[0]; },
      [&](int i) { double v[3]; chk(rigid_so3_vee_rmrt(rp[i].rot, v)); return v[0]; });
  add("CPose3D::sqrDistanceTo / rigid_pose3d_sqr_distance_to", [&](int i) { return mp[i].sqrDistanceTo(mp[n(i)]); },
      [&](int i) { double d; chk(rigid_pose3d_sqr_distance_to(&rp[i], &rp[n(i)], &d)); return d; });
  add("CPose3D::distance3DTo / rigid_pose3d_distance3d_to",
      [&](int i) { return mp[i].distance3DTo(pts[i].x, pts[i].y, pts[i].z); },
      [&](int i) { double d; chk(rigid_pose3d_distance3d_to(&rp[i], pts[i].x, pts[i].y, pts[i].z, &d)); return d; });
  add("CPose3DQuat::distanceTo / rigid_pose3d_quat_distance_to", [&](int i) { return mq[i].distanceTo(mq[n(i)]); },
      [&](int i) { double d; chk(rigid_pose3d_quat_distance_to(&rq[i], &rq[n(i)], &d)); return d; });
  add("CPose3D == / rigid_pose3d_equal", [&](int i) { return double(mp[i] == mp[n(i) & ~1]); },
      [&](int i) { int32_t e; chk(rigid_pose3d_equal(&rp[i], &rp[n(i) & ~1], 0, 1e-6, &e)); return double(e); });
  add("CPose3DQuat == / rigid_pose3d_quat_equal", [&](int i) { return double(mq[i] == mq[n(i) & ~1]); },
      [&](int i) { int32_t e; chk(rigid_pose3d_quat_equal(&rq[i], &rq[n(i) & ~1], 0, &e)); return double(e); });
  add("CPose3D::getAs12Vector / rigid_pose3d_get_as_12_vector",
      [&](int i) { mrpt::math::CVectorFixedDouble<12> v; mp[i].getAs12Vector(v); return kept(v, v[3]); },
      [&](int i) { double v[12]; chk(rigid_pose3d_get_as_12_vector(&rp[i], v)); return v[3]; });
  add("CPose3DQuat::asString / rigid_pose3d_quat_as_string",
      [&](int i) { return double(mq[i].asString().size()); },
      [&](int i) { char b[RIGID_TEXT_CAPACITY]; size_t l; chk(rigid_pose3d_quat_as_string(&rq[i], RIGID_TEXT_MRPT, b, sizeof b, &l)); return double(l); },
      ITERS / 10);
  {
    std::vector<std::string> texts;
    for (int i = 0; i < RING; i++) texts.push_back(mq[i].asString());
    add("CPose3DQuat::fromString / rigid_pose3d_quat_from_string",
        [&](int i) { CPose3DQuat p; p.fromString(texts[i]); return p.x(); },
        [&](int i) { rigid_pose3d_quat p; chk(rigid_pose3d_quat_from_string(texts[i].data(), texts[i].size(), &p)); return p.x; },
        ITERS / 10);
  }
  add("mrpt::math::slerp_ypr / rigid_pose3d_slerp_ypr",
      [&](int i) { mrpt::math::TPose3D p; mrpt::math::slerp_ypr(mp[i].asTPose(), mp[n(i)].asTPose(), 0.3, p); return kept(p, p.yaw); },
      [&](int i) { rigid_pose3d p; chk(rigid_pose3d_slerp_ypr(&rp[i], &rp[n(i)], 0.3, &p)); return p.rot[0]; });
  add("8 rotations: SO_average<3> append+get_average / rigid_so3_average_*",
      [&](int i) {
        mrpt::poses::SO_average<3> a;
        for (int k = 0; k < 8; k++) a.append(mp[(i + k) & (RING - 1)].getRotationMatrix(), 1.0 + 0.1 * k);
        return a.get_average()(0, 0);
      },
      [&](int i) {
        rigid_pose3d_average a;
        std::memset(&a, 0, sizeof a);
        for (int k = 0; k < 8; k++) chk(rigid_so3_average_append(&a, rp[(i + k) & (RING - 1)].rot, 1.0 + 0.1 * k));
        double r[9];
        chk(rigid_so3_average_get(&a, r));
        return r[0];
      },
      ITERS / 10);
  add("CPose3D::getAsQuaternion dq_dr / rigid_pose3d_to_quat_jacobian (7x6)",
      [&](int i) { mrpt::math::CQuaternionDouble q; mrpt::math::CMatrixDouble43 j; mp[i].getAsQuaternion(q, j); return kept(j, kept(q, q.r() + j(0, 0))); },
      [&](int i) { double j[42]; chk(rigid_pose3d_to_quat_jacobian(&rp[i], j)); return j[21]; });
  add("CPose3D::asString / rigid_pose3d_as_string",
      [&](int i) { return double(mp[i].asString().size()); },
      [&](int i) { char b[RIGID_TEXT_CAPACITY]; size_t l; chk(rigid_pose3d_as_string(&rp[i], RIGID_TEXT_MRPT, b, sizeof b, &l)); return double(l); },
      ITERS / 10);
  {
    std::vector<std::string> texts;
    for (int i = 0; i < RING; i++) texts.push_back(mp[i].asString());
    add("CPose3D::fromString / rigid_pose3d_from_string",
        [&](int i) { CPose3D p; p.fromString(texts[i]); return kept(p, p.x()); },
        [&](int i) { rigid_pose3d p; chk(rigid_pose3d_from_string(texts[i].data(), texts[i].size(), &p)); return p.x; },
        ITERS / 10);
  }
  {
    std::vector<mrpt::math::CQuaternionDouble> mqq(RING);
    std::vector<rigid_quaternion> rqq(RING);
    for (int i = 0; i < RING; i++) {
      mp[i].getAsQuaternion(mqq[i]);
      rqq[i] = {mqq[i].r(), mqq[i].x(), mqq[i].y(), mqq[i].z()};
    }
    add("mrpt::math::slerp(CQuaternion) / rigid_quaternion_slerp",
        [&](int i) { mrpt::math::CQuaternionDouble q; mrpt::math::slerp(mqq[i], mqq[n(i)], 0.3, q); return kept(q, q.r()); },
        [&](int i) { rigid_quaternion q; chk(rigid_quaternion_slerp(&rqq[i], &rqq[n(i)], 0.3, &q)); return q.qr; });
    add("mrpt::math::slerp(TPose3D) / rigid_pose3d_slerp",
        [&](int i) { mrpt::math::TPose3D p; mrpt::math::slerp(mp[i].asTPose(), mp[n(i)].asTPose(), 0.3, p); return kept(p, p.yaw); },
        [&](int i) { rigid_pose3d p; chk(rigid_pose3d_slerp(&rp[i], &rp[n(i)], 0.3, &p)); return p.yaw; });
  }
  add("CPose3D::sphericalCoordinates / rigid_pose3d_spherical_coordinates",
      [&](int i) { double r, y, p; mp[i].sphericalCoordinates(mrpt::math::TPoint3D(pts[i].x, pts[i].y, pts[i].z), r, y, p); return r + y + p; },
      [&](int i) { double r, y, p; chk(rigid_pose3d_spherical_coordinates(&rp[i], &pts[i], &r, &y, &p)); return r + y + p; });
  add("CPose3DQuat::sphericalCoordinates + Jacobians / rigid_pose3d_quat_spherical_coordinates",
      [&](int i) {
        double r, y, p;
        mrpt::math::CMatrixFixed<double, 3, 3> a;
        mrpt::math::CMatrixFixed<double, 3, 7> b;
        mq[i].sphericalCoordinates(mrpt::math::TPoint3D(pts[i].x, pts[i].y, pts[i].z), r, y, p, &a, &b);
        return r + a(0, 0) + b(0, 0);
      },
      [&](int i) {
        double r, y, p, a[9], b[21];
        chk(rigid_pose3d_quat_spherical_coordinates(&rq[i], &pts[i], &r, &y, &p, a, b));
        return r + a[0] + b[0];
      });
  add("CPose3D::isHorizontal / rigid_pose3d_is_horizontal", [&](int i) { return double(mp[i].isHorizontal(0.1)); },
      [&](int i) { int32_t h; chk(rigid_pose3d_is_horizontal(&rp[i], 0.1, &h)); return double(h); });
#ifndef RIGID_BENCH_AB
  // The members MRPT defines in its headers, which rigid.hpp computes inline
  // from the record (the C function where the inline result would differ).
  {
    std::vector<rigid::poses::CPose3D> hp;
    std::vector<rigid::poses::CPose3DQuat> hq;
    for (int i = 0; i < RING; i++) hp.push_back(rigid::poses::CPose3D::from_c(rp[i])), hq.emplace_back(hp.back());
    add("CPose3D::distanceTo / rigid.hpp inline", [&](int i) { return mp[i].distanceTo(mp[n(i)]); },
        [&](int i) { return hp[i].distanceTo(hp[n(i)]); });
    add("CPose3D::sqrDistanceTo / rigid.hpp inline", [&](int i) { return mp[i].sqrDistanceTo(mp[n(i)]); },
        [&](int i) { return hp[i].sqrDistanceTo(hp[n(i)]); });
    add("CPose3D::distance3DTo / rigid.hpp inline", [&](int i) { return mp[i].distance3DTo(pts[i].x, pts[i].y, pts[i].z); },
        [&](int i) { return hp[i].distance3DTo(pts[i].x, pts[i].y, pts[i].z); });
    add("CPose3DQuat::distanceTo / rigid.hpp inline", [&](int i) { return mq[i].distanceTo(mq[n(i)]); },
        [&](int i) { return hq[i].distanceTo(hq[n(i)]); });
    add("CPose3D == / rigid.hpp inline", [&](int i) { return double(mp[i] == mp[n(i) & ~1]); },
        [&](int i) { return double(hp[i] == hp[n(i) & ~1]); });
    add("CPose3DQuat == / rigid.hpp inline", [&](int i) { return double(mq[i] == mq[n(i) & ~1]); },
        [&](int i) { return double(hq[i] == hq[n(i) & ~1]); });
    add("CQuaternion::conj / rigid.hpp inline",
        [&](int i) { mrpt::math::CQuaternionDouble c; mq[i].quat().conj(c); return kept(c, c.x()); },
        [&](int i) { rigid::math::CQuaternionDouble c; hq[i].quat().conj(c); return kept(c, c.x()); });
    add("CPose3D::getAs12Vector / rigid.hpp inline",
        [&](int i) { mrpt::math::CVectorFixedDouble<12> v; mp[i].getAs12Vector(v); return kept(v, v[3]); },
        [&](int i) { rigid::math::CVectorFixedDouble<12> v; hp[i].getAs12Vector(v); return kept(v, v[3]); });
    add("CPose3D::distanceEuclidean6D / rigid.hpp inline", [&](int i) { return mp[i].distanceEuclidean6D(mp[n(i)]); },
        [&](int i) { return hp[i].distanceEuclidean6D(hp[n(i)]); });
    add("CPose3D::isHorizontal / rigid.hpp inline", [&](int i) { return double(mp[i].isHorizontal(0.1)); },
        [&](int i) { return double(hp[i].isHorizontal(0.1)); });
    add("CPose3D::yaw() / rigid.hpp inline (cached angles)", [&](int i) { return mp[i].yaw() + mp[n(i)].roll(); },
        [&](int i) { return hp[i].yaw() + hp[n(i)].roll(); });
    add("CPose3D::x() / rigid.hpp inline", [&](int i) { return mp[i].x() + mp[n(i)][1]; },
        [&](int i) { return hp[i].x() + hp[n(i)][1]; });
  }
#endif
  add("8 poses: SE_average<3> append+get_average / rigid_pose3d_average_n",
      [&](int i) {
        mrpt::poses::SE_average<3> a;
        for (int k = 0; k < 8; k++) a.append(mp[(i + k) & (RING - 1)], 1.0 + 0.1 * k);
        CPose3D p;
        a.get_average(p);
        return kept(p, p.x());
      },
      [&](int i) {
        static const double w[8] = {1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7};
        rigid_pose3d ps[8], p;
        for (int k = 0; k < 8; k++) ps[k] = rp[(i + k) & (RING - 1)];
        chk(rigid_pose3d_average_n(ps, w, 8, &p));
        return p.x;
      },
      ITERS / 10);
  // CPose3DInterpolator: 1e5 random query times in a path of 1e4 poses (ns per query).
  {
    constexpr int NP = 10000, NQ = 100000;
    mrpt::poses::CPose3DInterpolator mi;
    std::vector<rigid_stamped_pose> path;
    int64_t tick = 10000000;
    for (int k = 0; k < NP; k++) {
      tick += 1000000 + int64_t(rng.next() % 1000000);
      const auto& v = mp[k & (RING - 1)];
      mi.insert(mrpt::Clock::time_point(mrpt::Clock::duration(tick)), v.asTPose());
      path.push_back({double(tick) / 1e7, v.x(), v.y(), v.z(), v.yaw(), v.pitch(), v.roll()});
    }
    std::vector<int64_t> qt(NQ);
    std::vector<double> qd(NQ);
    for (int k = 0; k < NQ; k++) {
      qt[k] = 10000000 + int64_t(rng.next() % uint64_t(tick - 10000000));
      qd[k] = double(qt[k]) / 1e7;
    }
    std::vector<rigid_pose3d> out(NQ);
    std::vector<int32_t> valid(NQ);
    for (int method : {mrpt::poses::imLinearSlerp, mrpt::poses::imSpline}) {
      mi.setInterpolationMethod(mrpt::poses::TInterpolatorMethod(method));
      std::string name = method == mrpt::poses::imSpline ? "imSpline" : "imLinearSlerp";
      auto mrpt_run = [&](int) {
        double a = 0;
        CPose3D p;
        bool ok;
        for (int k = 0; k < NQ; k++) {
          mi.interpolate(mrpt::Clock::time_point(mrpt::Clock::duration(qt[k])), p, ok);
          a += p.x();
        }
        return a;
      };
      add("1e5 queries, 1e4 poses: CPose3DInterpolator " + name + " / rigid_pose3d_interpolate", mrpt_run,
          [&](int) {
            double a = 0;
            rigid_pose3d p;
            int32_t ok;
            for (int k = 0; k < NQ; k++) {
              chk(rigid_pose3d_interpolate(path.data(), NP, qd[k], method, 0, &p, &ok));
              a += p.x;
            }
            return a;
          },
          2, NQ);
      add("1e5 queries, 1e4 poses: CPose3DInterpolator " + name + " / rigid_pose3d_interpolate_n", mrpt_run,
          [&](int) { chk(rigid_pose3d_interpolate_n(path.data(), NP, qd.data(), NQ, method, 0, out.data(), valid.data())); return out[7].x; },
          2, NQ);
    }
  }
  add("Lie::SE<3>::exp / rigid_se3_pseudo_exp", [&](int i) { auto p = SE3::exp(mxi[i]); return kept(p, p.x()); },
      [&](int i) { rigid_pose3d p; chk(rigid_se3_pseudo_exp(xi[i].data(), &p)); return p.x; });
  add("Lie::SE<3>::exp / rigid_se3_exp (true exp)", [&](int i) { auto p = SE3::exp(mxi[i]); return kept(p, p.x()); },
      [&](int i) { rigid_pose3d p; chk(rigid_se3_exp(xi[i].data(), &p)); return p.x; });
  add("Lie::SE<3>::log / rigid_se3_pseudo_log", [&](int i) { return SE3::log(mp[i])[3]; },
      [&](int i) { double v[6]; chk(rigid_se3_pseudo_log(&rp[i], v)); return v[3]; });
  add("Lie::SE<3>::log / rigid_se3_log (true log)", [&](int i) { return SE3::log(mp[i])[3]; },
      [&](int i) { double v[6]; chk(rigid_se3_log(&rp[i], v)); return v[3]; });
  add("Lie::SE<3>::jacob_dexpeD_de", [&](int i) { return SE3::jacob_dexpeD_de(mp[i])(0, 4); },
      [&](int i) { double j[72]; chk(rigid_se3_jacob_dexped_de(&rp[i], j)); return j[4]; });
  add("Lie::SE<3>::jacob_dAB_dA", [&](int i) { return SE3::jacob_dAB_dA(mp[i], mp[n(i)])(0, 0); },
      [&](int i) { double j[144]; chk(rigid_se3_jacob_dab_da(&rp[i], &rp[n(i)], j)); return j[0]; });

  // The rest of the exports with an MRPT counterpart.
  using mrpt::math::CMatrixDouble33;
  using mrpt::math::CMatrixDouble44;
  using mrpt::math::CQuaternionDouble;
  std::vector<CMatrixDouble33> mR;
  std::vector<CMatrixDouble44> mH;
  std::vector<std::array<double, 16>> rH;
  std::vector<CQuaternionDouble> mqq;
  std::vector<rigid_quaternion> rqq;
  for (int i = 0; i < RING; i++) {
    mR.push_back(mp[i].getRotationMatrix());
    mH.push_back(mp[i].getHomogeneousMatrixVal<CMatrixDouble44>());
    std::array<double, 16> h;
    to_array(mH.back(), h.data());
    rH.push_back(h);
    mqq.push_back(mq[i].quat());
    rqq.push_back({rq[i].qr, rq[i].qx, rq[i].qy, rq[i].qz});
  }
  add("CPose3D(R, t) / rigid_pose3d_from_rotation_and_translation",
      [&](int i) { CPose3D p(mR[i], mrpt::math::CVectorFixedDouble<3>({pts[i].x, pts[i].y, pts[i].z})); return kept(p, p.x()); },
      [&](int i) { rigid_pose3d p; chk(rigid_pose3d_from_rotation_and_translation(rp[i].rot, &pts[i].x, &p)); return p.x; });
  add("CPose3D(CMatrixDouble44) / rigid_pose3d_from_homogeneous_matrix", [&](int i) { CPose3D p(mH[i]); return kept(p, p.x()); },
      [&](int i) { rigid_pose3d p; chk(rigid_pose3d_from_homogeneous_matrix(rH[i].data(), &p)); return p.x; });
  add("CPose3D(q, x, y, z) / rigid_pose3d_from_quaternion_and_translation",
      [&](int i) { CPose3D p(mqq[i], pts[i].x, pts[i].y, pts[i].z); return kept(p, p.x()); },
      [&](int i) { rigid_pose3d p; chk(rigid_pose3d_from_quaternion_and_translation(&rqq[i], pts[i].x, pts[i].y, pts[i].z, &p)); return p.x; });
  add("CPose3D::getAsQuaternion", [&](int i) { CQuaternionDouble q; mp[i].getAsQuaternion(q); return kept(q, q.r()); },
      [&](int i) { rigid_quaternion q; chk(rigid_pose3d_get_as_quaternion(&rp[i], &q, nullptr)); return q.qr; });
  add("CPose3D::getAsQuaternion + dq_dr",
      [&](int i) { CQuaternionDouble q; mrpt::math::CMatrixDouble43 j; mp[i].getAsQuaternion(q, j); return kept(j, kept(q, q.r() + j(0, 0))); },
      [&](int i) { rigid_quaternion q; double j[12]; chk(rigid_pose3d_get_as_quaternion(&rp[i], &q, j)); return q.qr + j[0]; });
  add("CPose3D::getHomogeneousMatrix", [&](int i) { CMatrixDouble44 m; mp[i].getHomogeneousMatrix(m); return kept(m, m(0, 3)); },
      [&](int i) { double m[16]; chk(rigid_pose3d_get_homogeneous_matrix(&rp[i], m)); return m[3]; });
  add("CPose3D::getInverseHomogeneousMatrix", [&](int i) { CMatrixDouble44 m; mp[i].getInverseHomogeneousMatrix(m); return kept(m, m(0, 3)); },
      [&](int i) { double m[16]; chk(rigid_pose3d_get_inverse_homogeneous_matrix(&rp[i], m)); return m[3]; });
  add("CPose3D::rotateVector", [&](int i) { auto v = mp[i].rotateVector({pts[i].x, pts[i].y, pts[i].z}); return kept(v, v.x); },
      [&](int i) { rigid_point3d v; chk(rigid_pose3d_rotate_vector(&rp[i], &pts[i], &v)); return v.x; });
  add("CPose3D::inverseRotateVector", [&](int i) { auto v = mp[i].inverseRotateVector({pts[i].x, pts[i].y, pts[i].z}); return kept(v, v.x); },
      [&](int i) { rigid_point3d v; chk(rigid_pose3d_inverse_rotate_vector(&rp[i], &pts[i], &v)); return v.x; });
  add("CPose3D::inverseComposePoint + 3 Jacobians",
      [&](int i) {
        double x, y, z;
        CMatrixDouble33 a;
        mrpt::math::CMatrixDouble36 b, c;
        mp[i].inverseComposePoint(pts[i].x, pts[i].y, pts[i].z, x, y, z, a, b, c);
        return x + b(0, 3);
      },
      [&](int i) {
        rigid_point3d g;
        double a[9], b[18], c[18];
        chk(rigid_pose3d_inverse_compose_point(&rp[i], &pts[i], &g, a, b, c));
        return g.x + b[3];
      });
  add("CPose3DQuat a-b / rigid_pose3d_quat_inverse_compose_from", [&](int i) { CPose3DQuat c = mq[i] - mq[n(i)]; return kept(c, c.x()); },
      [&](int i) { rigid_pose3d_quat c; chk(rigid_pose3d_quat_inverse_compose_from(&rq[i], &rq[n(i)], &c)); return c.x; });
  add("CPose3DQuat::inverse / rigid_pose3d_quat_inverse", [&](int i) { CPose3DQuat c = mq[i]; c.inverse(); return kept(c, c.x()); },
      [&](int i) { rigid_pose3d_quat c; chk(rigid_pose3d_quat_inverse(&rq[i], &c)); return c.x; });
  add("CPose3DQuat::composePoint + 2 Jacobians",
      [&](int i) {
        double x, y, z;
        mrpt::math::CMatrixFixed<double, 3, 3> a;
        mrpt::math::CMatrixFixed<double, 3, 7> b;
        mq[i].composePoint(pts[i].x, pts[i].y, pts[i].z, x, y, z, &a, &b);
        return x + b(0, 3);
      },
      [&](int i) {
        rigid_point3d g;
        double a[9], b[21];
        chk(rigid_pose3d_quat_compose_point(&rq[i], &pts[i], &g, a, b));
        return g.x + b[3];
      });
  add("CPose3DQuat(x, y, z, q) / rigid_pose3d_quat_from_xyz_quaternion",
      [&](int i) { CPose3DQuat q(pts[i].x, pts[i].y, pts[i].z, mqq[i]); return kept(q, q.x()); },
      [&](int i) { rigid_pose3d_quat q; chk(rigid_pose3d_quat_from_xyz_quaternion(pts[i].x, pts[i].y, pts[i].z, &rqq[i], &q)); return q.qr; });
  add("CPose3DQuat(CMatrixDouble44) / rigid_pose3d_quat_from_homogeneous_matrix", [&](int i) { CPose3DQuat q(mH[i]); return kept(q, q.x()); },
      [&](int i) { rigid_pose3d_quat q; chk(rigid_pose3d_quat_from_homogeneous_matrix(rH[i].data(), &q)); return q.qr; });
  add("CPose3DQuat::getHomogeneousMatrix", [&](int i) { CMatrixDouble44 m; mq[i].getHomogeneousMatrix(m); return kept(m, m(0, 3)); },
      [&](int i) { double m[16]; chk(rigid_pose3d_quat_get_homogeneous_matrix(&rq[i], m)); return m[3]; });
  add("CQuaternion::rotatePoint",
      [&](int i) { double g[3]; mqq[i].rotatePoint(pts[i].x, pts[i].y, pts[i].z, g[0], g[1], g[2]); return kept(g, g[0]); },
      [&](int i) { rigid_point3d g; chk(rigid_quaternion_rotate_point(&rqq[i], &pts[i], &g)); return g.x; });
  add("CQuaternion::inverseRotatePoint",
      [&](int i) { double g[3]; mqq[i].inverseRotatePoint(pts[i].x, pts[i].y, pts[i].z, g[0], g[1], g[2]); return kept(g, g[0]); },
      [&](int i) { rigid_point3d g; chk(rigid_quaternion_inverse_rotate_point(&rqq[i], &pts[i], &g)); return g.x; });
  add("CQuaternion::rotationMatrix", [&](int i) { CMatrixDouble33 m; mqq[i].rotationMatrix(m); return kept(m, m(0, 1)); },
      [&](int i) { double m[9]; chk(rigid_quaternion_rotation_matrix(&rqq[i], m)); return m[1]; });
  add("CQuaternion::crossProduct", [&](int i) { CQuaternionDouble c; c.crossProduct(mqq[i], mqq[n(i)]); return kept(c, c.r()); },
      [&](int i) { rigid_quaternion c; chk(rigid_quaternion_cross_product(&rqq[i], &rqq[n(i)], &c)); return c.qr; });
  add("CQuaternion::normalize", [&](int i) { CQuaternionDouble c = mqq[i]; c.normalize(); return kept(c, c.r()); },
      [&](int i) { rigid_quaternion c; chk(rigid_quaternion_normalize(&rqq[i], &c)); return c.qr; });
  add("CQuaternion::conj", [&](int i) { CQuaternionDouble c; mqq[i].conj(c); return kept(c, c.x()); },
      [&](int i) { rigid_quaternion c; chk(rigid_quaternion_conj(&rqq[i], &c)); return c.qx; });
  add("CQuaternion::normalizationJacobian",
      [&](int i) { mrpt::math::CMatrixDouble44 j; mqq[i].normalizationJacobian(j); return kept(j, j(0, 1)); },
      [&](int i) { double j[16]; chk(rigid_quaternion_normalization_jacobian(&rqq[i], j)); return j[1]; });
  add("CQuaternion::rpy_and_jacobian",
      [&](int i) { double a[3]; mrpt::math::CMatrixDouble34 j; mqq[i].rpy_and_jacobian(a[0], a[1], a[2], &j, false); return kept(a, kept(j, a[2] + j(0, 0))); },
      [&](int i) { double r, p, y, j[12]; chk(rigid_quaternion_rpy_and_jacobian(&rqq[i], &r, &p, &y, j)); return y + j[0]; });
  add("CQuaternion::ln", [&](int i) { mrpt::math::CVectorFixedDouble<3> w; mqq[i].ln(w); return kept(w, w[0]); },
      [&](int i) { double w[3]; chk(rigid_quaternion_ln(&rqq[i], w)); return w[0]; });
  add("CQuaternion::exp",
      [&](int i) { mrpt::math::CVectorFixedDouble<3> w; w[0] = xi[i][3]; w[1] = xi[i][4]; w[2] = xi[i][5]; auto q = CQuaternionDouble::exp(w); return kept(q, q.r()); },
      [&](int i) { rigid_quaternion q; chk(rigid_quaternion_exp(&xi[i][3], &q)); return q.qr; });
  add("Lie::SO<3>::jacob_dlogv_dv", [&](int i) { return SO3::jacob_dlogv_dv(mR[i])(0, 0); },
      [&](int i) { double j[27]; chk(rigid_so3_jacob_dlogv_dv(rp[i].rot, j)); return j[0]; });
  add("Lie::SO<3>::jacob_dexpe_de (MRPT: at 0 only; rigid: at ω)",
      [&](int i) { mrpt::math::CVectorFixedDouble<3> w; w[0] = xi[i][3]; w[1] = xi[i][4]; w[2] = xi[i][5]; return SO3::jacob_dexpe_de(w)(1, 0); },
      [&](int i) { double j[27]; chk(rigid_so3_jacob_dexpe_de(&xi[i][3], j)); return j[3]; });
  // The same operation: MRPT's value at any ω is rigid's at ω = 0.
  add("Lie::SO<3>::jacob_dexpe_de (both at 0: the same operation)",
      [&](int i) { mrpt::math::CVectorFixedDouble<3> w; w[0] = xi[i][3]; w[1] = xi[i][4]; w[2] = xi[i][5]; return SO3::jacob_dexpe_de(w)(1, 0); },
      [&](int) { const double zero[3] = {0.0, 0.0, 0.0}; double j[27]; chk(rigid_so3_jacob_dexpe_de(zero, j)); return j[3]; });
  add("Lie::SE<3>::jacob_dDexpe_de", [&](int i) { return SE3::jacob_dDexpe_de(mp[i])(0, 4); },
      [&](int i) { double j[72]; chk(rigid_se3_jacob_ddexpe_de(&rp[i], j)); return j[4]; });
  add("Lie::SE<3>::jacob_dAexpeD_de", [&](int i) { return SE3::jacob_dAexpeD_de(mp[i], mp[n(i)])(0, 4); },
      [&](int i) { double j[72]; chk(rigid_se3_jacob_daexped_de(&rp[i], &rp[n(i)], j)); return j[4]; });
  add("Lie::SE<3>::jacob_dAB_dB", [&](int i) { return SE3::jacob_dAB_dB(mp[i], mp[n(i)])(0, 0); },
      [&](int i) { double j[144]; chk(rigid_se3_jacob_dab_db(&rp[i], &rp[n(i)], j)); return j[0]; });
  add("Lie::SE<3>::jacob_dlogv_dv", [&](int i) { return SE3::jacob_dlogv_dv(mp[i])(3, 0); },
      [&](int i) { double j[72]; chk(rigid_se3_jacob_dlogv_dv(&rp[i], j)); return j[36]; });
  add("Lie::SE<3>::jacob_dDinvP1invP2_de1e2",
      [&](int i) {
        mrpt::math::CMatrixDouble66 a, b;
        SE3::jacob_dDinvP1invP2_de1e2(mp[i], mp[n(i)], mp[n(n(i))], a, b);
        return a(0, 0) + b(0, 0);
      },
      [&](int i) {
        double a[36], b[36];
        chk(rigid_se3_jacob_ddinvp1invp2_de1e2(&rp[i], &rp[n(i)], &rp[n(n(i))], a, b));
        return a[0] + b[0];
      },
      ITERS / 5);
  // The pairwise batches, 256 per call (ns per pair): MRPT in a loop.
  {
    std::vector<CPose3D> mout(RING);
    std::vector<CPose3DQuat> mqout(RING);
    std::vector<rigid_pose3d> rout(RING), rshift(RING);
    std::vector<rigid_pose3d_quat> rqout(RING), rqshift(RING);
    for (int i = 0; i < RING; i++) {
      rshift[i] = rp[n(i)];
      rqshift[i] = rq[n(i)];
    }
    add("256 pairs: CPose3D a+b loop / rigid_pose3d_compose_from_n",
        [&](int) { for (int k = 0; k < RING; k++) mout[k].composeFrom(mp[k], mp[n(k)]); return mout[7].x(); },
        [&](int) { chk(rigid_pose3d_compose_from_n(rp.data(), rshift.data(), rout.data(), RING)); return rout[7].x; },
        ITERS / RING, RING);
    add("256 pairs: CPose3DQuat a+b loop / rigid_pose3d_quat_compose_from_n",
        [&](int) { for (int k = 0; k < RING; k++) mqout[k] = mq[k] + mq[n(k)]; return mqout[7].x(); },
        [&](int) { chk(rigid_pose3d_quat_compose_from_n(rq.data(), rqshift.data(), rqout.data(), RING)); return rqout[7].x; },
        ITERS / RING, RING);
    std::vector<double> xflat(6 * RING), lout(6 * RING);
    for (int k = 0; k < RING; k++)
      for (int c = 0; c < 6; c++) xflat[6 * k + c] = xi[k][c];
    add("256 tangents: SE<3>::exp loop / rigid_se3_exp_n (true exp)",
        [&](int) { for (int k = 0; k < RING; k++) mout[k] = SE3::exp(mxi[k]); return mout[7].x(); },
        [&](int) { chk(rigid_se3_exp_n(xflat.data(), rout.data(), RING)); return rout[7].x; }, ITERS / RING, RING);
    add("256 poses: SE<3>::log loop / rigid_se3_log_n (true log)",
        [&](int) { double a = 0; for (int k = 0; k < RING; k++) a += SE3::log(mp[k])[3]; return a; },
        [&](int) { chk(rigid_se3_log_n(rp.data(), lout.data(), RING)); return lout[3]; }, ITERS / RING, RING);
  }

  // Gaussian poses: the same means with a fixed SPD covariance.
  {
    std::vector<mrpt::poses::CPose3DPDFGaussian> mg;
    std::vector<mrpt::poses::CPose3DQuatPDFGaussian> mgq;
    std::vector<rigid_pose3d_pdf_gaussian> rg;
    std::vector<rigid_pose3d_quat_pdf_gaussian> rgq;
    mrpt::math::CMatrixDouble66 C;
    const double sd[6] = {0.1, 0.2, 0.3, 0.01, 0.02, 0.03};
    for (int r = 0; r < 6; r++)
      for (int c = 0; c < 6; c++) C(r, c) = r == c ? sd[r] * sd[r] : 0;
    C(0, 1) = C(1, 0) = 0.005;
    C(3, 5) = C(5, 3) = 1e-4;
    for (int i = 0; i < RING; i++) {
      mg.emplace_back(mp[i], C);
      mgq.emplace_back(mg.back());
      rigid_pose3d_pdf_gaussian g;
      g.mean = rp[i];
      to_array(C, g.cov);
      rg.push_back(g);
      rigid_pose3d_quat_pdf_gaussian q;
      if (rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian(&g, RIGID_CONVERSION_LINEAR, nullptr, &q)) return 1;
      rgq.push_back(q);
    }
    add("CPose3DPDFGaussian a+b / rigid_pose3d_pdf_gaussian_compose",
        [&](int i) { auto c = mg[i] + mg[n(i)]; return c.cov(0, 0); },
        [&](int i) { rigid_pose3d_pdf_gaussian c; chk(rigid_pose3d_pdf_gaussian_compose(&rg[i], &rg[n(i)], &c)); return c.cov[0]; });
    add("CPose3DPDFGaussian += CPose3D / rigid_pose3d_pdf_gaussian_compose_pose",
        [&](int i) { auto c = mg[i]; c += mp[n(i)]; return c.cov(0, 0); },
        [&](int i) { rigid_pose3d_pdf_gaussian c; chk(rigid_pose3d_pdf_gaussian_compose_pose(&rg[i], &rp[n(i)], &c)); return c.cov[0]; });
    add("CPose3DPDFGaussian unary - / rigid_pose3d_pdf_gaussian_inverse",
        [&](int i) { auto c = -mg[i]; return c.cov(0, 0); },
        [&](int i) { rigid_pose3d_pdf_gaussian c; chk(rigid_pose3d_pdf_gaussian_inverse(&rg[i], &c)); return c.cov[0]; });
    add("CPose3DQuatPDFGaussian(CPose3DPDFGaussian) / rigid_..._from_pose3d_pdf_gaussian",
        [&](int i) { mrpt::poses::CPose3DQuatPDFGaussian q(mg[i]); return q.cov(0, 0); },
        [&](int i) { rigid_pose3d_quat_pdf_gaussian q; chk(rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian(&rg[i], RIGID_CONVERSION_LINEAR, nullptr, &q)); return q.cov[0]; });
    add("CPose3DQuatPDFGaussian a+b / rigid_pose3d_quat_pdf_gaussian_compose",
        [&](int i) { auto c = mgq[i] + mgq[n(i)]; return c.cov(0, 0); },
        [&](int i) { rigid_pose3d_quat_pdf_gaussian c; chk(rigid_pose3d_quat_pdf_gaussian_compose(&rgq[i], &rgq[n(i)], &c)); return c.cov[0]; });
    constexpr int PDF_ITERS = ITERS / 20;
    add("CPose3DPDFGaussian a-b / rigid_pose3d_pdf_gaussian_inverse_compose",
        [&](int i) { auto c = mg[i] - mg[n(i)]; return c.cov(0, 0); },
        [&](int i) { rigid_pose3d_pdf_gaussian c; chk(rigid_pose3d_pdf_gaussian_inverse_compose(&rg[i], &rg[n(i)], &c)); return c.cov[0]; },
        PDF_ITERS);
    add("CPose3DPDFGaussian::changeCoordinatesReference",
        [&](int i) { auto c = mg[i]; c.changeCoordinatesReference(mp[n(i)]); return c.cov(0, 0); },
        [&](int i) { rigid_pose3d_pdf_gaussian c; chk(rigid_pose3d_pdf_gaussian_change_coordinates_reference(&rg[i], &rp[n(i)], &c)); return c.cov[0]; },
        PDF_ITERS);
    add("CPose3DPDFGaussian::mahalanobisDistanceTo", [&](int i) { return mg[i].mahalanobisDistanceTo(mg[n(i)]); },
        [&](int i) { double d; chk(rigid_pose3d_pdf_gaussian_mahalanobis_distance_to(&rg[i], &rg[n(i)], &d)); return d; }, PDF_ITERS);
    add("CPose3DPDF::jacobiansPoseComposition (6x6 pair)",
        [&](int i) { mrpt::math::CMatrixDouble66 a, b; mrpt::poses::CPose3DPDF::jacobiansPoseComposition(mp[i], mp[n(i)], a, b); return a(3, 3); },
        [&](int i) { double a[36], b[36]; chk(rigid_pose3d_pdf_jacobians_pose_composition(&rp[i], &rp[n(i)], a, b)); return a[21]; },
        PDF_ITERS);
    add("CPose3DPDFGaussian(CPose3DQuatPDFGaussian) / rigid_..._from_pose3d_quat_pdf_gaussian",
        [&](int i) { mrpt::poses::CPose3DPDFGaussian g(mgq[i]); return g.cov(0, 0); },
        [&](int i) { rigid_pose3d_pdf_gaussian g; chk(rigid_pose3d_pdf_gaussian_from_pose3d_quat_pdf_gaussian(&rgq[i], RIGID_CONVERSION_LINEAR, nullptr, &g)); return g.cov[0]; },
        PDF_ITERS);
    add("CPose3DQuatPDF::jacobiansPoseComposition (7x7 pair)",
        [&](int i) { mrpt::math::CMatrixDouble77 a, b; mrpt::poses::CPose3DQuatPDF::jacobiansPoseComposition(mq[i], mq[n(i)], a, b); return a(3, 3); },
        [&](int i) { double a[49], b[49]; chk(rigid_pose3d_quat_pdf_jacobians_pose_composition(&rq[i], &rq[n(i)], a, b, nullptr)); return a[24]; },
        PDF_ITERS);
    add("CPose3DQuatPDFGaussian += CPose3DQuat / rigid_pose3d_quat_pdf_gaussian_compose_pose",
        [&](int i) { auto c = mgq[i]; c += mq[n(i)]; return c.cov(0, 0); },
        [&](int i) { rigid_pose3d_quat_pdf_gaussian c; chk(rigid_pose3d_quat_pdf_gaussian_compose_pose(&rgq[i], &rq[n(i)], &c)); return c.cov[0]; },
        PDF_ITERS);
    add("CPose3DQuatPDFGaussian::changeCoordinatesReference",
        [&](int i) { auto c = mgq[i]; c.changeCoordinatesReference(mq[n(i)]); return c.cov(0, 0); },
        [&](int i) { rigid_pose3d_quat_pdf_gaussian c; chk(rigid_pose3d_quat_pdf_gaussian_change_coordinates_reference(&rgq[i], &rq[n(i)], &c)); return c.cov[0]; },
        PDF_ITERS);
    add("CPose3DQuatPDFGaussian unary - / rigid_pose3d_quat_pdf_gaussian_inverse",
        [&](int i) { auto c = -mgq[i]; return c.cov(0, 0); },
        [&](int i) { rigid_pose3d_quat_pdf_gaussian c; chk(rigid_pose3d_quat_pdf_gaussian_inverse(&rgq[i], &c)); return c.cov[0]; },
        PDF_ITERS);
    add("CPose3DQuatPDFGaussian a-b / rigid_pose3d_quat_pdf_gaussian_inverse_compose",
        [&](int i) { auto c = mgq[i] - mgq[n(i)]; return c.cov(0, 0); },
        [&](int i) { rigid_pose3d_quat_pdf_gaussian c; chk(rigid_pose3d_quat_pdf_gaussian_inverse_compose(&rgq[i], &rgq[n(i)], &c)); return c.cov[0]; },
        PDF_ITERS);
#ifndef RIGID_BENCH_AB
    add("CPose3DPDFGaussian::getCovarianceEntropy / rigid_pose3d_pdf_gaussian_get_covariance_entropy",
        [&](int i) { return mg[i].getCovarianceEntropy(); },
        [&](int i) { double e; chk(rigid_pose3d_pdf_gaussian_get_covariance_entropy(&rg[i], &e)); return e; }, PDF_ITERS);
    {
      // evaluatePDF needs a full-rank 7x7: the converted covariance + 1e-4·I.
      std::vector<mrpt::poses::CPose3DQuatPDFGaussian> m7(mgq);
      std::vector<rigid_pose3d_quat_pdf_gaussian> r7(rgq);
      for (int i = 0; i < RING; i++)
        for (int k = 0; k < 7; k++) m7[i].cov(k, k) += 1e-4, r7[i].cov[8 * k] += 1e-4;
      add("CPose3DQuatPDFGaussian::evaluatePDF (7D) / rigid_pose3d_quat_pdf_gaussian_evaluate_pdf",
          [&](int i) { return m7[i].evaluatePDF(mq[n(i)]); },
          [&](int i) { double v; chk(rigid_pose3d_quat_pdf_gaussian_evaluate_pdf(&r7[i], &rq[n(i)], 0, &v)); return v; },
          PDF_ITERS);
      add("CPose3DQuatPDFGaussian::getCovarianceEntropy / rigid_pose3d_quat_pdf_gaussian_get_covariance_entropy",
          [&](int i) { return m7[i].getCovarianceEntropy(); },
          [&](int i) { double e; chk(rigid_pose3d_quat_pdf_gaussian_get_covariance_entropy(&r7[i], &e)); return e; },
          PDF_ITERS);
    }
#endif
    add("CPose3DQuatPDFGaussian::inverseJacobian", [&](int i) { return mgq[i].inverseJacobian()(0, 3); },
        [&](int i) { double j[49]; chk(rigid_pose3d_quat_pdf_inverse_jacobian(&rq[i], j)); return j[3]; }, PDF_ITERS);
    {
      std::vector<mrpt::poses::CPose3DQuatPDFGaussian> msum;
      std::vector<rigid_pose3d_quat_pdf_gaussian> rsum;
      for (int i = 0; i < RING; i++) {
        msum.push_back(mgq[i] + mgq[n(i)]);
        rigid_pose3d_quat_pdf_gaussian c;
        if (rigid_pose3d_quat_pdf_gaussian_compose(&rgq[i], &rgq[n(i)], &c)) return 1;
        rsum.push_back(c);
      }
      add("CPose3DQuatPDFGaussian::inverseCompositionCrossCorrelation",
          [&](int i) { return mgq[i].inverseCompositionCrossCorrelation(msum[i]).cov(0, 0); },
          [&](int i) { rigid_pose3d_quat_pdf_gaussian c; chk(rigid_pose3d_quat_pdf_gaussian_inverse_composition_cross_correlation(&rgq[i], &rsum[i], &c)); return c.cov[0]; },
          PDF_ITERS);
    }
    std::vector<mrpt::poses::CPose3DPDFGaussianInf> mi;
    std::vector<rigid_pose3d_pdf_gaussian_inf> ri;
    for (int i = 0; i < RING; i++) {
      mi.emplace_back();
      mi.back().copyFrom(mg[i]);
      rigid_pose3d_pdf_gaussian_inf g;
      if (rigid_pose3d_pdf_gaussian_inf_from_pose3d_pdf_gaussian(&rg[i], &g)) return 1;
      ri.push_back(g);
    }
    add("CPose3DPDFGaussianInf::copyFrom(CPose3DPDFGaussian) / rigid_..._inf_from_pose3d_pdf_gaussian",
        [&](int i) { mrpt::poses::CPose3DPDFGaussianInf g; g.copyFrom(mg[i]); return g.cov_inv(0, 0); },
        [&](int i) { rigid_pose3d_pdf_gaussian_inf g; chk(rigid_pose3d_pdf_gaussian_inf_from_pose3d_pdf_gaussian(&rg[i], &g)); return g.cov_inv[0]; },
        PDF_ITERS);
    add("CPose3DPDFGaussianInf += Inf / rigid_pose3d_pdf_gaussian_inf_compose",
        [&](int i) { auto c = mi[i]; c += mi[n(i)]; return c.cov_inv(0, 0); },
        [&](int i) { rigid_pose3d_pdf_gaussian_inf c; chk(rigid_pose3d_pdf_gaussian_inf_compose(&ri[i], &ri[n(i)], &c)); return c.cov_inv[0]; },
        PDF_ITERS);
    add("CPose3DPDFGaussianInf += CPose3D (MRPT: wrong formula)",
        [&](int i) { auto c = mi[i]; c += mp[n(i)]; return c.cov_inv(0, 0); },
        [&](int i) { rigid_pose3d_pdf_gaussian_inf c; chk(rigid_pose3d_pdf_gaussian_inf_compose_pose(&ri[i], &rp[n(i)], &c)); return c.cov_inv[0]; },
        PDF_ITERS);
    add("CPose3DPDFGaussianInf::inverse (MRPT: NaN)",
        [&](int i) { mrpt::poses::CPose3DPDFGaussianInf c; mi[i].inverse(c); return c.cov_inv(0, 0); },
        [&](int i) { rigid_pose3d_pdf_gaussian_inf c; chk(rigid_pose3d_pdf_gaussian_inf_inverse(&ri[i], &c)); return c.cov_inv[0]; },
        PDF_ITERS);
    add("CPose3DQuatPDFGaussianInf::copyFrom (rigid: pseudo-inverse of the rank-6 7x7)",
        [&](int i) { mrpt::poses::CPose3DQuatPDFGaussianInf g; g.copyFrom(mgq[i]); return g.cov_inv(0, 0); },
        [&](int i) { rigid_pose3d_quat_pdf_gaussian_inf g; chk(rigid_pose3d_quat_pdf_gaussian_inf_from_pose3d_quat_pdf_gaussian(&rgq[i], &g)); return g.cov_inv[0]; },
        PDF_ITERS);
  }

  // Batches: 1e6 points, ns per point; memcpy of the same input and output bytes
  // is the physical limit.
  if (wanted("1e6 points") && count_calls == 0) {
    const size_t N = 1000000;
    std::vector<double> in(3 * N), out(3 * N), in4(4 * N), out4(4 * N), sx(N), sy(N), sz(N), ox(N), oy(N), oz(N);
    for (size_t k = 0; k < 3 * N; k++) in[k] = rng.uniform(-10, 10);
    for (size_t k = 0; k < N; k++) {
      for (int c = 0; c < 3; c++) in4[4 * k + c] = in[3 * k + c];
      sx[k] = in[3 * k];
      sy[k] = in[3 * k + 1];
      sz[k] = in[3 * k + 2];
    }
    auto batch_ns = [&](const std::function<void()>& f) {
      double best = 1e300;
      for (int r = 0; r < 15; r++) {
        auto t0 = std::chrono::steady_clock::now();
        f();
        auto t1 = std::chrono::steady_clock::now();
        best = std::fmin(best, std::chrono::duration<double, std::nano>(t1 - t0).count() / N);
      }
      return best;
    };
    rigid_points aos{in.data(), in.data() + 1, in.data() + 2, 3};
    rigid_points_mut aos_out{out.data(), out.data() + 1, out.data() + 2, 3};
    auto run_aos = [&] { chk(rigid_pose3d_compose_points(&rp[0], N, &aos, &aos_out, nullptr, nullptr)); sink = out[7]; };
    rigid_points pad{in4.data(), in4.data() + 1, in4.data() + 2, 4};
    rigid_points_mut pad_out{out4.data(), out4.data() + 1, out4.data() + 2, 4};
    auto run_pad = [&] { chk(rigid_pose3d_compose_points(&rp[0], N, &pad, &pad_out, nullptr, nullptr)); sink = out4[7]; };
    rigid_points soa{sx.data(), sy.data(), sz.data(), 1};
    rigid_points_mut soa_out{ox.data(), oy.data(), oz.data(), 1};
    auto run_soa = [&] { chk(rigid_pose3d_compose_points(&rp[0], N, &soa, &soa_out, nullptr, nullptr)); sink = ox[7]; };
#ifdef RIGID_BENCH_AB
    auto ab = [&](const char* op, const std::function<void()>& f) {
      double base = 1e300, now = 1e300;
      for (int k = 0; k < 3; k++) {
        rigid_ab_select(0);
        base = std::fmin(base, batch_ns(f));
        rigid_ab_select(1);
        now = std::fmin(now, batch_ns(f));
      }
      rows.push_back({op, base, now});
    };
    ab("1e6 points: compose_points AoS (per point)", run_aos);
    ab("1e6 points: compose_points stride 4", run_pad);
    ab("1e6 points: compose_points SoA", run_soa);
#else
    double mrpt_loop = batch_ns([&] {
      for (size_t k = 0; k < N; k++) mp[0].composePoint(in[3 * k], in[3 * k + 1], in[3 * k + 2], out[3 * k], out[3 * k + 1], out[3 * k + 2]);
      sink = out[7];
    });
    double memcpy_ns = batch_ns([&] { std::memcpy(out.data(), in.data(), 3 * N * sizeof(double)); sink = out[5]; });
    double aos_ns = batch_ns(run_aos), pad_ns = batch_ns(run_pad), soa_ns = batch_ns(run_soa);
    rows.push_back({"1e6 points: composePoint loop / compose_points AoS (per point)", mrpt_loop, aos_ns});
    rows.push_back({"1e6 points: composePoint loop / compose_points stride 4", mrpt_loop, pad_ns});
    rows.push_back({"1e6 points: composePoint loop / compose_points SoA", mrpt_loop, soa_ns});
    rows.push_back({"1e6 points: memcpy (MRPT column) / compose_points AoS", memcpy_ns, aos_ns});
#endif
  }

#ifdef RIGID_BENCH_AB
  std::printf("%-62s | %9s | %9s | %6s\n", "operation", "base ns", "new ns", "ratio");
#else
  std::printf("%-62s | %9s | %9s | %6s\n", "operation", "MRPT ns", "rigid ns", "ratio");
#endif
  for (auto& r : rows) std::printf("%-62s | %9.2f | %9.2f | %6.3f\n", r.op.c_str(), r.mrpt, r.rigid, r.rigid / r.mrpt);
  return 0;
}

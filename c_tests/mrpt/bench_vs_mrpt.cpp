// Side-by-side timing of rigid (through its C ABI) and MRPT 2.5.8 on the same
// inputs in one run: a ring of 256 poses/points from a fixed seed, each
// operation looped 1e6 times per round, 21 alternating rounds per side, best
// round, ns per call. Not a test: run it
// with scripts/bench.sh. Prints `operation | MRPT ns | rigid ns | ratio`.
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/poses/CPose3DQuatPDFGaussian.h>
#include <mrpt/poses/Lie/SE.h>
#include <mrpt/poses/Lie/SO.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <functional>

#include "compare.hpp"

using mrpt::poses::CPose3D;
using mrpt::poses::CPose3DQuat;
using SE3 = mrpt::poses::Lie::SE<3>;
using SO3 = mrpt::poses::Lie::SO<3>;
using namespace cmp;

constexpr int RING = 256, ITERS = 1000000, ROUNDS = 21;
static volatile double sink;

// Every rigid call must succeed; the branch is predictable and costs nothing measurable.
static inline void chk(rigid_status s) {
  if (s != RIGID_STATUS_OK) std::abort();
}

static double round_ns(const std::function<double(int)>& f) {
  double acc = 0;
  auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < ITERS; i++) acc += f(i & (RING - 1));
  auto t1 = std::chrono::steady_clock::now();
  sink = acc;
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / ITERS;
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
  auto add = [&](const std::string& op, const std::function<double(int)>& m, const std::function<double(int)>& r) {
    if (!wanted(op)) return;
    double bm = 1e300, br = 1e300;
    for (int k = 0; k < ROUNDS; k++) {
      bm = std::fmin(bm, round_ns(m));
      br = std::fmin(br, round_ns(r));
    }
    rows.push_back({op, bm, br});
  };

  add("CPose3D a+b / rigid_pose3d_compose_from", [&](int i) { CPose3D c = mp[i] + mp[n(i)]; return c.x(); },
      [&](int i) { rigid_pose3d c; chk(rigid_pose3d_compose_from(&rp[i], &rp[n(i)], &c)); return c.x; });
  add("CPose3D a-b / rigid_pose3d_inverse_compose_from", [&](int i) { CPose3D c = mp[i] - mp[n(i)]; return c.x(); },
      [&](int i) { rigid_pose3d c; chk(rigid_pose3d_inverse_compose_from(&rp[i], &rp[n(i)], &c)); return c.x; });
  add("CPose3D::inverse / rigid_pose3d_inverse", [&](int i) { CPose3D c = mp[i]; c.inverse(); return c.x(); },
      [&](int i) { rigid_pose3d c; chk(rigid_pose3d_inverse(&rp[i], &c)); return c.x; });
  add("CPose3D::composePoint", [&](int i) { double x, y, z; mp[i].composePoint(pts[i].x, pts[i].y, pts[i].z, x, y, z); return x; },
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
  add("CPose3D::inverseComposePoint", [&](int i) { double x, y, z; mp[i].inverseComposePoint(pts[i].x, pts[i].y, pts[i].z, x, y, z); return x; },
      [&](int i) { rigid_point3d g; chk(rigid_pose3d_inverse_compose_point(&rp[i], &pts[i], &g, nullptr, nullptr, nullptr)); return g.x; });
  add("CPose3DQuat a+b", [&](int i) { CPose3DQuat c = mq[i] + mq[n(i)]; return c.x(); },
      [&](int i) { rigid_pose3d_quat c; chk(rigid_pose3d_quat_compose_from(&rq[i], &rq[n(i)], &c)); return c.x; });
  add("CPose3DQuat::composePoint", [&](int i) { double x, y, z; mq[i].composePoint(pts[i].x, pts[i].y, pts[i].z, x, y, z); return x; },
      [&](int i) { rigid_point3d g; chk(rigid_pose3d_quat_compose_point(&rq[i], &pts[i], &g, nullptr, nullptr)); return g.x; });
  add("CPose3DQuat::inverseComposePoint", [&](int i) { double x, y, z; mq[i].inverseComposePoint(pts[i].x, pts[i].y, pts[i].z, x, y, z); return x; },
      [&](int i) { rigid_point3d g; chk(rigid_pose3d_quat_inverse_compose_point(&rq[i], &pts[i], &g, nullptr, nullptr)); return g.x; });
  add("CPose3DQuat(CPose3D) / rigid_pose3d_quat_from_pose3d", [&](int i) { CPose3DQuat q(mp[i]); return q.x(); },
      [&](int i) { rigid_pose3d_quat q; chk(rigid_pose3d_quat_from_pose3d(&rp[i], &q)); return q.qr; });
  add("CPose3D(CPose3DQuat) / rigid_pose3d_from_pose3d_quat", [&](int i) { CPose3D p(mq[i]); return p.x(); },
      [&](int i) { rigid_pose3d p; chk(rigid_pose3d_from_pose3d_quat(&rq[i], &p)); return p.rot[0]; });
  add("setFromValues / rigid_pose3d_from_xyz_yaw_pitch_roll",
      [&](int i) { CPose3D p; p.setFromValues(pts[i].x, pts[i].y, pts[i].z, xi[i][3], xi[i][4], xi[i][5]); return p.x(); },
      [&](int i) { rigid_pose3d p; chk(rigid_pose3d_from_xyz_yaw_pitch_roll(pts[i].x, pts[i].y, pts[i].z, xi[i][3], xi[i][4], xi[i][5], &p)); return p.rot[0]; });
  add("getYawPitchRoll (from R) / rigid_pose3d_get_yaw_pitch_roll",
      [&](int i) { double y, p, r; mp[i].getYawPitchRoll(y, p, r); return y; },
      [&](int i) { double y, p, r; chk(rigid_pose3d_get_yaw_pitch_roll(&rpm[i], &y, &p, &r)); return y; });
  add("Lie::SO<3>::exp / rigid_so3_exp",
      [&](int i) { mrpt::math::CVectorFixedDouble<3> w; w[0] = xi[i][3]; w[1] = xi[i][4]; w[2] = xi[i][5]; return SO3::exp(w)(0, 0); },
      [&](int i) { double r[9]; chk(rigid_so3_exp(&xi[i][3], r)); return r[0]; });
  add("Lie::SO<3>::log / rigid_so3_log", [&](int i) { return SO3::log(mp[i].getRotationMatrix())[0]; },
      [&](int i) { double w[3]; chk(rigid_so3_log(rp[i].rot, w)); return w[0]; });
  add("Lie::SE<3>::exp / rigid_se3_pseudo_exp", [&](int i) { return SE3::exp(mxi[i]).x(); },
      [&](int i) { rigid_pose3d p; chk(rigid_se3_pseudo_exp(xi[i].data(), &p)); return p.x; });
  add("Lie::SE<3>::exp / rigid_se3_exp (true exp)", [&](int i) { return SE3::exp(mxi[i]).x(); },
      [&](int i) { rigid_pose3d p; chk(rigid_se3_exp(xi[i].data(), &p)); return p.x; });
  add("Lie::SE<3>::log / rigid_se3_pseudo_log", [&](int i) { return SE3::log(mp[i])[3]; },
      [&](int i) { double v[6]; chk(rigid_se3_pseudo_log(&rp[i], v)); return v[3]; });
  add("Lie::SE<3>::log / rigid_se3_log (true log)", [&](int i) { return SE3::log(mp[i])[3]; },
      [&](int i) { double v[6]; chk(rigid_se3_log(&rp[i], v)); return v[3]; });
  add("Lie::SE<3>::jacob_dexpeD_de", [&](int i) { return SE3::jacob_dexpeD_de(mp[i])(0, 4); },
      [&](int i) { double j[72]; chk(rigid_se3_jacob_dexped_de(&rp[i], j)); return j[4]; });
  add("Lie::SE<3>::jacob_dAB_dA", [&](int i) { return SE3::jacob_dAB_dA(mp[i], mp[n(i)])(0, 0); },
      [&](int i) { double j[144]; chk(rigid_se3_jacob_dab_da(&rp[i], &rp[n(i)], j)); return j[0]; });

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
  }

  // Batches: 1e6 points, ns per point; memcpy of the same input and output bytes
  // is the physical limit.
  if (wanted("1e6 points")) {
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
      for (int r = 0; r < 5; r++) {
        auto t0 = std::chrono::steady_clock::now();
        f();
        auto t1 = std::chrono::steady_clock::now();
        best = std::fmin(best, std::chrono::duration<double, std::nano>(t1 - t0).count() / N);
      }
      return best;
    };
    double mrpt_loop = batch_ns([&] {
      for (size_t k = 0; k < N; k++) mp[0].composePoint(in[3 * k], in[3 * k + 1], in[3 * k + 2], out[3 * k], out[3 * k + 1], out[3 * k + 2]);
      sink = out[7];
    });
    double memcpy_ns = batch_ns([&] { std::memcpy(out.data(), in.data(), 3 * N * sizeof(double)); sink = out[5]; });
    rigid_points aos{in.data(), in.data() + 1, in.data() + 2, 3};
    rigid_points_mut aos_out{out.data(), out.data() + 1, out.data() + 2, 3};
    double aos_ns = batch_ns([&] { chk(rigid_pose3d_compose_points(&rp[0], N, &aos, &aos_out, nullptr, nullptr)); sink = out[7]; });
    rigid_points pad{in4.data(), in4.data() + 1, in4.data() + 2, 4};
    rigid_points_mut pad_out{out4.data(), out4.data() + 1, out4.data() + 2, 4};
    double pad_ns = batch_ns([&] { chk(rigid_pose3d_compose_points(&rp[0], N, &pad, &pad_out, nullptr, nullptr)); sink = out4[7]; });
    rigid_points soa{sx.data(), sy.data(), sz.data(), 1};
    rigid_points_mut soa_out{ox.data(), oy.data(), oz.data(), 1};
    double soa_ns = batch_ns([&] { chk(rigid_pose3d_compose_points(&rp[0], N, &soa, &soa_out, nullptr, nullptr)); sink = ox[7]; });
    rows.push_back({"1e6 points: composePoint loop / compose_points AoS (per point)", mrpt_loop, aos_ns});
    rows.push_back({"1e6 points: composePoint loop / compose_points stride 4", mrpt_loop, pad_ns});
    rows.push_back({"1e6 points: composePoint loop / compose_points SoA", mrpt_loop, soa_ns});
    rows.push_back({"1e6 points: memcpy (MRPT column) / compose_points AoS", memcpy_ns, aos_ns});
  }

  std::printf("%-62s | %9s | %9s | %6s\n", "operation", "MRPT ns", "rigid ns", "ratio");
  for (auto& r : rows) std::printf("%-62s | %9.2f | %9.2f | %6.3f\n", r.op.c_str(), r.mrpt, r.rigid, r.rigid / r.mrpt);
  return 0;
}

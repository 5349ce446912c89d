// rigid_pose3d_pdf_gaussian_* / rigid_pose3d_quat_pdf_gaussian_* and their
// information forms against MRPT 2.5.8's CPose3DPDFGaussian,
// CPose3DQuatPDFGaussian, CPose3DPDFGaussianInf and CPose3DQuatPDFGaussianInf:
// MRPT's PDF unit-test poses (libs/poses/src/CPose3D{,Quat}PDFGaussian_unittest.cpp)
// with std 0.1 and 0.2, a golden PDF case (MRPT's output printed by a separate run), the edge list and 2,000 fixed-seed random means with
// random SPD covariances. Means and covariances must agree to 1e-10 relative
// (matrices: relative to their largest entry). Where MRPT is wrong (its q→YPR
// band near pitch ±90°, the missing sign of its 7D composition Jacobian when
// the product's qr < 0 is flipped, its information-form defects) rigid is
// checked against a finite-difference linearization of MRPT's own exact
// (matrix or quaternion) composition instead, as a named deviation.
#include <Eigen/Dense>
#include <mrpt/math/distributions.h>
#include <mrpt/math/transform_gaussian.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/poses/CPose3DPDFGaussianInf.h>
#include <mrpt/poses/CPose3DQuatPDFGaussian.h>
#include <mrpt/poses/CPose3DQuatPDFGaussianInf.h>

#include <functional>

#include "compare.hpp"

#include <algorithm>
#include <array>
#include <cstring>

using mrpt::poses::CPose3D;
using mrpt::poses::CPose3DPDF;
using mrpt::poses::CPose3DPDFGaussian;
using mrpt::poses::CPose3DPDFGaussianInf;
using mrpt::poses::CPose3DQuat;
using mrpt::poses::CPose3DQuatPDF;
using mrpt::poses::CPose3DQuatPDFGaussian;
using mrpt::poses::CPose3DQuatPDFGaussianInf;
using M66 = mrpt::math::CMatrixDouble66;
using M77 = mrpt::math::CMatrixDouble77;
using namespace cmp;

static Report rep("PDF");
constexpr double RTOL = 1e-10;  // means and covariances, relative
// Random Gaussians per operation: 2,000, or RIGID_TEST_CASES when fewer.
static const int N_PDF = std::min(2000, N_RANDOM);

static void check(rigid_status s, const char* what) { rep.ok(what, s); }

struct Case {
  Ypr6 p;
  double C[36];
};

// A random SPD covariance with standard deviations s[i] and random correlations.
static void random_cov(Rng& rng, int n, const double* s, double* out) {
  double a[49], c[49];
  for (int i = 0; i < n * n; i++) a[i] = rng.uniform(-1, 1);
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      c[i * n + j] = i == j ? 0.5 : 0;
      for (int k = 0; k < n; k++) c[i * n + j] += a[i * n + k] * a[j * n + k];
    }
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) out[i * n + j] = c[i * n + j] * s[i] * s[j] / std::sqrt(c[i * n + i] * c[j * n + j]);
}

static std::vector<Case> cases() {
  std::vector<Case> v;
  auto diag = [](double sx, double sa, double* C) {
    for (int i = 0; i < 36; i++) C[i] = 0;
    for (int i = 0; i < 6; i++) C[7 * i] = i < 3 ? sx * sx : sa * sa;
  };
  // §3.3 / §3.4 poses (degrees), std 0.1 and 0.2 on every component.
  const double list[][6] = {{0, 0, 0, 0, 0, 0},     {6, -2, -3, 0, 0, 0},    {6, -2, -3, 10, 40, 5},
                            {6, -2, -3, -50, 87, 20}, {6, -2, -3, -50, -87, 20}, {1, 2, 3, 2, 0, 0},
                            {-8, 45, 10, 0, 0, 0},  {1, -2, 3, 2, 0, 0},     {1, 2, -3, 2, 0, 0},
                            {1, 2, 3, 20, 80, 70},  {-8, 45, 10, 50, -10, 30}, {1, 2, 3, 20, -80, 70},
                            {1, 2, 3, 20, 80, -70}, {-8, 45, 10, -50, -10, 30}, {-8, 45, 10, 50, 10, 30},
                            {-8, 45, 10, 50, -10, -30}, {1, 2, 3, 10, 0, 0},    {1, 2, 3, 0, 10, 0},
                            {1, 2, 3, 0, 0, 10},    {-8, 45, 10, 10, 0, 0},  {-30, 10, 60, -30, 10, 60},
                            {1, 2, 3, 30, 88, 0},   {1, 2, 3, 30, 89.5, 0},  {1, 2, 3, 30, 0, 0},
                            {-1, 2, -3, -30, 0, 0}, {1, 2, 3, 0, 30, 0},     {1, 2, 3, 0, -30, 0}};
  for (double s : {0.1, 0.2})
    for (auto& r : list) {
      Case c{{r[0], r[1], r[2], r[3] * DEG, r[4] * DEG, r[5] * DEG}, {}};
      diag(s, s, c.C);
      v.push_back(c);
    }
  // The golden case: C = diag(0.1,0.2,0.3,0.01,0.02,0.03)² + C01 = 0.005, C35 = 1e-4.
  for (auto p : {Ypr6{1, 2, 3, 30 * DEG, 10 * DEG, 60 * DEG}, Ypr6{4, -5, 6, -20 * DEG, 40 * DEG, 5 * DEG}}) {
    Case c{p, {}};
    const double sd[6] = {0.1, 0.2, 0.3, 0.01, 0.02, 0.03};
    for (int i = 0; i < 36; i++) c.C[i] = 0;
    for (int i = 0; i < 6; i++) c.C[7 * i] = sd[i] * sd[i];
    c.C[1] = c.C[6] = 0.005;
    c.C[3 * 6 + 5] = c.C[5 * 6 + 3] = 1e-4;
    v.push_back(c);
  }
  Rng rng(20261214);
  const double s6[6] = {0.1, 0.15, 0.2, 0.01, 0.02, 0.015};
  for (auto& e : edge_list()) {
    Case c{e, {}};
    random_cov(rng, 6, s6, c.C);
    v.push_back(c);
  }
  for (int i = 0; i < N_PDF; i++) {
    Case c{{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-M_PI, M_PI),
            rng.uniform(-M_PI / 2, M_PI / 2), rng.uniform(-M_PI, M_PI)},
           {}};
    double s[6];
    for (int k = 0; k < 6; k++) s[k] = s6[k] * rng.uniform(0.2, 3);
    random_cov(rng, 6, s, c.C);
    v.push_back(c);
  }
  return v;
}

// ---- conversions between the two sides ----
static CPose3D mpose(const Ypr6& p) { return CPose3D(p.x, p.y, p.z, p.yaw, p.pitch, p.roll); }
static rigid_pose3d rpose(const Ypr6& p) {
  rigid_pose3d r;
  check(rigid_pose3d_from_xyz_yaw_pitch_roll(p.x, p.y, p.z, p.yaw, p.pitch, p.roll, &r), "from_xyz_ypr");
  return r;
}
static CPose3DPDFGaussian m6(const Case& c) {
  M66 C;
  for (int i = 0; i < 36; i++) C(i / 6, i % 6) = c.C[i];
  return CPose3DPDFGaussian(mpose(c.p), C);
}
static rigid_pose3d_pdf_gaussian r6(const Case& c) {
  rigid_pose3d_pdf_gaussian g;
  g.mean = rpose(c.p);
  for (int i = 0; i < 36; i++) g.cov[i] = c.C[i];
  return g;
}
static rigid_pose3d_quat rquat(const CPose3DQuat& q) {
  return {q.x(), q.y(), q.z(), q.quat().r(), q.quat().x(), q.quat().y(), q.quat().z()};
}
static rigid_pose3d_quat_pdf_gaussian r7(const CPose3DQuatPDFGaussian& g) {
  rigid_pose3d_quat_pdf_gaussian r;
  r.mean = rquat(g.mean);
  to_array(g.cov, r.cov);
  return r;
}

static double pitch_of(const rigid_pose3d& p) {
  double y, pi, r;
  check(rigid_pose3d_get_yaw_pitch_roll(&p, &y, &pi, &r), "get_ypr");
  return pi;
}
// MRPT's CQuaternion::rpy band (|sin pitch| > 2·0.49999) and a margin.
static bool in_band(double pitch) { return std::fabs(std::sin(pitch)) > 0.99996; }

static void vec6(const CPose3D& p, double* v) {
  v[0] = p.x();
  v[1] = p.y();
  v[2] = p.z();
  p.getYawPitchRoll(v[3], v[4], v[5]);
}

// The 6-vector and covariance of rigid's result against MRPT's.
static void compare6(const std::string& op, const rigid_pose3d_pdf_gaussian& r, const CPose3DPDFGaussian& m) {
  double mt[3] = {m.mean.x(), m.mean.y(), m.mean.z()}, mr[9], mc[36], ry[3];
  rep.values(op + ": mean t", &r.mean.x, mt, 3, RTOL);
  to_array(m.mean.getRotationMatrix(), mr);
  rep.values(op + ": mean R", r.mean.rot, mr, 9, RTOL);
  check(rigid_pose3d_get_yaw_pitch_roll(&r.mean, &ry[0], &ry[1], &ry[2]), "get_ypr");
  double my[3] = {m.mean.yaw(), m.mean.pitch(), m.mean.roll()};
  for (int k = 0; k < 3; k++) rep.angle(op + ": mean yaw pitch roll", ry[k], my[k]);
  to_array(m.cov, mc);
  rep.matrix(op + ": cov (rel. to max|C|, 1e-10)", r.cov, mc, 36, RTOL);
}

static void compare7(const std::string& op, const rigid_pose3d_quat_pdf_gaussian& r, const CPose3DQuatPDFGaussian& m) {
  double mv[7] = {m.mean.x(), m.mean.y(), m.mean.z(), m.mean.quat().r(), m.mean.quat().x(), m.mean.quat().y(),
                  m.mean.quat().z()},
         mc[49];
  rep.values(op + ": mean", &r.mean.x, mv, 7, RTOL);
  to_array(m.cov, mc);
  rep.matrix(op + ": cov (rel. to max|C|, 1e-10)", r.cov, mc, 49, RTOL);
}

// J C Jᵀ with J from central differences of f (n → m) at x; outputs flagged in
// `angles` are differenced modulo 2π.
static void fd_propagate(const std::function<void(const double*, double*)>& f, int n, int m, const double* x,
                         const double* C, const std::vector<int>& angles, double* out) {
  double J[7 * 14], xp[14], xm[14], fp[7], fm[7];
  for (int c = 0; c < n; c++) {
    double h = 1e-6 * std::fmax(1.0, std::fabs(x[c]));
    for (int k = 0; k < n; k++) xp[k] = xm[k] = x[k];
    xp[c] += h;
    xm[c] -= h;
    f(xp, fp);
    f(xm, fm);
    for (int r = 0; r < m; r++) {
      double d = fp[r] - fm[r];
      for (int a : angles)
        if (a == r) d = wrap(d);
      J[r * n + c] = d / (2 * h);
    }
  }
  for (int i = 0; i < m; i++)
    for (int j = 0; j < m; j++) {
      double s = 0;
      for (int a = 0; a < n; a++)
        for (int b = 0; b < n; b++) s += J[i * n + a] * C[a * n + b] * J[j * n + b];
      out[i * m + j] = s;
    }
}

static double rel_err(const double* a, const double* ref, int n) {
  double scale = 0, e = 0;
  for (int i = 0; i < n; i++) scale = std::fmax(scale, std::fabs(ref[i]));
  for (int i = 0; i < n; i++) {
    double d = std::fabs(a[i] - ref[i]) / (scale > 0 ? scale : 1);
    e = std::isnan(d) ? INFINITY : std::fmax(e, d);
  }
  return e;
}

// 1 if any of the n values is NaN or infinite.
static double nonfinite(const double* v, int n) {
  for (int i = 0; i < n; i++)
    if (!std::isfinite(v[i])) return 1;
  return 0;
}

// Block-diagonal joint covariance of two 6D (or 7D) Gaussians.
static void joint(const double* a, const double* b, int n, double* out) {
  for (int i = 0; i < 4 * n * n; i++) out[i] = 0;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      out[i * 2 * n + j] = a[i * n + j];
      out[(n + i) * 2 * n + n + j] = b[i * n + j];
    }
}

// The exact composition of two 6-vectors by MRPT's matrix path, as a 6-vector.
static void compose6(const double* xu, double* out) {
  CPose3D x(xu[0], xu[1], xu[2], xu[3], xu[4], xu[5]), u(xu[6], xu[7], xu[8], xu[9], xu[10], xu[11]);
  vec6(x + u, out);
}

// ---------------------------------------------------------------- 6D
// qr of MRPT's quaternion product a ⊗ b (getAsQuaternion of each).
static double raw_r6(const CPose3D& a, const CPose3D& b, bool conj_a = false) {
  mrpt::math::CQuaternionDouble qa, qb;
  a.getAsQuaternion(qa);
  b.getAsQuaternion(qb);
  double s = conj_a ? -1 : 1;
  return qa.r() * qb.r() - s * (qa.x() * qb.x() + qa.y() * qb.y() + qa.z() * qb.z());
}

// One 6D operation: rigid against MRPT where MRPT is right; where MRPT's
// composition Jacobian misses the flip of q_a⊗q_b to qr ≥ 0 (its 6D operations
// go through the 7D ones), or its q→YPR band is involved, rigid
// against the linearization (central differences) of MRPT's exact matrix
// composition `f` at `x` with input covariance `C` (n = 6 or 12).
static void op6(const std::string& op, const rigid_pose3d_pdf_gaussian& r, const CPose3DPDFGaussian& m, bool flip,
                const std::function<void(const double*, double*)>& f, int n, const double* x, const double* C,
                bool band_in = false, const char* product = "q_a*q_b") {
  bool band = band_in || in_band(pitch_of(r.mean));
  if (!flip && !band) return compare6(op, r, m);
  if (std::fabs(std::cos(pitch_of(r.mean))) < 1e-5) {
    // Exact gimbal lock: the angles are not differentiable, MRPT is inf/NaN.
    double mc[36];
    to_array(m.cov, mc);
    rep.deviation(op + " at exact gimbal lock (rigid: finite limit)", "finite", nonfinite(r.cov, 36), 0,
                  nonfinite(mc, 36) ? INFINITY : rel_err(mc, r.cov, 36));
    return;
  }
  double ref[36], mc[36];
  fd_propagate(f, n, 6, x, C, {3, 4, 5}, ref);
  to_array(m.cov, mc);
  rep.deviation(op + (band ? std::string(" in MRPT's q->YPR band (|pitch| > 89.63 deg)")
                           : " when " + std::string(product) + " has qr < 0 (MRPT's Jacobian misses the flip)"),
                "FD of exact composition", rel_err(r.cov, ref, 36), 1e-6, rel_err(mc, ref, 36));
}

static void test_pose3d(const std::vector<Case>& cs) {
  mrpt::global_settings::USE_SUT_EULER2QUAT_CONVERSION(false);
  mrpt::global_settings::USE_SUT_QUAT2EULER_CONVERSION(false);
  for (size_t i = 0; i < cs.size(); i++) {
    const Case& a = cs[i];
    const Case& b = cs[(i + 1) % cs.size()];
    CPose3DPDFGaussian ma = m6(a), mb = m6(b);
    rigid_pose3d_pdf_gaussian ra = r6(a), rb = r6(b), out;
    if (std::fabs(std::cos(a.p.pitch)) < 1e-5 || std::fabs(std::cos(b.p.pitch)) < 1e-5) {
      // An input at the exact lock: MRPT's 7D -> 6D Jacobian is inf there.
      check(rigid_pose3d_pdf_gaussian_compose(&ra, &rb, &out), "compose");
      double mc[36];
      to_array((ma + mb).cov, mc);
      rep.deviation("a + b with an input at exact gimbal lock (rigid: finite limit)", "finite",
                    nonfinite(out.cov, 36), 0, nonfinite(mc, 36) ? INFINITY : rel_err(mc, out.cov, 36));
      continue;
    }
    double x12[12], Cj[144];
    vec6(ma.mean, x12);
    vec6(mb.mean, x12 + 6);
    joint(a.C, b.C, 6, Cj);
    const CPose3D &pa = ma.mean, &pb = mb.mean;
    bool flip_ab = raw_r6(pa, pb) < 0, flip_ba = raw_r6(pb, pa) < 0, flip_minus = raw_r6(pb, pa, true) < 0;
    bool flip_inv = [&] {
      mrpt::math::CQuaternionDouble q;
      pa.getAsQuaternion(q);
      return q.r() < 0;
    }();
    auto near_flip = [&] {
      return std::fabs(raw_r6(pa, pb)) < 1e-6 || std::fabs(raw_r6(pb, pa)) < 1e-6 || std::fabs(raw_r6(pb, pa, true)) < 1e-6;
    };
    if (near_flip()) continue;  // the flip is a discontinuity of MRPT's output sign

    // jacobiansPoseComposition
    M66 jx, ju;
    CPose3DPDF::jacobiansPoseComposition(pa, pb, jx, ju);
    double rjx[36], rju[36], mjx[36], mju[36];
    check(rigid_pose3d_pdf_jacobians_pose_composition(&ra.mean, &rb.mean, rjx, rju), "jacobians");
    to_array(jx, mjx);
    to_array(ju, mju);
    check(rigid_pose3d_pdf_gaussian_compose(&ra, &rb, &out), "compose");
    if (!flip_ab && !in_band(pitch_of(out.mean)) && !in_band(a.p.pitch) && !in_band(b.p.pitch)) {
      rep.matrix("jacobiansPoseComposition df_dx", rjx, mjx, 36, RTOL);
      rep.matrix("jacobiansPoseComposition df_du", rju, mju, 36, RTOL);
    }
    bool band_in = in_band(a.p.pitch) || in_band(b.p.pitch);
    op6("a + b", out, ma + mb, flip_ab, compose6, 12, x12, Cj, band_in);
    if (band_in) continue;

    // += fixed pose, changeCoordinatesReference
    CPose3DPDFGaussian m = ma;
    m += pb;
    check(rigid_pose3d_pdf_gaussian_compose_pose(&ra, &rb.mean, &out), "compose_pose");
    auto plus_fixed = [&](const double* x, double* o) {
      vec6(CPose3D(x[0], x[1], x[2], x[3], x[4], x[5]) + pb, o);
    };
    op6("a += pose", out, m, flip_ab, plus_fixed, 6, x12, a.C);
    m = ma;
    m.changeCoordinatesReference(pb);
    check(rigid_pose3d_pdf_gaussian_change_coordinates_reference(&ra, &rb.mean, &out), "ccr");
    auto base_plus = [&](const double* x, double* o) {
      vec6(pb + CPose3D(x[0], x[1], x[2], x[3], x[4], x[5]), o);
    };
    op6("changeCoordinatesReference", out, m, flip_ba, base_plus, 6, x12, a.C, false, "q_base*q_a");
    // a - b, unary -
    check(rigid_pose3d_pdf_gaussian_inverse_compose(&ra, &rb, &out), "inverse_compose");
    auto minus = [](const double* xu, double* o) {
      vec6(CPose3D(xu[0], xu[1], xu[2], xu[3], xu[4], xu[5]) - CPose3D(xu[6], xu[7], xu[8], xu[9], xu[10], xu[11]), o);
    };
    op6("a - b", out, ma - mb, flip_minus, minus, 12, x12, Cj, false, "conj(q_b)*q_a");
    check(rigid_pose3d_pdf_gaussian_inverse(&ra, &out), "inverse");
    auto inv = [](const double* x, double* o) {
      vec6(CPose3D() - CPose3D(x[0], x[1], x[2], x[3], x[4], x[5]), o);
    };
    op6("-a (inverse)", out, -ma, flip_inv, inv, 6, x12, a.C, false, "conj(q_a)");
    // mahalanobisDistanceTo
    double d;
    check(rigid_pose3d_pdf_gaussian_mahalanobis_distance_to(&ra, &rb, &d), "mahalanobis");
    rep.values("mahalanobisDistanceTo", &d, std::vector<double>{ma.mahalanobisDistanceTo(mb)}.data(), 1, RTOL);

    // 6D -> 7D and back, linear
    CPose3DQuatPDFGaussian mq(ma);
    rigid_pose3d_quat_pdf_gaussian rq;
    check(rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian(&ra, RIGID_CONVERSION_LINEAR, nullptr, &rq), "6->7");
    compare7("6D -> 7D (linear)", rq, mq);
    CPose3DPDFGaussian mback(mq);
    check(rigid_pose3d_pdf_gaussian_from_pose3d_quat_pdf_gaussian(&rq, RIGID_CONVERSION_LINEAR, nullptr, &out), "7->6");
    compare6("7D -> 6D (linear)", out, mback);

    // Information form (where MRPT's covariance operation is right).
    if (i % 4 != 0 || flip_ab || flip_ba || flip_inv) continue;
    rigid_pose3d_pdf_gaussian_inf ia, ib, io;
    check(rigid_pose3d_pdf_gaussian_inf_from_pose3d_pdf_gaussian(&ra, &ia), "inf from");
    check(rigid_pose3d_pdf_gaussian_inf_from_pose3d_pdf_gaussian(&rb, &ib), "inf from");
    CPose3DPDFGaussianInf mia, mib;
    mia.copyFrom(ma);
    mib.copyFrom(mb);
    double mci[36], ref[36];
    to_array(mia.cov_inv, mci);
    rep.matrix("Inf copyFrom: cov_inv (rel.)", ia.cov_inv, mci, 36, 1e-9);
    CPose3DPDFGaussianInf mo = mia;
    mo += mib;
    check(rigid_pose3d_pdf_gaussian_inf_compose(&ia, &ib, &io), "inf compose");
    to_array(mo.cov_inv, mci);
    if (!in_band(pitch_of(io.mean))) rep.matrix("Inf a += b: cov_inv (rel.)", io.cov_inv, mci, 36, 1e-9);
    mo = mia;
    mo.changeCoordinatesReference(pb);
    check(rigid_pose3d_pdf_gaussian_inf_change_coordinates_reference(&ia, &rb.mean, &io), "inf ccr");
    to_array(mo.cov_inv, mci);
    if (!in_band(pitch_of(io.mean))) rep.matrix("Inf changeCoordinatesReference: cov_inv (rel.)", io.cov_inv, mci, 36, 1e-9);
    // MRPT defect: += CPose3D applies J Λ Jᵀ to the information matrix.
    mo = mia;
    mo += pb;
    check(rigid_pose3d_pdf_gaussian_inf_compose_pose(&ia, &rb.mean, &io), "inf compose_pose");
    CPose3DPDFGaussian mc = ma;
    mc += pb;
    to_array(mc.cov.inverse_LLt(), ref);
    to_array(mo.cov_inv, mci);
    rep.deviation("Inf += CPose3D: MRPT applies J*Inf*J^T", "inverse of MRPT's 6D cov result",
                  rel_err(io.cov_inv, ref, 36), 1e-8, rel_err(mci, ref, 36));
    // MRPT defect: inverse() inverts a zero matrix (NaN).
    CPose3DPDFGaussianInf minv;
    mia.inverse(minv);
    check(rigid_pose3d_pdf_gaussian_inf_inverse(&ia, &io), "inf inverse");
    to_array((-ma).cov.inverse_LLt(), ref);
    to_array(minv.cov_inv, mci);
    rep.deviation("Inf inverse(): MRPT returns NaN", "inverse of MRPT's -a cov",
                  rel_err(io.cov_inv, ref, 36), 1e-8, rel_err(mci, ref, 36));
  }
}

// ---------------------------------------------------------------- SUT conversions
static void test_unscented(const std::vector<Case>& cs) {
  for (size_t i = 0; i < cs.size(); i += 3) {
    const Case& a = cs[i];
    if (std::fabs(a.p.pitch) > 80 * DEG || std::fabs(a.p.yaw) > 170 * DEG || std::fabs(a.p.roll) > 170 * DEG)
      continue;  // keep sigma points clear of the angle wrap (MRPT averages wrapped angles by halves)
    CPose3DPDFGaussian ma = m6(a);
    rigid_pose3d_pdf_gaussian ra = r6(a), out;
    rigid_pose3d_quat_pdf_gaussian rq;
    mrpt::global_settings::USE_SUT_EULER2QUAT_CONVERSION(true);
    CPose3DQuatPDFGaussian mq(ma);
    mrpt::global_settings::USE_SUT_EULER2QUAT_CONVERSION(false);
    check(rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian(&ra, RIGID_CONVERSION_UNSCENTED, nullptr, &rq), "sut");
    // MRPT's SUT weights (W0 = 1 − 1e6 at α = 1e-3) cancel: its means carry
    // ~1e6·eps relative rounding, so the SUT rows are compared at 1e-8.
    {
      double mv[7] = {mq.mean.x(), mq.mean.y(), mq.mean.z(), mq.mean.quat().r(), mq.mean.quat().x(),
                      mq.mean.quat().y(), mq.mean.quat().z()},
             mc[49];
      rep.values("6D -> 7D (SUT): mean [1e-8]", &rq.mean.x, mv, 7, 1e-8);
      to_array(mq.cov, mc);
      rep.matrix("6D -> 7D (SUT): cov (rel. to max|C|) [1e-8]", rq.cov, mc, 49, 1e-8);
    }
    // 7D -> 6D by SUT needs a full-rank 7D covariance: add isotropic noise on q.
    CPose3DQuatPDFGaussian mq7(ma);
    for (int k = 3; k < 7; k++) mq7.cov(k, k) += 1e-6;
    rigid_pose3d_quat_pdf_gaussian rq7 = r7(mq7);
    mrpt::global_settings::USE_SUT_QUAT2EULER_CONVERSION(true);
    CPose3DPDFGaussian mback(mq7);
    mrpt::global_settings::USE_SUT_QUAT2EULER_CONVERSION(false);
    check(rigid_pose3d_pdf_gaussian_from_pose3d_quat_pdf_gaussian(&rq7, RIGID_CONVERSION_UNSCENTED, nullptr, &out), "sut back");
    double mt[3] = {mback.mean.x(), mback.mean.y(), mback.mean.z()}, mc[36], ry[3];
    rep.values("7D -> 6D (SUT): mean t [1e-8]", &out.mean.x, mt, 3, 1e-8);
    check(rigid_pose3d_get_yaw_pitch_roll(&out.mean, &ry[0], &ry[1], &ry[2]), "ypr");
    double my[3] = {mback.mean.yaw(), mback.mean.pitch(), mback.mean.roll()};
    rep.values("7D -> 6D (SUT): mean yaw pitch roll [1e-8]", ry, my, 3, 1e-8);
    to_array(mback.cov, mc);
    rep.matrix("7D -> 6D (SUT): cov (rel. to max|C|) [1e-8]", out.cov, mc, 36, 1e-8);
  }
}

// ---------------------------------------------------------------- 7D
static void compose7(const double* xu, double* out) {
  CPose3DQuat x(xu[0], xu[1], xu[2], mrpt::math::CQuaternionDouble(xu[3], xu[4], xu[5], xu[6]));
  CPose3DQuat u(xu[7], xu[8], xu[9], mrpt::math::CQuaternionDouble(xu[10], xu[11], xu[12], xu[13]));
  CPose3DQuat c = x + u;  // MRPT's crossProduct normalizes, qr >= 0
  double v[7] = {c.x(), c.y(), c.z(), c.quat().r(), c.quat().x(), c.quat().y(), c.quat().z()};
  for (int k = 0; k < 7; k++) out[k] = v[k];
}

static void vec7(const CPose3DQuat& c, double* out) {
  double v[7] = {c.x(), c.y(), c.z(), c.quat().r(), c.quat().x(), c.quat().y(), c.quat().z()};
  for (int k = 0; k < 7; k++) out[k] = v[k];
}
static CPose3DQuat pose7(const double* v) {
  return CPose3DQuat(v[0], v[1], v[2], mrpt::math::CQuaternionDouble(v[3], v[4], v[5], v[6]));
}

// One 7D operation: rigid against MRPT, or, where MRPT's Jacobian misses the
// flip of the product to qr ≥ 0, against the linearization of MRPT's own
// composition `f` (n = 7 or 14 inputs).
static void op7(const std::string& op, const rigid_pose3d_quat_pdf_gaussian& r, const CPose3DQuatPDFGaussian& m,
                bool flip, const std::function<void(const double*, double*)>& f, int n, const double* x, const double* C) {
  if (!flip) return compare7(op, r, m);
  double ref[49], mc[49];
  fd_propagate(f, n, 7, x, C, {}, ref);
  to_array(m.cov, mc);
  rep.deviation(op + " when the product has qr < 0 (MRPT's Jacobian misses the flip)", "FD of MRPT's composition",
                rel_err(r.cov, ref, 49), 1e-6, rel_err(mc, ref, 49));
}

static void test_pose3d_quat(const std::vector<Case>& cs) {
  for (size_t i = 0; i < cs.size(); i++) {
    CPose3DQuatPDFGaussian ma(m6(cs[i])), mb(m6(cs[(i + 1) % cs.size()]));
    // Full-rank 7D covariances too (every other case), as a user may supply.
    if (i % 2) {
      Rng rng(i);
      double s7[7] = {0.1, 0.2, 0.15, 0.01, 0.02, 0.015, 0.01}, c[49];
      random_cov(rng, 7, s7, c);
      for (int k = 0; k < 49; k++) ma.cov(k / 7, k % 7) = c[k];
    }
    rigid_pose3d_quat_pdf_gaussian ra = r7(ma), rb = r7(mb), out;
    auto raw_r = [](const CPose3DQuat& x, const CPose3DQuat& u) {
      auto& a = x.quat();
      auto& b = u.quat();
      return a.r() * b.r() - a.x() * b.x() - a.y() * b.y() - a.z() * b.z();
    };
    bool flip = raw_r(ma.mean, mb.mean) < 0;
    if (std::fabs(raw_r(ma.mean, mb.mean)) < 1e-6) continue;  // the flip itself is a discontinuity

    M77 jx, ju;
    CPose3DQuat mo;
    CPose3DQuatPDF::jacobiansPoseComposition(ma.mean, mb.mean, jx, ju, &mo);
    double rjx[49], rju[49], mjx[49], mju[49];
    rigid_pose3d_quat ro;
    check(rigid_pose3d_quat_pdf_jacobians_pose_composition(&ra.mean, &rb.mean, rjx, rju, &ro), "jac7");
    to_array(jx, mjx);
    to_array(ju, mju);
    CPose3DQuatPDFGaussian msum = ma + mb;
    check(rigid_pose3d_quat_pdf_gaussian_compose(&ra, &rb, &out), "compose7");
    if (!flip) {
      rep.matrix("7D jacobiansPoseComposition df_dx", rjx, mjx, 49, RTOL);
      rep.matrix("7D jacobiansPoseComposition df_du", rju, mju, 49, RTOL);
      compare7("7D a + b", out, msum);
    } else {
      // MRPT flips q_x⊗q_u to qr ≥ 0 but not its Jacobian's quaternion rows.
      double y14[14], Cy[196], ref[49], mc[49];
      for (int k = 0; k < 7; k++) {
        y14[k] = (&ra.mean.x)[k];
        y14[7 + k] = (&rb.mean.x)[k];
      }
      joint(ra.cov, rb.cov, 7, Cy);
      fd_propagate(compose7, 14, 7, y14, Cy, {}, ref);
      to_array(msum.cov, mc);
      rep.deviation("7D a + b when q_a*q_b has qr < 0 (MRPT's Jacobian misses the flip)",
                    "FD of MRPT's composition", rel_err(out.cov, ref, 49), 1e-6, rel_err(mc, ref, 49));
    }
    // += pose, changeCoordinatesReference (composition with the pose first / second)
    double xa[7], x14[14], Cj[196];
    vec7(ma.mean, xa);
    for (int k = 0; k < 7; k++) {
      x14[k] = xa[k];
      x14[7 + k] = (&rb.mean.x)[k];
    }
    joint(ra.cov, rb.cov, 7, Cj);
    const CPose3DQuat& pb = mb.mean;
    CPose3DQuatPDFGaussian m = ma;
    m += pb;
    check(rigid_pose3d_quat_pdf_gaussian_compose_pose(&ra, &rb.mean, &out), "compose_pose7");
    op7("7D a += pose", out, m, flip, [&](const double* x, double* o) { vec7(pose7(x) + pb, o); }, 7, xa, ra.cov);
    m = ma;
    m.changeCoordinatesReference(pb);
    check(rigid_pose3d_quat_pdf_gaussian_change_coordinates_reference(&ra, &rb.mean, &out), "ccr7");
    if (std::fabs(raw_r(pb, ma.mean)) > 1e-6)
      op7("7D changeCoordinatesReference", out, m, raw_r(pb, ma.mean) < 0,
          [&](const double* x, double* o) { vec7(pb + pose7(x), o); }, 7, xa, ra.cov);
    // inverse, inverseJacobian
    check(rigid_pose3d_quat_pdf_gaussian_inverse(&ra, &out), "inverse7");
    compare7("7D -a (inverse)", out, -ma);
    double rj[49], mj[49];
    check(rigid_pose3d_quat_pdf_inverse_jacobian(&ra.mean, rj), "inverseJacobian");
    to_array(ma.inverseJacobian(), mj);
    rep.matrix("7D inverseJacobian", rj, mj, 49, RTOL);
    // a - b = (-b) + a
    CPose3DQuatPDFGaussian minus = -mb;
    bool flip_m = raw_r(minus.mean, ma.mean) < 0;
    check(rigid_pose3d_quat_pdf_gaussian_inverse_compose(&ra, &rb, &out), "inverse_compose7");
    if (std::fabs(raw_r(minus.mean, ma.mean)) > 1e-6)
      op7("7D a - b", out, ma - mb, flip_m, [](const double* x, double* o) { vec7(pose7(x) - pose7(x + 7), o); }, 14, x14,
          Cj);
    // inverseCompositionCrossCorrelation(pose_to = a ⊕ b)
    if (!flip) {
      CPose3DQuatPDFGaussian mi = ma.inverseCompositionCrossCorrelation(msum);
      rigid_pose3d_quat_pdf_gaussian rsum = r7(msum);
      check(rigid_pose3d_quat_pdf_gaussian_inverse_composition_cross_correlation(&ra, &rsum, &out), "xcorr");
      bool f2 = raw_r((-ma).mean, msum.mean) < 0 || raw_r(ma.mean, mi.mean) < 0;
      if (!f2) compare7("7D inverseCompositionCrossCorrelation", out, mi);
    }
  }
}

// ---------------------------------------------------------------- 7D information form
static void test_pose3d_quat_inf(const std::vector<Case>& cs) {
  for (size_t i = 0; i < cs.size(); i += 5) {
    CPose3DQuatPDFGaussian ga(m6(cs[i])), gb(m6(cs[(i + 1) % cs.size()]));
    rigid_pose3d_quat_pdf_gaussian ra = r7(ga), rb = r7(gb), rc;
    rigid_pose3d_quat_pdf_gaussian_inf ia, ib, io;
    check(rigid_pose3d_quat_pdf_gaussian_inf_from_pose3d_quat_pdf_gaussian(&ra, &ia), "inf7 from");
    check(rigid_pose3d_quat_pdf_gaussian_inf_from_pose3d_quat_pdf_gaussian(&rb, &ib), "inf7 from");
    check(rigid_pose3d_quat_pdf_gaussian_inf_compose(&ia, &ib, &io), "inf7 compose");
    check(rigid_pose3d_quat_pdf_gaussian_inf_to_pose3d_quat_pdf_gaussian(&io, &rc), "inf7 to");
    // Reference: the covariance composition (MRPT's CPose3DQuatPDFGaussian +),
    // recovered exactly from rigid's information result.
    CPose3DQuatPDFGaussian sum = ga + gb;
    CPose3DQuatPDFGaussianInf ma, mb;
    ma.copyFrom(ga);
    mb.copyFrom(gb);
    ma += mb;
    double ref[49], mrc[49];
    to_array(sum.cov, ref);
    to_array(ma.cov_inv.inverse_LLt(), mrc);
    bool qa = true;
    {
      const auto& a = ga.mean.quat();
      const auto& b = gb.mean.quat();
      qa = a.r() * b.r() - a.x() * b.x() - a.y() * b.y() - a.z() * b.z() > 1e-6;
    }
    if (!qa) continue;
    // The pseudo-inverse round trip loses eps·cond(C) (cond up to 1e8 here).
    rep.deviation("7D Inf a += b: MRPT inverts a rank-6 7x7", "pinv round trip = MRPT's 7D cov",
                  rel_err(rc.cov, ref, 49), 1e-6, rel_err(mrc, ref, 49));
  }
}

// The members beyond the algebra: density, entropy, many samples, the
// uncertain point through a Gaussian quaternion pose, the conversion Jacobians.
static void test_uncertainty(const std::vector<Case>& cs) {
  Rng rng(4242);
  for (size_t i = 0; i < cs.size(); i++) {
    const Case& c = cs[i];
    const rigid_pose3d_pdf_gaussian g6 = r6(c);
    CPose3DPDFGaussian m = m6(c);
    // Entropy (getCovarianceEntropy).
    double e;
    check(rigid_pose3d_pdf_gaussian_get_covariance_entropy(&g6, &e), "entropy6");
    rep.value("pdf_gaussian_get_covariance_entropy (getCovarianceEntropy)", e, m.getCovarianceEntropy());
    // 6D density (MRPT's evaluatePDF is a stub): MRPT's normalPDF of the
    // wrapped 6-vector difference, which is rigid's definition.
    const Ypr6& q = cs[(i * 7 + 3) % cs.size()].p;
    Ypr6 xq = {c.p.x + 0.1 * (q.x - c.p.x) / 20, c.p.y + 0.05, c.p.z - 0.02, q.yaw, c.p.pitch + 0.01, c.p.roll - 0.01};
    rigid_pose3d x = rpose(xq);
    double v[2];
    check(rigid_pose3d_pdf_gaussian_evaluate_pdf(&g6, &x, 0, &v[0]), "evaluate_pdf6");
    check(rigid_pose3d_pdf_gaussian_evaluate_pdf(&g6, &x, 1, &v[1]), "evaluate_pdf6");
    mrpt::math::CVectorFixedDouble<6> d, zero;
    double xv[6], mv[6];
    vec6(mpose(xq), xv);
    vec6(m.mean, mv);
    for (int k = 0; k < 6; k++) d[k] = k < 3 ? xv[k] - mv[k] : wrap(xv[k] - mv[k]), zero[k] = 0;
    M66 C;
    for (int k = 0; k < 36; k++) C(k / 6, k % 6) = c.C[k];
    double want[2] = {mrpt::math::normalPDF(d, zero, C), mrpt::math::normalPDF(d, zero, C, true)};
    rep.values("pdf_gaussian_evaluate_pdf 6D, normalized (normalPDF of the wrapped difference)", v, want, 2);
    // Many samples = single samples, bit for bit, with one factorization.
    double z[3 * 6];
    for (double& w : z) w = rng.uniform(-2, 2);
    rigid_pose3d many[3];
    check(rigid_pose3d_pdf_gaussian_draw_many_samples(&g6, z, 3, many), "draw_many_samples");
    double same = 1;
    for (int k = 0; k < 3; k++) {
      rigid_pose3d one;
      check(rigid_pose3d_pdf_gaussian_draw_single_sample(&g6, z + 6 * k, &one), "draw_single_sample");
      same = same && std::memcmp(&one, &many[k], sizeof one) == 0;
    }
    double yes = 1;
    rep.values("draw_many_samples = draw_single_sample, bit for bit", &same, &yes, 1, 0);

    // 7D: from the 6D Gaussian (linear, rank 6) and with a full-rank 7x7.
    rigid_pose3d_quat_pdf_gaussian g7;
    check(rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian(&g6, RIGID_CONVERSION_LINEAR, nullptr, &g7), "to7");
    // The uncertain point: through the quaternion pose, as through the YPR pose.
    rigid_point3d_pdf_gaussian l = {{1.5, -2, 0.25}, {0.01, 0.002, 0, 0.002, 0.02, 0.001, 0, 0.001, 0.03}}, a, b;
    check(rigid_pose3d_quat_pdf_gaussian_compose_point(&g7, &l, &a), "quat compose_point");
    check(rigid_pose3d_pdf_gaussian_compose_point(&g6, &l, &b), "compose_point");
    rep.values("quat_pdf_gaussian_compose_point mean = pdf_gaussian_compose_point", &a.mean.x, &b.mean.x, 3);
    rep.matrix("quat_pdf_gaussian_compose_point cov = pdf_gaussian_compose_point", a.cov, b.cov, 9, TOL);
    check(rigid_pose3d_quat_pdf_gaussian_inverse_compose_point(&g7, &l, &a), "quat inverse_compose_point");
    check(rigid_pose3d_pdf_gaussian_inverse_compose_point(&g6, &l, &b), "inverse_compose_point");
    rep.values("quat_pdf_gaussian_inverse_compose_point mean = pdf_gaussian_inverse_compose_point", &a.mean.x, &b.mean.x, 3);
    rep.matrix("quat_pdf_gaussian_inverse_compose_point cov = pdf_gaussian_inverse_compose_point", a.cov, b.cov, 9, TOL);
    // The 7x6 Jacobian against MRPT's getAsQuaternion(q, dq_dr).
    double j76[42], want76[42] = {0};
    check(rigid_pose3d_to_quat_jacobian(&g6.mean, j76), "to_quat_jacobian");
    mrpt::math::CQuaternionDouble mq;
    mrpt::math::CMatrixFixed<double, 4, 3> dq;
    m.mean.getAsQuaternion(mq, dq);
    for (int k = 0; k < 3; k++) want76[6 * k + k] = 1;
    for (int r = 0; r < 4; r++)
      for (int k = 0; k < 3; k++) want76[(3 + r) * 6 + 3 + k] = dq(r, k);
    rep.matrix("to_quat_jacobian 7x6 (diag(I, getAsQuaternion dq_dr))", j76, want76, 42, TOL);
    // The 6x7 Jacobian against MRPT's rpy_and_jacobian · normalizationJacobian (away from the lock band).
    if (!in_band(c.p.pitch)) {
      double j67[42], want67[42] = {0};
      check(rigid_pose3d_quat_to_pose3d_jacobian(&g7.mean, j67), "to_pose3d_jacobian");
      mrpt::math::CQuaternionDouble mq7(mrpt::math::UNINITIALIZED_QUATERNION);  // as stored (no sign flip)
      mq7.r(g7.mean.qr), mq7.x(g7.mean.qx), mq7.y(g7.mean.qy), mq7.z(g7.mean.qz);
      double roll, pitch, yaw;
      mrpt::math::CMatrixFixed<double, 3, 4> dr;
      mrpt::math::CMatrixFixed<double, 4, 4> jn;
      mq7.rpy_and_jacobian(roll, pitch, yaw, &dr);
      mq7.normalizationJacobian(jn);
      for (int k = 0; k < 3; k++) want67[7 * k + k] = 1;
      for (int r = 0; r < 3; r++)
        for (int k = 0; k < 4; k++) {
          double s = 0;
          for (int t = 0; t < 4; t++) s += dr(r, t) * jn(t, k);
          want67[(3 + r) * 7 + 3 + k] = s;
        }
      rep.matrix("quat_to_pose3d_jacobian 6x7 (rpy_and_jacobian · normalizationJacobian)", j67, want67, 42, TOL);
    }
    // evaluatePDF of a full-rank 7x7 against MRPT's; the rank-6 one is SINGULAR.
    double v7;
    rep.values("quat evaluate_pdf of a rank-6 covariance is SINGULAR",
               std::array<double, 1>{double(rigid_pose3d_quat_pdf_gaussian_evaluate_pdf(&g7, &g7.mean, 0, &v7) ==
                                            RIGID_STATUS_SINGULAR)}.data(),
               &yes, 1, 0);
    const double s7[7] = {0.1, 0.1, 0.1, 0.01, 0.01, 0.01, 0.01};
    random_cov(rng, 7, s7, g7.cov);
    CPose3DQuatPDFGaussian m7;
    m7.mean = CPose3DQuat(g7.mean.x, g7.mean.y, g7.mean.z,
                          mrpt::math::CQuaternionDouble(g7.mean.qr, g7.mean.qx, g7.mean.qy, g7.mean.qz));
    g7.mean = rquat(m7.mean);
    for (int k = 0; k < 49; k++) m7.cov(k / 7, k % 7) = g7.cov[k];
    rigid_pose3d_quat x7 = {g7.mean.x + 0.05, g7.mean.y - 0.1, g7.mean.z, g7.mean.qr + 0.01, g7.mean.qx, g7.mean.qy - 0.01, g7.mean.qz};
    CPose3DQuat mx7;
    for (int k = 0; k < 3; k++) mx7[k] = (&x7.x)[k];
    mx7.quat().r(x7.qr), mx7.quat().x(x7.qx), mx7.quat().y(x7.qy), mx7.quat().z(x7.qz);
    double w7[2];
    check(rigid_pose3d_quat_pdf_gaussian_evaluate_pdf(&g7, &x7, 0, &w7[0]), "evaluate_pdf7");
    check(rigid_pose3d_quat_pdf_gaussian_evaluate_pdf(&g7, &x7, 1, &w7[1]), "evaluate_pdf7");
    double m7v[2] = {m7.evaluatePDF(mx7), m7.evaluateNormalizedPDF(mx7)};
    rep.values("quat_pdf_gaussian_evaluate_pdf 7D, normalized (evaluatePDF, evaluateNormalizedPDF)", w7, m7v, 2);
    {  // Mahalanobis distance of two full-rank 7D Gaussians (a rank-6 sum is SINGULAR).
      rigid_pose3d_quat_pdf_gaussian h7 = g7;
      h7.mean = x7;
      CPose3DQuatPDFGaussian n7 = m7;
      n7.mean = mx7;
      double dm;
      check(rigid_pose3d_quat_pdf_gaussian_mahalanobis_distance_to(&g7, &h7, &dm), "mahalanobis7");
      rep.value("quat_pdf_gaussian_mahalanobis_distance_to (mahalanobisDistanceTo), full rank", dm,
                m7.mahalanobisDistanceTo(n7));
    }
    check(rigid_pose3d_quat_pdf_gaussian_get_covariance_entropy(&g7, &e), "entropy7");
    rep.value("quat_pdf_gaussian_get_covariance_entropy (getCovarianceEntropy)", e, m7.getCovarianceEntropy());
    double z7[2 * 7];
    for (double& w : z7) w = rng.uniform(-2, 2);
    rigid_pose3d_quat many7[2];
    check(rigid_pose3d_quat_pdf_gaussian_draw_many_samples(&g7, z7, 2, many7), "draw_many_samples7");
    for (int k = 0; k < 2; k++) {
      rigid_pose3d_quat one;
      check(rigid_pose3d_quat_pdf_gaussian_draw_single_sample(&g7, z7 + 7 * k, &one), "draw_single_sample7");
      same = std::memcmp(&one, &many7[k], sizeof one) == 0;
      rep.values("quat draw_many_samples = draw_single_sample, bit for bit", &same, &yes, 1, 0);
    }
  }
}

int main() {
  std::vector<Case> cs = cases();
  test_uncertainty(cs);
  test_pose3d(cs);
  test_unscented(cs);
  test_pose3d_quat(cs);
  test_pose3d_quat_inf(cs);
  return rep.finish();
}

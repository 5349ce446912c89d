// rigid_so3_* / rigid_se3_* against mrpt::poses::Lie::SO<3> and Lie::SE<3> on
// MRPT's Lie unit-test poses (libs/poses/src/Lie/LieTraits_unittest.cpp, all 13³ triples for
// jacob_dDinvP1invP2_de1e2), the edge list of angles and 10,000 fixed-seed
// random inputs. Where MRPT is wrong (its log snapping to π within 2e-7, its
// constant 10.11 branch below θ = 4.5e-3, jacob_dexpe_de ignoring its argument,
// the pseudo-exponential's translation) rigid is checked against __float128
// references or finite differences instead.
#include <mrpt/math/geometry.h>
#include <mrpt/poses/Lie/SE.h>
#include <mrpt/poses/Lie/SO.h>

#include "compare.hpp"

using mrpt::poses::CPose3D;
using SO3 = mrpt::poses::Lie::SO<3>;
using SE3 = mrpt::poses::Lie::SE<3>;
using namespace cmp;

static Report rep("Lie");

// ---- __float128 references ----
struct Q3 {
  hp m[9];
};
static Q3 qmul(const Q3& a, const Q3& b) {
  Q3 r;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      r.m[3 * i + j] = 0;
      for (int k = 0; k < 3; k++) r.m[3 * i + j] += a.m[3 * i + k] * b.m[3 * k + j];
    }
  return r;
}
static Q3 qhat(const hp* w) { return Q3{{0, -w[2], w[1], w[2], 0, -w[0], -w[1], w[0], 0}}; }
// e^W and J_l = sum W^n/(n+1)! by their power series (45 terms: < 1e-33 at |w| = pi).
static void qseries(const hp* w, Q3& e, Q3& jl) {
  Q3 W = qhat(w), term{{1, 0, 0, 0, 1, 0, 0, 0, 1}};
  e = Q3{{0}};
  jl = Q3{{0}};
  hp f = 1;
  for (int n = 0; n < 45; n++) {
    for (int i = 0; i < 9; i++) {
      e.m[i] += term.m[i] / f;
      jl.m[i] += term.m[i] / (f * (n + 1));
    }
    term = qmul(term, W);
    f *= (n + 1);
  }
}
// Tutorial eq. 10.11 (formal derivative) evaluated in __float128.
static void qdlogv(const double* R, hp* J) {
  hp v[3] = {hp(R[7]) - R[5], hp(R[2]) - R[6], hp(R[3]) - R[1]};
  hp s = hp_sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) / 2, c = (hp(R[0]) + R[4] + R[8] - 1) / 2;
  hp th = hp_atan2(s, c), st = hp_sin(th);
  // cos from theta, not the trace: for a rounded R the two differ by ~eps, which
  // the cancellation in theta cos - sin would amplify near 0.
  hp ka = (th * hp_cos(th) - st) / (4 * st * st * st), b = th / (2 * st);
  if (th < 1e-6) {  // the closed form's 0/0; series error < 1e-24 here
    ka = -(hp(1) / 12 + th * th / 30);
    b = hp(0.5) + th * th / 12;
  }
  for (int i = 0; i < 27; i++) J[i] = 0;
  for (int i = 0; i < 3; i++)
    for (int d : {0, 4, 8}) J[9 * i + d] = ka * v[i];
  auto idx = [](int r, int c) { return 3 * c + r; };
  J[0 * 9 + idx(2, 1)] = b;
  J[0 * 9 + idx(1, 2)] = -b;
  J[1 * 9 + idx(0, 2)] = b;
  J[1 * 9 + idx(2, 0)] = -b;
  J[2 * 9 + idx(1, 0)] = b;
  J[2 * 9 + idx(0, 1)] = -b;
}

static rigid_pose3d rpose(const CPose3D& m) {
  rigid_pose3d p;
  double r[9], t[3] = {m.x(), m.y(), m.z()};
  to_array(m.getRotationMatrix(), r);
  rep.ok("from_rotation_and_translation", rigid_pose3d_from_rotation_and_translation(r, t, &p));
  return p;
}

template <class M>
static void mat_vs(const std::string& name, const double* a, const M& m) {
  double b[144];
  to_array(m, b);
  rep.values(name, a, b, int(m.rows() * m.cols()));
}

static std::vector<CPose3D> lie_poses() {
  const double v[][6] = {{0, 0, 0, 0, 0, 0},      {1, 2, 3, 0, 0, 0},       {1, 2, 3, 10, 0, 0},
                         {1, 2, 3, 0, 1, 0},      {1, 2, 3, 0, 0, 1},       {-6, 2, 3, 40, 20, 15},
                         {1, 8, 0, -45, 10, 70},  {1, 2, 3, 89, .5, 1},     {1, -2, .4, -89, .5, 1},
                         {1, 2, 3, .1, 89, 1},    {1, -2, .4, .1, -88, 1},  {1, 2, 3, .1, .9, 178},
                         {1, -2, .4, .1, .9, -179.1}};
  std::vector<CPose3D> out;
  for (auto& r : v) out.emplace_back(r[0], r[1], r[2], r[3] * DEG, r[4] * DEG, r[5] * DEG);
  return out;
}

static void so3_case(const double* w, bool reference_checks) {
  mrpt::math::CVectorFixedDouble<3> mw;
  for (int i = 0; i < 3; i++) mw[i] = w[i];
  double th = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  double r[9], mr[9], l[3], jd[27];
  rep.ok("so3_exp", rigid_so3_exp(w, r));
  to_array(SO3::exp(mw), mr);
  // MRPT's exp goes through its quaternion; below 1e-6 its Taylor branch is off by <1e-12.
  rep.values("so3_exp (SO<3>::exp)", r, mr, 9);
  double vr[3];
  rep.ok("so3_vee_rmrt", rigid_so3_vee_rmrt(mr, vr));
  auto mv = SO3::vee_RmRt(SO3::exp(mw));
  double mva[3] = {mv[0], mv[1], mv[2]};
  rep.values("so3_vee_rmrt (SO<3>::vee_RmRt) of exp(w)", vr, mva, 3);

  // log of the same matrix (MRPT's): MRPT snaps the angle to pi within 2e-7.
  rep.ok("so3_log", rigid_so3_log(mr, l));
  auto ml = SO3::log(SO3::exp(mw));
  double mla[3] = {ml[0], ml[1], ml[2]};
  double e_rigid = 0, e_mrpt = 0, scale = std::fmax(1.0, th);
  for (int i = 0; i < 3; i++) {
    e_rigid = std::fmax(e_rigid, std::fabs(l[i] - w[i]) / scale);
    e_mrpt = std::fmax(e_mrpt, std::fabs(mla[i] - w[i]) / scale);
  }
  if (th == M_PI) {  // either sign
    double er2 = 0, em2 = 0;
    for (int i = 0; i < 3; i++) {
      er2 = std::fmax(er2, std::fabs(l[i] + w[i]));
      em2 = std::fmax(em2, std::fabs(mla[i] + w[i]));
    }
    e_rigid = std::fmin(e_rigid, er2);
    e_mrpt = std::fmin(e_mrpt, em2);
  }
  if (e_mrpt <= TOL)
    rep.values("so3_log (SO<3>::log)", l, mla, 3);
  else
    rep.deviation("SO<3>::log snaps to pi within 2e-7", "log(exp(w)) = w, 2e-15", e_rigid, 2e-15, e_mrpt);

  // d vec(exp)/dw: MRPT returns the w = 0 value for every w.
  rep.ok("so3_jacob_dexpe_de", rigid_so3_jacob_dexpe_de(w, jd));
  if (th == 0) {
    mat_vs("so3_jacob_dexpe_de at 0 (eq. 10.10)", jd, SO3::jacob_dexpe_de(mw));
  } else if (reference_checks) {
    // __float128 central differences of the series exponential (h = 1e-16: error < 1e-30).
    hp J[27];
    for (int k = 0; k < 3; k++) {
      hp wp[3] = {w[0], w[1], w[2]}, wm[3] = {w[0], w[1], w[2]};
      const hp h = 1e-16;
      wp[k] += h;
      wm[k] -= h;
      Q3 ep, em, jp, jm;
      qseries(wp, ep, jp);
      qseries(wm, em, jm);
      for (int c = 0; c < 3; c++)
        for (int rr = 0; rr < 3; rr++) J[(3 * c + rr) * 3 + k] = (ep.m[3 * rr + c] - em.m[3 * rr + c]) / (2 * h);
    }
    double mj[27];
    to_array(SO3::jacob_dexpe_de(mw), mj);
    double er = 0, em = 0;
    for (int i = 0; i < 27; i++) {
      er = std::fmax(er, double(hp_abs(jd[i] - J[i])));
      em = std::fmax(em, double(hp_abs(mj[i] - J[i])));
    }
    rep.deviation("SO<3>::jacob_dexpe_de ignores its argument", "float128 FD of exp, 1e-15", er, 1e-15, em);
  }

  // Eq. 10.11: MRPT replaces it by a constant below theta = 4.47e-3; ill-conditioned near pi.
  if (th <= 3.0) {
    double jl[27];
    rep.ok("so3_jacob_dlogv_dv", rigid_so3_jacob_dlogv_dv(mr, jl));
    double mj[27];
    to_array(SO3::jacob_dlogv_dv(SO3::exp(mw)), mj);
    hp ref[27];
    qdlogv(mr, ref);
    rep.with_reference("so3_jacob_dlogv_dv (eq. 10.11)", "SO<3>::jacob_dlogv_dv constant branch (theta < 4.5e-3)", jl,
                       mj, ref, 27);
  }
}

int main() {
  Rng rng(1789);
  std::vector<std::array<double, 3>> ws;
  const double axis[3] = {0.3 / 1.0, -0.8, 0.52};
  double an = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  std::vector<double> thetas = {0, 1e-12, 1e-10, 1e-8, 1e-7, 1e-6 * (1 - 1e-9), 1e-6, 1e-4, 4e-3, 4.5e-3, 1e-2, 0.3, 1, 2, 3};
  for (int k = 1; k <= 12; k++) thetas.push_back(M_PI - std::pow(10.0, -k));
  thetas.push_back(M_PI);
  for (double t : thetas) ws.push_back({axis[0] / an * t, axis[1] / an * t, axis[2] / an * t});
  for (auto& p : lie_poses()) {
    rigid_pose3d rp = rpose(p);
    double w[3];
    rep.ok("log", rigid_so3_log(rp.rot, w));
    ws.push_back({w[0], w[1], w[2]});
  }
  for (int i = 0; i < N_RANDOM; i++) {
    double a[3] = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]), t = rng.uniform(0, M_PI);
    if (i % 5 == 0) t = std::pow(10.0, rng.uniform(-9, -1));
    ws.push_back({a[0] / n * t, a[1] / n * t, a[2] / n * t});
  }
  for (size_t i = 0; i < ws.size(); i++) so3_case(ws[i].data(), i < 600);
  // vee_RmRt of any matrix (MRPT takes any 3x3): 10,000 matrices, entries of
  // magnitude 1e-300 to 1e300, and the zero and identity matrices.
  for (int i = 0; i < N_RANDOM + 2; i++) {
    double m[9], v[3];
    mrpt::math::CMatrixDouble33 mm;
    for (int k = 0; k < 9; k++) {
      m[k] = i == N_RANDOM ? 0.0 : i == N_RANDOM + 1 ? (k % 4 == 0) : rng.uniform(-1, 1) * std::pow(10.0, rng.uniform(-300, 300));
      mm(k / 3, k % 3) = m[k];
    }
    rep.ok("so3_vee_rmrt", rigid_so3_vee_rmrt(m, v));
    auto mv = SO3::vee_RmRt(mm);
    double mva[3] = {mv[0], mv[1], mv[2]};
    rep.values("so3_vee_rmrt (SO<3>::vee_RmRt) of any 3x3", v, mva, 3);
    // rigid_so3_vee: the vee of the skew part, half of vee_RmRt (exact in binary).
    double h[3], half[3] = {mva[0] / 2, mva[1] / 2, mva[2] / 2};
    if (std::fabs(mva[0]) + std::fabs(mva[1]) + std::fabs(mva[2]) < 1e300) {
      rep.ok("so3_vee", rigid_so3_vee(m, h));
      rep.values("so3_vee = SO<3>::vee_RmRt / 2", h, half, 3);
    }
  }
  // skew_symmetric3: the hat of 10,000 vectors.
  for (int i = 0; i < N_RANDOM; i++) {
    double w[3] = {rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)}, hat[9], mh[9];
    rep.ok("so3_hat", rigid_so3_hat(w, hat));
    auto mm = mrpt::math::skew_symmetric3(mrpt::math::CVectorFixedDouble<3>(w));
    to_array(mm, mh);
    rep.values("so3_hat (skew_symmetric3)", hat, mh, 9, 0);
  }

  // SE(3): the pseudo exp/log are MRPT's; rigid_se3_exp is the true exponential.
  std::vector<CPose3D> poses = lie_poses();
  for (int i = 0; i < N_RANDOM; i++)
    poses.emplace_back(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-M_PI, M_PI),
                       rng.uniform(-M_PI / 2, M_PI / 2), rng.uniform(-M_PI, M_PI));
  for (size_t i = 0; i < poses.size(); i++) {
    const CPose3D& m = poses[i];
    const CPose3D& d = poses[(i + 1) % poses.size()];
    rigid_pose3d p = rpose(m), q = rpose(d), e;
    double xi[6], j[144];
    rep.ok("pseudo_log", rigid_se3_pseudo_log(&p, xi));
    auto mxi = SE3::log(m);
    double mxa[6];
    for (int k = 0; k < 6; k++) mxa[k] = mxi[k];
    double wn = std::sqrt(xi[3] * xi[3] + xi[4] * xi[4] + xi[5] * xi[5]);
    if (wn < M_PI - 3e-7) rep.values("se3_pseudo_log (SE<3>::log)", xi, mxa, 6);
    rep.ok("pseudo_exp", rigid_se3_pseudo_exp(xi, &e));
    CPose3D me = SE3::exp(mxi);
    double ea[12] = {e.rot[0], e.rot[1], e.rot[2], e.rot[3], e.rot[4], e.rot[5], e.rot[6], e.rot[7], e.rot[8], e.x, e.y, e.z};
    double eb[12];
    to_array(me.getRotationMatrix(), eb);
    eb[9] = me.x();
    eb[10] = me.y();
    eb[11] = me.z();
    rep.values("se3_pseudo_exp (SE<3>::exp)", ea, eb, 12);
    if (i < 600) {
      // The true exponential differs from MRPT's by V(w) on the translation: check it in __float128.
      rep.ok("exp", rigid_se3_exp(xi, &e));
      hp w[3] = {xi[3], xi[4], xi[5]};
      Q3 R, J;
      qseries(w, R, J);
      double er = 0, em = 0, tn = 1;
      hp tq[3];
      for (int k = 0; k < 3; k++) {
        tq[k] = J.m[3 * k] * xi[0] + J.m[3 * k + 1] * xi[1] + J.m[3 * k + 2] * xi[2];
        tn = std::fmax(tn, double(hp_abs(tq[k])));
      }
      for (int k = 0; k < 3; k++) {  // normwise: relative to max(1, |t|)
        double te = k == 0 ? e.x : k == 1 ? e.y : e.z;
        er = std::fmax(er, double(hp_abs(te - tq[k])) / tn);
        em = std::fmax(em, double(hp_abs(eb[9 + k] - tq[k])) / tn);
      }
      for (int k = 0; k < 9; k++) er = std::fmax(er, double(hp_abs(e.rot[k] - R.m[k])));
      rep.deviation("SE<3>::exp is the pseudo-exponential (t passed through)", "true exp vs float128 series, 2e-15",
                    er, 2e-15, em);
    }
    rep.ok("dexped", rigid_se3_jacob_dexped_de(&p, j));
    mat_vs("se3_jacob_dexped_de (jacob_dexpeD_de)", j, SE3::jacob_dexpeD_de(m));
    rep.ok("ddexpe", rigid_se3_jacob_ddexpe_de(&p, j));
    mat_vs("se3_jacob_ddexpe_de (jacob_dDexpe_de)", j, SE3::jacob_dDexpe_de(m));
    rep.ok("daexped", rigid_se3_jacob_daexped_de(&p, &q, j));
    mat_vs("se3_jacob_daexped_de (jacob_dAexpeD_de)", j, SE3::jacob_dAexpeD_de(m, d));
    rep.ok("dab_da", rigid_se3_jacob_dab_da(&p, &q, j));
    mat_vs("se3_jacob_dab_da (jacob_dAB_dA)", j, SE3::jacob_dAB_dA(m, d));
    rep.ok("dab_db", rigid_se3_jacob_dab_db(&p, &q, j));
    mat_vs("se3_jacob_dab_db (jacob_dAB_dB)", j, SE3::jacob_dAB_dB(m, d));
    if (i == 0) {
      rep.ok("dexpe", rigid_se3_jacob_dexpe_de(j));
      mat_vs("se3_jacob_dexpe_de at 0 (eq. 10.10)", j, SE3::jacob_dexpe_de(mrpt::math::CVectorFixedDouble<6>()));
    }
  }

  // jacob_dDinvP1invP2_de1e2 on all 13^3 triples of MRPT's test (every fourth
  // D in a reduced run: valgrind's). Where rigid and MRPT differ, both are
  // checked against central differences of the definition
  // pseudo-log(Dinv (P1 e^e1)^-1 (P2 e^e2)) (h = 1e-6, truncation ~1e-11).
  auto lp = lie_poses();
  const size_t d_step = N_RANDOM < 10000 ? 4 : 1;
  auto plog = [&](const rigid_pose3d& a, const rigid_pose3d& p1, const rigid_pose3d& p2, double* out) {
    rigid_pose3d t1, t2;
    rep.ok("inverse_compose", rigid_pose3d_inverse_compose_from(&p2, &p1, &t1));  // p1^-1 p2
    rep.ok("compose", rigid_pose3d_compose_from(&a, &t1, &t2));
    rep.ok("pseudo_log", rigid_se3_pseudo_log(&t2, out));
  };
  auto perturbed = [&](const rigid_pose3d& p, int k, double h) {
    double dx[6] = {0, 0, 0, 0, 0, 0};
    dx[k] = h;
    rigid_pose3d e, out;
    rep.ok("exp", rigid_se3_exp(dx, &e));
    rep.ok("compose", rigid_pose3d_compose_from(&p, &e, &out));
    return out;
  };
  for (size_t di = 0; di < lp.size(); di += d_step)
    for (auto& p1 : lp)
      for (auto& p2 : lp) {
        CPose3D dinv = -lp[di];
        rigid_pose3d a = rpose(dinv), b = rpose(p1), c = rpose(p2);
        double j1[36], j2[36];
        rep.ok("ddinvp1invp2", rigid_se3_jacob_ddinvp1invp2_de1e2(&a, &b, &c, j1, j2));
        mrpt::math::CMatrixDouble66 m1, m2;
        SE3::jacob_dDinvP1invP2_de1e2(dinv, p1, p2, m1, m2);
        double ma1[36], ma2[36], d = 0;
        to_array(m1, ma1);
        to_array(m2, ma2);
        for (int k = 0; k < 36; k++) d = std::fmax(d, std::fmax(std::fabs(j1[k] - ma1[k]), std::fabs(j2[k] - ma2[k])));
        if (d <= TOL) {
          rep.values("se3_jacob_ddinvp1invp2_de1e2: df_de1", j1, ma1, 36);
          rep.values("se3_jacob_ddinvp1invp2_de1e2: df_de2", j2, ma2, 36);
          continue;
        }
        const double h = 1e-6;
        double e = 0, em = 0, scale = 1;
        for (int k = 0; k < 36; k++) scale = std::fmax(scale, std::fmax(std::fabs(j1[k]), std::fabs(j2[k])));
        for (int k = 0; k < 6; k++) {
          double xp[6], xm[6];
          plog(a, perturbed(b, k, h), c, xp);
          plog(a, perturbed(b, k, -h), c, xm);
          for (int r = 0; r < 6; r++) {
            double fd = (xp[r] - xm[r]) / (2 * h);
            e = std::fmax(e, std::fabs(j1[6 * r + k] - fd));
            em = std::fmax(em, std::fabs(ma1[6 * r + k] - fd));
          }
          plog(a, b, perturbed(c, k, h), xp);
          plog(a, b, perturbed(c, k, -h), xm);
          for (int r = 0; r < 6; r++) {
            double fd = (xp[r] - xm[r]) / (2 * h);
            e = std::fmax(e, std::fabs(j2[6 * r + k] - fd));
            em = std::fmax(em, std::fabs(ma2[6 * r + k] - fd));
          }
        }
        double wm[3];
        rigid_pose3d t1, t2;
        rep.ok("c", rigid_pose3d_inverse_compose_from(&c, &b, &t1));
        rep.ok("c", rigid_pose3d_compose_from(&a, &t1, &t2));
        rep.ok("log", rigid_so3_log(t2.rot, wm));
        double th = std::sqrt(wm[0] * wm[0] + wm[1] * wm[1] + wm[2] * wm[2]);
        rep.deviation(th < 4.48e-3 ? "jacob_dDinvP1invP2_de1e2, theta(M) < 4.5e-3 (constant 10.11)"
                                   : "jacob_dDinvP1invP2_de1e2, theta(M) near pi (acos in 10.11)",
                      "central differences, 1e-8 rel", e / scale, 1e-8, em / scale);
      }
  return rep.finish();
}

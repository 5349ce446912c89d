// rigid_quaternion_* against mrpt::math::CQuaternionDouble on MRPT's
// unit-test inputs, the edge list and 10,000 fixed-seed random quaternions.
// Where MRPT loses digits (its acos-based ln, its q->YPR band, its inf
// Jacobian at the lock) rigid is checked against a long-double reference or
// finite differences instead.
#include "compare.hpp"

using mrpt::math::CMatrixDouble33;
using mrpt::math::CMatrixDouble44;
using mrpt::math::CQuaternionDouble;
using namespace cmp;

static Report rep("CQuaternion");

static CQuaternionDouble mq(const rigid_quaternion& q) {
  CQuaternionDouble m(mrpt::math::UNINITIALIZED_QUATERNION);
  m.r(q.qr);
  m.x(q.qx);
  m.y(q.qy);
  m.z(q.qz);
  return m;
}

// MRPT's q->YPR formulas (tutorial 2.9-2.10, non-degenerate) and their raw
// Jacobian (errata 2.13) in __float128 at q/|q|: the exact values.
static hp rpy_reference(const rigid_quaternion& q, hp ypr[3], hp J[12]) {
  hp r = q.qr, x = q.qx, y = q.qy, z = q.qz;
  hp n = hp_sqrt(r * r + x * x + y * y + z * z);  // exactly unit, as the formulas assume
  r /= n;
  x /= n;
  y /= n;
  z /= n;
  hp n1 = 2 * (r * z + x * y), d1 = 1 - 2 * (y * y + z * z);
  hp n3 = 2 * (r * x + y * z), d3 = 1 - 2 * (x * x + y * y);
  hp dl = r * y - x * z;
  // cos(pitch) = sqrt(1 - 4 dl^2), written without its cancellation near the lock.
  hp a = hp_hypot(r + y, x - z), b = hp_hypot(r - y, x + z), cp = 2 * a * b / (a * a + b * b);
  ypr[0] = hp_atan2(n1, d1);
  ypr[1] = hp_asin(2 * dl);
  ypr[2] = hp_atan2(n3, d3);
  hp dn1[4] = {2 * z, 2 * y, 2 * x, 2 * r}, dd1[4] = {0, 0, -4 * y, -4 * z};
  hp dn3[4] = {2 * x, 2 * r, 2 * z, 2 * y}, dd3[4] = {0, -4 * x, -4 * y, 0};
  hp dp[4] = {2 * y, -2 * z, 2 * r, -2 * x};
  for (int c = 0; c < 4; c++) {
    J[c] = (d1 * dn1[c] - n1 * dd1[c]) / (n1 * n1 + d1 * d1);
    J[4 + c] = dp[c] / cp;
    J[8 + c] = (d3 * dn3[c] - n3 * dd3[c]) / (n3 * n3 + d3 * d3);
  }
  return cp;
}

static void unit_ops(const rigid_quaternion& q) {
  CQuaternionDouble m = mq(q);
  double a[16], b[16];
  rigid_point3d p = {1.5, -2.0, 0.7}, g;
  rep.ok("rotate_point", rigid_quaternion_rotate_point(&q, &p, &g));
  m.rotatePoint(p.x, p.y, p.z, b[0], b[1], b[2]);
  rep.values("rotate_point", &g.x, b, 3);
  rep.ok("inverse_rotate_point", rigid_quaternion_inverse_rotate_point(&q, &p, &g));
  m.inverseRotatePoint(p.x, p.y, p.z, b[0], b[1], b[2]);
  rep.values("inverse_rotate_point", &g.x, b, 3);
  rep.ok("rotation_matrix", rigid_quaternion_rotation_matrix(&q, a));
  CMatrixDouble33 R;
  m.rotationMatrix(R);
  to_array(R, b);
  rep.values("rotation_matrix 3x3", a, b, 9);
  rigid_quaternion c;
  rep.ok("conj", rigid_quaternion_conj(&q, &c));
  CQuaternionDouble mc;
  m.conj(mc);
  double mca[4] = {mc.r(), mc.x(), mc.y(), mc.z()};
  rep.values("conj", &c.qr, mca, 4);

  // ln: MRPT uses 2·acos(qr)/|v|; the reference is 2·atan2(|v|, qr)/|v| in hp.
  double w[3];
  rep.ok("ln", rigid_quaternion_ln(&q, w));
  mrpt::math::CVectorFixedDouble<3> mw;
  m.ln(mw);
  double mwa[3] = {mw[0], mw[1], mw[2]};
  hp vx = q.qx, vy = q.qy, vz = q.qz, nv = hp_sqrt(vx * vx + vy * vy + vz * vz);
  hp k = nv == 0 ? hp(2) : 2 * hp_atan2(nv, hp(q.qr)) / nv;
  hp wref[3] = {k * vx, k * vy, k * vz};
  rep.with_reference("ln (rotation vector)", "ln: MRPT's acos loses digits", w, mwa, wref, 3);

  // q -> YPR and its Jacobian.
  double ypr[3], J[12];
  rep.ok("rpy_and_jacobian", rigid_quaternion_rpy_and_jacobian(&q, &ypr[2], &ypr[1], &ypr[0], J));
  double mr, mp, my;
  mrpt::math::CMatrixFixed<double, 3, 4> mJ;
  m.rpy_and_jacobian(mr, mp, my, &mJ, false);
  double mypr[3] = {my, mp, mr}, mJa[12];
  to_array(mJ, mJa);
  double dl = q.qr * q.qy - q.qx * q.qz;
  double exact[9], ra[9], rm[9];
  rep.ok("rotation_matrix", rigid_quaternion_rotation_matrix(&q, exact));
  ypr_matrix(ypr[0], ypr[1], ypr[2], ra);
  ypr_matrix(my, mp, mr, rm);
  hp yref[3], Jref[12];
  hp cos_pitch = rpy_reference(q, yref, Jref);
  if (std::fabs(dl) <= 0.49999) {
    for (int i = 0; i < 3; i++) rep.angle("rpy_and_jacobian: yaw/pitch/roll", ypr[i], mypr[i]);
    bool mfinite = true;
    for (double v : mJa) mfinite = mfinite && std::isfinite(v);
    rep.with_reference("rpy_and_jacobian: dr_dq 3x4",
                       mfinite ? "rpy Jacobian near the band: MRPT's sqrt(1-4D^2) cancels"
                               : "rpy Jacobian NaN at yaw or roll = +-90 deg (MRPT divides by 0)",
                       J, mJa, Jref, 12);
  } else {
    rep.deviation("rpy in MRPT's 0.49999 band: angles", "R(ypr) vs R(q), 2e-15 rad", rotation_distance(ra, exact),
                  2e-15, rotation_distance(rm, exact));
    double delta = double(cos_pitch);  // = pi/2 - |pitch| to first order
    bool mfinite = true;
    for (double v : mJa) mfinite = mfinite && std::isfinite(v);
    if (delta > 0) {
      // The exact Jacobian of the formulas (its entries grow as 1/delta).
      double scale = 0, e = 0, em = 0;
      for (int i = 0; i < 12; i++) scale = std::fmax(scale, double(hp_abs(Jref[i])));
      for (int i = 0; i < 12; i++) {
        e = std::fmax(e, double(hp_abs(J[i] - Jref[i])) / scale);
        em = std::fmax(em, mfinite ? double(hp_abs(mJa[i] - Jref[i])) / scale : INFINITY);
      }
      rep.deviation("rpy Jacobian in MRPT's band (MRPT: degenerate branch)", "float128 ref, 1e-14 rel", e, 1e-14,
                    em);
    } else {
      // Exact lock: yaw row (+-2qx, -+2qr, 0, 0)/(qr^2+qx^2), other rows 0 (errata 2.13, MRPT #1290).
      double sg = ypr[1] > 0 ? 1 : -1, d = q.qr * q.qr + q.qx * q.qx, e = 0;
      double expect[12] = {sg * 2 * q.qx / d, -sg * 2 * q.qr / d, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
      for (int i = 0; i < 12; i++) e = std::fmax(e, std::fabs(J[i] - expect[i]) / std::fmax(1.0, std::fabs(expect[i])));
      rep.deviation("rpy Jacobian at the exact lock (MRPT 2.5.8: inf, #1289)", "errata 2.13 limit, 1e-15", e,
                    1e-15, mfinite ? 0 : INFINITY);
    }
  }
}

int main() {
  Rng rng(31337);
  std::vector<rigid_quaternion> unit;
  for (auto& s : all_poses(5)) unit.push_back(quaternion_of(s.yaw, s.pitch, s.roll));
  // The band: pitch within 0.37 deg of the lock, and the exact lock.
  for (int i = 0; i < 500; i++) {
    double d = std::pow(10.0, rng.uniform(-12, -2.2)), s = i % 2 ? 1 : -1;
    unit.push_back(quaternion_of(rng.uniform(-3, 3), s * (M_PI / 2 - d), rng.uniform(-3, 3)));
  }
  for (auto& e : edge_quaternions()) unit.push_back(e);
  for (int i = 0; i < N_RANDOM; i++) unit.push_back(random_unit_quaternion(rng));
  for (auto& q : unit) unit_ops(q);

  // Any norm: normalize, normalizationJacobian; products.
  for (size_t i = 0; i < unit.size(); i++) {
    double s = rng.uniform(0.5, 2.0);
    rigid_quaternion q = {s * unit[i].qr, s * unit[i].qx, s * unit[i].qy, s * unit[i].qz}, n;
    CQuaternionDouble m = mq(q);
    rep.ok("normalize", rigid_quaternion_normalize(&q, &n));
    m.normalize();
    double ma[4] = {m.r(), m.x(), m.y(), m.z()};
    rep.values("normalize (qr >= 0)", &n.qr, ma, 4);
    double J[16], mJa[16];
    rep.ok("normalization_jacobian", rigid_quaternion_normalization_jacobian(&q, J));
    CMatrixDouble44 mJ;
    mq(q).normalizationJacobian(mJ);
    to_array(mJ, mJa);
    rep.values("normalization_jacobian 4x4", J, mJa, 16);
    const rigid_quaternion& b = unit[(i + 1) % unit.size()];
    rigid_quaternion c;
    rep.ok("cross_product", rigid_quaternion_cross_product(&q, &b, &c));
    CQuaternionDouble mc;
    mc.crossProduct(mq(q), mq(b));
    double mca[4] = {mc.r(), mc.x(), mc.y(), mc.z()};
    rep.values("cross_product (normalized, qr >= 0)", &c.qr, mca, 4);
  }

  // exp of rotation vectors: random, tiny (MRPT's Taylor branch below 1e-6) and MRPT's test vectors.
  std::vector<std::array<double, 3>> vs = {{0, 0, 0},       {1, 0, 0},        {-1, 0, 0},       {0, 1, 0},
                                           {0, -1, 0},      {0, 0, 1},        {0, 0, -1},       {1e-3, 0, 0},
                                           {-1e-3, 0, 0},   {0, 1e-3, 0},     {0, 0, -1e-3},    {-.1, .2, .3},
                                           {-.1, -.2, .3},  {-.1, -.2, -.3},  {-.1, .2, -.3},   {.1, .2, -.3},
                                           {.1, .2, .3}};
  for (int i = 0; i < N_RANDOM; i++) {
    double s = i % 3 == 0 ? std::pow(10.0, rng.uniform(-12, -5)) : rng.uniform(0, M_PI) / std::sqrt(3.0);
    vs.push_back({s * rng.uniform(-1, 1), s * rng.uniform(-1, 1), s * rng.uniform(-1, 1)});
  }
  for (auto& v : vs) {
    rigid_quaternion q;
    rep.ok("exp", rigid_quaternion_exp(v.data(), &q));
    mrpt::math::CVectorFixedDouble<3> mv;
    for (int k = 0; k < 3; k++) mv[k] = v[k];
    CQuaternionDouble m = CQuaternionDouble::exp(mv);
    double ma[4] = {m.r(), m.x(), m.y(), m.z()};
    hp th = hp_sqrt(hp(v[0]) * v[0] + hp(v[1]) * v[1] + hp(v[2]) * v[2]);
    hp k = th == 0 ? hp(0.5) : hp_sin(th / 2) / th;
    hp ref[4] = {hp_cos(th / 2), k * v[0], k * v[1], k * v[2]};
    rep.with_reference("exp", "exp: MRPT's Taylor branch (theta < 1e-6)", &q.qr, ma, ref, 4);
    // ln near the identity, and of -q (qr < 0, same rotation).
    for (double sg : {1.0, -1.0}) {
      rigid_quaternion qs = {sg * q.qr, sg * q.qx, sg * q.qy, sg * q.qz};
      double w[3];
      rep.ok("ln", rigid_quaternion_ln(&qs, w));
      mrpt::math::CVectorFixedDouble<3> mw;
      mq(qs).ln(mw);
      double mwa[3] = {mw[0], mw[1], mw[2]};
      hp vx = qs.qx, vy = qs.qy, vz = qs.qz, nv = hp_sqrt(vx * vx + vy * vy + vz * vz);
      hp kk = nv == 0 ? hp(2) : 2 * hp_atan2(nv, hp(qs.qr)) / nv;
      hp wref[3] = {kk * vx, kk * vy, kk * vz};
      rep.with_reference(sg > 0 ? "ln of exp(v)" : "ln of -exp(v) (qr < 0)",
                         sg > 0 ? "ln near the identity: MRPT's acos" : "ln, qr < 0, |q_v| < 1e-7: MRPT returns 2 q_v",
                         w, mwa, wref, 3);
    }
  }
  return rep.finish();
}

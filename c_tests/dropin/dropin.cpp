// One C++ program, compiled twice: against MRPT 2.5.8 (-DRIGID_DROPIN_MRPT)
// and against rigid.hpp. It uses only MRPT's names (CPose3D, CPose3DQuat,
// CQuaternionDouble, TPoint3D, CMatrixDouble44, ...) through two namespace
// aliases, prints every result, and scripts/compare_dropin.py requires the
// two outputs to agree line for line (labels equal, numbers within 1e-12
// relative). Its cases follow MRPT's unit tests of these classes
// (libs/poses/src/CPose3D_unittest.cpp, CPose3DQuat_unittest.cpp,
// CQuaternion_unittest.cpp, Lie/LieTraits_unittest.cpp,
// CPose3D{,Quat}PDFGaussian_unittest.cpp: their pose list, compositions, inverses, point
// compositions with Jacobians, conversions), written from MRPT's documented
// behaviour, plus 1,000 fixed-seed random poses. Inputs where rigid is
// documented to differ from MRPT (docs/deviations.md: near gimbal lock, near
// θ = π, small θ for the log Jacobian, SO(3)'s dexpe_de away from 0,
// unnormalized quaternions, the Gaussian compositions whose quaternion
// product has qr < 0) are left out.
#ifdef RIGID_DROPIN_MRPT
#include <mrpt/math/CMatrixFixed.h>
#include <mrpt/math/CQuaternion.h>
#include <mrpt/math/TPoint3D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/poses/CPose3DQuat.h>
#include <mrpt/poses/CPose3DQuatPDFGaussian.h>
#include <mrpt/poses/CPose3DPDFGaussianInf.h>
#include <mrpt/poses/Lie/SE.h>
#include <mrpt/poses/Lie/SO.h>
#include <mrpt/math/slerp.h>
#include <mrpt/poses/CPose3DInterpolator.h>
#include <mrpt/poses/SO_SE_average.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/math/CMatrixDynamic.h>
#include <mrpt/math/CVectorDynamic.h>
#include <mrpt/math/TPose3D.h>
#include <mrpt/math/num_jacobian.h>
#include <mrpt/math/transform_gaussian.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/poses/CPoint3D.h>

#include <Eigen/Dense>
namespace P = mrpt::poses;
namespace M = mrpt::math;
namespace K = mrpt;
#else
#include <Eigen/Dense>

#include "rigid.hpp"
namespace P = rigid::poses;
namespace M = rigid::math;
namespace K = rigid;
#endif

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

static const double DEG = M_PI / 180.0;

static void out(const char* label, std::initializer_list<double> v) {
  std::printf("%s", label);
  for (double x : v) std::printf(" %.17g", x);
  std::printf("\n");
}

template <class MAT>
static void out_matrix(const char* label, const MAT& m, int rows, int cols) {
  std::printf("%s", label);
  for (int r = 0; r < rows; r++)
    for (int c = 0; c < cols; c++) std::printf(" %.17g", m(r, c));
  std::printf("\n");
}

static void out_pose(const char* label, const P::CPose3D& p) {
  M::CMatrixDouble44 h;
  p.getHomogeneousMatrix(h);
  out_matrix(label, h, 3, 4);
}

static void out_quat_pose(const char* label, const P::CPose3DQuat& p) {
  out(label, {p.x(), p.y(), p.z(), p.quat().r(), p.quat().x(), p.quat().y(), p.quat().z()});
}

static bool away_from_lock(double pitch) { return std::fabs(std::fabs(pitch) - M_PI / 2) > 1.0 * DEG; }

// The MRPT members rigid.hpp adds for MRPT's own code (MRPT's unit tests use
// them): points, TPose3D, the quaternion as a 4-vector, the matrix members,
// templated outputs of any container, the 12-vector of a perturbed R.
static void mrpt_face(const P::CPose3D& a, const P::CPose3D& b) {
  const P::CPoint3D p(b.x(), -b.z(), b.y());
  const P::CPoint3D ap = a + p, pa = p - a;
  out("CPose3D + CPoint3D, CPoint3D - CPose3D", {ap.x(), ap.y(), ap.z(), pa.x(), pa.y(), pa.z()});
  const P::CPose3DQuat qa(a);
  const P::CPoint3D qp = qa + p, pq = p - qa;
  out("CPose3DQuat + CPoint3D, CPoint3D - CPose3DQuat", {qp.x(), qp.y(), qp.z(), pq.x(), pq.y(), pq.z()});
  const P::CPose3D pb = p + b;
  out_pose("CPoint3D + CPose3D", pb);
  const P::CPoint3D sum = p + ap, dif = p - ap;
  out("CPoint3D +, -, distanceTo, norm",
      {sum.x(), sum.y(), sum.z(), dif.x(), dif.y(), dif.z(), p.distanceTo(ap), p.norm(), p.distance3DTo(1, 2, 3)});
  const auto pv = p.asVectorVal();
  out("CPoint3D::asVectorVal", {pv[0], pv[1], pv[2]});

  const M::TPose3D t = a.asTPose();
  M::CMatrixDouble44 h, hi;
  t.getHomogeneousMatrix(h);
  t.getInverseHomogeneousMatrix(hi);
  out_matrix("TPose3D::getHomogeneousMatrix", h, 4, 4);
  out_matrix("TPose3D::getInverseHomogeneousMatrix", hi, 4, 4);
  M::CMatrixDouble33 r;
  t.getRotationMatrix(r);
  out_matrix("TPose3D::getRotationMatrix", r, 3, 3);
  const M::TPoint3D l(0.3, -1.2, 2.5);
  const M::TPoint3D g = t.composePoint(l), li = t.inverseComposePoint(g);
  out("TPose3D::composePoint, inverseComposePoint", {g.x, g.y, g.z, li.x, li.y, li.z});
  M::TPose3D tc;
  t.composePose(b.asTPose(), tc);
  if (away_from_lock(tc.pitch)) out_pose("TPose3D::composePose", P::CPose3D(tc));
  M::CQuaternionDouble tq;
  t.getAsQuaternion(tq);
  out("TPose3D::getAsQuaternion", {tq.r(), tq.x(), tq.y(), tq.z()});
  out("TPose3D::operator[], norm", {t[0], t[1], t[2], t[3], t[4], t[5], t.norm()});
  if (away_from_lock(t.pitch)) {
    M::TPose3D th;
    th.fromHomogeneousMatrix(h);
    double yaw, pitch, roll;
    M::TPose3D::SO3_to_yaw_pitch_roll(r, yaw, pitch, roll);
    out("TPose3D::fromHomogeneousMatrix, SO3_to_yaw_pitch_roll", {th.x, th.y, th.z, th.yaw, th.pitch, th.roll, yaw, pitch, roll});
  }
  const M::TPoint3D s = g + l, d = g - l, m = g * 2.5;
  out("TPoint3D +, -, *, norm, sqrNorm, distanceTo", {s.x, s.y, s.z, d.x, d.y, d.z, m.x, m.y, m.z, g.norm(), g.sqrNorm(), g.distanceTo(l)});
  out("TPoint3D ==, !=", {double(g == g), double(g == l), double(g != l)});
  {
    std::ostringstream os;  // the text is a label: compared byte for byte
    os << "operator<< " << a << " " << qa << " " << p << " " << t;
    out(os.str().c_str(), {});
  }

  // The quaternion as a 4-vector; ln into containers that must be resized.
  M::CQuaternionDouble q1, q2;
  a.getAsQuaternion(q1);
  b.getAsQuaternion(q2);
  const auto qd = q1 - q2;
  out("CQuaternion - CQuaternion, sum_abs, norm", {qd[0], qd[1], qd[2], qd[3], (q1 - q2).array().abs().sum(), q1.norm()});
  std::vector<double> lnv;
  q1.ln(lnv);
  const auto lnr = q1.ln<std::vector<double>>();
  M::CVectorDouble lnd;
  q1.ln(lnd);
  out("CQuaternion::ln<std::vector>, <CVectorDouble>", {double(lnv.size()), lnv[0], lnv[1], lnv[2], lnr[2], double(lnd.size()), lnd[1]});
  M::CQuaternionDouble qw = q1;
  qw.r() = q2.r();
  qw[1] = q2.x();
  out("CQuaternion r() =, [1] =", {qw.r(), qw.x(), qw.y(), qw.z()});
  std::vector<double> v12(12);
  a.getAs12Vector(v12);
  out("getAs12Vector<std::vector>", {v12[0], v12[4], v12[8], v12[9], v12[11]});

  // A 12-vector off SO(3) by 1e-6 (MRPT's numeric Jacobians): R stored as given.
  M::CVectorFixedDouble<12> v;
  a.getAs12Vector(v);
  v[4] += 1e-6;
  P::CPose3D off;
  off.setFrom12Vector(v);
  out_matrix("setFrom12Vector(R + 1e-6)", off.getRotationMatrix(), 3, 3);

  // Matrix members.
  const M::CMatrixDouble44 ha = a.getHomogeneousMatrixVal<M::CMatrixDouble44>(),
                           hb = b.getHomogeneousMatrixVal<M::CMatrixDouble44>();
  const M::CMatrixDouble44 hs = ha + hb, hd = ha - hb;
  out("CMatrixFixed +, -, sum_abs, norm_inf, sum, det", {hs(0, 1), hd(2, 3), (ha - hb).sum_abs(), hd.norm_inf(), hd.sum(), ha.det()});
  M::CMatrixDouble44 hp;
  hp = ha.asEigen() * hb.asEigen();
  out_matrix("CMatrixFixed asEigen() * asEigen()", hp, 4, 4);
  M::CMatrixDouble66 big;
  big.setZero();
  big.insertMatrix(1, 2, r);
  big.insertMatrixTransposed(3, 0, r);
  out_matrix("CMatrixFixed::insertMatrix, insertMatrixTransposed", big, 6, 6);
  const auto blk = ha.extractMatrix<2, 3>(1, 1);
  out_matrix("CMatrixFixed::extractMatrix<2, 3>(1, 1)", blk, 2, 3);
  M::CMatrixFixed<double, 6, 2> A;
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 2; j++) A(i, j) = ha(i % 4, (i + j) % 4) - 0.5 * j;
  M::CMatrixDouble66 aat;
  aat.matProductOf_AAt(A);
  out_matrix("CMatrixFixed::matProductOf_AAt", aat, 6, 6);
  M::CMatrixDouble33 rt = r;
  rt.sum_At(r);
  out_matrix("CMatrixFixed::sum_At", rt, 3, 3);
  out("CMatrixFixed::maximumDiagonal, minimumDiagonal, trace", {ha.maximumDiagonal(), ha.minimumDiagonal(), ha.trace()});
  const M::CMatrixDouble44 I4 = M::CMatrixDouble44::Identity();
  out("(HM * HMi - I).array().abs().sum()", {(ha.asEigen() * a.getInverseHomogeneousMatrixVal<M::CMatrixDouble44>().asEigen() - I4.asEigen()).array().abs().sum()});
}

// Matrix text, numeric Jacobians and the Gaussian transforms (MRPT's
// functions of mrpt-math that its pose tests call).
static void square_fn(const M::CVectorFixedDouble<3>& x, const double& k, M::CVectorFixedDouble<2>& y) {
  y[0] = k * x[0] * x[1] + std::sin(x[2]);
  y[1] = x[0] * x[0] - std::cos(x[1] * x[2]);
}

static void math_helpers() {
  M::CMatrixDouble22 I2;
  I2.setIdentity();
  out(("CMatrixFixed::asString " + I2.asString()).c_str(), {});
  M::CMatrixDouble33 mm;
  const bool ok = mm.fromMatlabStringFormat("[1 2 3; 4 5 6; 7 8 10]");
  out_matrix("fromMatlabStringFormat", mm, 3, 3);
  M::CMatrixDouble22 m2;
  const bool bad = m2.fromMatlabStringFormat("[1 2 3; 4 5 6]");
  out("fromMatlabStringFormat ok, wrong size", {double(ok), double(bad)});
  out(("inMatlabFormat " + mm.inMatlabFormat()).c_str(), {});
  const double vals[] = {1, 2, 3, 4, 5, 6};
  const M::CMatrixFixed<double, 2, 3> fromArray(vals);
  out_matrix("CMatrixFixed(const double[6])", fromArray, 2, 3);
  const M::CVectorFixedDouble<3> b3(mm.asEigen().col(0));
  const auto xs = mm.lu_solve(b3);
  out("lu_solve", {xs[0], xs[1], xs[2]});
  M::CMatrixDouble dyn(2, 3);
  dyn(1, 2) = 5;
  out("CMatrixDouble(2, 3)", {double(dyn.rows()), double(dyn.cols()), dyn(1, 2), dyn.sum_abs()});
  for (double ang : {-10.0, -M_PI, -3.0, 0.0, 3.0, M_PI, 7.5, 1e6})
    out("wrapToPi wrapTo2Pi", {ang, M::wrapToPi(ang), M::wrapTo2Pi(ang)});
  using namespace K::literals;
  out("DEG2RAD RAD2DEG _deg square", {K::DEG2RAD(30.0), K::RAD2DEG(0.5), 45.0_deg, K::square(1.5)});

  const M::CVectorFixedDouble<3> x0(std::array<double, 3>{0.3, -0.7, 1.1}.data());
  const M::CVectorFixedDouble<3> inc(std::array<double, 3>{1e-6, 1e-6, 1e-6}.data());
  M::CMatrixFixed<double, 2, 3> J;
  M::estimateJacobian(x0,
                      std::function<void(const M::CVectorFixedDouble<3>&, const double&, M::CVectorFixedDouble<2>&)>(&square_fn),
                      inc, 2.0, J);
  out_matrix("estimateJacobian", J, 2, 3);
  M::CMatrixDouble33 cov;
  cov.setZero();
  cov(0, 0) = 0.04, cov(1, 1) = 0.09, cov(2, 2) = 0.01, cov(0, 1) = cov(1, 0) = 0.01;
  M::CVectorFixedDouble<2> ym;
  M::CMatrixDouble22 yc;
  M::transform_gaussian_linear(x0, cov, &square_fn, 2.0, ym, yc, inc);
  out("transform_gaussian_linear", {ym[0], ym[1], yc(0, 0), yc(0, 1), yc(1, 1)});
  M::transform_gaussian_unscented(x0, cov, &square_fn, 2.0, ym, yc);
  out("transform_gaussian_unscented", {ym[0], ym[1], yc(0, 0), yc(0, 1), yc(1, 1)});
}

// The same fixed-seed sequence in both builds.
struct Lcg {
  uint64_t s;
  double uniform(double a, double b) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return a + (b - a) * double(s >> 11) * (1.0 / 9007199254740992.0);
  }
};

static void pose_pair(const P::CPose3D& a, const P::CPose3D& b) {
  out_pose("a+b", a + b);
  out_pose("a-b", a - b);
  out_pose("-a", -a);
  P::CPose3D c = a;
  c += b;
  out_pose("a+=b", c);
  c.composeFrom(a, b);
  out_pose("composeFrom", c);
  c.inverseComposeFrom(a, b);
  out_pose("inverseComposeFrom", c);
  c = a;
  c.inverse();
  out_pose("inverse", c);
  out("a==b a==a a!=b", {double(a == b), double(a == a), double(a != b)});
  out("distanceTo sqrDistanceTo distance3DTo norm",
      {a.distanceTo(b), a.sqrDistanceTo(b), a.distance3DTo(1, -2, 3), a.norm()});
  if (away_from_lock(a.pitch()) && away_from_lock(b.pitch())) {
    out("distanceEuclidean6D", {a.distanceEuclidean6D(b)});
    // The text is a label: compared byte for byte.
    out(("asString " + a.asString()).c_str(), {});
    out_pose("FromString(asString)", P::CPose3D::FromString(a.asString()));
  }

  // Spherical coordinates of a point off b's position; isHorizontal.
  const M::TPoint3D sp(b.x() + 0.31, b.y() - 0.17, b.z() + 0.23);
  double range, yaw, pitch;
  a.sphericalCoordinates(sp, range, yaw, pitch);
  out("sphericalCoordinates", {range, yaw, pitch});
  if (away_from_lock(a.pitch()))
    out("isHorizontal(0, 0.05, 0.5, 1.6)",
        {double(a.isHorizontal()), double(a.isHorizontal(0.05)), double(a.isHorizontal(0.5)), double(a.isHorizontal(1.6))});
  {
    P::CPose3DQuat qa(a);
    M::CMatrixFixed<double, 3, 3> jp;
    M::CMatrixFixed<double, 3, 7> jq;
    qa.sphericalCoordinates(sp, range, yaw, pitch, &jp, &jq);
    out("CPose3DQuat::sphericalCoordinates", {range, yaw, pitch});
    out_matrix("CPose3DQuat::sphericalCoordinates dryp_dpoint", jp, 3, 3);
    out_matrix("CPose3DQuat::sphericalCoordinates dryp_dpose", jq, 3, 7);
  }
  // SLERP of the two rotations, away from MRPT's linear band (|q0·q1| > 1 − 5e-7).
  {
    M::CQuaternionDouble q0, q1, q;
    a.getAsQuaternion(q0);
    b.getAsQuaternion(q1);
    double dot = q0.r() * q1.r() + q0.x() * q1.x() + q0.y() * q1.y() + q0.z() * q1.z();
    if (std::fabs(dot) < 0.999) {
      M::slerp(q0, q1, 0.3, q);
      out("slerp(CQuaternion) 0.3", {q.r(), q.x(), q.y(), q.z()});
      M::TPose3D t, ty;
      M::slerp(a.asTPose(), b.asTPose(), 0.7, t);
      M::slerp_ypr(a.asTPose(), b.asTPose(), 0.7, ty);
      if (away_from_lock(t.pitch)) {
        out_pose("slerp(TPose3D) 0.7", P::CPose3D(t));
        out_pose("slerp_ypr 0.7", P::CPose3D(ty));
      }
    }
  }

  double gx, gy, gz, lx, ly, lz;
  M::CMatrixDouble33 dp;
  M::CMatrixDouble36 dpose, dse3;
  a.composePoint(b.x(), b.y(), b.z(), gx, gy, gz, dp, dpose, dse3);
  out("composePoint", {gx, gy, gz});
  out_matrix("composePoint df_dpoint", dp, 3, 3);
  out_matrix("composePoint df_dpose", dpose, 3, 6);
  out_matrix("composePoint df_dse3", dse3, 3, 6);
  a.composePoint(b.x(), b.y(), b.z(), gx, gy, gz, std::nullopt, dpose, std::nullopt, true);
  out_matrix("composePoint small_rot df_dpose", dpose, 3, 6);
  a.inverseComposePoint(b.x(), b.y(), b.z(), lx, ly, lz, dp, dpose, dse3);
  out("inverseComposePoint", {lx, ly, lz});
  out_matrix("inverseComposePoint df_dpoint", dp, 3, 3);
  out_matrix("inverseComposePoint df_dpose", dpose, 3, 6);
  out_matrix("inverseComposePoint df_dse3", dse3, 3, 6);
  M::TPoint3D g = a.composePoint(M::TPoint3D(b.x(), b.y(), b.z()));
  M::TPoint3D l = a.inverseComposePoint(g);
  out("composePoint TPoint3D, back", {g.x, g.y, g.z, l.x, l.y, l.z});
  M::TVector3D v = a.rotateVector(M::TVector3D(1, -2, 0.5)), w = a.inverseRotateVector(v);
  out("rotateVector, inverseRotateVector", {v.x, v.y, v.z, w.x, w.y, w.z});

  M::CMatrixDouble44 hi;
  a.getInverseHomogeneousMatrix(hi);
  out_matrix("getInverseHomogeneousMatrix", hi, 4, 4);
  M::CMatrixDouble33 r = a.getRotationMatrix();
  out_matrix("getRotationMatrix", r, 3, 3);
  M::CQuaternionDouble q;
  M::CMatrixDouble43 dq;
  a.getAsQuaternion(q, dq);
  out("getAsQuaternion", {q.r(), q.x(), q.y(), q.z()});
  out_matrix("getAsQuaternion dq_dr", dq, 4, 3);
  out("yaw pitch roll", {a.yaw(), a.pitch(), a.roll()});
  out("operator[]", {a[0], a[1], a[2], a[3], a[4], a[5]});
  P::CPose3D ab = a + b;
  if (away_from_lock(ab.pitch())) {
    double y, p, ro;
    ab.getYawPitchRoll(y, p, ro);
    out("getYawPitchRoll of a+b", {y, p, ro});
  }
  P::CPose3D fromh(a.getHomogeneousMatrixVal<M::CMatrixDouble44>());
  out_pose("CPose3D(CMatrixDouble44)", fromh);
  if (away_from_lock(a.pitch())) out_pose("CPose3D(q, x, y, z)", P::CPose3D(q, a.x(), a.y(), a.z()));

  // The quaternion pose.
  P::CPose3DQuat qa(a), qb(b);
  out_quat_pose("CPose3DQuat(CPose3D)", qa);
  out(("CPose3DQuat asString " + qa.asString()).c_str(), {});
  out_quat_pose("CPose3DQuat FromString(asString)", P::CPose3DQuat::FromString(qa.asString()));
  out_quat_pose("qa+qb", qa + qb);
  out_quat_pose("qa-qb", qa - qb);
  out_quat_pose("-qa", -qa);
  P::CPose3DQuat qc = qa;
  qc += qb;
  out_quat_pose("qa+=qb", qc);
  qc = qa;
  qc -= qb;
  out_quat_pose("qa-=qb", qc);
  qc = qa;
  qc.inverse();
  out_quat_pose("qa.inverse()", qc);
  out("qa==qb qa==qa qa!=qb", {double(qa == qb), double(qa == qa), double(qa != qb)});
  out("CPose3DQuat distanceTo sqrDistanceTo distance3DTo norm",
      {qa.distanceTo(qb), qa.sqrDistanceTo(qb), qa.distance3DTo(1, -2, 3), qa.norm()});
  M::CMatrixFixed<double, 3, 3> qdp;
  M::CMatrixFixed<double, 3, 7> qdpose;
  qa.composePoint(b.x(), b.y(), b.z(), gx, gy, gz, &qdp, &qdpose);
  out("CPose3DQuat::composePoint", {gx, gy, gz});
  out_matrix("CPose3DQuat::composePoint df_dpoint", qdp, 3, 3);
  out_matrix("CPose3DQuat::composePoint df_dpose", qdpose, 3, 7);
  qa.inverseComposePoint(gx, gy, gz, lx, ly, lz, &qdp, &qdpose);
  out("CPose3DQuat::inverseComposePoint", {lx, ly, lz});
  out_matrix("CPose3DQuat::inverseComposePoint df_dpoint", qdp, 3, 3);
  out_matrix("CPose3DQuat::inverseComposePoint df_dpose", qdpose, 3, 7);
  M::CMatrixDouble44 qh;
  qa.getHomogeneousMatrix(qh);
  out_matrix("CPose3DQuat::getHomogeneousMatrix", qh, 4, 4);
  out_pose("CPose3D(CPose3DQuat)", P::CPose3D(qa));
  M::TPoint3D qg = qa + M::TPoint3D(1, 2, 3);
  out("CPose3DQuat + TPoint3D", {qg.x, qg.y, qg.z});

  // The quaternion.
  M::CQuaternionDouble qq = qa.quat(), qbq = qb.quat(), x;
  x.crossProduct(qq, qbq);
  out("crossProduct", {x.r(), x.x(), x.y(), x.z()});
  qq.rotatePoint(1, 2, 3, gx, gy, gz);
  qq.inverseRotatePoint(gx, gy, gz, lx, ly, lz);
  out("rotatePoint, inverseRotatePoint", {gx, gy, gz, lx, ly, lz});
  out_matrix("rotationMatrix", qq.rotationMatrix<M::CMatrixDouble33>(), 3, 3);
  M::CQuaternionDouble cj = qq.conj();
  out("conj", {cj.r(), cj.x(), cj.y(), cj.z()});
  if (away_from_lock(a.pitch())) {
    double ro, pi, ya;
    M::CMatrixFixed<double, 3, 4> dr;
    qq.rpy_and_jacobian(ro, pi, ya, &dr, false);
    out("rpy_and_jacobian", {ro, pi, ya});
    out_matrix("rpy_and_jacobian dr_dq", dr, 3, 4);
    qq.rpy(ro, pi, ya);
    out("rpy", {ro, pi, ya});
  }
  M::CMatrixFixed<double, 4, 4> nj;
  qq.normalizationJacobian(nj);
  out_matrix("normalizationJacobian", nj, 4, 4);
  std::vector<double> lnv(3);
  qq.ln(lnv);
  if (std::sqrt(lnv[0] * lnv[0] + lnv[1] * lnv[1] + lnv[2] * lnv[2]) > 1e-2) {  // MRPT's acos loses digits below
    out("ln", {lnv[0], lnv[1], lnv[2]});
    M::CQuaternionDouble e = M::CQuaternionDouble::exp(lnv);
    out("exp(ln)", {e.r(), e.x(), e.y(), e.z()});
  }
}

static double norm3(double a, double b, double c) { return std::sqrt(a * a + b * b + c * c); }

static void lie(const P::CPose3D& a, const P::CPose3D& b, const P::CPose3D& c) {
  using SO3 = P::Lie::SO<3>;
  using SE3 = P::Lie::SE<3>;
  SO3::tangent_vector w;
  w[0] = b.x() / 10, w[1] = b.y() / 10, w[2] = b.z() / 10;
  SO3::type r = SO3::exp(w);
  out_matrix("SO<3>::exp", r, 3, 3);
  SO3::tangent_vector lw = SO3::log(r);
  double th = norm3(lw[0], lw[1], lw[2]);
  if (th < M_PI - 1e-6) out_matrix("SO<3>::log(exp)", lw, 3, 1);
  out_matrix("SO<3>::vee_RmRt", SO3::vee_RmRt(r), 3, 1);
  if (th > 1e-2 && th < 3) out_matrix("SO<3>::jacob_dlogv_dv", SO3::jacob_dlogv_dv(r), 3, 9);
  SO3::tangent_vector zero;
  zero[0] = zero[1] = zero[2] = 0;
  out_matrix("SO<3>::jacob_dexpe_de(0)", SO3::jacob_dexpe_de(zero), 9, 3);
  out_matrix("SO<3>::fromYPR", SO3::fromYPR(a.yaw(), a.pitch(), a.roll()), 3, 3);

  SE3::tangent_vector xi;
  for (int k = 0; k < 3; k++) xi[k] = (&w[0])[k] * 10, xi[k + 3] = w[k];
  out_pose("SE<3>::exp", SE3::exp(xi));
  SE3::tangent_vector v = SE3::log(a);
  double tha = norm3(v[3], v[4], v[5]);
  if (tha < M_PI - 1e-6) out_matrix("SE<3>::log", v, 6, 1);
  out_matrix("SE<3>::jacob_dexpe_de", SE3::jacob_dexpe_de(xi), 12, 6);
  out_matrix("SE<3>::jacob_dexpeD_de", SE3::jacob_dexpeD_de(a), 12, 6);
  out_matrix("SE<3>::jacob_dDexpe_de", SE3::jacob_dDexpe_de(a), 12, 6);
  out_matrix("SE<3>::jacob_dAexpeD_de", SE3::jacob_dAexpeD_de(a, b), 12, 6);
  out_matrix("SE<3>::jacob_dAB_dA", SE3::jacob_dAB_dA(a, b), 12, 12);
  out_matrix("SE<3>::jacob_dAB_dB", SE3::jacob_dAB_dB(a, b), 12, 12);
  if (tha > 1e-2 && tha < 3) out_matrix("SE<3>::jacob_dlogv_dv", SE3::jacob_dlogv_dv(a), 6, 12);
  SE3::tangent_vector m = SE3::log(a + (-b) + c);
  if (norm3(m[3], m[4], m[5]) < 3) {
    SE3::matrix_TxT j1, j2;
    SE3::jacob_dDinvP1invP2_de1e2(a, b, c, j1, j2);
    out_matrix("SE<3>::jacob_dDinvP1invP2_de1e2 df_de1", j1, 6, 6);
    out_matrix("SE<3>::jacob_dDinvP1invP2_de1e2 df_de2", j2, 6, 6);
  }
}

// A random SPD covariance L·Lᵀ, the same in both builds.
template <class MAT>
static MAT random_cov(Lcg& rng, int n, double scale) {
  double l[7][7] = {};
  for (int i = 0; i < n; i++)
    for (int j = 0; j <= i; j++) l[i][j] = i == j ? rng.uniform(0.5, 1.0) * scale : rng.uniform(-0.5, 0.5) * scale;
  MAT c;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      double v = 0;
      for (int k = 0; k < n; k++) v += l[i][k] * l[j][k];
      c(i, j) = v;
    }
  return c;
}

// qr of the raw product p ⊗ q (MRPT's 7D Jacobians miss the flip when it is < 0).
static double product_qr(const M::CQuaternionDouble& p, const M::CQuaternionDouble& q) {
  return p.r() * q.r() - p.x() * q.x() - p.y() * q.y() - p.z() * q.z();
}

static M::CQuaternionDouble quat_of(const P::CPose3D& p) {
  M::CQuaternionDouble q;
  p.getAsQuaternion(q);
  return q;
}

static M::CQuaternionDouble conj_of(const M::CQuaternionDouble& q) {
  M::CQuaternionDouble c = q;
  c.x(-q.x()), c.y(-q.y()), c.z(-q.z());
  return c;
}

static void out_pdf(const char* label, const P::CPose3DPDFGaussian& g) {
  std::printf("%s mean", label);
  out_pose("", g.mean);
  std::printf("%s cov", label);
  out_matrix("", g.cov, 6, 6);
}

static void out_qpdf(const char* label, const P::CPose3DQuatPDFGaussian& g) {
  std::printf("%s mean", label);
  out_quat_pose("", g.mean);
  std::printf("%s cov", label);
  out_matrix("", g.cov, 7, 7);
}

static void gaussians(Lcg& rng, const P::CPose3D& a, const P::CPose3D& b) {
  P::CPose3DPDFGaussian A(a, random_cov<M::CMatrixDouble66>(rng, 6, 0.1)), B(b, random_cov<M::CMatrixDouble66>(rng, 6, 0.2));
  M::CQuaternionDouble qa = quat_of(a), qb = quat_of(b);
  bool lock = !away_from_lock((a + b).pitch()) || !away_from_lock((b + a).pitch()) || !away_from_lock((a - b).pitch());
  if (lock || !away_from_lock(a.pitch()) || !away_from_lock(b.pitch())) return;
  if (product_qr(qa, qb) > 0) {
    out_pdf("6D a+b", A + B);
    P::CPose3DPDFGaussian C = A;
    C += b;
    out_pdf("6D a+=pose", C);
  }
  if (product_qr(conj_of(qb), qa) > 0) out_pdf("6D a-b", A - B);
  if (qa.r() > 0) out_pdf("6D -a", -A);
  if (product_qr(qb, qa) > 0) {
    P::CPose3DPDFGaussian C = A;
    C.changeCoordinatesReference(b);
    out_pdf("6D changeCoordinatesReference", C);
  }
  out("6D mahalanobisDistanceTo", {A.mahalanobisDistanceTo(B)});
  out("6D getCovarianceEntropy", {A.getCovarianceEntropy()});
  {
    M::CMatrixDouble66 inf, dfx, dfu;
    A.getInformationMatrix(inf);
    out_matrix("6D getInformationMatrix", inf, 6, 6);
    // jacobiansPoseComposition: compared in mrpt_pdf, away from the angles
    // where MRPT's route through 7D flips a sign (docs/deviations.md).
    P::CPose3DPDFGaussian::jacobiansPoseComposition(a, b, dfx, dfu);
    if (product_qr(qa, qb) > 0) out_matrix("6D jacobiansPoseComposition df_du", dfu, 6, 6);
    out("distance2DTo distance2DToSquare distance3DToSquare",
        {a.distance2DTo(1, 2), a.distance2DToSquare(1, 2), a.distance3DToSquare(1, 2, 3)});
  }
  {  // The information form where MRPT computes it right (docs/deviations.md).
    P::CPose3DPDFGaussianInf IA, IB;
    IA.copyFrom(A);
    IB.copyFrom(B);
    out_matrix("6D Inf copyFrom cov_inv", IA.cov_inv, 6, 6);
    M::CMatrixDouble66 c;
    P::CPose3D m;
    std::tie(c, m) = IA.getCovarianceAndMean();
    out_matrix("6D Inf getCovarianceAndMean cov", c, 6, 6);
    if (product_qr(qa, qb) > 0) {
      P::CPose3DPDFGaussianInf S = IA;
      S += IB;
      out_pose("6D Inf += mean", S.mean);
      std::tie(c, m) = S.getCovarianceAndMean();  // the covariance: the inverse's rounding is amplified
      out_matrix("6D Inf += cov", c, 6, 6);
    }
    if (product_qr(qb, qa) > 0) {
      P::CPose3DPDFGaussianInf S = IA;
      S.changeCoordinatesReference(b);
      std::tie(c, m) = S.getCovarianceAndMean();
      out_matrix("6D Inf changeCoordinatesReference cov", c, 6, 6);
    }
  }

  P::CPose3DQuatPDFGaussian QA(A), QB(B);
  out_qpdf("7D from 6D", QA);
  M::CQuaternionDouble pa = QA.mean.quat(), pb = QB.mean.quat();
  if (product_qr(pa, pb) > 0) {
    out_qpdf("7D a+b", QA + QB);
    P::CPose3DQuatPDFGaussian C = QA;
    C += QB.mean;
    out_qpdf("7D a+=pose", C);
    out_pdf("6D from 7D a+b", P::CPose3DPDFGaussian(QA + QB));
  }
  if (product_qr(conj_of(pb), pa) > 0) out_qpdf("7D a-b", QA - QB);
  out_qpdf("7D -a", -QA);
  out_matrix("7D inverseJacobian", QA.inverseJacobian(), 7, 7);
  {  // evaluatePDF of a full-rank 7x7 (a converted one has rank 6: docs/deviations.md)
    P::CPose3DQuatPDFGaussian F(QA.mean, random_cov<M::CMatrixFixed<double, 7, 7>>(rng, 7, 0.1));
    P::CPose3DQuat x = QB.mean;
    out("7D evaluatePDF evaluateNormalizedPDF getCovarianceEntropy",
        {F.evaluatePDF(F.mean), F.evaluateNormalizedPDF(F.mean), F.getCovarianceEntropy()});
    out("7D evaluateNormalizedPDF elsewhere", {F.evaluateNormalizedPDF(x)});
  }
  if (product_qr(pb, pa) > 0) {
    P::CPose3DQuatPDFGaussian C = QA;
    C.changeCoordinatesReference(QB.mean);
    out_qpdf("7D changeCoordinatesReference", C);
  }
}

int main() {
  const double list[][6] = {{0, 0, 0, 0, 0, 0},       {1, 2, 3, 0, 0, 0},        {1, 2, 3, 10, 0, 0},
                            {1, 2, 3, 0, 1, 0},       {1, 2, 3, 0, 0, 1},        {1, 2, 3, 80, 5, 5},
                            {1, 2, 3, -20, -30, -40}, {1, 2, 3, -45, 10, 70},    {1, 2, 3, 40, -5, 25},
                            {1, 2, 3, 40, 20, -15},   {-6, 2, 3, 40, 20, 15},    {6, -5, 3, 40, 20, 15},
                            {6, 2, -9, 40, 20, 15},   {0, 8, 5, -45, 10, 70},    {1, 0, 5, -45, 10, 70},
                            {1, 8, 0, -45, 10, 70},   {1, 2, 3, 90, 0, 0},       {1, 2, 3, -30, 10, 60},
                            {1, 2, 3, 179, 0, 60},    {1, 2, 3, -179, 0, 60},    {2, -5, 8, 40, -5, 25},
                            {-10, 4, -8, 20, 9, 0},   {1, 2, 3, 10, -50, -40},   {0, 0, 0, 10, 30, -20},
                            {0, 0, 0, 30, -20, 10},   {0, 0, 0, 20, 30, 40},     {0, 0, 0, -30, 10, 60},
                            {0, 0, 0, -10, -20, -30}, {1, 2, 3, 200, -100, 400}};
  math_helpers();
  std::vector<P::CPose3D> poses;
  for (auto& v : list) poses.emplace_back(v[0], v[1], v[2], v[3] * DEG, v[4] * DEG, v[5] * DEG);
  Lcg rng{2025};
  for (int i = 0; i < 1000; i++) {
    double x = rng.uniform(-10, 10), y = rng.uniform(-10, 10), z = rng.uniform(-10, 10);
    double yaw = rng.uniform(-M_PI, M_PI), pitch = rng.uniform(-1.5, 1.5), roll = rng.uniform(-M_PI, M_PI);
    poses.emplace_back(x, y, z, yaw, pitch, roll);
  }
  for (size_t i = 0; i < poses.size(); i++) {
    pose_pair(poses[i], poses[(i * 7 + 3) % poses.size()]);
    mrpt_face(poses[i], poses[(i * 7 + 3) % poses.size()]);
    lie(poses[i], poses[(i * 7 + 3) % poses.size()], poses[(i * 13 + 5) % poses.size()]);
    gaussians(rng, poses[i], poses[(i * 7 + 3) % poses.size()]);
  }

  // SE_average<3> / SO_average<3> of 5 weighted poses clustered around each
  // pose (as a filter's particles; a spread set makes Σw·R ill-conditioned,
  // where MRPT loses digits: docs/deviations.md).
  for (size_t i = 0; i < poses.size(); i += 3) {
    P::SE_average<3> se;
    P::SO_average<3> so;
    for (size_t k = 0; k < 5; k++) {
      const double d = 0.05 * (double(k) - 2);
      const P::CPose3D pk = poses[i] + P::CPose3D(d, -d, 2 * d, 0.3 * d, -0.5 * d, 0.7 * d);
      se.append(pk, 0.5 + 0.25 * double(k));
      so.append(pk.getRotationMatrix(), 0.5 + 0.25 * double(k));
    }
    P::CPose3D m;
    se.get_average(m);
    out_pose("SE_average<3>", m);
    out_matrix("SO_average<3>", so.get_average(), 3, 3);
  }

  // CPose3DInterpolator: a path of 400 poses (|pitch| < 1.2), 2,000 queries
  // per method, with and without a max time step.
  {
    Lcg prng{77};
    std::vector<std::pair<int64_t, M::TPose3D>> path;
    int64_t tick = 10000000;
    for (int k = 0; k < 400; k++) {
      tick += 100000 * (1 + int64_t(prng.uniform(0, 10))) + (k % 40 == 39 ? 30000000 : 0);
      path.push_back({tick, M::TPose3D(prng.uniform(-10, 10), prng.uniform(-10, 10), prng.uniform(-2, 2),
                                       prng.uniform(-M_PI, M_PI), prng.uniform(-1.2, 1.2), prng.uniform(-M_PI, M_PI))});
    }
    for (int method = 0; method < 7; method++)
      for (int64_t maxt : {int64_t(0), int64_t(15000000)}) {
        P::CPose3DInterpolator pi;
        pi.setInterpolationMethod(P::TInterpolatorMethod(method));
        if (maxt) pi.setMaxTimeInterpolation(K::Clock::duration(maxt));
        for (auto& e : path) pi.insert(K::Clock::time_point(K::Clock::duration(e.first)), e.second);
        // imSplineSlerp away from the first two and the last segments (docs/deviations.md).
        const int64_t lo = method == 6 ? path[2].first + 1 : path.front().first - 20000000;
        const int64_t hi = method == 6 ? path[path.size() - 2].first : path.back().first + 20000000;
        for (int q = 0; q < 2000; q++) {
          int64_t t = lo + int64_t(prng.uniform(0, double(hi - lo)));
          if (q % 100 == 0) t = path[size_t(q / 100) * 17 % path.size()].first;  // stored times
          P::CPose3D ip;
          bool valid = false;
          pi.interpolate(K::Clock::time_point(K::Clock::duration(t)), ip, valid);
          if (valid && !away_from_lock(ip.pitch())) continue;
          out("interpolate valid", {double(valid)});
          if (valid) out_pose("interpolate", ip);
          M::TPose3D tp;
          pi.interpolate(K::Clock::time_point(K::Clock::duration(t)), tp, valid);
          if (valid && method < 5) out("interpolate TPose3D x y z", {tp.x, tp.y, tp.z});
        }
      }
  }

  // Constructors and statics.
  out_pose("Identity", P::CPose3D::Identity());
  out_pose("FromXYZYawPitchRoll", P::CPose3D::FromXYZYawPitchRoll(1, 2, 3, 0.1, 0.2, 0.3));
  out_pose("FromYawPitchRoll", P::CPose3D::FromYawPitchRoll(0.1, -0.2, 0.3));
  out_pose("FromTranslation", P::CPose3D::FromTranslation(1, 2, 3));
  P::CPose3D s;
  s.setFromValues(1, 2, 3, 4, 5, 6);  // wrapped
  out("setFromValues wrapped", {s.yaw(), s.pitch(), s.roll()});
  s.x(7);
  s.y() = 8;
  out("x(v), y() =", {s.x(), s.y(), s.z()});
  M::CQuaternionDouble qn(-0.5, 0.5, -0.5, 0.5);  // r < 0 is flipped
  out("CQuaternion(r < 0)", {qn.r(), qn.x(), qn.y(), qn.z()});
  out_quat_pose("CPose3DQuat(x, y, z, q)", P::CPose3DQuat(1, 2, 3, qn));
  out_quat_pose("CPose3DQuat()", P::CPose3DQuat());
  try {
    M::CQuaternionDouble bad(2, 0, 0, 0);
    out("CQuaternion(2, 0, 0, 0) did not throw", {bad.r()});
  } catch (const std::logic_error&) {
    out("CQuaternion(2, 0, 0, 0) throws std::logic_error", {});
  }

  // Text: MRPT's unit-test strings (CPose3D_unittest FromStringAndHomogeneousMatrixRef).
  out_pose("FromString([1 2 3 30 10 60])", P::CPose3D::FromString("[1 2 3 30 10 60]"));
  out_pose("FromString(spaces, tab, newline)", P::CPose3D::FromString(" \t[1  2\t3 30 10 -60]\n"));
  out_pose("FromString(wrapped degrees)", P::CPose3D::FromString("[1 2 3 400 -100 200.5]"));
  s.fromStringRaw("4 5 6 -30 45 90");
  out_pose("fromStringRaw", s);
  out(("asString(CPose3D(1,2,3,0.5,0.1,-0.2)) " + P::CPose3D(1, 2, 3, 0.5, 0.1, -0.2).asString()).c_str(), {});
  out_quat_pose("CPose3DQuat::FromString", P::CPose3DQuat::FromString("[0.02 1.04 -0.8 1 0 0 0]"));
  P::CPose3DQuat qs;
  qs.fromStringRaw("1 2 3 0.5 0.5 -0.5 0.5");
  out(("CPose3DQuat fromStringRaw asString " + qs.asString()).c_str(), {});
  for (const char* t : {"[1 2 oops]", "[1 2 3 30 10]", "1 2 3 30 10 60", "[1 2 3 30 10 60 70]", "[]", "[1 2 3 nan 0 0]"}) {
    try {
      s.fromString(t);
      out((std::string("fromString did not throw: ") + t).c_str(), {});
    } catch (const std::exception&) {
      out((std::string("fromString throws: ") + t).c_str(), {});
    }
  }
  return 0;
}

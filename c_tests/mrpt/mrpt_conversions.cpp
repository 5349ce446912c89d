// Conversions among YPR, rotation matrix and quaternion against MRPT 2.5.8
// (SO<3>::fromYPR, TPose3D::SO3_to_yaw_pitch_roll, TPose3D::getAsQuaternion,
// CPose3D(R).getAsQuaternion, wrapToPi), MRPT's own Quat_vs_YPR ground truth,
// and the round trips at gimbal lock where rigid is more accurate.
#include <mrpt/math/TPose3D.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/poses/Lie/SO.h>

#include "compare.hpp"

using mrpt::math::CMatrixDouble33;
using mrpt::math::TPose3D;
using mrpt::poses::CPose3D;
using namespace cmp;

static Report rep("conversions");

static rigid_pose3d from_rot(const double* r) {
  rigid_pose3d p;
  double t[3] = {0, 0, 0};
  rep.ok("from_rotation_and_translation", rigid_pose3d_from_rotation_and_translation(r, t, &p));
  return p;
}

int main() {
  Rng rng(4242);
  for (auto& s : all_poses(4243)) {
    // YPR -> R (eq. 2.18) and YPR -> q with dq/dypr (eq. 2.3-2.8).
    rigid_pose3d p;
    rep.ok("from_xyz_yaw_pitch_roll", rigid_pose3d_from_xyz_yaw_pitch_roll(0, 0, 0, s.yaw, s.pitch, s.roll, &p));
    double mr[9];
    to_array(mrpt::poses::Lie::SO<3>::fromYPR(s.yaw, s.pitch, s.roll), mr);
    rep.values("YPR -> R (SO<3>::fromYPR)", p.rot, mr, 9);
    rigid_quaternion q;
    double dq[12], mdq[12];
    rep.ok("get_as_quaternion", rigid_pose3d_get_as_quaternion(&p, &q, dq));
    mrpt::math::CQuaternionDouble mq;
    mrpt::math::CMatrixFixed<double, 4, 3> mj;
    TPose3D(0, 0, 0, p.yaw, p.pitch, p.roll).getAsQuaternion(mq, mj);
    double mqa[4] = {mq.r(), mq.x(), mq.y(), mq.z()};
    rep.values("YPR -> q (TPose3D::getAsQuaternion)", &q.qr, mqa, 4);
    to_array(mj, mdq);
    rep.values("YPR -> q: dq_dr 4x3", dq, mdq, 12);

    // R -> YPR: MRPT's SO3_to_yaw_pitch_roll vs rigid's Shepperd + half-angle route.
    rigid_pose3d pm = from_rot(p.rot);
    double a[3], b[3];
    rep.ok("get_yaw_pitch_roll", rigid_pose3d_get_yaw_pitch_roll(&pm, &a[0], &a[1], &a[2]));
    CMatrixDouble33 R;
    for (int i = 0; i < 9; i++) R(i / 3, i % 3) = p.rot[i];
    TPose3D::SO3_to_yaw_pitch_roll(R, b[0], b[1], b[2]);
    double ra[9], rb[9];
    ypr_matrix(a[0], a[1], a[2], ra);
    ypr_matrix(b[0], b[1], b[2], rb);
    if (std::cos(b[1]) > 1e-3) {
      for (int i = 0; i < 3; i++) rep.angle("R -> YPR (TPose3D::SO3_to_yaw_pitch_roll)", a[i], b[i]);
    } else {
      rep.deviation("R -> YPR near the lock: yaw/roll split", "R(ypr) vs R, 2e-15 rad", rotation_distance(ra, p.rot),
                    2e-15, rotation_distance(rb, p.rot));
    }

    // R -> q: MRPT has no direct conversion; CPose3D(R).getAsQuaternion() goes via YPR.
    rigid_quaternion qs;
    rep.ok("from_rotation_matrix", rigid_quaternion_from_rotation_matrix(p.rot, &qs));
    mrpt::math::CQuaternionDouble mq2;
    CPose3D(R, mrpt::math::CVectorFixedDouble<3>()).getAsQuaternion(mq2);
    double qa[4] = {qs.qr, qs.qx, qs.qy, qs.qz}, qb[4] = {mq2.r(), mq2.x(), mq2.y(), mq2.z()};
    hp ref[4] = {q.qr, q.qx, q.qy, q.qz};  // R was built from these angles, so q is its quaternion
    for (double* v : {qa, qb})
      if (v[0] * q.qr + v[1] * q.qx + v[2] * q.qy + v[3] * q.qz < 0)
        for (int k = 0; k < 4; k++) v[k] = -v[k];
    rep.with_reference("R -> q (Shepperd vs MRPT's R -> YPR -> q, up to sign)", "R -> q near the lock (MRPT via YPR)",
                       qa, qb, ref, 4);

    // q -> R.
    double rq[9], mrq[9];
    rep.ok("rotation_matrix", rigid_quaternion_rotation_matrix(&q, rq));
    to_array(mq.rotationMatrix<CMatrixDouble33>(), mrq);
    rep.values("q -> R (CQuaternion::rotationMatrix)", rq, mrq, 9);
  }

  // wrapToPi, bit for bit, through the cached angles of a pose.
  std::vector<double> angles = {M_PI, -M_PI, 3 * M_PI, -3 * M_PI, 2 * M_PI, -2 * M_PI, 0, -0.0, 1e-300};
  for (int i = 0; i < N_RANDOM; i++) angles.push_back(rng.uniform(-20, 20));
  for (double x : angles) {
    rigid_pose3d p;
    rep.ok("from_xyz_yaw_pitch_roll", rigid_pose3d_from_xyz_yaw_pitch_roll(0, 0, 0, x, x, x, &p));
    double w = mrpt::math::wrapToPi(x);
    double got[3] = {p.yaw, p.pitch, p.roll}, want[3] = {w, w, w};
    rep.values("wrapToPi of the given angles (bit for bit)", got, want, 3);
    if (got[0] != w) rep.value("wrapToPi exact", 1, 0);
  }

  // MRPT's Quat_vs_YPR ground truth (an online converter, 7 digits): tolerance 1e-4 as MRPT's test.
  struct Gt {
    double ypr[3], q[4] /* qx qy qz qw */, R[9];
  };
  const Gt gt[] = {
      {{0, 0, 0}, {0, 0, 0, 1}, {1, 0, 0, 0, 1, 0, 0, 0, 1}},
      {{90, 0, 0}, {0, 0, 0.7071068, 0.7071068}, {0, -1, 0, 1, 0, 0, 0, 0, 1}},
      {{30, 10, 60},
       {0.4615897, 0.2018243, 0.1811979, 0.8446119},
       {0.8528686, -0.1197639, 0.5082046, 0.4924039, 0.5082046, -0.7065880, -0.1736482, 0.8528686, 0.4924039}},
      {{-10, -20, -30},
       {-0.2685358, -0.1448781, -0.1276794, 0.9437144},
       {0.9254166, 0.3187958, -0.2048741, -0.1631759, 0.8231729, 0.5438381, 0.3420202, -0.4698463, 0.8137977}},
      {{-179.9995949, -90, 0},
       {0.7071068, 0, 0.7071068, -0.000005},
       {0, 0.0000071, 1, -0.0000071, -1, 0.0000071, 1, -0.0000071, 0}}};
  for (auto& g : gt) {
    rigid_pose3d p;
    rigid_quaternion q;
    rep.ok("gt", rigid_pose3d_from_xyz_yaw_pitch_roll(0, 0, 0, g.ypr[0] * DEG, g.ypr[1] * DEG, g.ypr[2] * DEG, &p));
    rep.ok("gt q", rigid_pose3d_get_as_quaternion(&p, &q, nullptr));
    double qa[4] = {q.qr, q.qx, q.qy, q.qz}, qg[4] = {g.q[3], g.q[0], g.q[1], g.q[2]};
    double e = 0, dot = 0;
    for (int i = 0; i < 4; i++) dot += qa[i] * qg[i];
    for (int i = 0; i < 4; i++) e = std::fmax(e, std::fabs((dot < 0 ? -qa[i] : qa[i]) - qg[i]));
    for (int i = 0; i < 9; i++) e = std::fmax(e, std::fabs(p.rot[i] - g.R[i]));
    double rq[9];
    rep.ok("gt R", rigid_quaternion_rotation_matrix(&q, rq));
    for (int i = 0; i < 9; i++) e = std::fmax(e, std::fabs(rq[i] - g.R[i]));
    rep.deviation("MRPT's Quat_vs_YPR ground truth (7 digits)", "table, 1e-4 as MRPT's test", e, 1e-4, 0);
  }

  // Round trips at gimbal lock on noisy matrices (+-1/2 ulp per entry). Within 1e-3
  // of the lock (cos pitch < 1e-3) rigid goes through the quaternion and stays within
  // 2e-15 rad, where MRPT's R -> YPR (and so R -> YPR -> q) loses yaw-roll (errata
  // N4). Farther out rigid reads the angles off the entries (eq. 2.20/2.22, exact
  // for the given entries, as MRPT), so a noisy matrix comes back within its noise
  // over cos pitch: 3e-16 / cos pitch.
  for (int k = 1; k <= 12; k++) {
    double d = std::pow(10.0, -k);
    for (int i = 0; i < 40; i++) {
      double r0[9], r[9];
      ypr_matrix(rng.uniform(-3, 3), (i % 2 ? 1 : -1) * (M_PI / 2 - d), rng.uniform(-3, 3), r0);
      for (int j = 0; j < 9; j++) r[j] = r0[j] + rng.uniform(-0.5, 0.5) * 2.220446049250313e-16;
      rigid_pose3d p = from_rot(r);
      double a[3], b[3], ra[9], rb[9];
      rep.ok("ypr", rigid_pose3d_get_yaw_pitch_roll(&p, &a[0], &a[1], &a[2]));
      CMatrixDouble33 R;
      for (int j = 0; j < 9; j++) R(j / 3, j % 3) = r[j];
      TPose3D::SO3_to_yaw_pitch_roll(R, b[0], b[1], b[2]);
      ypr_matrix(a[0], a[1], a[2], ra);
      ypr_matrix(b[0], b[1], b[2], rb);
      char name[96];
      std::snprintf(name, sizeof name, "R -> YPR -> R, noisy R, pitch = +-(90 deg - 1e-%d)", k);
      double bound = std::fmax(2e-15, 3e-16 / std::sin(d));
      rep.deviation(name, "R(ypr) vs R, max(2e-15, 3e-16/cos p) rad", rotation_distance(ra, r), bound,
                    rotation_distance(rb, r));
      rigid_quaternion q;
      rep.ok("q", rigid_quaternion_from_rotation_matrix(r, &q));
      double rq[9];
      rep.ok("R(q)", rigid_quaternion_rotation_matrix(&q, rq));
      mrpt::math::CQuaternionDouble mq;
      CPose3D(R, mrpt::math::CVectorFixedDouble<3>()).getAsQuaternion(mq);
      std::snprintf(name, sizeof name, "R -> q -> R, noisy R, pitch = +-(90 deg - 1e-%d)", k);
      rep.deviation(name, "R(q) vs R, 2e-15 rad", rotation_distance(rq, r), 2e-15,
                    rotation_distance(mq.rotationMatrix<CMatrixDouble33>().data(), r));
    }
  }
  return rep.finish();
}

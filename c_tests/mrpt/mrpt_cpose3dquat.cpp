// rigid_pose3d_quat_* against mrpt::poses::CPose3DQuat on MRPT's unit-test
// poses, the edge list (incl. negative-scalar and unnormalized quaternions) and
// 10,000 fixed-seed random poses.
#include "compare.hpp"

using mrpt::math::CMatrixDouble44;
using mrpt::math::CQuaternionDouble;
using mrpt::poses::CPose3D;
using mrpt::poses::CPose3DQuat;
using namespace cmp;

static Report rep("CPose3DQuat");

static void pose_vs(const std::string& what, const rigid_pose3d_quat& p, const CPose3DQuat& m) {
  double a[7] = {p.x, p.y, p.z, p.qr, p.qx, p.qy, p.qz};
  double b[7] = {m.x(), m.y(), m.z(), m.quat().r(), m.quat().x(), m.quat().y(), m.quat().z()};
  rep.values(what + ": translation", a, b, 3);
  rep.values(what + ": quaternion (same sign)", a + 3, b + 3, 4);
}

static void point_ops(const rigid_pose3d_quat& p, const CPose3DQuat& m, const rigid_point3d& l,
                      const std::string& tag) {
  rigid_point3d g;
  double jp[9], jx[21], a[21];
  mrpt::math::CMatrixFixed<double, 3, 3> mjp;
  mrpt::math::CMatrixFixed<double, 3, 7> mjx;
  double gx, gy, gz;
  rep.ok("compose_point", rigid_pose3d_quat_compose_point(&p, &l, &g, jp, jx));
  m.composePoint(l.x, l.y, l.z, gx, gy, gz, &mjp, &mjx);
  double mg[3] = {gx, gy, gz};
  rep.values("compose_point" + tag + ": point", &g.x, mg, 3);
  to_array(mjp, a);
  rep.values("compose_point" + tag + ": df_dpoint 3x3", jp, a, 9);
  to_array(mjx, a);
  rep.values("compose_point" + tag + ": df_dpose 3x7", jx, a, 21);
  rep.ok("inverse_compose_point", rigid_pose3d_quat_inverse_compose_point(&p, &l, &g, jp, jx));
  m.inverseComposePoint(l.x, l.y, l.z, gx, gy, gz, &mjp, &mjx);
  double ml[3] = {gx, gy, gz};
  rep.values("inverse_compose_point" + tag + ": point", &g.x, ml, 3);
  to_array(mjp, a);
  rep.values("inverse_compose_point" + tag + ": df_dpoint 3x3", jp, a, 9);
  to_array(mjx, a);
  rep.values("inverse_compose_point" + tag + ": df_dpose 3x7", jx, a, 21);
}

int main() {
  Rng rng(99);
  auto points = mrpt_points();
  // Quaternions: from every pose of the list (qr of either sign), plus random
  // unit quaternions of either sign.
  std::vector<std::array<double, 7>> inputs;
  for (auto& s : all_poses(77)) {
    rigid_quaternion q = quaternion_of(s.yaw, s.pitch, s.roll);
    inputs.push_back({s.x, s.y, s.z, q.qr, q.qx, q.qy, q.qz});
  }
  for (auto& e : edge_quaternions()) inputs.push_back({1, -2, 3, e.qr, e.qx, e.qy, e.qz});
  for (int i = 0; i < N_RANDOM; i++) {
    rigid_quaternion q = random_unit_quaternion(rng);
    inputs.push_back({rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10), q.qr, q.qx, q.qy, q.qz});
  }

  std::vector<rigid_pose3d_quat> rp;
  std::vector<CPose3DQuat> mp;
  for (auto& in : inputs) {
    // MRPT's CQuaternion(r,x,y,z) flips to qr >= 0; the pose ctor normalizes.
    rigid_quaternion q = {in[3], in[4], in[5], in[6]};
    rigid_pose3d_quat p;
    rep.ok("from_xyz_quaternion", rigid_pose3d_quat_from_xyz_quaternion(in[0], in[1], in[2], &q, &p));
    CPose3DQuat m(in[0], in[1], in[2], CQuaternionDouble(in[3], in[4], in[5], in[6]));
    pose_vs("from_xyz_quaternion", p, m);
    rp.push_back(p);
    mp.push_back(m);

    double hm[16], mh[16];
    rep.ok("get_homogeneous_matrix", rigid_pose3d_quat_get_homogeneous_matrix(&p, hm));
    CMatrixDouble44 M;
    m.getHomogeneousMatrix(M);
    to_array(M, mh);
    rep.values("get_homogeneous_matrix 4x4", hm, mh, 16);

    // From a homogeneous matrix: MRPT goes matrix -> YPR -> q, rigid by Shepperd.
    rigid_pose3d_quat pm;
    rep.ok("from_homogeneous_matrix", rigid_pose3d_quat_from_homogeneous_matrix(hm, &pm));
    CPose3DQuat mm(M);
    double a[4] = {pm.qr, pm.qx, pm.qy, pm.qz}, b[4] = {mm.quat().r(), mm.quat().x(), mm.quat().y(), mm.quat().z()};
    // The exact quaternion of hm is p's own (to rounding of hm): align signs to it.
    hp ref[4] = {p.qr, p.qx, p.qy, p.qz};
    for (double* v : {a, b})
      if (v[0] * p.qr + v[1] * p.qx + v[2] * p.qy + v[3] * p.qz < 0)
        for (int k = 0; k < 4; k++) v[k] = -v[k];
    rep.with_reference("from_homogeneous_matrix: quaternion (up to sign)",
                       "from_homogeneous_matrix near gimbal lock (MRPT via YPR)", a, b, ref, 4);
    double at[3] = {pm.x, pm.y, pm.z}, bt[3] = {mm.x(), mm.y(), mm.z()};
    rep.values("from_homogeneous_matrix: translation", at, bt, 3);

    rigid_point3d l = {rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)};
    point_ops(p, m, l, "");
    point_ops(p, m, points[rp.size() % points.size()], " (MRPT test points)");
  }

  // From a CPose3D: q by the half-angle formulas, sign as MRPT (qr may be < 0).
  for (auto& s : all_poses(78)) {
    rigid_pose3d p;
    rigid_pose3d_quat pq;
    rep.ok("pose", rigid_pose3d_from_xyz_yaw_pitch_roll(s.x, s.y, s.z, s.yaw, s.pitch, s.roll, &p));
    rep.ok("from_pose3d", rigid_pose3d_quat_from_pose3d(&p, &pq));
    pose_vs("from_pose3d", pq, CPose3DQuat(CPose3D(s.x, s.y, s.z, s.yaw, s.pitch, s.roll)));
  }

  // Unnormalized quaternions: MRPT's composePoint rotates by q unnormalized
  // (the point is scaled by |q|^2); rigid rotates by q/|q|.
  for (int i = 0; i < 200; i++) {
    const auto& in = inputs[inputs.size() - 1 - i];
    double s = rng.uniform(0.5, 2.0);
    rigid_pose3d_quat p = {in[0], in[1], in[2], s * in[3], s * in[4], s * in[5], s * in[6]};
    CPose3DQuat m;
    m.x(in[0]);
    m.y(in[1]);
    m.z(in[2]);
    m.quat() = CQuaternionDouble(mrpt::math::UNINITIALIZED_QUATERNION);
    m.quat().r(p.qr);
    m.quat().x(p.qx);
    m.quat().y(p.qy);
    m.quat().z(p.qz);
    rigid_point3d l = {rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)}, g, gu;
    rigid_pose3d_quat unit = {in[0], in[1], in[2], in[3], in[4], in[5], in[6]};
    rep.ok("compose_point", rigid_pose3d_quat_compose_point(&p, &l, &g, nullptr, nullptr));
    rep.ok("compose_point", rigid_pose3d_quat_compose_point(&unit, &l, &gu, nullptr, nullptr));
    double gx, gy, gz;
    m.composePoint(l.x, l.y, l.z, gx, gy, gz);
    double er = std::fmax(std::fabs(g.x - gu.x), std::fmax(std::fabs(g.y - gu.y), std::fabs(g.z - gu.z)));
    double em = std::fmax(std::fabs(gx - gu.x), std::fmax(std::fabs(gy - gu.y), std::fabs(gz - gu.z)));
    rep.deviation("compose_point with unnormalized q (MRPT scales by |q|^2)", "vs the unit-q result, 1e-13", er,
                  1e-13, em);
  }

  for (size_t i = 0; i < rp.size(); i++) {
    size_t j = (i + 1) % rp.size();
    rigid_pose3d_quat c;
    rep.ok("compose_from", rigid_pose3d_quat_compose_from(&rp[i], &rp[j], &c));
    pose_vs("compose_from", c, mp[i] + mp[j]);
    rep.ok("inverse_compose_from", rigid_pose3d_quat_inverse_compose_from(&rp[i], &rp[j], &c));
    pose_vs("inverse_compose_from", c, mp[i] - mp[j]);
    CPose3DQuat mi = mp[i];
    mi.inverse();
    rep.ok("inverse", rigid_pose3d_quat_inverse(&rp[i], &c));
    pose_vs("inverse", c, mi);

    // Distances and norms (CPoseOrPoint's).
    double d;
    rep.ok("sqr_distance_to", rigid_pose3d_quat_sqr_distance_to(&rp[i], &rp[j], &d));
    rep.value("sqr_distance_to (sqrDistanceTo)", d, mp[i].sqrDistanceTo(mp[j]));
    rep.ok("distance_to", rigid_pose3d_quat_distance_to(&rp[i], &rp[j], &d));
    rep.value("distance_to (distanceTo)", d, mp[i].distanceTo(mp[j]));
    rep.ok("distance3d_to", rigid_pose3d_quat_distance3d_to(&rp[i], 1.5, -2, 0.25, &d));
    rep.value("distance3d_to (distance3DTo)", d, mp[i].distance3DTo(1.5, -2, 0.25));
    rep.ok("norm", rigid_pose3d_quat_norm(&rp[i], &d));
    rep.value("norm (norm)", d, mp[i].norm());

    // Equality: MRPT's exact operator==, and up to the quaternion's sign.
    {
      int32_t e[3];
      rigid_pose3d_quat neg = {rp[i].x, rp[i].y, rp[i].z, -rp[i].qr, -rp[i].qx, -rp[i].qy, -rp[i].qz};
      rep.ok("quat_equal", rigid_pose3d_quat_equal(&rp[i], &rp[j], 0, &e[0]));
      rep.ok("quat_equal", rigid_pose3d_quat_equal(&rp[i], &rp[i], 0, &e[1]));
      rep.ok("quat_equal", rigid_pose3d_quat_equal(&rp[i], &neg, 1e-15, &e[2]));
      double a[3] = {double(e[0]), double(e[1]), double(e[2])},
             b[3] = {double(mp[i] == mp[j]), double(mp[i] == mp[i]), 1.0};
      rep.values("quat_equal (operator==; -q within 1e-15 is the same pose)", a, b, 3, 0);
    }
    // sphericalCoordinates with both Jacobians, of two points.
    for (auto& g : {rigid_point3d{mp[j].x() + 0.31, mp[j].y() - 0.17, mp[j].z() + 0.23}, rigid_point3d{1.5, -2, 0.25}}) {
      double r[3], jp[9], jq[21], m[3];
      rep.ok("quat_spherical_coordinates",
             rigid_pose3d_quat_spherical_coordinates(&rp[i], &g, &r[0], &r[1], &r[2], jp, jq));
      mrpt::math::CMatrixFixed<double, 3, 3> mjp;
      mrpt::math::CMatrixFixed<double, 3, 7> mjq;
      mp[i].sphericalCoordinates(mrpt::math::TPoint3D(g.x, g.y, g.z), m[0], m[1], m[2], &mjp, &mjq);
      double ajp[9], ajq[21];
      to_array(mjp, ajp);
      to_array(mjq, ajq);
      rigid_point3d l;
      rep.ok("inverse_compose_point", rigid_pose3d_quat_inverse_compose_point(&rp[i], &g, &l, nullptr, nullptr));
      rep.values("spherical_coordinates range yaw (sphericalCoordinates)", r, m, 2);
      bool mrpt_finite = true;
      for (double v : ajq) mrpt_finite = mrpt_finite && std::isfinite(v);
      if (!mrpt_finite) {
        // MRPT's yaw row divides by lx²: NaN at lx = 0. rigid's against
        // central differences of its own (range, yaw, pitch) in the point.
        double worst = 0;
        for (int c = 0; c < 3; c++) {
          rigid_point3d a = g, b = g;
          (&a.x)[c] += 1e-6, (&b.x)[c] -= 1e-6;
          double ra[3], rb[3];
          rep.ok("quat_spherical_coordinates", rigid_pose3d_quat_spherical_coordinates(&rp[i], &a, &ra[0], &ra[1], &ra[2], nullptr, nullptr));
          rep.ok("quat_spherical_coordinates", rigid_pose3d_quat_spherical_coordinates(&rp[i], &b, &rb[0], &rb[1], &rb[2], nullptr, nullptr));
          for (int k = 0; k < 3; k++) worst = std::fmax(worst, std::fabs((ra[k] - rb[k]) / 2e-6 - jp[3 * k + c]));
        }
        rep.deviation("sphericalCoordinates Jacobian at lx = 0 (MRPT: NaN)", "central differences", worst, 1e-6, INFINITY);
      } else if (std::fabs(l.z) < 0.99 * m[0]) {
        rep.value("spherical_coordinates pitch (sphericalCoordinates)", r[2], m[2]);
        rep.matrix("spherical_coordinates d(r,y,p)/dpoint 3x3", jp, ajp, 9, TOL);
        rep.matrix("spherical_coordinates d(r,y,p)/dpose 3x7", jq, ajq, 21, TOL);
      }
    }
  }
  return rep.finish();
}

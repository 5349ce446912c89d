// rigid_pose3d_* against mrpt::poses::CPose3D on MRPT's unit-test poses, the
// edge list and 10,000 fixed-seed random poses.
#include "compare.hpp"

using mrpt::math::CMatrixDouble33;
using mrpt::math::CMatrixDouble36;
using mrpt::math::CMatrixDouble44;
using mrpt::poses::CPose3D;
using namespace cmp;

static Report rep("CPose3D");

static void pose_vs(const std::string& what, const rigid_pose3d& p, const CPose3D& m) {
  double r[9], t[3] = {m.x(), m.y(), m.z()};
  to_array(m.getRotationMatrix(), r);
  rep.values(what + ": rot", p.rot, r, 9);
  double pt[3] = {p.x, p.y, p.z};
  rep.values(what + ": translation", pt, t, 3);
}

// Yaw/pitch/roll of a pose whose cache MRPT recomputes from R. Near the lock yaw
// and roll are individually ill-conditioned (error ~1e-16/cos(pitch) in any
// method), so there both are compared as the rotation they describe.
static void derived_ypr_vs(const std::string& what, const rigid_pose3d& p, const CPose3D& m) {
  double a[3];
  rep.ok(what + " get_yaw_pitch_roll", rigid_pose3d_get_yaw_pitch_roll(&p, &a[0], &a[1], &a[2]));
  double b[3] = {m.yaw(), m.pitch(), m.roll()};
  if (std::cos(b[1]) > 1e-3) {
    for (int i = 0; i < 3; i++) rep.angle(what + ": yaw/pitch/roll", a[i], b[i]);
  } else {
    double ra[9], rb[9];
    ypr_matrix(a[0], a[1], a[2], ra);
    ypr_matrix(b[0], b[1], b[2], rb);
    rep.deviation("near-lock yaw/roll split (" + what + ")", "R(ypr) vs R of the pose, 2e-15 rad",
                  rotation_distance(ra, p.rot), 2e-15, rotation_distance(rb, p.rot));
  }
}

static void point_ops(const rigid_pose3d& p, const CPose3D& m, const rigid_point3d& l, const std::string& tag,
                      bool jac_pose) {
  rigid_point3d g;
  double jp[9], jx[18], je[18];
  for (int small = 0; small <= 1; small++) {
    rep.ok("compose_point", rigid_pose3d_compose_point(&p, &l, &g, jp, jac_pose ? jx : nullptr, je, small));
    double gx, gy, gz;
    CMatrixDouble33 mjp;
    CMatrixDouble36 mjx, mje;
    if (jac_pose)
      m.composePoint(l.x, l.y, l.z, gx, gy, gz, mjp, mjx, mje, small != 0);
    else
      m.composePoint(l.x, l.y, l.z, gx, gy, gz, mjp, std::nullopt, mje, small != 0);
    double mg[3] = {gx, gy, gz}, a[18];
    rep.values("compose_point" + tag + ": point", &g.x, mg, 3);
    to_array(mjp, a);
    rep.values("compose_point" + tag + ": df_dpoint 3x3", jp, a, 9);
    if (jac_pose) {
      to_array(mjx, a);
      rep.values(std::string("compose_point") + tag + (small ? ": df_dpose 3x6 (small rot)" : ": df_dpose 3x6"), jx,
                 a, 18);
    }
    to_array(mje, a);
    rep.values("compose_point" + tag + ": df_dse3 3x6", je, a, 18);
  }
  rep.ok("inverse_compose_point", rigid_pose3d_inverse_compose_point(&p, &l, &g, jp, jac_pose ? jx : nullptr, je));
  double lx, ly, lz;
  CMatrixDouble33 mjp;
  CMatrixDouble36 mjx, mje;
  if (jac_pose)
    m.inverseComposePoint(l.x, l.y, l.z, lx, ly, lz, mjp, mjx, mje);
  else
    m.inverseComposePoint(l.x, l.y, l.z, lx, ly, lz, mjp, std::nullopt, mje);
  double ml[3] = {lx, ly, lz}, a[18];
  rep.values("inverse_compose_point" + tag + ": point", &g.x, ml, 3);
  to_array(mjp, a);
  rep.values("inverse_compose_point" + tag + ": df_dpoint 3x3", jp, a, 9);
  if (jac_pose) {
    to_array(mjx, a);
    rep.values("inverse_compose_point" + tag + ": df_dpose 3x6", jx, a, 18);
  }
  to_array(mje, a);
  rep.values("inverse_compose_point" + tag + ": df_dse3 3x6", je, a, 18);

  rigid_point3d v;
  rep.ok("rotate_vector", rigid_pose3d_rotate_vector(&p, &l, &v));
  auto mv = m.rotateVector({l.x, l.y, l.z});
  double mva[3] = {mv.x, mv.y, mv.z};
  rep.values("rotate_vector" + tag, &v.x, mva, 3);
  rep.ok("inverse_rotate_vector", rigid_pose3d_inverse_rotate_vector(&p, &l, &v));
  mv = m.inverseRotateVector({l.x, l.y, l.z});
  double mvb[3] = {mv.x, mv.y, mv.z};
  rep.values("inverse_rotate_vector" + tag, &v.x, mvb, 3);
}

int main() {
  auto poses = all_poses(2024);
  Rng rng(7);
  auto points = mrpt_points();
  std::vector<rigid_pose3d> rp;
  std::vector<CPose3D> mp;
  for (auto& s : poses) {
    rigid_pose3d p;
    rep.ok("from_xyz_yaw_pitch_roll", rigid_pose3d_from_xyz_yaw_pitch_roll(s.x, s.y, s.z, s.yaw, s.pitch, s.roll, &p));
    CPose3D m(s.x, s.y, s.z, s.yaw, s.pitch, s.roll);
    rp.push_back(p);
    mp.push_back(m);
    pose_vs("from_xyz_yaw_pitch_roll", p, m);
    double a[3], b[3] = {m.yaw(), m.pitch(), m.roll()};
    rep.ok("get_yaw_pitch_roll", rigid_pose3d_get_yaw_pitch_roll(&p, &a[0], &a[1], &a[2]));
    rep.values("get_yaw_pitch_roll (angles as given, MRPT-wrapped)", a, b, 3);

    double h[16], mh[16];
    rep.ok("get_homogeneous_matrix", rigid_pose3d_get_homogeneous_matrix(&p, h));
    to_array(m.getHomogeneousMatrixVal<CMatrixDouble44>(), mh);
    rep.values("get_homogeneous_matrix 4x4", h, mh, 16);
    rep.ok("get_inverse_homogeneous_matrix", rigid_pose3d_get_inverse_homogeneous_matrix(&p, h));
    to_array(m.getInverseHomogeneousMatrixVal<CMatrixDouble44>(), mh);
    rep.values("get_inverse_homogeneous_matrix 4x4", h, mh, 16);

    rigid_quaternion q;
    double dq[12], mdq[12];
    rep.ok("get_as_quaternion", rigid_pose3d_get_as_quaternion(&p, &q, dq));
    mrpt::math::CQuaternionDouble mq;
    mrpt::math::CMatrixFixed<double, 4, 3> mj;
    m.getAsQuaternion(mq, mj);
    double mqa[4] = {mq.r(), mq.x(), mq.y(), mq.z()};
    rep.values("get_as_quaternion (same sign as MRPT)", &q.qr, mqa, 4);
    to_array(mj, mdq);
    rep.values("get_as_quaternion: dq_dr 4x3", dq, mdq, 12);

    rigid_point3d l = {rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)};
    point_ops(p, m, l, "", true);
    point_ops(p, m, points[rp.size() % points.size()], " (MRPT test points)", true);

    // From the rotation matrix: the cache is stale in both, angles derived from R.
    rigid_pose3d pm;
    double t[3] = {s.x, s.y, s.z};
    rep.ok("from_rotation_and_translation", rigid_pose3d_from_rotation_and_translation(p.rot, t, &pm));
    CPose3D mm(m.getRotationMatrix(), mrpt::math::CVectorFixedDouble<3>(t));
    pose_vs("from_rotation_and_translation", pm, mm);
    derived_ypr_vs("from_rotation_and_translation", pm, mm);
    if (std::cos(mm.pitch()) > 1e-3) point_ops(pm, mm, l, " (matrix-built pose)", true);
    rep.ok("from_homogeneous_matrix", rigid_pose3d_from_homogeneous_matrix(h, &pm));
    CMatrixDouble44 mh44;
    for (int i = 0; i < 16; i++) mh44(i / 4, i % 4) = h[i];
    pose_vs("from_homogeneous_matrix", pm, CPose3D(mh44));

    // From a quaternion: MRPT goes q → rpy() → R and snaps within its 0.49999 band.
    rigid_quaternion uq = q;
    rep.ok("from_quaternion_and_translation", rigid_pose3d_from_quaternion_and_translation(&uq, s.x, s.y, s.z, &pm));
    CPose3D mqp(mrpt::math::CQuaternionDouble(q.qr, q.qx, q.qy, q.qz), s.x, s.y, s.z);
    double exact[9];
    rep.ok("rotation_matrix", rigid_quaternion_rotation_matrix(&uq, exact));
    double dlt = q.qr * q.qy - q.qx * q.qz;
    if (std::fabs(dlt) <= 0.49999) {
      pose_vs("from_quaternion_and_translation", pm, mqp);
      if (std::cos(mqp.pitch()) > 1e-3) {
        double a2[3];
        rep.ok("ypr", rigid_pose3d_get_yaw_pitch_roll(&pm, &a2[0], &a2[1], &a2[2]));
        rep.angle("from_quaternion_and_translation: yaw/pitch/roll", a2[0], mqp.yaw());
        rep.angle("from_quaternion_and_translation: yaw/pitch/roll", a2[1], mqp.pitch());
        rep.angle("from_quaternion_and_translation: yaw/pitch/roll", a2[2], mqp.roll());
      }
    } else {
      double mr[9];
      to_array(mqp.getRotationMatrix(), mr);
      rep.deviation("from_quaternion_and_translation in MRPT's q->YPR band", "rotation vs R(q), 2e-15 rad",
                    rotation_distance(pm.rot, exact), 2e-15, rotation_distance(mr, exact));
    }
    rigid_pose3d_quat pq;
    rep.ok("quat_from_pose3d", rigid_pose3d_quat_from_pose3d(&p, &pq));
    rep.ok("from_pose3d_quat", rigid_pose3d_from_pose3d_quat(&pq, &pm));
    pose_vs("from_pose3d_quat", pm, CPose3D(mrpt::poses::CPose3DQuat(m)));
  }

  // Pairwise operations on consecutive poses.
  for (size_t i = 0; i < rp.size(); i++) {
    size_t j = (i + 1) % rp.size();
    rigid_pose3d c;
    rep.ok("compose_from", rigid_pose3d_compose_from(&rp[i], &rp[j], &c));
    CPose3D mc = mp[i] + mp[j];
    pose_vs("compose_from", c, mc);
    derived_ypr_vs("compose_from", c, mc);
    if (std::cos(mc.pitch()) > 1e-3) {
      rigid_point3d l = {rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)};
      point_ops(c, mc, l, " (composed pose)", true);
    }
    rep.ok("inverse_compose_from", rigid_pose3d_inverse_compose_from(&rp[i], &rp[j], &c));
    pose_vs("inverse_compose_from", c, mp[i] - mp[j]);
    CPose3D mi = mp[i];
    mi.inverse();
    rep.ok("inverse", rigid_pose3d_inverse(&rp[i], &c));
    pose_vs("inverse", c, mi);

    // Distances and norms (CPoseOrPoint's, and distanceEuclidean6D).
    double d;
    rep.ok("sqr_distance_to", rigid_pose3d_sqr_distance_to(&rp[i], &rp[j], &d));
    rep.value("sqr_distance_to (sqrDistanceTo)", d, mp[i].sqrDistanceTo(mp[j]));
    rep.ok("distance_to", rigid_pose3d_distance_to(&rp[i], &rp[j], &d));
    rep.value("distance_to (distanceTo)", d, mp[i].distanceTo(mp[j]));
    rep.ok("distance3d_to", rigid_pose3d_distance3d_to(&rp[i], 1.5, -2, 0.25, &d));
    rep.value("distance3d_to (distance3DTo)", d, mp[i].distance3DTo(1.5, -2, 0.25));
    rep.ok("norm", rigid_pose3d_norm(&rp[i], &d));
    rep.value("norm (norm)", d, mp[i].norm());
    if (std::cos(mp[i].pitch()) > 1e-3 && std::cos(mp[j].pitch()) > 1e-3) {  // the angles of MRPT's lock band differ
      rep.ok("distance_euclidean_6d", rigid_pose3d_distance_euclidean_6d(&rp[i], &rp[j], &d));
      rep.value("distance_euclidean_6d (distanceEuclidean6D)", d, mp[i].distanceEuclidean6D(mp[j]));
    }

    // sphericalCoordinates of a point: MRPT's −asin(z/r) loses digits near
    // ±90°, so its pitch is compared there with a float128 reference.
    for (auto& g : {rigid_point3d{mp[j].x() + 0.31, mp[j].y() - 0.17, mp[j].z() + 0.23}, rigid_point3d{1.5, -2, 0.25}}) {
      double r[3];
      rep.ok("spherical_coordinates", rigid_pose3d_spherical_coordinates(&rp[i], &g, &r[0], &r[1], &r[2]));
      double m[3];
      mp[i].sphericalCoordinates(mrpt::math::TPoint3D(g.x, g.y, g.z), m[0], m[1], m[2]);
      rigid_point3d l;
      rep.ok("inverse_compose_point", rigid_pose3d_inverse_compose_point(&rp[i], &g, &l, nullptr, nullptr, nullptr));
      hp rho = hp_hypot(hp(l.x), hp(l.y)), pitch_ref = -hp_atan2(hp(l.z), rho);
      rep.values("spherical_coordinates range yaw (sphericalCoordinates)", r, m, 2);
      if (std::fabs(l.z) < 0.99 * m[0])
        rep.value("spherical_coordinates pitch (sphericalCoordinates)", r[2], m[2]);
      else
        rep.deviation("sphericalCoordinates pitch near ±90° (MRPT: -asin(z/r))", "float128 -atan2(z, rho)",
                      double(hp_abs(r[2] - pitch_ref)), 4e-16, double(hp_abs(m[2] - pitch_ref)));
    }
    // Vector forms and equality.
    {
      double v12[12], m12[12], v6[6];
      rep.ok("get_as_12_vector", rigid_pose3d_get_as_12_vector(&rp[i], v12));
      mrpt::math::CVectorFixedDouble<12> mv;
      mp[i].getAs12Vector(mv);
      for (int k = 0; k < 12; k++) m12[k] = mv[k];
      rep.values("get_as_12_vector (getAs12Vector)", v12, m12, 12);
      rigid_pose3d back;
      rep.ok("from_12_vector", rigid_pose3d_from_12_vector(m12, &back));
      CPose3D mb(mv);
      pose_vs("from_12_vector (CPose3D(vec12))", back, mb);
      rep.ok("as_vector", rigid_pose3d_as_vector(&rp[i], v6));
      auto mvv = mp[i].asVectorVal();
      double m6[6] = {mvv[0], mvv[1], mvv[2], mvv[3], mvv[4], mvv[5]};
      rep.values("as_vector (asVectorVal)", v6, m6, 6);
      // MRPT's ==: t exactly, R within 1e-6; a pose rotated by 5e-7 and 2e-6 rad.
      CPose3D r1 = mp[i] + CPose3D(0, 0, 0, 5e-7, 0, 0), r2 = mp[i] + CPose3D(0, 0, 0, 2e-6, 0, 0);
      r1.x(mp[i].x()), r1.y(mp[i].y()), r1.z(mp[i].z()), r2.x(mp[i].x()), r2.y(mp[i].y()), r2.z(mp[i].z());
      rigid_pose3d q1 = rp[i], q2 = rp[i];
      q1.ypr_cached = q2.ypr_cached = 0;
      for (int k = 0; k < 9; k++) q1.rot[k] = r1.getRotationMatrix()(k / 3, k % 3), q2.rot[k] = r2.getRotationMatrix()(k / 3, k % 3);
      int32_t e[4];
      rep.ok("equal", rigid_pose3d_equal(&rp[i], &rp[j], 0, 1e-6, &e[0]));
      rep.ok("equal", rigid_pose3d_equal(&rp[i], &rp[i], 0, 1e-6, &e[1]));
      rep.ok("equal", rigid_pose3d_equal(&rp[i], &q1, 0, 1e-6, &e[2]));
      rep.ok("equal", rigid_pose3d_equal(&rp[i], &q2, 0, 1e-6, &e[3]));
      double a[4] = {double(e[0]), double(e[1]), double(e[2]), double(e[3])},
             b[4] = {double(mp[i] == mp[j]), double(mp[i] == mp[i]), double(mp[i] == r1), double(mp[i] == r2)};
      rep.values("equal(0, 1e-6) (operator==)", a, b, 4, 0);
    }
    // isHorizontal at tolerances around the pose's own pitch and roll.
    for (double tol : {0.0, 1e-9, 0.05, 0.5, 1.6, 3.2}) {
      int32_t h = -1;
      rep.ok("is_horizontal", rigid_pose3d_is_horizontal(&rp[i], tol, &h));
      double a = h, b = mp[i].isHorizontal(tol);
      if (std::cos(mp[i].pitch()) > 1e-3) rep.values("is_horizontal (isHorizontal)", &a, &b, 1, 0);
    }
  }
  // isHorizontal on horizontal poses: rolls 0 and ±π, pitch 0 and ±π.
  for (double roll : {0.0, M_PI, -M_PI, 1e-12})
    for (double pitch : {0.0, M_PI, -1e-12}) {
      rigid_pose3d p;
      rep.ok("from_xyz_yaw_pitch_roll", rigid_pose3d_from_xyz_yaw_pitch_roll(1, 2, 3, 0.7, pitch, roll, &p));
      for (double tol : {0.0, 1e-11}) {
        int32_t h = -1;
        rep.ok("is_horizontal", rigid_pose3d_is_horizontal(&p, tol, &h));
        double a = h, b = CPose3D(1, 2, 3, 0.7, pitch, roll).isHorizontal(tol);
        rep.values("is_horizontal (isHorizontal), horizontal poses", &a, &b, 1, 0);
      }
    }
  // A point straight above, and at the pose itself.
  {
    rigid_pose3d p = RIGID_POSE3D_IDENTITY;
    rigid_point3d up = {0, 0, 2}, at = {0, 0, 0};
    double r[3], m[3];
    for (auto& g : {up, at}) {
      rep.ok("spherical_coordinates", rigid_pose3d_spherical_coordinates(&p, &g, &r[0], &r[1], &r[2]));
      CPose3D().sphericalCoordinates(mrpt::math::TPoint3D(g.x, g.y, g.z), m[0], m[1], m[2]);
      rep.values("spherical_coordinates on the axis and at the origin", r, m, 3, 0);
    }
  }
  return rep.finish();
}

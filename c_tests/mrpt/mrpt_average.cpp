// rigid's weighted averages of rotations and poses against MRPT 2.5.8's
// SO_average<3> and SE_average<3>: 10,000 fixed-seed sets of 1 to 12 poses
// (clustered, as a filter's particles, and spread over all of SO(3)) with
// random weights, plus the edges (one pose, equal poses, a pair 180° apart,
// a negative weight, Σw ≤ 0). Where Σw·R is ill-conditioned MRPT's route
// through the SVD of MᵀM loses digits: rigid is then checked to be the
// rotation nearest Σw·R (tr(Rᵀ·M) no smaller than MRPT's, R orthonormal).
#include "compare.hpp"

#include <mrpt/poses/SO_SE_average.h>

#include <cstring>

using namespace cmp;
using mrpt::poses::CPose3D;

namespace {

Report rep("average");

double orthonormality(const double* r) {
  double e = 0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double d = -(i == j);
      for (int k = 0; k < 3; k++) d += r[3 * k + i] * r[3 * k + j];
      e = std::fmax(e, std::fabs(d));
    }
  return e;
}

double score(const double* r, const double* m) {  // tr(Rᵀ M)
  double s = 0;
  for (int i = 0; i < 9; i++) s += r[i] * m[i];
  return s;
}

void one_set(const std::vector<Ypr6>& set, const std::vector<double>& w) {
  rigid_pose3d_average acc;
  std::memset(&acc, 0, sizeof acc);
  rigid_pose3d_average racc = acc;
  mrpt::poses::SE_average<3> se;
  mrpt::poses::SO_average<3> so;
  std::vector<rigid_pose3d> poses;
  for (size_t k = 0; k < set.size(); k++) {
    const Ypr6& s = set[k];
    rigid_pose3d p;
    rep.ok("from_xyz_ypr", rigid_pose3d_from_xyz_yaw_pitch_roll(s.x, s.y, s.z, s.yaw, s.pitch, s.roll, &p));
    poses.push_back(p);
    rep.ok("pose3d_average_append", rigid_pose3d_average_append(&acc, &p, w[k]));
    rep.ok("so3_average_append", rigid_so3_average_append(&racc, p.rot, w[k]));
    CPose3D m(s.x, s.y, s.z, s.yaw, s.pitch, s.roll);
    se.append(m, w[k]);
    so.append(m.getRotationMatrix(), w[k]);
  }
  rigid_pose3d avg, avg_n;
  double rot[9];
  rigid_status st = rigid_pose3d_average_get(&acc, &avg);
  rigid_status st_so = rigid_so3_average_get(&racc, rot);
  rigid_status st_n = rigid_pose3d_average_n(poses.data(), w.data(), poses.size(), &avg_n);
  double same = st == st_so && st == st_n && (st != RIGID_STATUS_OK || std::memcmp(&avg, &avg_n, sizeof avg) == 0), one = 1;
  rep.values("append/get = average_n = so3 (status and bits)", &same, &one, 1, 0);
  if (st != RIGID_STATUS_OK) {
    double ok = st == RIGID_STATUS_SINGULAR || st == RIGID_STATUS_INVALID_ARGUMENT;
    rep.values("undetermined average: SINGULAR or INVALID_ARGUMENT", &ok, &one, 1, 0);
    return;
  }
  CPose3D m;
  se.get_average(m);
  double mr[9], mt[3] = {m.x(), m.y(), m.z()}, rt[3] = {avg.x, avg.y, avg.z};
  to_array(m.getRotationMatrix(), mr);
  rep.values("SE_average<3> translation", rt, mt, 3);
  double so_r[9];
  to_array(so.get_average(), so_r);
  // The weighted sum M = Σw·R and how well it determines the rotation.
  double msum[9];
  std::memcpy(msum, acc.sum_rot, sizeof msum);
  bool mrpt_finite = true;
  for (double v : mr) mrpt_finite = mrpt_finite && std::isfinite(v);
  double e_rigid = orthonormality(avg.rot), e_mrpt = mrpt_finite ? orthonormality(mr) : INFINITY;
  rep.deviation("average: orthonormality of rigid's rotation (every case)", "|R'R - I|", e_rigid, 4e-15, e_mrpt);
  if (mrpt_finite && e_mrpt < 1e-13) {
    rep.values("SE_average<3> rotation", avg.rot, mr, 9);
    rep.values("SO_average<3>::get_average", rot, so_r, 9);
  } else {
    // MRPT's result is not a rotation to 1e-13: rigid must be one, at
    // least as near Σw·R.
    // MRPT's matrix, not a rotation, may score above any rotation by its
    // departure from one: the slack allowed is that departure times ‖M‖₁.
    double mnorm = 0;
    for (double v : msum) mnorm += std::fabs(v);
    double gap = mrpt_finite ? score(mr, msum) - score(avg.rot, msum) - 3 * e_mrpt * mnorm : 0;
    rep.deviation("SO/SE_average of an ill-conditioned sum (MRPT: SVD of MtM)", "orthonormal, tr(R'M) >= MRPT's",
                  std::fmax(e_rigid, gap), 4e-15, e_mrpt);
  }
}

}  // namespace

int main() {
  Rng rng(77);
  for (int i = 0; i < N_RANDOM; i++) {
    int n = 1 + int(rng.next() % 12);
    bool spread = i % 4 == 0;
    Ypr6 c = {rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-M_PI, M_PI),
              rng.uniform(-1.5, 1.5), rng.uniform(-M_PI, M_PI)};
    std::vector<Ypr6> set;
    std::vector<double> w;
    for (int k = 0; k < n; k++) {
      double s = spread ? 1.0 : 0.05;
      set.push_back({c.x + rng.uniform(-1, 1), c.y + rng.uniform(-1, 1), c.z + rng.uniform(-1, 1),
                     spread ? rng.uniform(-M_PI, M_PI) : c.yaw + s * rng.uniform(-1, 1),
                     spread ? rng.uniform(-1.5, 1.5) : c.pitch + s * rng.uniform(-1, 1),
                     spread ? rng.uniform(-M_PI, M_PI) : c.roll + s * rng.uniform(-1, 1)});
      w.push_back(rng.uniform(0.01, 2));
    }
    one_set(set, w);
  }
  // Edges: one pose; equal poses; 180° apart (rank 1: SINGULAR); a negative
  // weight; Σw = 0 (INVALID_ARGUMENT).
  Ypr6 a = {1, 2, 3, 0.3, 0.2, 0.1}, b = {-1, 0, 1, 0.3 + M_PI, 0.2, 0.1};
  one_set({a}, {1});
  one_set({a, a, a}, {1, 2, 3});
  one_set({a, b}, {1, 1});
  one_set({a, b, a}, {1, -0.5, 1});
  one_set({a, a}, {1, -1});
  return rep.finish();
}

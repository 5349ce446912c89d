// A C shim over MRPT 2.5.8 for the criterion side-by-side bench
// (benches/vs_mrpt.rs dlopens it): each function runs one MRPT operation on the
// i-th input of a ring built by shim_new from the same numbers rigid gets.
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DQuat.h>
#include <mrpt/poses/Lie/SE.h>
#include <mrpt/poses/Lie/SO.h>

#include <vector>

using mrpt::poses::CPose3D;
using mrpt::poses::CPose3DQuat;
using SE3 = mrpt::poses::Lie::SE<3>;
using SO3 = mrpt::poses::Lie::SO<3>;

namespace {
struct Ctx {
  std::vector<CPose3D> p;
  std::vector<CPose3DQuat> q;
  std::vector<double> pts;  // n×3
  std::vector<mrpt::math::CVectorFixedDouble<6>> xi;
  int n;
  int next(int i) const { return (i + 1) % n; }
};
}  // namespace

extern "C" {
void* shim_new(const double* ypr6, const double* pts, int n) {
  auto* c = new Ctx;
  c->n = n;
  for (int i = 0; i < n; i++) {
    const double* v = ypr6 + 6 * i;
    c->p.emplace_back(v[0], v[1], v[2], v[3], v[4], v[5]);
    c->q.emplace_back(c->p.back());
    c->xi.push_back(SE3::log(c->p.back()));
  }
  c->pts.assign(pts, pts + 3 * n);
  return c;
}
void shim_free(void* c) { delete static_cast<Ctx*>(c); }

#define CTX auto& c = *static_cast<Ctx*>(ctx)
double shim_compose_from(void* ctx, int i) { CTX; CPose3D r = c.p[i] + c.p[c.next(i)]; return r.x(); }
double shim_inverse_compose_from(void* ctx, int i) { CTX; CPose3D r = c.p[i] - c.p[c.next(i)]; return r.x(); }
double shim_inverse(void* ctx, int i) { CTX; CPose3D r = c.p[i]; r.inverse(); return r.x(); }
double shim_compose_point(void* ctx, int i) {
  CTX;
  double x, y, z;
  const double* l = &c.pts[3 * i];
  c.p[i].composePoint(l[0], l[1], l[2], x, y, z);
  return x;
}
double shim_compose_point_jacobians(void* ctx, int i) {
  CTX;
  double x, y, z;
  const double* l = &c.pts[3 * i];
  mrpt::math::CMatrixDouble33 a;
  mrpt::math::CMatrixDouble36 b, e;
  c.p[i].composePoint(l[0], l[1], l[2], x, y, z, a, b, e);
  return x + b(0, 3);
}
double shim_inverse_compose_point(void* ctx, int i) {
  CTX;
  double x, y, z;
  const double* l = &c.pts[3 * i];
  c.p[i].inverseComposePoint(l[0], l[1], l[2], x, y, z);
  return x;
}
double shim_quat_compose_from(void* ctx, int i) { CTX; CPose3DQuat r = c.q[i] + c.q[c.next(i)]; return r.x(); }
double shim_quat_compose_point(void* ctx, int i) {
  CTX;
  double x, y, z;
  const double* l = &c.pts[3 * i];
  c.q[i].composePoint(l[0], l[1], l[2], x, y, z);
  return x;
}
double shim_quat_inverse_compose_point(void* ctx, int i) {
  CTX;
  double x, y, z;
  const double* l = &c.pts[3 * i];
  c.q[i].inverseComposePoint(l[0], l[1], l[2], x, y, z);
  return x;
}
double shim_pose_to_quat(void* ctx, int i) { CTX; CPose3DQuat q(c.p[i]); return q.quat().r(); }
double shim_quat_to_pose(void* ctx, int i) { CTX; CPose3D p(c.q[i]); return p.getRotationMatrix()(0, 0); }
double shim_from_ypr(void* ctx, int i) {
  CTX;
  CPose3D p;
  const double* l = &c.pts[3 * i];
  p.setFromValues(l[0], l[1], l[2], c.xi[i][3], c.xi[i][4], c.xi[i][5]);
  return p.getRotationMatrix()(0, 0);
}
double shim_get_ypr(void* ctx, int i) { CTX; double y, p, r; c.p[i].getYawPitchRoll(y, p, r); return y; }
double shim_so3_exp(void* ctx, int i) {
  CTX;
  mrpt::math::CVectorFixedDouble<3> w;
  for (int k = 0; k < 3; k++) w[k] = c.xi[i][3 + k];
  return SO3::exp(w)(0, 0);
}
double shim_so3_log(void* ctx, int i) { CTX; return SO3::log(c.p[i].getRotationMatrix())[0]; }
double shim_se3_exp(void* ctx, int i) { CTX; return SE3::exp(c.xi[i]).x(); }
double shim_se3_log(void* ctx, int i) { CTX; return SE3::log(c.p[i])[3]; }
// composePoint over n points (AoS, n×3 in and out), pose 0.
void shim_compose_points(void* ctx, const double* in, double* out, long n) {
  CTX;
  for (long k = 0; k < n; k++) c.p[0].composePoint(in[3 * k], in[3 * k + 1], in[3 * k + 2], out[3 * k], out[3 * k + 1], out[3 * k + 2]);
}
}

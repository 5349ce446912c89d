// What rigid.hpp adds over the C function it calls, per class: the same
// operation on the same fixed-seed inputs through rigid.h and through
// rigid.hpp, alternating rounds, best round (scripts/bench.sh runs it and
// writes the table into docs/performance.md). Prints
// `operation | C ns | C++ ns | difference ns`.
#include "rigid.hpp"

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "../bench_common.hpp"

using namespace bench;
using namespace rigid::poses;
using rigid::math::CQuaternionDouble;

int main() {
  uint64_t s = 7;
  auto uniform = [&](double a, double b) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return a + (b - a) * double(s >> 11) * (1.0 / 9007199254740992.0);
  };
  std::vector<CPose3D> p;
  std::vector<CPose3DQuat> q;
  std::vector<CPose3DPDFGaussian> g;
  std::vector<CPose3DQuatPDFGaussian> gq;
  for (int i = 0; i < RING; i++) {
    p.emplace_back(uniform(-10, 10), uniform(-10, 10), uniform(-10, 10), uniform(-3, 3), uniform(-1.5, 1.5),
                   uniform(-3, 3));
    q.emplace_back(p.back());
    rigid::math::CMatrixDouble66 c;
    for (int k = 0; k < 6; k++) c(k, k) = 0.01 * (k + 1);
    g.emplace_back(p.back(), c);
    gq.emplace_back(g.back());
  }
  auto n = [](int i) { return (i + 1) & (RING - 1); };
  std::vector<CPose3DPDFGaussianInf> gi(RING);
  std::vector<CPose3DQuatPDFGaussianInf> gqi(RING);
  for (int i = 0; i < RING; i++) gi[i].copyFrom(g[i]), gqi[i].copyFrom(gq[i]);
  CPose3DInterpolator interp;
  for (int i = 0; i < RING; i++) interp.insert(rigid::Clock::time_point(rigid::Clock::duration(10000000LL * (i + 1))), p[i]);
  const std::vector<rigid_stamped_pose>& path = interp.path();
  struct Row {
    std::string op;
    std::function<double(int)> c, cpp;
    int iters;
  };
  std::vector<Row> rows = {
      {"CPose3D a+b / rigid_pose3d_compose_from",
       [&](int i) { rigid_pose3d o; chk(rigid_pose3d_compose_from(&p[i].c(), &p[n(i)].c(), &o)); return o.x; },
       [&](int i) { return (p[i] + p[n(i)]).x(); }, 1000000},
      {"CPose3D::composePoint / rigid_pose3d_compose_point",
       [&](int i) { rigid_point3d l = {1, 2, 3}, o; chk(rigid_pose3d_compose_point(&p[i].c(), &l, &o, nullptr, nullptr, nullptr, 0)); return o.x; },
       [&](int i) { double x, y, z; p[i].composePoint(1, 2, 3, x, y, z); return x; }, 1000000},
      {"CPose3DQuat a+b / rigid_pose3d_quat_compose_from",
       [&](int i) { rigid_pose3d_quat a = q[i].c(), b = q[n(i)].c(), o; chk(rigid_pose3d_quat_compose_from(&a, &b, &o)); return o.x; },
       [&](int i) { return (q[i] + q[n(i)]).x(); }, 1000000},
      {"CQuaternionDouble::crossProduct / rigid_quaternion_cross_product",
       [&](int i) { rigid_quaternion a = q[i].quat().c(), b = q[n(i)].quat().c(), o; chk(rigid_quaternion_cross_product(&a, &b, &o)); return o.qr; },
       [&](int i) { CQuaternionDouble o; o.crossProduct(q[i].quat(), q[n(i)].quat()); return o.r(); }, 1000000},
      {"Lie::SO<3>::exp / rigid_so3_exp",
       [&](int i) { double w[3] = {p[i].x() / 10, p[i].y() / 10, p[i].z() / 10}, r[9]; chk(rigid_so3_exp(w, r)); return r[0]; },
       [&](int i) { Lie::SO<3>::tangent_vector w; w[0] = p[i].x() / 10, w[1] = p[i].y() / 10, w[2] = p[i].z() / 10; return Lie::SO<3>::exp(w)(0, 0); }, 1000000},
      {"Lie::SE<3>::log / rigid_se3_pseudo_log",
       [&](int i) { double v[6]; chk(rigid_se3_pseudo_log(&p[i].c(), v)); return v[3]; },
       [&](int i) { return Lie::SE<3>::log(p[i])[3]; }, 1000000},
      {"CPose3DPDFGaussian a+b / rigid_pose3d_pdf_gaussian_compose",
       [&](int i) { rigid_pose3d_pdf_gaussian a = g[i].c(), b = g[n(i)].c(), o; chk(rigid_pose3d_pdf_gaussian_compose(&a, &b, &o)); return o.cov[0]; },
       [&](int i) { return (g[i] + g[n(i)]).cov(0, 0); }, 50000},
      {"CPose3DQuatPDFGaussian a+b / rigid_pose3d_quat_pdf_gaussian_compose",
       [&](int i) { rigid_pose3d_quat_pdf_gaussian a = gq[i].c(), b = gq[n(i)].c(), o; chk(rigid_pose3d_quat_pdf_gaussian_compose(&a, &b, &o)); return o.cov[0]; },
       [&](int i) { return (gq[i] + gq[n(i)]).cov(0, 0); }, 50000},
      {"CPose3DPDFGaussianInf::changeCoordinatesReference / rigid_pose3d_pdf_gaussian_inf_change_coordinates_reference",
       [&](int i) { rigid_pose3d_pdf_gaussian_inf o = *gi[i].cp(); chk(rigid_pose3d_pdf_gaussian_inf_change_coordinates_reference(&o, &p[n(i)].c(), &o)); return o.cov_inv[0]; },
       [&](int i) { CPose3DPDFGaussianInf o = gi[i]; o.changeCoordinatesReference(p[n(i)]); return o.cov_inv(0, 0); }, 50000},
      {"CPose3DQuatPDFGaussianInf::changeCoordinatesReference / rigid_pose3d_quat_pdf_gaussian_inf_change_coordinates_reference",
       [&](int i) { rigid_pose3d_quat_pdf_gaussian_inf o = *gqi[i].cp(); chk(rigid_pose3d_quat_pdf_gaussian_inf_change_coordinates_reference(&o, q[n(i)].cp(), &o)); return o.cov_inv[0]; },
       [&](int i) { CPose3DQuatPDFGaussianInf o = gqi[i]; o.changeCoordinatesReference(q[n(i)]); return o.cov_inv(0, 0); }, 20000},
      {"CPose3D::asString / rigid_pose3d_as_string",
       [&](int i) { char b[RIGID_TEXT_CAPACITY]; size_t l; chk(rigid_pose3d_as_string(&p[i].c(), RIGID_TEXT_MRPT, b, sizeof b, &l)); return double(l); },
       [&](int i) { return double(p[i].asString().size()); }, 100000},
      {"CPose3D::sphericalCoordinates / rigid_pose3d_spherical_coordinates",
       [&](int i) { rigid_point3d g3 = {1, 2, 3}; double r, y, z; chk(rigid_pose3d_spherical_coordinates(&p[i].c(), &g3, &r, &y, &z)); return r; },
       [&](int i) { double r, y, z; p[i].sphericalCoordinates(rigid::math::TPoint3D(1, 2, 3), r, y, z); return r; }, 1000000},
      {"math::slerp(CQuaternionDouble) / rigid_quaternion_slerp",
       [&](int i) { rigid_quaternion a = q[i].quat().c(), b = q[n(i)].quat().c(), o; chk(rigid_quaternion_slerp(&a, &b, 0.3, &o)); return o.qr; },
       [&](int i) { CQuaternionDouble o; rigid::math::slerp(q[i].quat(), q[n(i)].quat(), 0.3, o); return o.r(); }, 1000000},
      {"SE_average<3> append x2 + get_average / rigid_pose3d_average_*",
       [&](int i) {
         rigid_pose3d_average a = {};
         rigid_pose3d o;
         chk(rigid_pose3d_average_append(&a, &p[i].c(), 1.0));
         chk(rigid_pose3d_average_append(&a, &p[n(i)].c(), 2.0));
         chk(rigid_pose3d_average_get(&a, &o));
         return o.x;
       },
       [&](int i) { SE_average<3> a; CPose3D o; a.append(p[i], 1.0); a.append(p[n(i)], 2.0); a.get_average(o); return o.x(); }, 200000},
      {"CPose3DInterpolator::interpolate / rigid_pose3d_interpolate",
       [&](int i) {
         // The same time, converted from ticks as rigid.hpp converts it.
         const auto t = rigid::Clock::duration(15000000 + 10000000LL * i);
         const double ts = std::chrono::duration_cast<std::chrono::duration<double>>(t).count();
         rigid_pose3d o;
         int32_t v;
         chk(rigid_pose3d_interpolate(path.data(), path.size(), ts, RIGID_INTERP_LINEAR_SLERP, -1.0, &o, &v));
         return o.x;
       },
       [&](int i) { CPose3D o; bool v; interp.interpolate(rigid::Clock::time_point(rigid::Clock::duration(15000000 + 10000000LL * i)), o, v); return o.x(); }, 200000},
  };
  std::printf("%-66s | %8s | %8s | %s\n", "operation (rigid.hpp / rigid.h)", "C ns", "C++ ns", "difference ns");
  for (auto& r : rows) {
    double bc = 1e300, bcpp = 1e300;
    for (int k = 0; k < ROUNDS; k++) {
      bc = std::min(bc, round_ns(r.c, r.iters));
      bcpp = std::min(bcpp, round_ns(r.cpp, r.iters));
    }
    std::printf("%-66s | %8.2f | %8.2f | %+.2f\n", r.op.c_str(), bc, bcpp, bcpp - bc);
  }
  return 0;
}

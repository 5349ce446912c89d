// Error against the exact value as the input approaches each singularity,
// for rigid, MRPT 2.5.8 and Eigen, on tests/data/singularity_reference.txt
// (scripts/singularity_reference.py, mpmath at 80 digits):
//   ln0    θ → 0: ln q, relative error ‖Δω‖/‖ω‖;
//   lnneg  θ → 0 with qr < 0: ln q judged as the rotation exp(ln q) against
//          R(q), max |ΔR|;
//   logpi  θ → π: log R, ‖Δω‖;
//   pitch  pitch → ±90°: q → yaw, pitch, roll judged as the rotation
//          R(yaw, pitch, roll) against R(q), max |ΔR|.
// Usage: singularity_sweep REFERENCE [CSV]. Writes one CSV row per case
// (family, k, rigid, mrpt, eigen; k = −log10 of the distance) and fails if
// rigid's error exceeds its bound anywhere. scripts/docs.sh plots the CSV.
#include <mrpt/math/CQuaternion.h>
#include <mrpt/poses/Lie/SO.h>

#include <Eigen/Geometry>
#include <quadmath.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern "C" {
#include "rigid.h"
}

using hp = __float128;

static double max_diff(const hp* a, const std::vector<double>& ref) {
  double e = 0;
  for (int i = 0; i < 9; i++) e = std::fmax(e, (double)fabsq(a[i] - (hp)ref[i]));
  return e;
}

static void ypr_matrix(double y, double p, double r, hp* m) {
  hp cy = cosq(y), sy = sinq(y), cp = cosq(p), sp = sinq(p), cr = cosq(r), sr = sinq(r);
  hp v[9] = {cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
             sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
             -sp,     cp * sr,                cp * cr};
  for (int i = 0; i < 9; i++) m[i] = v[i];
}

static void exp_matrix(const double* w, hp* m) {
  hp x = w[0], y = w[1], z = w[2], th = sqrtq(x * x + y * y + z * z);
  hp a = th == 0 ? 1 : sinq(th) / th, b = th == 0 ? 0.5Q : (1 - cosq(th)) / (th * th);
  hp k[9] = {0, -z, y, z, 0, -x, -y, x, 0}, k2[9];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) k2[3 * i + j] = k[3 * i] * k[j] + k[3 * i + 1] * k[3 + j] + k[3 * i + 2] * k[6 + j];
  for (int i = 0; i < 9; i++) m[i] = (i % 4 == 0 ? 1 : 0) + a * k[i] + b * k2[i];
}

// An MRPT quaternion holding these components as they are: its (r, x, y, z)
// constructor would flip qr < 0 to qr > 0, its setters keep them (as after a
// crossProduct or a direct write).
static mrpt::math::CQuaternionDouble mrpt_quat(const std::vector<double>& x) {
  mrpt::math::CQuaternionDouble m(mrpt::math::UNINITIALIZED_QUATERNION);
  m.r(x[0]), m.x(x[1]), m.y(x[2]), m.z(x[3]);
  return m;
}

static double vec_err(const double* w, const std::vector<double>& ref, bool relative) {
  double e = 0, s = 0;
  for (int i = 0; i < 3; i++) {
    e += (w[i] - ref[i]) * (w[i] - ref[i]);
    s += ref[i] * ref[i];
  }
  return relative ? std::sqrt(e / s) : std::sqrt(e);
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s REFERENCE [CSV]\n", argv[0]);
    return 2;
  }
  std::ifstream in(argv[1]);
  FILE* csv = argc > 2 ? std::fopen(argv[2], "w") : nullptr;
  if (!in || (argc > 2 && !csv)) {
    std::fprintf(stderr, "cannot open %s\n", !in ? argv[1] : argv[2]);
    return 2;
  }
  if (csv) std::fprintf(csv, "family,k,rigid,mrpt,eigen\n");
  // rigid's bounds: 4 ulp relative for ln near 0; 2e-15 absolute otherwise.
  struct Worst { double rigid = 0, mrpt = 0, eigen = 0; int n = 0; };
  std::vector<std::pair<std::string, Worst>> worst = {{"ln0", {}}, {"lnneg", {}}, {"logpi", {}}, {"pitch", {}}};
  const double bound_ln0 = 4 * 2.220446049250313e-16, bound_abs = 2e-15;
  int failures = 0, cases = 0;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string family, tok;
    double k;
    ss >> family >> k;
    std::vector<double> x, ref;
    bool after = false;
    while (ss >> tok) {
      if (tok == "|") after = true;
      else (after ? ref : x).push_back(std::stod(tok));
    }
    double er = 0, em = 0, ee = 0, bound = bound_abs;
    rigid_status st = RIGID_STATUS_OK;
    if (family == "ln0" || family == "lnneg") {
      rigid_quaternion q = {x[0], x[1], x[2], x[3]};
      double w[3];
      st = rigid_quaternion_ln(&q, w);
      mrpt::math::CVectorFixedDouble<3> mw;
      mrpt_quat(x).ln(mw);
      double mwa[3] = {mw[0], mw[1], mw[2]};
      Eigen::AngleAxisd aa(Eigen::Quaterniond(x[0], x[1], x[2], x[3]));
      Eigen::Vector3d ew = aa.angle() * aa.axis();
      double ewa[3] = {ew[0], ew[1], ew[2]};
      if (family == "ln0") {
        bound = bound_ln0;
        er = vec_err(w, ref, true), em = vec_err(mwa, ref, true), ee = vec_err(ewa, ref, true);
      } else {
        hp m[9];
        exp_matrix(w, m), er = max_diff(m, ref);
        exp_matrix(mwa, m), em = max_diff(m, ref);
        exp_matrix(ewa, m), ee = max_diff(m, ref);
      }
    } else if (family == "logpi") {
      double w[3];
      st = rigid_so3_log(x.data(), w);
      mrpt::math::CMatrixDouble33 R;
      Eigen::Matrix3d E;
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) R(i, j) = E(i, j) = x[3 * i + j];
      auto ml = mrpt::poses::Lie::SO<3>::log(R);
      double mwa[3] = {ml[0], ml[1], ml[2]};
      Eigen::AngleAxisd aa(E);
      Eigen::Vector3d ew = aa.angle() * aa.axis();
      double ewa[3] = {ew[0], ew[1], ew[2]};
      er = vec_err(w, ref, false), em = vec_err(mwa, ref, false), ee = vec_err(ewa, ref, false);
    } else if (family == "pitch") {
      rigid_quaternion q = {x[0], x[1], x[2], x[3]};
      double y, p, r;
      st = rigid_quaternion_rpy_and_jacobian(&q, &r, &p, &y, nullptr);
      hp m[9];
      ypr_matrix(y, p, r, m), er = max_diff(m, ref);
      double mr, mp, my;
      mrpt_quat(x).rpy(mr, mp, my);
      ypr_matrix(my, mp, mr, m), em = max_diff(m, ref);
      Eigen::Vector3d ea = Eigen::Quaterniond(x[0], x[1], x[2], x[3]).toRotationMatrix().eulerAngles(2, 1, 0);
      ypr_matrix(ea[0], ea[1], ea[2], m), ee = max_diff(m, ref);
    } else {
      std::fprintf(stderr, "unknown family %s\n", family.c_str());
      return 2;
    }
    cases++;
    if (st != RIGID_STATUS_OK || !(er <= bound)) {
      std::fprintf(stderr, "FAIL %s k=%g: status %d, error %.3g > %.3g\n", family.c_str(), k, (int)st, er, bound);
      failures++;
    }
    for (auto& f : worst)
      if (f.first == family) {
        f.second.rigid = std::fmax(f.second.rigid, er), f.second.mrpt = std::fmax(f.second.mrpt, em);
        f.second.eigen = std::fmax(f.second.eigen, ee), f.second.n++;
      }
    if (csv) std::fprintf(csv, "%s,%g,%.6e,%.6e,%.6e\n", family.c_str(), k, er, em, ee);
  }
  if (csv) std::fclose(csv);
  std::printf("%-6s %6s %12s %12s %12s\n", "family", "cases", "rigid worst", "MRPT worst", "Eigen worst");
  for (auto& f : worst)
    std::printf("%-6s %6d %12.3g %12.3g %12.3g\n", f.first.c_str(), f.second.n, f.second.rigid, f.second.mrpt,
                f.second.eigen);
  if (cases != 153) {
    std::fprintf(stderr, "FAIL: %d cases read, 153 expected\n", cases);
    return 1;
  }
  return failures ? 1 : 0;
}

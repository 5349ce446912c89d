// rigid's text forms against MRPT 2.5.8's asString / fromString / FromString
// and glibc's printf: the MRPT form byte for byte, the exact form as "%.17g"
// and read back, the reader on well-formed text (values as MRPT's) and on
// malformed text (rejected where MRPT rejects it; the two grammar
// differences of docs/deviations.md counted apart).
#include "compare.hpp"

#include <cfloat>
#include <cstring>

using namespace cmp;
using mrpt::poses::CPose3D;
using mrpt::poses::CPose3DQuat;

namespace {

Report rep("text");

void same(const std::string& name, bool equal) {
  double a = equal ? 0 : 1, z = 0;
  rep.values(name, &a, &z, 1, 0);
}

std::string pose_text(const rigid_pose3d& p, int32_t format) {
  char buf[RIGID_TEXT_CAPACITY];
  size_t n = 0, q = 0;
  rep.ok("pose3d_as_string", rigid_pose3d_as_string(&p, format, buf, sizeof buf, &n));
  rep.ok("pose3d_as_string (query)", rigid_pose3d_as_string(&p, format, nullptr, 0, &q));
  same("pose3d_as_string: query = length = strlen", q == n && n == std::strlen(buf));
  std::string small(n, 'x');
  same("pose3d_as_string: size = length is BUFFER_TOO_SMALL, buffer untouched",
       rigid_pose3d_as_string(&p, format, &small[0], n, &q) == RIGID_STATUS_BUFFER_TOO_SMALL &&
           small == std::string(n, 'x'));
  return buf;
}

std::string quat_text(const rigid_pose3d_quat& p, int32_t format) {
  char buf[RIGID_TEXT_CAPACITY];
  size_t n = 0;
  rep.ok("pose3d_quat_as_string", rigid_pose3d_quat_as_string(&p, format, buf, sizeof buf, &n));
  same("pose3d_quat_as_string: length = strlen", n == std::strlen(buf));
  return buf;
}

std::string printf_row(const double* v, int n, const char* fmt) {
  std::string s = "[";
  char b[400];
  for (int i = 0; i < n; i++) {
    std::snprintf(b, sizeof b, fmt, v[i]);
    s += (i ? " " : "") + std::string(b);
  }
  return s + "]";
}

bool bits_equal(const double* a, const double* b, int n) { return std::memcmp(a, b, n * sizeof(double)) == 0; }

// Distance in ulps between two doubles of the same sign.
double ulps(double a, double b) {
  if (a == b) return 0;
  return std::fabs(a - b) / (std::nextafter(std::fabs(b), INFINITY) - std::fabs(b));
}

void pose_vs_mrpt(const std::string& name, const rigid_pose3d& p, const CPose3D& m) {
  double a[6] = {p.x, p.y, p.z, p.yaw, p.pitch, p.roll}, b[6] = {m.x(), m.y(), m.z(), m.yaw(), m.pitch(), m.roll()};
  same(name + ": x y z yaw pitch roll bit for bit", p.ypr_cached == 1 && bits_equal(a, b, 6));
  double r[9];
  to_array(m.getRotationMatrix(), r);
  rep.values(name + ": R", p.rot, r, 9);
}

// Both readers on `s`: equal results where both accept; `mrpt_only` /
// `rigid_only` count the documented grammar differences.
void read_both(const std::string& s, bool expect_ok) {
  rigid_pose3d p;
  rigid_status st = rigid_pose3d_from_string(s.data(), s.size(), &p);
  bool mrpt_ok = true;
  CPose3D m;
  try {
    m.fromString(s);
  } catch (std::exception&) {
    mrpt_ok = false;
  }
  bool commas = s.find(',') != std::string::npos;
  if (st == RIGID_STATUS_OK && mrpt_ok) {
    pose_vs_mrpt("pose3d_from_string = fromString", p, m);
  } else if (st == RIGID_STATUS_OK && !mrpt_ok) {
    // The one text rigid reads and MRPT does not: commas between numbers.
    same("pose3d_from_string accepts only commas beyond MRPT (deviation)", commas);
    rep.deviation("fromString: commas between numbers (MRPT rejects)", "read as with spaces", 0, 0, 0);
  } else if (st == RIGID_STATUS_NOT_REPRESENTABLE && mrpt_ok) {
    // Degrees whose radians overflow: MRPT stores a NaN angle.
    same("NOT_REPRESENTABLE where MRPT's pose is not finite", !std::isfinite(m.yaw() + m.pitch() + m.roll()));
    rep.deviation("fromString: degrees beyond 5.7e305 (MRPT: NaN angles)", "NOT_REPRESENTABLE", 0, 0, 0);
  } else if (st != RIGID_STATUS_OK && mrpt_ok) {
    // What MRPT reads and rigid rejects: characters after a row's numbers
    // (MRPT ignores them, "6O" reads as 6) and empty rows ("[;…]", "[…;]").
    same("pose3d_from_string rejects MRPT's partial reads with PARSE_ERROR", st == RIGID_STATUS_PARSE_ERROR);
    rep.deviation("fromString: text after the numbers or empty rows (MRPT ignores)", "PARSE_ERROR", 0, 0, 0);
  } else {
    same("both reject: PARSE_ERROR or NOT_REPRESENTABLE",
         st == RIGID_STATUS_PARSE_ERROR || st == RIGID_STATUS_NOT_REPRESENTABLE);
  }
  if (expect_ok) same("well-formed text read", st == RIGID_STATUS_OK);
}

// A number in one of the forms strtod reads.
std::string number(Rng& rng, double v) {
  char b[64];
  static const char* const forms[] = {"%.17g", "%g", "%.3f", "%e", "%E", "%+.6f", "%.0f", "%.10g"};
  std::snprintf(b, sizeof b, forms[rng.next() % 8], v);
  std::string s = b;
  if (rng.next() % 8 == 0 && s.size() > 1 && s[0] == '0' && s[1] == '.') s = s.substr(1);  // ".5"
  if (rng.next() % 8 == 0 && s.find_first_of(".eE") == std::string::npos) s += ".";            // "5."
  return s;
}

std::string separator(Rng& rng, bool commas) {
  static const char* const seps[] = {" ", "  ", "\t", "\n", " \r\n "};
  static const char* const cseps[] = {",", ", ", " ,", " , "};
  return commas ? cseps[rng.next() % 4] : seps[rng.next() % 5];
}

}  // namespace

int main() {
  // 1. CPose3D::asString on poses built from angles: byte for byte.
  auto poses = all_poses(31);
  size_t exact_angles = 0, angles = 0;
  Rng rng(5);
  for (int i = 0; i < 200; i++) {  // wide translations and ranges
    double e = rng.uniform(-300, 300);
    poses.push_back({std::pow(10.0, e), -std::pow(10.0, -e), rng.uniform(-1, 1) * 1e-7, rng.uniform(-10, 10),
                     rng.uniform(-10, 10), rng.uniform(-10, 10)});
  }
  poses.push_back({DBL_MAX, -DBL_MAX, 5e-324, 0, 0, 0});
  poses.push_back({-0.0, 0.0078125, -0.0078125, M_PI, -M_PI, -M_PI / 2});
  for (int k = 1; k < 256; k++) poses.push_back({k / 128.0, -k / 1048576.0, k * 0.5, 0, 0, k / 128.0 * DEG});
  for (auto& s : poses) {
    rigid_pose3d p;
    rep.ok("pose3d_from_xyz_yaw_pitch_roll", rigid_pose3d_from_xyz_yaw_pitch_roll(s.x, s.y, s.z, s.yaw, s.pitch,
                                                                                   s.roll, &p));
    CPose3D m(s.x, s.y, s.z, s.yaw, s.pitch, s.roll);
    std::string t = pose_text(p, RIGID_TEXT_MRPT);
    same("pose3d_as_string(MRPT) = CPose3D::asString byte for byte", t == m.asString());

    // The MRPT form read by both: the same pose.
    read_both(t, true);

    // The exact form: x y z as "%.17g", read back bit for bit; the angles
    // within 2 ulp (docs/conventions.md), and read by MRPT to the same pose.
    std::string x = pose_text(p, RIGID_TEXT_EXACT);
    rigid_pose3d back;
    rep.ok("pose3d_from_string(exact)", rigid_pose3d_from_string(x.data(), x.size(), &back));
    double t0[3] = {p.x, p.y, p.z}, t1[3] = {back.x, back.y, back.z};
    same("exact form: x y z read back bit for bit", bits_equal(t0, t1, 3));
    double a0[3] = {p.yaw, p.pitch, p.roll}, a1[3] = {back.yaw, back.pitch, back.roll};
    for (int k = 0; k < 3; k++) {
      bool wrapped = std::fabs(a0[k]) == M_PI || std::fabs(a1[k]) == M_PI;  // -π and π name one angle
      double u = wrapped ? 0 : ulps(a1[k], a0[k]);
      rep.deviation("exact form: angles read back within 2 ulp (MRPT's DEG2RAD cannot reach every radian)",
                    "ulp of the angle", u, 2, 0);
      exact_angles += u == 0, angles++;
    }
    read_both(x, true);
  }

  // 2. Poses built from a rotation matrix: both derive the angles from R;
  // the texts agree to the printed digits away from gimbal lock.
  for (int i = 0; i < N_RANDOM; i++) {
    double yaw = rng.uniform(-M_PI, M_PI), pitch = rng.uniform(-1.5, 1.5), roll = rng.uniform(-M_PI, M_PI);
    double r[9], t[3] = {rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)};
    ypr_matrix(yaw, pitch, roll, r);
    rigid_pose3d p;
    rep.ok("pose3d_from_rotation_and_translation", rigid_pose3d_from_rotation_and_translation(r, t, &p));
    mrpt::math::CMatrixDouble33 R;
    for (int k = 0; k < 9; k++) R(k / 3, k % 3) = r[k];
    CPose3D m(R, mrpt::math::CVectorFixedDouble<3>(t));
    std::string a = pose_text(p, RIGID_TEXT_MRPT), b = m.asString();
    double va[6], vb[6];
    std::sscanf(a.c_str(), "[%lf %lf %lf %lf %lf %lf]", &va[0], &va[1], &va[2], &va[3], &va[4], &va[5]);
    std::sscanf(b.c_str(), "[%lf %lf %lf %lf %lf %lf]", &vb[0], &vb[1], &vb[2], &vb[3], &vb[4], &vb[5]);
    rep.values("pose3d_as_string(MRPT), matrix-built, to the printed 1e-6", va, vb, 6, 1.01e-6);
  }

  // 3. CPose3DQuat::asString: byte for byte, the quaternion as stored (either
  // sign, unnormalized); the exact form is glibc's "%.17g" and reads back.
  std::vector<double> specials = {0.0, -0.0, 0.0078125, -0.0078125, 0.5, 2.5e-7, 1e22, 1e300, DBL_MAX, -DBL_MAX,
                                  5e-324, 2.2250738585072014e-308, 1e-5, 1e-4, 1e16, 1e17, 123456789012345678.0};
  for (int k = 1; k < 256; k++) specials.push_back(k / 128.0);
  for (int i = 0; i < N_RANDOM + int(specials.size()); i++) {
    rigid_quaternion q = random_unit_quaternion(rng);
    double f = i % 3 == 0 ? 1 : (i % 3 == 1 ? 2.5 : 1e-3);
    double v[7] = {rng.uniform(-10, 10), rng.uniform(-1e6, 1e6), rng.uniform(-1e-3, 1e-3), f * q.qr, f * q.qx,
                   f * q.qy, f * q.qz};
    if (i >= N_RANDOM) v[0] = v[1] = v[2] = specials[i - N_RANDOM];
    rigid_pose3d_quat p = {v[0], v[1], v[2], v[3], v[4], v[5], v[6]};
    CPose3DQuat m;
    for (int k = 0; k < 3; k++) m[k] = v[k];
    m.quat().r(v[3]), m.quat().x(v[4]), m.quat().y(v[5]), m.quat().z(v[6]);
    same("pose3d_quat_as_string(MRPT) = CPose3DQuat::asString byte for byte", quat_text(p, RIGID_TEXT_MRPT) == m.asString());
    std::string x = quat_text(p, RIGID_TEXT_EXACT);
    same("pose3d_quat_as_string(EXACT) = glibc \"%.17g\" byte for byte", x == printf_row(v, 7, "%.17g"));
    rigid_pose3d_quat back;
    rep.ok("pose3d_quat_from_string(exact)", rigid_pose3d_quat_from_string(x.data(), x.size(), &back));
    same("exact form: all 7 numbers read back bit for bit", bits_equal(v, &back.x, 7));
    CPose3DQuat mb = CPose3DQuat::FromString(x);
    double w[7] = {mb[0], mb[1], mb[2], mb.quat().r(), mb.quat().x(), mb.quat().y(), mb.quat().z()};
    same("pose3d_quat_from_string = CPose3DQuat::FromString bit for bit", bits_equal(w, &back.x, 7));
  }

  // 4. Well-formed text in every form strtod reads, with MRPT's separators
  // (and commas, rigid's one addition), degrees beyond ±180 (wrapped).
  for (int i = 0; i < N_RANDOM; i++) {
    bool commas = i % 10 == 0;
    std::string s = i % 2 ? "[" : " \t[";
    double v[6] = {rng.uniform(-1e3, 1e3), rng.uniform(-1, 1), rng.uniform(-1e-3, 1e-3), rng.uniform(-720, 720),
                   rng.uniform(-90, 90), rng.uniform(-180, 180)};
    if (i % 7 == 0) s += " ";
    for (int k = 0; k < 6; k++) s += (k ? separator(rng, commas) : "") + number(rng, v[k]);
    s += i % 3 ? "]" : " ]\n";
    read_both(s, true);
  }

  // 5. Malformed text: each a mutation of a well-formed one.
  const std::vector<std::string> bad = {
      "", " ", "[]", "[ ]", "1 2 3 30 10 60", "[1 2 3 30 10 60", "1 2 3 30 10 60]", "[1 2 3 30 10]",
      "[1 2 3 30 10 60 7]", "[1 2 3 30 10 60] x", "x[1 2 3 30 10 60]", "[1e400 2 3 30 10 60]",
      "[1 2 3 1e308 10 60]", "[nan 2 3 30 10 60]", "[inf 2 3 30 10 60]", "[-inf 2 3 30 10 60]",
      "[0x10 2 3 30 10 60]", "[1 2 3 30 10 60e]", "[1 2 3 30 10 e5]", "[1 2 3 30 10 .]", "[1 2 3 30 10 +]",
      "[1 2 3 30 10 60junk]", "[1 2 3 30 10 6O]", "[1 2 3 30 10 60 junk]", "[1 2 3 30 10 60;]", "[;1 2 3 30 10 60]",
      "[1 2 3 30 10 60]]", "[1 2 3 30 10 60;;]", "[1 2 3 30 10 60;1 2 3 4 5 6]", "[1 2 3;30 10 60]",
      "[1,,2 3 30 10 60]", "[,1 2 3 30 10 60]", "[1 2 3 30 10 60,]", "[1 2 3 30 10 --60]", "[1 2 3 30 10 6 0]",
      "[1 2 3 30 10 1e]", "[1 2 3 30 10 1e+]", "[[1 2 3 30 10 60]]", "[1\v2 3 30 10 60]", "[1 2 3 30 10 60\f]"};
  for (auto& s : bad) read_both(s, false);
  {
    std::string nul("[1 2 3 30 10 60]");
    nul[5] = '\0';
    rigid_pose3d p;
    same("embedded NUL is PARSE_ERROR", rigid_pose3d_from_string(nul.data(), nul.size(), &p) == RIGID_STATUS_PARSE_ERROR);
    rigid_pose3d_quat q;
    std::string zero = "[1 2 3 0 0 0 0]";
    same("zero quaternion is ZERO_QUATERNION",
         rigid_pose3d_quat_from_string(zero.data(), zero.size(), &q) == RIGID_STATUS_ZERO_QUATERNION);
  }
  std::printf("exact form: %zu of %zu angles read back bit for bit\n", exact_angles, angles);
  return rep.finish();
}

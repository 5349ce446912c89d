/**
 * \file rigid.hpp
 * rigid's C++17 face with MRPT 2.5.8's names: `rigid::poses::CPose3D`,
 * `CPose3DQuat`, `CPose3DPDFGaussian`, `CPose3DQuatPDFGaussian`, `Lie::SO<3>`,
 * `Lie::SE<3>`, `CPose3DPDFGaussianInf`, `CPose3DQuatPDFGaussianInf`,
 * `SO_average<3>`, `SE_average<3>`, `CPose3DInterpolator` and
 * `rigid::math::CQuaternionDouble`, `TPoint3D`, `TPose3D`, `slerp`,
 * `CMatrixFixed`, header-only, each member an inline call of one C function
 * of rigid.h. A program written against `mrpt::poses` / `mrpt::math` builds
 * against these with the namespaces changed (c_tests/dropin/dropin.cpp is
 * compiled both ways and the outputs compared). A status other than OK
 * throws `rigid::status_error` (a `std::logic_error`, as MRPT's asserts).
 * Where rigid's result differs from MRPT's (docs/deviations.md), these give
 * rigid's. Covered: the members of these classes that the C ABI has
 * (docs/mrpt-mapping.md, docs/coverage.md).
 */
#ifndef RIGID_HPP
#define RIGID_HPP

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "rigid.h"

namespace rigid {

/** A rigid call that did not return OK: its status and message. */
class status_error : public std::logic_error {
 public:
  /** The error of status `s`, with its message (`rigid_status_str`). */
  explicit status_error(rigid_status s) : std::logic_error(rigid_status_str(s)), status_(s) {}
  /** The status the call returned. */
  rigid_status status() const noexcept { return status_; }

 private:
  rigid_status status_;
};

/** Throws `status_error` unless `s` is OK. */
inline void check(rigid_status s) {
  if (s != RIGID_STATUS_OK) throw status_error(s);
}

/** The text `f(record, format, …)` writes (the C text writers). */
template <class P>
std::string text_of(rigid_status (*f)(const P*, int32_t, char*, std::size_t, std::size_t*), const P* p,
                    int32_t format) {
  char buf[RIGID_TEXT_CAPACITY];
  std::size_t n = 0;
  check(f(p, format, buf, sizeof buf, &n));
  return std::string(buf, n);
}

/** MRPT's `mrpt::Clock` types: 100 ns ticks in an `int64_t`. `now()` counts
 * from the Unix epoch (MRPT's clock may count from another). */
struct Clock {
  using rep = int64_t;                             /**< Ticks. */
  using period = std::ratio<1, 10000000>;          /**< 100 ns. */
  using duration = std::chrono::duration<rep, period>; /**< A span of ticks. */
  using time_point = std::chrono::time_point<Clock>;   /**< An instant. */
  static constexpr bool is_steady = false;         /**< As the system clock. */
  /** The system clock's time. */
  static time_point now() noexcept {
    return time_point(std::chrono::duration_cast<duration>(std::chrono::system_clock::now().time_since_epoch()));
  }
};

/** The standard-normal draws rigid.hpp's `drawSingleSample` /
 * `drawManySamples` use (MRPT's read its global generator): one engine per
 * thread; `randomize(seed)` reseeds this thread's. The C ABI has no state:
 * its samplers take the caller's draws. */
inline std::mt19937_64& random_engine() {
  thread_local std::mt19937_64 engine(5489u);
  return engine;
}
/** Reseeds this thread's `random_engine()`. */
inline void randomize(uint64_t seed) { random_engine().seed(seed); }
/** `n` standard-normal draws from `random_engine()`. */
template <std::size_t N>
std::array<double, N> normal_draws() {
  std::normal_distribution<double> d(0.0, 1.0);
  std::array<double, N> z;
  for (double& v : z) v = d(random_engine());
  return z;
}

/** An optional output by reference (MRPT's `mrpt::optional_ref`). */
template <class T>
using optional_ref = std::optional<std::reference_wrapper<T>>;

namespace math {

/** MRPT's flag for an uninitialized matrix. */
enum TConstructorFlags_Matrices { UNINITIALIZED_MATRIX = 0 };

/** A fixed-size row-major matrix (MRPT `CMatrixFixed<double, R, C>`). */
template <typename T, std::size_t R, std::size_t C>
class CMatrixFixed {
  static_assert(std::is_same<T, double>::value, "rigid's matrices hold doubles");

 public:
  /** Zero-initialized. */
  CMatrixFixed() : m_data{} {}
  /** Uninitialized (MRPT's `UNINITIALIZED_MATRIX`). */
  explicit CMatrixFixed(TConstructorFlags_Matrices) {}
  /** Entry (r, c). */
  double& operator()(std::size_t r, std::size_t c) { return m_data[r * C + c]; }
  /** Entry (r, c). */
  double operator()(std::size_t r, std::size_t c) const { return m_data[r * C + c]; }
  /** Entry i of a vector (R or C is 1). */
  double& operator[](std::size_t i) {
    static_assert(R == 1 || C == 1, "operator[] is for vectors");
    return m_data[i];
  }
  /** Entry i of a vector (R or C is 1). */
  double operator[](std::size_t i) const {
    static_assert(R == 1 || C == 1, "operator[] is for vectors");
    return m_data[i];
  }
  /** Number of rows. */
  static constexpr std::size_t rows() { return R; }
  /** Number of columns. */
  static constexpr std::size_t cols() { return C; }
  /** The R·C entries, row-major. */
  double* data() { return m_data; }
  /** The R·C entries, row-major. */
  const double* data() const { return m_data; }
  /** All entries zero. */
  void setZero() {
    for (double& v : m_data) v = 0;
  }
  /** The identity (ones on the diagonal). */
  void setIdentity() {
    setZero();
    for (std::size_t i = 0; i < (R < C ? R : C); i++) (*this)(i, i) = 1;
  }
#ifdef EIGEN_WORLD_VERSION
  /** A view as an Eigen matrix (Eigen included before this header). */
  Eigen::Map<Eigen::Matrix<double, R, C, (C == 1 ? Eigen::ColMajor : Eigen::RowMajor)>> asEigen() {
    return Eigen::Map<Eigen::Matrix<double, R, C, (C == 1 ? Eigen::ColMajor : Eigen::RowMajor)>>(m_data);
  }
#endif

 private:
  double m_data[R * C];
};

/** 3x3 (MRPT `CMatrixDouble33`). */
using CMatrixDouble33 = CMatrixFixed<double, 3, 3>;
/** 4x4 (MRPT `CMatrixDouble44`). */
using CMatrixDouble44 = CMatrixFixed<double, 4, 4>;
/** 3x6 (MRPT `CMatrixDouble36`). */
using CMatrixDouble36 = CMatrixFixed<double, 3, 6>;
/** 4x3 (MRPT `CMatrixDouble43`). */
using CMatrixDouble43 = CMatrixFixed<double, 4, 3>;
/** 6x6 (MRPT `CMatrixDouble66`). */
using CMatrixDouble66 = CMatrixFixed<double, 6, 6>;
/** A vector of doubles (MRPT `CVectorDouble`: `size`, `resize`, `operator[]`). */
using CVectorDouble = std::vector<double>;

/** A fixed-size column vector (MRPT `CVectorFixedDouble<N>`). */
template <std::size_t N>
using CVectorFixedDouble = CMatrixFixed<double, N, 1>;

/** A 3D point (MRPT `TPoint3D`). */
struct TPoint3D {
  double x = 0; /**< x coordinate. */
  double y = 0; /**< y coordinate. */
  double z = 0; /**< z coordinate. */
  TPoint3D() = default;
  /** (x, y, z). */
  TPoint3D(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}
};
/** A 3D vector (MRPT `TVector3D`). */
using TVector3D = TPoint3D;

/** A pose as x, y, z, yaw, pitch, roll (MRPT `TPose3D`; angles in rad). */
struct TPose3D {
  double x = 0;     /**< x coordinate. */
  double y = 0;     /**< y coordinate. */
  double z = 0;     /**< z coordinate. */
  double yaw = 0;   /**< Yaw, rad. */
  double pitch = 0; /**< Pitch, rad. */
  double roll = 0;  /**< Roll, rad. */
  TPose3D() = default;
  /** (x, y, z, yaw, pitch, roll). */
  TPose3D(double x_, double y_, double z_, double yaw_, double pitch_, double roll_)
      : x(x_), y(y_), z(z_), yaw(yaw_), pitch(pitch_), roll(roll_) {}
};

/** The C pose of `p` (`rigid_pose3d_from_xyz_yaw_pitch_roll`). */
inline rigid_pose3d pose_of(const TPose3D& p) {
  rigid_pose3d r;
  check(rigid_pose3d_from_xyz_yaw_pitch_roll(p.x, p.y, p.z, p.yaw, p.pitch, p.roll, &r));
  return r;
}

/** The `TPose3D` of a C pose (its angles: `rigid_pose3d_get_yaw_pitch_roll`). */
inline TPose3D tpose_of(const rigid_pose3d& p) {
  TPose3D t(p.x, p.y, p.z, 0, 0, 0);
  check(rigid_pose3d_get_yaw_pitch_roll(&p, &t.yaw, &t.pitch, &t.roll));
  return t;
}

/** MRPT's flag for an uninitialized quaternion. */
enum TConstructorFlags_Quaternions { UNINITIALIZED_QUATERNION = 0 };

/** A quaternion `r + x i + y j + z k` (MRPT `CQuaternion<double>`). */
template <typename T>
class CQuaternion {
  static_assert(std::is_same<T, double>::value, "rigid's quaternions hold doubles");

 public:
  /** The identity (1, 0, 0, 0). */
  CQuaternion() : m_q{1, 0, 0, 0} {}
  /** Uninitialized, as MRPT's (here zero). */
  explicit CQuaternion(TConstructorFlags_Quaternions) : m_q{0, 0, 0, 0} {}
  /** (r, x, y, z), flipped to r ≥ 0; throws unless |‖q‖² − 1| < 1e-3, as MRPT. */
  CQuaternion(double r_, double x_, double y_, double z_) : m_q{r_, x_, y_, z_} {
    ensurePositiveRealPart();
    if (!(std::fabs(normSqr() - 1.0) < 1e-3))
      throw std::logic_error("Initialization data for quaternion is not normalized");
  }
  /** Scalar part. */
  double r() const { return m_q.qr; }
  /** Scalar part (MRPT's alias). */
  double w() const { return m_q.qr; }
  /** i component. */
  double x() const { return m_q.qx; }
  /** j component. */
  double y() const { return m_q.qy; }
  /** k component. */
  double z() const { return m_q.qz; }
  /** Sets the scalar part. */
  void r(double v) { m_q.qr = v; }
  /** Sets the scalar part. */
  void w(double v) { m_q.qr = v; }
  /** Sets the i component. */
  void x(double v) { m_q.qx = v; }
  /** Sets the j component. */
  void y(double v) { m_q.qy = v; }
  /** Sets the k component. */
  void z(double v) { m_q.qz = v; }
  /** Component i in the order r, x, y, z. */
  double operator[](std::size_t i) const { return (&m_q.qr)[i]; }
  /** Negates every component if r < 0 (r = 0 left alone). */
  void ensurePositiveRealPart() {
    if (m_q.qr < 0) m_q = {-m_q.qr, -m_q.qx, -m_q.qy, -m_q.qz};
  }
  /** ‖q‖². */
  double normSqr() const { return m_q.qr * m_q.qr + m_q.qx * m_q.qx + m_q.qy * m_q.qy + m_q.qz * m_q.qz; }
  /** q/‖q‖ with r ≥ 0 (`rigid_quaternion_normalize`). */
  void normalize() { check(rigid_quaternion_normalize(&m_q, &m_q)); }
  /** `this = normalize(q1 ⊗ q2)`, r ≥ 0 (`rigid_quaternion_cross_product`). */
  void crossProduct(const CQuaternion& q1, const CQuaternion& q2) {
    check(rigid_quaternion_cross_product(&q1.m_q, &q2.m_q, &m_q));
  }
  /** `g = R(q/‖q‖) l` (`rigid_quaternion_rotate_point`). */
  void rotatePoint(double lx, double ly, double lz, double& gx, double& gy, double& gz) const {
    rigid_point3d l = {lx, ly, lz}, g;
    check(rigid_quaternion_rotate_point(&m_q, &l, &g));
    gx = g.x, gy = g.y, gz = g.z;
  }
  /** `l = R(q/‖q‖)ᵀ g` (`rigid_quaternion_inverse_rotate_point`). */
  void inverseRotatePoint(double gx, double gy, double gz, double& lx, double& ly, double& lz) const {
    rigid_point3d g = {gx, gy, gz}, l;
    check(rigid_quaternion_inverse_rotate_point(&m_q, &g, &l));
    lx = l.x, ly = l.y, lz = l.z;
  }
  /** R(q/‖q‖) (`rigid_quaternion_rotation_matrix`). */
  void rotationMatrix(CMatrixDouble33& m) const { check(rigid_quaternion_rotation_matrix(&m_q, m.data())); }
  /** R(q/‖q‖) (`rigid_quaternion_rotation_matrix`). */
  template <class MATRIX = CMatrixDouble33>
  MATRIX rotationMatrix() const {
    MATRIX m;
    rotationMatrix(m);
    return m;
  }
  /** (r, −x, −y, −z). */
  void conj(CQuaternion& out) const { check(rigid_quaternion_conj(&m_q, &out.m_q)); }
  /** (r, −x, −y, −z). */
  CQuaternion conj() const {
    CQuaternion out(UNINITIALIZED_QUATERNION);
    conj(out);
    return out;
  }
  /** roll, pitch, yaw of q/‖q‖, MRPT's argument order (`rigid_quaternion_rpy_and_jacobian`). */
  void rpy(double& roll, double& pitch, double& yaw) const {
    check(rigid_quaternion_rpy_and_jacobian(&m_q, &roll, &pitch, &yaw, nullptr));
  }
  /** roll, pitch, yaw and the 3x4 Jacobian, rows (yaw, pitch, roll) (`rigid_quaternion_rpy_and_jacobian`). */
  template <class MATRIX = CMatrixFixed<double, 3, 4>>
  void rpy_and_jacobian(double& roll, double& pitch, double& yaw, MATRIX* out_dr_dq = nullptr,
                        bool /*resize_out_dr_dq_to3x4*/ = true) const {
    check(rigid_quaternion_rpy_and_jacobian(&m_q, &roll, &pitch, &yaw, out_dr_dq ? out_dr_dq->data() : nullptr));
  }
  /** The rotation vector θu (`rigid_quaternion_ln`). */
  template <class ARRAYLIKE3>
  void ln(ARRAYLIKE3& out) const {
    double w[3];
    check(rigid_quaternion_ln(&m_q, w));
    out[0] = w[0], out[1] = w[1], out[2] = w[2];
  }
  /** The rotation vector θu (`rigid_quaternion_ln`). */
  template <class ARRAYLIKE3>
  ARRAYLIKE3 ln() const {
    ARRAYLIKE3 out;
    ln(out);
    return out;
  }
  /** `this = exp(v)` (`rigid_quaternion_exp`). */
  template <class ARRAYLIKE3>
  void fromRodriguesVector(const ARRAYLIKE3& v) {
    const double w[3] = {v[0], v[1], v[2]};
    check(rigid_quaternion_exp(w, &m_q));
  }
  /** exp(v) (`rigid_quaternion_exp`). */
  template <class ARRAYLIKE3>
  static CQuaternion exp(const ARRAYLIKE3& v) {
    CQuaternion q(UNINITIALIZED_QUATERNION);
    q.fromRodriguesVector(v);
    return q;
  }
  /** `ln` into `out` (MRPT's non-resizing variant). */
  template <class ARRAYLIKE3>
  void ln_noresize(ARRAYLIKE3& out) const {
    ln(out);
  }
  /** R(q/‖q‖) into `m` (MRPT's non-resizing variant). */
  template <class MATRIXLIKE>
  void rotationMatrixNoResize(MATRIXLIKE& m) const {
    CMatrixDouble33 r;
    rotationMatrix(r);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) m(i, j) = r(i, j);
  }
  /** The components times `s` (MRPT `operator*`). */
  CQuaternion operator*(double s) const {
    return from_c({m_q.qr * s, m_q.qx * s, m_q.qy * s, m_q.qz * s});
  }
  /** ∂(q/‖q‖)/∂q, 4x4 (`rigid_quaternion_normalization_jacobian`). */
  template <class MATRIX>
  void normalizationJacobian(MATRIX& J) const {
    check(rigid_quaternion_normalization_jacobian(&m_q, J.data()));
  }
  /** The C record. */
  const rigid_quaternion& c() const { return m_q; }
  /** From the C record, as it is. */
  static CQuaternion from_c(const rigid_quaternion& q) {
    CQuaternion out(UNINITIALIZED_QUATERNION);
    out.m_q = q;
    return out;
  }

 private:
  rigid_quaternion m_q;
};

/** MRPT `CQuaternionDouble`. */
using CQuaternionDouble = CQuaternion<double>;

/** MRPT `mrpt::math::slerp(q0, q1, t, q)`, t ∈ [0, 1] (`rigid_quaternion_slerp`). */
template <typename T>
void slerp(const CQuaternion<T>& q0, const CQuaternion<T>& q1, double t, CQuaternion<T>& q) {
  rigid_quaternion r;
  check(rigid_quaternion_slerp(&q0.c(), &q1.c(), t, &r));
  q = CQuaternion<T>::from_c(r);
}

/** MRPT `mrpt::math::slerp(TPose3D, TPose3D, t, TPose3D&)` (`rigid_pose3d_slerp`). */
inline void slerp(const TPose3D& p0, const TPose3D& p1, double t, TPose3D& p) {
  const rigid_pose3d a = pose_of(p0), b = pose_of(p1);
  rigid_pose3d r;
  check(rigid_pose3d_slerp(&a, &b, t, &r));
  p = tpose_of(r);
}

/** MRPT `mrpt::math::slerp_ypr`: the rotation only, x = y = z = 0 (`rigid_pose3d_slerp_ypr`). */
inline void slerp_ypr(const TPose3D& p0, const TPose3D& p1, double t, TPose3D& p) {
  const rigid_pose3d a = pose_of(p0), b = pose_of(p1);
  rigid_pose3d r;
  check(rigid_pose3d_slerp_ypr(&a, &b, t, &r));
  p = tpose_of(r);
}

}  // namespace math

namespace poses {

using math::CMatrixDouble33;
using math::CMatrixDouble36;
using math::CMatrixDouble43;
using math::CMatrixDouble44;
using math::CQuaternionDouble;
using math::TPoint3D;
using math::TPose3D;

class CPose3DQuat;

/** MRPT's flag for an uninitialized pose. */
enum TConstructorFlags_Poses { UNINITIALIZED_POSE = 0 };

/** A 3D pose `[R | t]` (MRPT `CPose3D`), over `rigid_pose3d`. */
class CPose3D {
 public:
  /** The identity. */
  CPose3D() : m_p(RIGID_POSE3D_IDENTITY_VALUE()) {}
  /** Uninitialized (MRPT's `UNINITIALIZED_POSE`): assign before use. */
  explicit CPose3D(TConstructorFlags_Poses) {}
  /** From translation and yaw, pitch, roll (rad), wrapped and cached as MRPT's `setFromValues`. */
  CPose3D(double x, double y, double z, double yaw = 0, double pitch = 0, double roll = 0) {
    setFromValues(x, y, z, yaw, pitch, roll);
  }
  /** From q (any non-zero norm) and t; R = R(q/‖q‖) directly (MRPT goes through yaw/pitch/roll). */
  CPose3D(const CQuaternionDouble& q, double x, double y, double z) {
    check(rigid_pose3d_from_quaternion_and_translation(&q.c(), x, y, z, &m_p));
  }
  /** From a 4x4 homogeneous matrix; rejects a non-rotation (MRPT does not check). */
  explicit CPose3D(const CMatrixDouble44& m) { check(rigid_pose3d_from_homogeneous_matrix(m.data(), &m_p)); }
  /** From a quaternion pose: R = R(q) directly. */
  explicit CPose3D(const CPose3DQuat& p);
  /** From a `TPose3D` (as `CPose3D(x, y, z, yaw, pitch, roll)`). */
  explicit CPose3D(const TPose3D& p) : m_p(math::pose_of(p)) {}
  /** x, y, z and the angles (`rigid_pose3d_get_yaw_pitch_roll`). */
  TPose3D asTPose() const { return math::tpose_of(m_p); }
  /** From `[r11 r21 r31 r12 r22 r32 r13 r23 r33 tx ty tz]` (`rigid_pose3d_from_12_vector`). */
  explicit CPose3D(const math::CVectorFixedDouble<12>& vec12) { setFrom12Vector(vec12); }
  /** `[r11 r21 r31 r12 … r33 tx ty tz]`, R by columns (`rigid_pose3d_get_as_12_vector`). */
  template <class ARRAYORVECTOR>
  void getAs12Vector(ARRAYORVECTOR& vec12) const {
    double v[12];
    check(rigid_pose3d_get_as_12_vector(&m_p, v));
    for (int k = 0; k < 12; k++) vec12[k] = v[k];
  }
  /** From a 12-vector in `getAs12Vector`'s order (`rigid_pose3d_from_12_vector`; rejects a non-rotation). */
  template <class ARRAYORVECTOR>
  void setFrom12Vector(const ARRAYORVECTOR& vec12) {
    double v[12];
    for (int k = 0; k < 12; k++) v[k] = vec12[k];
    check(rigid_pose3d_from_12_vector(v, &m_p));
  }
  /** `[x y z yaw pitch roll]` (`rigid_pose3d_as_vector`). */
  math::CVectorFixedDouble<6> asVectorVal() const {
    math::CVectorFixedDouble<6> v;
    check(rigid_pose3d_as_vector(&m_p, v.data()));
    return v;
  }
  /** `[x y z yaw pitch roll]` into `v` (`rigid_pose3d_as_vector`). */
  void asVector(math::CVectorFixedDouble<6>& v) const { check(rigid_pose3d_as_vector(&m_p, v.data())); }
  /** The identity. */
  static CPose3D Identity() { return CPose3D(); }
  /** From translation and yaw, pitch, roll. */
  static CPose3D FromXYZYawPitchRoll(double x, double y, double z, double yaw, double pitch, double roll) {
    return CPose3D(x, y, z, yaw, pitch, roll);
  }
  /** A pure rotation. */
  static CPose3D FromYawPitchRoll(double yaw, double pitch, double roll) { return CPose3D(0, 0, 0, yaw, pitch, roll); }
  /** A pure translation. */
  static CPose3D FromTranslation(double x, double y, double z) { return CPose3D(x, y, z); }
  /** A pure translation. */
  static CPose3D FromTranslation(const TPoint3D& t) { return CPose3D(t.x, t.y, t.z); }
  /** A pure rotation by q. */
  static CPose3D FromQuaternion(const CQuaternionDouble& q) { return CPose3D(q, 0, 0, 0); }
  /** From q and t. */
  static CPose3D FromQuaternionAndTranslation(const CQuaternionDouble& q, double x, double y, double z) {
    return CPose3D(q, x, y, z);
  }
  /** From a 4x4 homogeneous matrix. */
  static CPose3D FromHomogeneousMatrix(const CMatrixDouble44& m) { return CPose3D(m); }
  /** From R and t (`rigid_pose3d_from_rotation_and_translation`). */
  template <class VECTOR3>
  static CPose3D FromRotationAndTranslation(const CMatrixDouble33& rot, const VECTOR3& t) {
    CPose3D p(UNINITIALIZED_POSE);
    const double tv[3] = {t[0], t[1], t[2]};
    check(rigid_pose3d_from_rotation_and_translation(rot.data(), tv, &p.m_p));
    return p;
  }
  /** Sets R, keeping t (`rigid_pose3d_from_rotation_and_translation`; rejects a non-rotation). */
  void setRotationMatrix(const CMatrixDouble33& rot) {
    const double t[3] = {m_p.x, m_p.y, m_p.z};
    check(rigid_pose3d_from_rotation_and_translation(rot.data(), t, &m_p));
  }
  /** Sets t and R = R(q) (`rigid_pose3d_from_quaternion_and_translation`). */
  void setFromXYZQ(const math::CVectorFixedDouble<7>& v) {
    const math::CQuaternionDouble q = math::CQuaternionDouble::from_c({v[3], v[4], v[5], v[6]});
    check(rigid_pose3d_from_quaternion_and_translation(&q.c(), v[0], v[1], v[2], &m_p));
  }
  /** The translation. */
  TPoint3D translation() const { return TPoint3D(m_p.x, m_p.y, m_p.z); }
  /** This pose (MRPT's interface shared with the PDFs). */
  const CPose3D& getPoseMean() const { return *this; }
  /** A 3D pose: true. */
  static constexpr bool is_3D() { return true; }
  /** Not a PDF: false. */
  static constexpr bool is_PDF() { return false; }
  /** Number of components of `[x y z yaw pitch roll]`, 6. */
  static constexpr std::size_t size() { return 6; }
  /** Never empty. */
  static constexpr bool empty() { return false; }
  /** 6. */
  static constexpr std::size_t max_size() { return 6; }
  /** Only 6 is valid (MRPT asserts it). */
  static void resize(std::size_t n) {
    if (n != 6) throw std::logic_error("CPose3D has 6 components");
  }
  /** The angles are always wrapped to [−π, π): nothing to do. */
  void normalizeAngles() {}
  /** `(−x, −y, −z, −yaw, −pitch, −roll)` of the current angles (MRPT reads stale cached ones). */
  CPose3D getOppositeScalar() const {
    double a[3];
    getYawPitchRoll(a[0], a[1], a[2]);
    return CPose3D(-m_p.x, -m_p.y, -m_p.z, -a[0], -a[1], -a[2]);
  }
  /** Adds `p`'s `[x y z yaw pitch roll]` component-wise, angles wrapped (MRPT reads stale angles). */
  void addComponents(const CPose3D& p) {
    double a[3], b[3];
    getYawPitchRoll(a[0], a[1], a[2]);
    p.getYawPitchRoll(b[0], b[1], b[2]);
    setFromValues(m_p.x + p.m_p.x, m_p.y + p.m_p.y, m_p.z + p.m_p.z, a[0] + b[0], a[1] + b[1], a[2] + b[2]);
  }
  /** Scales `[x y z yaw pitch roll]` by `s`, angles wrapped (MRPT leaves them unwrapped). */
  void operator*=(double s) {
    double a[3];
    getYawPitchRoll(a[0], a[1], a[2]);
    setFromValues(s * m_p.x, s * m_p.y, s * m_p.z, s * a[0], s * a[1], s * a[2]);
  }

  /** √(Δx² + Δy²) to `b` (MRPT `distance2DTo`). */
  double distance2DTo(double ax, double ay) const { return std::hypot(x() - ax, y() - ay); }
  /** Δx² + Δy² to (ax, ay) (MRPT `distance2DToSquare`). */
  double distance2DToSquare(double ax, double ay) const {
    return (x() - ax) * (x() - ax) + (y() - ay) * (y() - ay);
  }
  /** Δx² + Δy² + Δz² to (ax, ay, az) (MRPT `distance3DToSquare`). */
  double distance3DToSquare(double ax, double ay, double az) const {
    return (x() - ax) * (x() - ax) + (y() - ay) * (y() - ay) + (z() - az) * (z() - az);
  }
  /** x += v. */
  void x_incr(double v) { x() += v; }
  /** y += v. */
  void y_incr(double v) { y() += v; }
  /** A 3D pose or point: true. */
  static constexpr bool is3DPoseOrPoint() { return true; }
  /** This object (MRPT's CRTP accessor). */
  const CPose3D& derived() const { return *this; }
  /** Translation x. */
  double x() const { return m_p.x; }
  /** Translation y. */
  double y() const { return m_p.y; }
  /** Translation z. */
  double z() const { return m_p.z; }
  /** Translation x, writable. */
  double& x() { return m_p.x; }
  /** Translation y, writable. */
  double& y() { return m_p.y; }
  /** Translation z, writable. */
  double& z() { return m_p.z; }
  /** Sets x. */
  void x(double v) { m_p.x = v; }
  /** Sets y. */
  void y(double v) { m_p.y = v; }
  /** Sets z. */
  void z(double v) { m_p.z = v; }
  /** Yaw (rad): the cached angle, or from R. */
  double yaw() const { return ypr(0); }
  /** Pitch (rad): the cached angle, or from R. */
  double pitch() const { return ypr(1); }
  /** Roll (rad): the cached angle, or from R. */
  double roll() const { return ypr(2); }
  /** Yaw, pitch, roll (`rigid_pose3d_get_yaw_pitch_roll`: the cached angles when the pose has them). */
  void getYawPitchRoll(double& yaw, double& pitch, double& roll) const {
    check(rigid_pose3d_get_yaw_pitch_roll(&m_p, &yaw, &pitch, &roll));
  }
  /** Component i of `[x y z yaw pitch roll]`. */
  double operator[](unsigned i) const { return i < 3 ? (&m_p.x)[i] : ypr(i - 3); }
  /** Sets translation and angles, wrapped to [−π, π) and cached (`rigid_pose3d_from_xyz_yaw_pitch_roll`). */
  void setFromValues(double x0, double y0, double z0, double yaw = 0, double pitch = 0, double roll = 0) {
    check(rigid_pose3d_from_xyz_yaw_pitch_roll(x0, y0, z0, yaw, pitch, roll, &m_p));
  }
  /** Sets the angles, keeping the translation. */
  void setYawPitchRoll(double yaw, double pitch, double roll) { setFromValues(m_p.x, m_p.y, m_p.z, yaw, pitch, roll); }
  /** The rotation matrix. */
  CMatrixDouble33 getRotationMatrix() const {
    CMatrixDouble33 r;
    getRotationMatrix(r);
    return r;
  }
  /** The rotation matrix. */
  void getRotationMatrix(CMatrixDouble33& r) const {
    for (int i = 0; i < 9; i++) r.data()[i] = m_p.rot[i];
  }
  /** The 4x4 homogeneous matrix (`rigid_pose3d_get_homogeneous_matrix`). */
  void getHomogeneousMatrix(CMatrixDouble44& m) const { check(rigid_pose3d_get_homogeneous_matrix(&m_p, m.data())); }
  /** The 4x4 homogeneous matrix. */
  template <class MATRIX44 = CMatrixDouble44>
  MATRIX44 getHomogeneousMatrixVal() const {
    MATRIX44 m;
    getHomogeneousMatrix(m);
    return m;
  }
  /** `[Rᵀ | −Rᵀt]` (`rigid_pose3d_get_inverse_homogeneous_matrix`). */
  void getInverseHomogeneousMatrix(CMatrixDouble44& m) const {
    check(rigid_pose3d_get_inverse_homogeneous_matrix(&m_p, m.data()));
  }
  /** `[Rᵀ | −Rᵀt]`. */
  template <class MATRIX44 = CMatrixDouble44>
  MATRIX44 getInverseHomogeneousMatrixVal() const {
    MATRIX44 m;
    getInverseHomogeneousMatrix(m);
    return m;
  }
  /** q from yaw, pitch, roll and the optional 4x3 ∂q/∂(yaw, pitch, roll) (`rigid_pose3d_get_as_quaternion`). */
  void getAsQuaternion(CQuaternionDouble& q, optional_ref<CMatrixDouble43> out_dq_dr = std::nullopt) const {
    rigid_quaternion c;
    check(rigid_pose3d_get_as_quaternion(&m_p, &c, out_dq_dr ? out_dq_dr->get().data() : nullptr));
    q = CQuaternionDouble::from_c(c);
  }
  /** `g = R l + t` and the optional Jacobians (`rigid_pose3d_compose_point`). */
  void composePoint(double lx, double ly, double lz, double& gx, double& gy, double& gz,
                    optional_ref<CMatrixDouble33> out_jacobian_df_dpoint = std::nullopt,
                    optional_ref<CMatrixDouble36> out_jacobian_df_dpose = std::nullopt,
                    optional_ref<CMatrixDouble36> out_jacobian_df_dse3 = std::nullopt,
                    bool use_small_rot_approx = false) const {
    rigid_point3d l = {lx, ly, lz}, g;
    check(rigid_pose3d_compose_point(&m_p, &l, &g, data_of(out_jacobian_df_dpoint), data_of(out_jacobian_df_dpose),
                                     data_of(out_jacobian_df_dse3), use_small_rot_approx ? 1 : 0));
    gx = g.x, gy = g.y, gz = g.z;
  }
  /** `g = R l + t`. */
  void composePoint(const TPoint3D& l, TPoint3D& g) const { composePoint(l.x, l.y, l.z, g.x, g.y, g.z); }
  /** `R l + t`. */
  TPoint3D composePoint(const TPoint3D& l) const {
    TPoint3D g;
    composePoint(l, g);
    return g;
  }
  /** `l = Rᵀ(g − t)` and the optional Jacobians (`rigid_pose3d_inverse_compose_point`). */
  void inverseComposePoint(double gx, double gy, double gz, double& lx, double& ly, double& lz,
                           optional_ref<CMatrixDouble33> out_jacobian_df_dpoint = std::nullopt,
                           optional_ref<CMatrixDouble36> out_jacobian_df_dpose = std::nullopt,
                           optional_ref<CMatrixDouble36> out_jacobian_df_dse3 = std::nullopt) const {
    rigid_point3d g = {gx, gy, gz}, l;
    check(rigid_pose3d_inverse_compose_point(&m_p, &g, &l, data_of(out_jacobian_df_dpoint),
                                             data_of(out_jacobian_df_dpose), data_of(out_jacobian_df_dse3)));
    lx = l.x, ly = l.y, lz = l.z;
  }
  /** `l = Rᵀ(g − t)`. */
  void inverseComposePoint(const TPoint3D& g, TPoint3D& l) const { inverseComposePoint(g.x, g.y, g.z, l.x, l.y, l.z); }
  /** `Rᵀ(g − t)`. */
  TPoint3D inverseComposePoint(const TPoint3D& g) const {
    TPoint3D l;
    inverseComposePoint(g, l);
    return l;
  }
  /** `R v` (`rigid_pose3d_rotate_vector`). */
  math::TVector3D rotateVector(const math::TVector3D& v) const {
    rigid_point3d in = {v.x, v.y, v.z}, out;
    check(rigid_pose3d_rotate_vector(&m_p, &in, &out));
    return {out.x, out.y, out.z};
  }
  /** `Rᵀ v` (`rigid_pose3d_inverse_rotate_vector`). */
  math::TVector3D inverseRotateVector(const math::TVector3D& v) const {
    rigid_point3d in = {v.x, v.y, v.z}, out;
    check(rigid_pose3d_inverse_rotate_vector(&m_p, &in, &out));
    return {out.x, out.y, out.z};
  }
  /** `this = A ⊕ B` (`rigid_pose3d_compose_from`). */
  void composeFrom(const CPose3D& A, const CPose3D& B) { check(rigid_pose3d_compose_from(&A.m_p, &B.m_p, &m_p)); }
  /** `this = A ⊖ B = B⁻¹ ⊕ A` (`rigid_pose3d_inverse_compose_from`). */
  void inverseComposeFrom(const CPose3D& A, const CPose3D& B) {
    check(rigid_pose3d_inverse_compose_from(&A.m_p, &B.m_p, &m_p));
  }
  /** `this = this⁻¹` (`rigid_pose3d_inverse`). */
  void inverse() { check(rigid_pose3d_inverse(&m_p, &m_p)); }
  /** `this = p ⊕ this`. */
  void changeCoordinatesReference(const CPose3D& p) { composeFrom(p, *this); }
  /** `this ⊕ b`. */
  CPose3D operator+(const CPose3D& b) const {
    CPose3D out(UNINITIALIZED_POSE);
    out.composeFrom(*this, b);
    return out;
  }
  /** `this = this ⊕ b`. */
  CPose3D& operator+=(const CPose3D& b) {
    composeFrom(*this, b);
    return *this;
  }
  /** `this ⊖ b`. */
  CPose3D operator-(const CPose3D& b) const {
    CPose3D out(UNINITIALIZED_POSE);
    out.inverseComposeFrom(*this, b);
    return out;
  }
  /** `this ⊕ l`, a point. */
  TPoint3D operator+(const TPoint3D& l) const { return composePoint(l); }
  /** ‖t − b.t‖² (`rigid_pose3d_sqr_distance_to`). */
  double sqrDistanceTo(const CPose3D& b) const { return scalar(rigid_pose3d_sqr_distance_to, b); }
  /** ‖t − b.t‖ (`rigid_pose3d_distance_to`). */
  double distanceTo(const CPose3D& b) const { return scalar(rigid_pose3d_distance_to, b); }
  /** ‖t − (ax, ay, az)‖ (`rigid_pose3d_distance3d_to`). */
  double distance3DTo(double ax, double ay, double az) const {
    double d;
    check(rigid_pose3d_distance3d_to(&m_p, ax, ay, az, &d));
    return d;
  }
  /** ‖t‖ (`rigid_pose3d_norm`). */
  double norm() const {
    double d;
    check(rigid_pose3d_norm(&m_p, &d));
    return d;
  }
  /** The 6-vectors' distance, angle differences wrapped (`rigid_pose3d_distance_euclidean_6d`). */
  double distanceEuclidean6D(const CPose3D& o) const { return scalar(rigid_pose3d_distance_euclidean_6d, o); }
  /** Range, yaw and pitch of `point` seen from this pose (`rigid_pose3d_spherical_coordinates`). */
  void sphericalCoordinates(const TPoint3D& point, double& out_range, double& out_yaw, double& out_pitch) const {
    const rigid_point3d g = {point.x, point.y, point.z};
    check(rigid_pose3d_spherical_coordinates(&m_p, &g, &out_range, &out_yaw, &out_pitch));
  }
  /** Pitch and roll within `tolerance` of 0 or ±π (`rigid_pose3d_is_horizontal`). */
  bool isHorizontal(double tolerance = 0) const {
    int32_t h = 0;
    check(rigid_pose3d_is_horizontal(&m_p, tolerance, &h));
    return h != 0;
  }
  /** `"[x y z yaw pitch roll]"`, `%f`, angles in degrees (`rigid_pose3d_as_string`, `RIGID_TEXT_MRPT`). */
  std::string asString() const { return text_of(rigid_pose3d_as_string, &m_p, RIGID_TEXT_MRPT); }
  /** The same numbers as `%.17g` (`RIGID_TEXT_EXACT`; beyond MRPT). */
  std::string asStringExact() const { return text_of(rigid_pose3d_as_string, &m_p, RIGID_TEXT_EXACT); }
  /** From `"[x y z yaw pitch roll]"`, angles in degrees (`rigid_pose3d_from_string`). */
  void fromString(const std::string& s) { check(rigid_pose3d_from_string(s.data(), s.size(), &m_p)); }
  /** `fromString` without the brackets, as MRPT: `fromString("[" + s + "]")`. */
  void fromStringRaw(const std::string& s) { fromString("[" + s + "]"); }
  /** The pose of `fromString(s)`. */
  static CPose3D FromString(const std::string& s) {
    CPose3D o;
    o.fromString(s);
    return o;
  }
  /** The C record. */
  const rigid_pose3d& c() const { return m_p; }
  /** From a C record (as it is). */
  static CPose3D from_c(const rigid_pose3d& p) {
    CPose3D out(UNINITIALIZED_POSE);
    out.m_p = p;
    return out;
  }
  /** The C record, writable (rigid's functions write it only on success). */
  rigid_pose3d* cp() { return &m_p; }

 private:
  static rigid_pose3d RIGID_POSE3D_IDENTITY_VALUE() {
    rigid_pose3d p = RIGID_POSE3D_IDENTITY;
    return p;
  }
  double scalar(rigid_status (*f)(const rigid_pose3d*, const rigid_pose3d*, double*), const CPose3D& b) const {
    double d;
    check(f(&m_p, &b.m_p, &d));
    return d;
  }
  template <class M>
  static double* data_of(optional_ref<M>& m) {
    return m ? m->get().data() : nullptr;
  }
  double ypr(int i) const {
    double a[3];
    getYawPitchRoll(a[0], a[1], a[2]);
    return a[i];
  }
  rigid_pose3d m_p;
  friend class CPose3DQuat;
};

/** `−p`, the inverse pose. */
inline CPose3D operator-(const CPose3D& p) {
  CPose3D out(UNINITIALIZED_POSE);
  check(rigid_pose3d_inverse(&p.c(), out.cp()));
  return out;
}

/** MRPT's equality: translations exactly equal, rotations within 1e-6 entry-wise. */
inline bool operator==(const CPose3D& a, const CPose3D& b) {
  int32_t e = 0;
  check(rigid_pose3d_equal(&a.c(), &b.c(), 0, 1e-6, &e));
  return e != 0;
}
/** Not `==`. */
inline bool operator!=(const CPose3D& a, const CPose3D& b) { return !(a == b); }

/** A 3D pose as translation and unit quaternion (MRPT `CPose3DQuat`). */
class CPose3DQuat {
 public:
  /** The identity. */
  CPose3DQuat() : m_x(0), m_y(0), m_z(0) {}
  /** From t and q, normalized with r ≥ 0 (`rigid_pose3d_quat_from_xyz_quaternion`). */
  CPose3DQuat(double x, double y, double z, const CQuaternionDouble& q) {
    check(rigid_pose3d_quat_from_xyz_quaternion(x, y, z, &q.c(), cp()));
  }
  /** From a YPR pose; r may be negative, as MRPT's (`rigid_pose3d_quat_from_pose3d`). */
  explicit CPose3DQuat(const CPose3D& p) { check(rigid_pose3d_quat_from_pose3d(&p.m_p, cp())); }
  /** From a 4x4 homogeneous matrix (`rigid_pose3d_quat_from_homogeneous_matrix`). */
  explicit CPose3DQuat(const CMatrixDouble44& m) { check(rigid_pose3d_quat_from_homogeneous_matrix(m.data(), cp())); }
  /** √(Δx² + Δy²) to `b` (MRPT `distance2DTo`). */
  double distance2DTo(double ax, double ay) const { return std::hypot(x() - ax, y() - ay); }
  /** Δx² + Δy² to (ax, ay) (MRPT `distance2DToSquare`). */
  double distance2DToSquare(double ax, double ay) const {
    return (x() - ax) * (x() - ax) + (y() - ay) * (y() - ay);
  }
  /** Δx² + Δy² + Δz² to (ax, ay, az) (MRPT `distance3DToSquare`). */
  double distance3DToSquare(double ax, double ay, double az) const {
    return (x() - ax) * (x() - ax) + (y() - ay) * (y() - ay) + (z() - az) * (z() - az);
  }
  /** x += v. */
  void x_incr(double v) { x() += v; }
  /** y += v. */
  void y_incr(double v) { y() += v; }
  /** A 3D pose or point: true. */
  static constexpr bool is3DPoseOrPoint() { return true; }
  /** This object (MRPT's CRTP accessor). */
  const CPose3DQuat& derived() const { return *this; }
  /** The 4x4 homogeneous matrix. */
  template <class MATRIX44 = CMatrixDouble44>
  MATRIX44 getHomogeneousMatrixVal() const {
    MATRIX44 m;
    getHomogeneousMatrix(m);
    return m;
  }
  /** The inverse 4x4 homogeneous matrix, through the YPR pose of R(q). */
  void getInverseHomogeneousMatrix(CMatrixDouble44& m) const;
  /** The inverse 4x4 homogeneous matrix. */
  template <class MATRIX44 = CMatrixDouble44>
  MATRIX44 getInverseHomogeneousMatrixVal() const {
    MATRIX44 m;
    getInverseHomogeneousMatrix(m);
    return m;
  }
  /** Translation x. */
  double x() const { return m_x; }
  /** Translation y. */
  double y() const { return m_y; }
  /** Translation z. */
  double z() const { return m_z; }
  /** Translation x, writable. */
  double& x() { return m_x; }
  /** Translation y, writable. */
  double& y() { return m_y; }
  /** Translation z, writable. */
  double& z() { return m_z; }
  /** The quaternion. */
  const CQuaternionDouble& quat() const { return m_quat; }
  /** The quaternion, writable. */
  CQuaternionDouble& quat() { return m_quat; }
  /** Component i of `[x y z qr qx qy qz]`. */
  double operator[](unsigned i) const { return i < 3 ? (i == 0 ? m_x : i == 1 ? m_y : m_z) : m_quat[i - 3]; }
  /** Number of components, 7. */
  static constexpr std::size_t size() { return 7; }
  /** Never empty. */
  static constexpr bool empty() { return false; }
  /** 7. */
  static constexpr std::size_t max_size() { return 7; }
  /** Only 7 is valid (MRPT asserts it). */
  static void resize(std::size_t n) {
    if (n != 7) throw std::logic_error("CPose3DQuat has 7 components");
  }
  /** `[x y z qr qx qy qz]`, from the first component (the record's layout). */
  double* begin() { return &m_x; }
  /** One past the last component. */
  double* end() { return &m_x + 7; }
  /** From the first component. */
  const double* begin() const { return &m_x; }
  /** One past the last component. */
  const double* end() const { return &m_x + 7; }
  /** From the last component backwards. */
  std::reverse_iterator<double*> rbegin() { return std::reverse_iterator<double*>(end()); }
  /** Before the first component. */
  std::reverse_iterator<double*> rend() { return std::reverse_iterator<double*>(begin()); }
  /** Sets all 7 components to `v` (MRPT's `assign(N, v)`, N = 7). */
  void assign(std::size_t N, double v) {
    resize(N);
    std::fill(begin(), end(), v);
  }
  /** Exchanges the values with `o`. */
  void swap(CPose3DQuat& o) { std::swap_ranges(begin(), end(), o.begin()); }
  /** The translation as a 3-vector. */
  math::CVectorFixedDouble<3> xyz() const {
    math::CVectorFixedDouble<3> v;
    v[0] = m_x, v[1] = m_y, v[2] = m_z;
    return v;
  }
  /** `[x y z qr qx qy qz]`. */
  math::CVectorFixedDouble<7> asVectorVal() const {
    math::CVectorFixedDouble<7> v;
    std::copy(begin(), end(), v.data());
    return v;
  }
  /** `[x y z qr qx qy qz]` into `v`. */
  void asVector(math::CVectorFixedDouble<7>& v) const { v = asVectorVal(); }
  /** This pose (MRPT's interface shared with the PDFs). */
  const CPose3DQuat& getPoseMean() const { return *this; }
  /** A 3D pose: true. */
  static constexpr bool is_3D() { return true; }
  /** Not a PDF: false. */
  static constexpr bool is_PDF() { return false; }
  /** Scales the 7 components by `s` (MRPT's, a component-wise product). */
  void operator*=(double s) {
    for (double* v = begin(); v != end(); ++v) *v *= s;
  }
  /** The 4x4 homogeneous matrix (`rigid_pose3d_quat_get_homogeneous_matrix`). */
  void getHomogeneousMatrix(CMatrixDouble44& m) const { check(rigid_pose3d_quat_get_homogeneous_matrix(cp(), m.data())); }
  /** `this = A ⊕ B` (`rigid_pose3d_quat_compose_from`). */
  void composeFrom(const CPose3DQuat& A, const CPose3DQuat& B) {
    check(rigid_pose3d_quat_compose_from(A.cp(), B.cp(), cp()));
  }
  /** `this = A ⊖ B` (`rigid_pose3d_quat_inverse_compose_from`). */
  void inverseComposeFrom(const CPose3DQuat& A, const CPose3DQuat& B) {
    check(rigid_pose3d_quat_inverse_compose_from(A.cp(), B.cp(), cp()));
  }
  /** `this = this⁻¹` (`rigid_pose3d_quat_inverse`). */
  void inverse() { check(rigid_pose3d_quat_inverse(cp(), cp())); }
  /** `this ⊕ b`. */
  CPose3DQuat operator+(const CPose3DQuat& b) const {
    CPose3DQuat out;
    out.composeFrom(*this, b);
    return out;
  }
  /** `this = this ⊕ b`. */
  CPose3DQuat& operator+=(const CPose3DQuat& b) {
    composeFrom(*this, b);
    return *this;
  }
  /** `this ⊖ b`. */
  CPose3DQuat operator-(const CPose3DQuat& b) const {
    CPose3DQuat out;
    out.inverseComposeFrom(*this, b);
    return out;
  }
  /** `this = this ⊖ b`. */
  CPose3DQuat& operator-=(const CPose3DQuat& b) {
    inverseComposeFrom(*this, b);
    return *this;
  }
  /** `g = R(q/‖q‖) l + t` and the optional Jacobians (`rigid_pose3d_quat_compose_point`). */
  void composePoint(double lx, double ly, double lz, double& gx, double& gy, double& gz,
                    math::CMatrixFixed<double, 3, 3>* out_jacobian_df_dpoint = nullptr,
                    math::CMatrixFixed<double, 3, 7>* out_jacobian_df_dpose = nullptr) const {
    rigid_point3d l = {lx, ly, lz}, g;
    check(rigid_pose3d_quat_compose_point(cp(), &l, &g, out_jacobian_df_dpoint ? out_jacobian_df_dpoint->data() : nullptr,
                                          out_jacobian_df_dpose ? out_jacobian_df_dpose->data() : nullptr));
    gx = g.x, gy = g.y, gz = g.z;
  }
  /** `l = R(q/‖q‖)ᵀ(g − t)` and the optional Jacobians (`rigid_pose3d_quat_inverse_compose_point`). */
  void inverseComposePoint(double gx, double gy, double gz, double& lx, double& ly, double& lz,
                           math::CMatrixFixed<double, 3, 3>* out_jacobian_df_dpoint = nullptr,
                           math::CMatrixFixed<double, 3, 7>* out_jacobian_df_dpose = nullptr) const {
    rigid_point3d g = {gx, gy, gz}, l;
    check(rigid_pose3d_quat_inverse_compose_point(cp(), &g, &l,
                                                  out_jacobian_df_dpoint ? out_jacobian_df_dpoint->data() : nullptr,
                                                  out_jacobian_df_dpose ? out_jacobian_df_dpose->data() : nullptr));
    lx = l.x, ly = l.y, lz = l.z;
  }
  /** `this ⊕ l`, a point. */
  TPoint3D operator+(const TPoint3D& l) const {
    TPoint3D g;
    composePoint(l.x, l.y, l.z, g.x, g.y, g.z);
    return g;
  }
  /** ‖t − b.t‖² (`rigid_pose3d_quat_sqr_distance_to`). */
  double sqrDistanceTo(const CPose3DQuat& b) const { return scalar(rigid_pose3d_quat_sqr_distance_to, b); }
  /** ‖t − b.t‖ (`rigid_pose3d_quat_distance_to`). */
  double distanceTo(const CPose3DQuat& b) const { return scalar(rigid_pose3d_quat_distance_to, b); }
  /** ‖t − (ax, ay, az)‖ (`rigid_pose3d_quat_distance3d_to`). */
  double distance3DTo(double ax, double ay, double az) const {
    double d;
    check(rigid_pose3d_quat_distance3d_to(cp(), ax, ay, az, &d));
    return d;
  }
  /** ‖t‖ (`rigid_pose3d_quat_norm`). */
  double norm() const {
    double d;
    check(rigid_pose3d_quat_norm(cp(), &d));
    return d;
  }
  /** Range, yaw and pitch of `point` seen from this pose, with the optional
   * 3x3 and 3x7 Jacobians (`rigid_pose3d_quat_spherical_coordinates`). */
  void sphericalCoordinates(const TPoint3D& point, double& out_range, double& out_yaw, double& out_pitch,
                            math::CMatrixFixed<double, 3, 3>* out_jacob_dryp_dpoint = nullptr,
                            math::CMatrixFixed<double, 3, 7>* out_jacob_dryp_dpose = nullptr) const {
    const rigid_point3d g = {point.x, point.y, point.z};
    check(rigid_pose3d_quat_spherical_coordinates(cp(), &g, &out_range, &out_yaw, &out_pitch,
                                                  out_jacob_dryp_dpoint ? out_jacob_dryp_dpoint->data() : nullptr,
                                                  out_jacob_dryp_dpose ? out_jacob_dryp_dpose->data() : nullptr));
  }
  /** `"[x y z qr qx qy qz]"`, `%f` (`rigid_pose3d_quat_as_string`, `RIGID_TEXT_MRPT`). */
  std::string asString() const { return text_of(rigid_pose3d_quat_as_string, cp(), RIGID_TEXT_MRPT); }
  /** The same numbers as `%.17g` (`RIGID_TEXT_EXACT`; beyond MRPT): they read back exactly. */
  std::string asStringExact() const { return text_of(rigid_pose3d_quat_as_string, cp(), RIGID_TEXT_EXACT); }
  /** From `"[x y z qr qx qy qz]"`, q as given (`rigid_pose3d_quat_from_string`). */
  void fromString(const std::string& s) { check(rigid_pose3d_quat_from_string(s.data(), s.size(), cp())); }
  /** `fromString` without the brackets, as MRPT. */
  void fromStringRaw(const std::string& s) { fromString("[" + s + "]"); }
  /** The pose of `fromString(s)`. */
  static CPose3DQuat FromString(const std::string& s) {
    CPose3DQuat o;
    o.fromString(s);
    return o;
  }
  /** The C record. */
  rigid_pose3d_quat c() const { return {m_x, m_y, m_z, m_quat.r(), m_quat.x(), m_quat.y(), m_quat.z()}; }
  /** From a C record (as it is). */
  static CPose3DQuat from_c(const rigid_pose3d_quat& p) {
    CPose3DQuat out;
    *out.cp() = p;
    return out;
  }
  /** The C record in place: this class has its layout (asserted below). */
  const rigid_pose3d_quat* cp() const { return reinterpret_cast<const rigid_pose3d_quat*>(this); }
  /** The C record in place, writable (rigid's functions write it only on success). */
  rigid_pose3d_quat* cp() { return reinterpret_cast<rigid_pose3d_quat*>(this); }

 private:
  double scalar(rigid_status (*f)(const rigid_pose3d_quat*, const rigid_pose3d_quat*, double*),
                const CPose3DQuat& b) const {
    double d;
    check(f(cp(), b.cp(), &d));
    return d;
  }
  double m_x, m_y, m_z;
  CQuaternionDouble m_quat;
};

/** `−p`, the inverse pose. */
inline CPose3DQuat operator-(const CPose3DQuat& p) {
  CPose3DQuat out = p;
  out.inverse();
  return out;
}

/** MRPT's equality: all 7 numbers exactly equal (`rigid_pose3d_quat_equal`, tolerance 0). */
inline bool operator==(const CPose3DQuat& a, const CPose3DQuat& b) {
  int32_t e = 0;
  check(rigid_pose3d_quat_equal(a.cp(), b.cp(), 0, &e));
  return e != 0;
}
/** Not `==`. */
inline bool operator!=(const CPose3DQuat& a, const CPose3DQuat& b) { return !(a == b); }

inline CPose3D::CPose3D(const CPose3DQuat& p) { check(rigid_pose3d_from_pose3d_quat(p.cp(), &m_p)); }
inline void CPose3DQuat::getInverseHomogeneousMatrix(CMatrixDouble44& m) const {
  CPose3D(*this).getInverseHomogeneousMatrix(m);
}

/** MRPT `TInterpolatorMethod`, in its order (the `RIGID_INTERP_*` codes). */
enum TInterpolatorMethod {
  imSpline = RIGID_INTERP_SPLINE,                  /**< Cubic spline through 4 points. */
  imLinear2Neig = RIGID_INTERP_LINEAR_2_NEIG,      /**< Linear between the neighbours. */
  imLinear4Neig = RIGID_INTERP_LINEAR_4_NEIG,      /**< Least-squares line of 4 points. */
  imSSLLLL = RIGID_INTERP_SSLLLL,                  /**< Spline x, y; line z and angles. */
  imSSLSLL = RIGID_INTERP_SSLSLL,                  /**< Spline x, y, yaw; line z, pitch, roll. */
  imLinearSlerp = RIGID_INTERP_LINEAR_SLERP,       /**< Linear x, y, z; SLERP rotation. */
  imSplineSlerp = RIGID_INTERP_SPLINE_SLERP        /**< Spline x, y, z; SLERP rotation. */
};

/** MRPT `CPose3DInterpolator`: a time-stamped path (sorted vectors, as
 * MRPT's map) interpolated by `rigid_pose3d_interpolate`. */
class CPose3DInterpolator {
 public:
  using pose_t = TPose3D;  /**< The stored pose type. */
  using cpose_t = CPose3D; /**< The pose class. */
  /** Forgets every pose. */
  void clear() {
    m_ticks.clear();
    m_path.clear();
  }
  /** Stores `p` at `t`, replacing a pose at the same time (MRPT `m_path[t] = p`). */
  void insert(const Clock::time_point& t, const TPose3D& p) {
    const int64_t k = t.time_since_epoch().count();
    auto it = std::lower_bound(m_ticks.begin(), m_ticks.end(), k);
    const std::size_t i = std::size_t(it - m_ticks.begin());
    const rigid_stamped_pose s = {seconds(t), p.x, p.y, p.z, p.yaw, p.pitch, p.roll};
    if (it != m_ticks.end() && *it == k) {
      m_path[i] = s;
      return;
    }
    m_ticks.insert(it, k);
    m_path.insert(m_path.begin() + std::ptrdiff_t(i), s);
  }
  /** Stores `p.asTPose()` at `t`. */
  void insert(const Clock::time_point& t, const CPose3D& p) { insert(t, p.asTPose()); }
  /** The pose at `t` (`rigid_pose3d_interpolate`); `out_valid` false and the
   * identity where MRPT's is. */
  CPose3D& interpolate(const Clock::time_point& t, CPose3D& out, bool& out_valid) const {
    int32_t v = 0;
    check(rigid_pose3d_interpolate(m_path.data(), m_path.size(), seconds(t), m_method, max_seconds(), out.cp(), &v));
    out_valid = v != 0;
    return out;
  }
  /** As the `CPose3D` overload, as x, y, z and angles; a stored time gives the stored `TPose3D`. */
  TPose3D& interpolate(const Clock::time_point& t, TPose3D& out, bool& out_valid) const {
    auto it = std::lower_bound(m_ticks.begin(), m_ticks.end(), t.time_since_epoch().count());
    if (it != m_ticks.end() && *it == t.time_since_epoch().count()) {
      const rigid_stamped_pose& s = m_path[std::size_t(it - m_ticks.begin())];
      out = TPose3D(s.x, s.y, s.z, s.yaw, s.pitch, s.roll);
      out_valid = true;
      return out;
    }
    CPose3D p(UNINITIALIZED_POSE);
    interpolate(t, p, out_valid);
    out = out_valid ? p.asTPose() : TPose3D();
    return out;
  }
  /** Gaps longer than `time` make a query invalid (MRPT asserts time > 0). */
  void setMaxTimeInterpolation(const Clock::duration& time) {
    if (!(time.count() > 0)) throw std::logic_error("setMaxTimeInterpolation: time must be positive");
    m_max = time;
  }
  /** The max gap (negative: no limit, the default). */
  Clock::duration getMaxTimeInterpolation() const { return m_max; }
  /** The method (default `imLinearSlerp`, as MRPT). */
  void setInterpolationMethod(TInterpolatorMethod method) { m_method = method; }
  /** The method. */
  TInterpolatorMethod getInterpolationMethod() const { return m_method; }
  /** The number of stored poses. */
  std::size_t size() const { return m_path.size(); }
  /** Whether no pose is stored. */
  bool empty() const { return m_path.empty(); }
  /** The stored path, sorted by time (the C array `rigid_pose3d_interpolate_n` takes). */
  const std::vector<rigid_stamped_pose>& path() const { return m_path; }

 private:
  static double seconds(const Clock::time_point& t) {
    return std::chrono::duration_cast<std::chrono::duration<double>>(t.time_since_epoch()).count();
  }
  double max_seconds() const { return std::chrono::duration_cast<std::chrono::duration<double>>(m_max).count(); }
  std::vector<int64_t> m_ticks;
  std::vector<rigid_stamped_pose> m_path;
  TInterpolatorMethod m_method = imLinearSlerp;
  Clock::duration m_max = std::chrono::seconds(-1);
};

template <std::size_t DOF>
class SO_average;
template <std::size_t DOF>
class SE_average;

/** MRPT `SO_average<3>`: the weighted average of rotations (the rotation
 * nearest Σw·R) over `rigid_pose3d_average`. */
template <>
class SO_average<3> {
 public:
  SO_average() { clear(); }
  /** Forgets every rotation. */
  void clear() { m_acc = rigid_pose3d_average{}; }
  /** Adds R with weight 1 (`rigid_so3_average_append`). */
  void append(const CMatrixDouble33& M) { append(M, 1.0); }
  /** Adds R with `weight` (`rigid_so3_average_append`). */
  void append(const CMatrixDouble33& M, double weight) { check(rigid_so3_average_append(&m_acc, M.data(), weight)); }
  /** The average (`rigid_so3_average_get`). Undetermined (Σw·R of rank < 2):
   * the identity, or `status_error` with `enable_exception_on_undeterminate`. */
  CMatrixDouble33 get_average() const {
    CMatrixDouble33 r;
    rigid_status s = rigid_so3_average_get(&m_acc, r.data());
    if (s == RIGID_STATUS_SINGULAR && !enable_exception_on_undeterminate) {
      r.setIdentity();
      return r;
    }
    check(s);
    return r;
  }
  /** Throw, rather than return the identity, when the average is undetermined. */
  bool enable_exception_on_undeterminate = false;

 private:
  rigid_pose3d_average m_acc;
};

/** MRPT `SE_average<3>`: the weighted average of poses (mean translation,
 * `SO_average<3>` rotation) over `rigid_pose3d_average`. */
template <>
class SE_average<3> {
 public:
  SE_average() { clear(); }
  /** Forgets every pose. */
  void clear() { m_acc = rigid_pose3d_average{}; }
  /** Adds `p` with weight 1 (`rigid_pose3d_average_append`). */
  void append(const CPose3D& p) { append(p, 1.0); }
  /** Adds `p` with `weight` (`rigid_pose3d_average_append`). */
  void append(const CPose3D& p, double weight) { check(rigid_pose3d_average_append(&m_acc, &p.c(), weight)); }
  /** Adds `p` with `weight`. */
  void append(const TPose3D& p, double weight) { append(CPose3D(p), weight); }
  /** The average (`rigid_pose3d_average_get`); undetermined: as `SO_average<3>`. */
  void get_average(CPose3D& out_mean) const {
    rigid_pose3d r;
    rigid_status s = rigid_pose3d_average_get(&m_acc, &r);
    if (s == RIGID_STATUS_SINGULAR && !enable_exception_on_undeterminate) {
      out_mean = CPose3D(m_acc.sum_t[0] / m_acc.count, m_acc.sum_t[1] / m_acc.count, m_acc.sum_t[2] / m_acc.count);
      return;
    }
    check(s);
    out_mean = CPose3D::from_c(r);
  }
  /** Throw, rather than return the identity rotation, when undetermined. */
  bool enable_exception_on_undeterminate = false;

 private:
  rigid_pose3d_average m_acc;
};

class CPose3DQuatPDFGaussian;

/** A Gaussian 3D pose (MRPT `CPose3DPDFGaussian`): `mean` and the 6x6 `cov` over
 * `x y z yaw pitch roll`; first-order propagation over the C functions. */
class CPose3DPDFGaussian {
 public:
  /** The mean. */
  CPose3D mean;
  /** The covariance. */
  math::CMatrixDouble66 cov;

  /** Identity mean, zero covariance. */
  CPose3DPDFGaussian() = default;
  /** `init_Mean`, zero covariance. */
  explicit CPose3DPDFGaussian(const CPose3D& init_Mean) : mean(init_Mean) {}
  /** `init_Mean` and `init_Cov`. */
  CPose3DPDFGaussian(const CPose3D& init_Mean, const math::CMatrixDouble66& init_Cov) : mean(init_Mean), cov(init_Cov) {}
  /** From a quaternion-pose Gaussian, linearized (MRPT's default). */
  explicit CPose3DPDFGaussian(const CPose3DQuatPDFGaussian& o) { copyFrom(o); }
  /** From a quaternion-pose Gaussian, linearized (`rigid_pose3d_pdf_gaussian_from_pose3d_quat_pdf_gaussian`). */
  void copyFrom(const CPose3DQuatPDFGaussian& o);
  /** The mean. */
  void getMean(CPose3D& p) const { p = mean; }
  /** The mean. */
  CPose3D getMeanVal() const { return mean; }
  /** `this = this ⊕ Ap` for a fixed pose (`rigid_pose3d_pdf_gaussian_compose_pose`). */
  void operator+=(const CPose3D& Ap) { check(rigid_pose3d_pdf_gaussian_compose_pose(cp(), &Ap.c(), cp())); }
  /** `this = this ⊕ Ap`, independent (`rigid_pose3d_pdf_gaussian_compose`). */
  void operator+=(const CPose3DPDFGaussian& Ap) { check(rigid_pose3d_pdf_gaussian_compose(cp(), Ap.cp(), cp())); }
  /** `this = this ⊖ Ap`, independent (`rigid_pose3d_pdf_gaussian_inverse_compose`). */
  void operator-=(const CPose3DPDFGaussian& Ap) {
    check(rigid_pose3d_pdf_gaussian_inverse_compose(cp(), Ap.cp(), cp()));
  }
  /** `o = this⁻¹` (`rigid_pose3d_pdf_gaussian_inverse`). */
  void inverse(CPose3DPDFGaussian& o) const { check(rigid_pose3d_pdf_gaussian_inverse(cp(), o.cp())); }
  /** `this⁻¹`. */
  CPose3DPDFGaussian operator-() const {
    CPose3DPDFGaussian o(UNINITIALIZED_POSE);
    inverse(o);
    return o;
  }
  /** `this = base ⊕ this` (`rigid_pose3d_pdf_gaussian_change_coordinates_reference`). */
  void changeCoordinatesReference(const CPose3D& base) {
    check(rigid_pose3d_pdf_gaussian_change_coordinates_reference(cp(), &base.c(), cp()));
  }
  /** Mahalanobis distance of the means under the summed covariance (`rigid_pose3d_pdf_gaussian_mahalanobis_distance_to`). */
  double mahalanobisDistanceTo(const CPose3DPDFGaussian& theOther) const {
    double d;
    check(rigid_pose3d_pdf_gaussian_mahalanobis_distance_to(cp(), theOther.cp(), &d));
    return d;
  }
  /** The mean. */
  const CPose3D& getPoseMean() const { return mean; }
  /** (covariance, mean). */
  std::tuple<math::CMatrixDouble66, CPose3D> getCovarianceAndMean() const { return {cov, mean}; }
  /** The covariance and the mean. */
  void getCovarianceAndMean(math::CMatrixDouble66& c, CPose3D& m) const { c = cov, m = mean; }
  /** The 3x3 covariance of (x, y, yaw) (MRPT `getCovSubmatrix2D`). */
  void getCovSubmatrix2D(math::CMatrixFixed<double, 3, 3>& out_cov) const {
    const int k[3] = {0, 1, 3};
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) out_cov(i, j) = cov(k[i], k[j]);
  }
  /** The covariance. */
  void getCovariance(math::CMatrixDouble66& c) const { c = cov; }
  /** The information matrix, `cov⁻¹` (`rigid_pose3d_pdf_gaussian_inf_from_pose3d_pdf_gaussian`). */
  void getInformationMatrix(math::CMatrixDouble66& inf) const {
    rigid_pose3d_pdf_gaussian_inf g;
    check(rigid_pose3d_pdf_gaussian_inf_from_pose3d_pdf_gaussian(cp(), &g));
    std::copy(g.cov_inv, g.cov_inv + 36, inf.data());
  }
  /** 6. */
  static constexpr std::size_t state_length = 6;
  /** A 3D PDF: true. */
  static constexpr bool is_3D() { return true; }
  /** A PDF: true. */
  static constexpr bool is_PDF() { return true; }
  /** ∂(x ⊕ u)/∂x and ∂(x ⊕ u)/∂u (`rigid_pose3d_pdf_jacobians_pose_composition`). */
  static void jacobiansPoseComposition(const CPose3D& x, const CPose3D& u, math::CMatrixDouble66& df_dx,
                                       math::CMatrixDouble66& df_du) {
    check(rigid_pose3d_pdf_jacobians_pose_composition(&x.c(), &u.c(), df_dx.data(), df_du.data()));
  }
  /** A covariance form: false. */
  static constexpr bool isInfType() { return false; }
  /** The density at `x` (`rigid_pose3d_pdf_gaussian_evaluate_pdf`; a stub in MRPT). */
  double evaluatePDF(const CPose3D& x) const { return density(x, 0); }
  /** `exp(−½ dᵀC⁻¹d)` at `x` (`rigid_pose3d_pdf_gaussian_evaluate_pdf`, normalized). */
  double evaluateNormalizedPDF(const CPose3D& x) const { return density(x, 1); }
  /** `½(6 + 6 ln 2π + ln det C)` (`rigid_pose3d_pdf_gaussian_get_covariance_entropy`). */
  double getCovarianceEntropy() const {
    double e;
    check(rigid_pose3d_pdf_gaussian_get_covariance_entropy(cp(), &e));
    return e;
  }
  /** A sample with draws from `rigid::random_engine()` (`rigid_pose3d_pdf_gaussian_draw_single_sample`). */
  void drawSingleSample(CPose3D& outPart) const {
    const auto z = normal_draws<6>();
    check(rigid_pose3d_pdf_gaussian_draw_single_sample(cp(), z.data(), outPart.cp()));
  }
  /** `N` samples as `[x y z yaw pitch roll]` (`rigid_pose3d_pdf_gaussian_draw_many_samples`). */
  void drawManySamples(std::size_t N, std::vector<math::CVectorDouble>& outSamples) const {
    std::vector<double> z(6 * N);
    std::normal_distribution<double> d(0.0, 1.0);
    for (double& v : z) v = d(random_engine());
    std::vector<rigid_pose3d> p(N);
    check(rigid_pose3d_pdf_gaussian_draw_many_samples(cp(), z.data(), N, p.data()));
    outSamples.assign(N, math::CVectorDouble(6));
    for (std::size_t k = 0; k < N; k++) check(rigid_pose3d_as_vector(&p[k], outSamples[k].data()));
  }
  /** Uninitialized (MRPT's `UNINITIALIZED_POSE`): assign before use. */
  explicit CPose3DPDFGaussian(TConstructorFlags_Poses) : mean(UNINITIALIZED_POSE), cov(math::UNINITIALIZED_MATRIX) {}
  /** The C record in place: this class has its layout (asserted below). */
  const rigid_pose3d_pdf_gaussian* cp() const { return reinterpret_cast<const rigid_pose3d_pdf_gaussian*>(this); }
  /** The C record in place, writable (rigid's functions write it only on success). */
  rigid_pose3d_pdf_gaussian* cp() { return reinterpret_cast<rigid_pose3d_pdf_gaussian*>(this); }
  /** The C record. */
  rigid_pose3d_pdf_gaussian c() const {
    rigid_pose3d_pdf_gaussian g;
    g.mean = mean.c();
    for (int i = 0; i < 36; i++) g.cov[i] = cov.data()[i];
    return g;
  }

 private:
  double density(const CPose3D& x, int32_t normalized) const {
    double v;
    check(rigid_pose3d_pdf_gaussian_evaluate_pdf(cp(), &x.c(), normalized, &v));
    return v;
  }
  friend class CPose3DQuatPDFGaussian;
};

/** `x ⊕ u`, independent. */
inline CPose3DPDFGaussian operator+(const CPose3DPDFGaussian& x, const CPose3DPDFGaussian& u) {
  CPose3DPDFGaussian r(UNINITIALIZED_POSE);
  check(rigid_pose3d_pdf_gaussian_compose(x.cp(), u.cp(), r.cp()));
  return r;
}
/** `x ⊖ u`, independent. */
inline CPose3DPDFGaussian operator-(const CPose3DPDFGaussian& x, const CPose3DPDFGaussian& u) {
  CPose3DPDFGaussian r(UNINITIALIZED_POSE);
  check(rigid_pose3d_pdf_gaussian_inverse_compose(x.cp(), u.cp(), r.cp()));
  return r;
}

/** A Gaussian quaternion pose (MRPT `CPose3DQuatPDFGaussian`): `mean` and the 7x7
 * `cov` over `x y z qr qx qy qz`. */
class CPose3DQuatPDFGaussian {
 public:
  /** The mean. */
  CPose3DQuat mean;
  /** The covariance. */
  math::CMatrixFixed<double, 7, 7> cov;

  /** Identity mean, zero covariance. */
  CPose3DQuatPDFGaussian() = default;
  /** `init_Mean`, zero covariance. */
  explicit CPose3DQuatPDFGaussian(const CPose3DQuat& init_Mean) : mean(init_Mean) {}
  /** `init_Mean` and `init_Cov`. */
  CPose3DQuatPDFGaussian(const CPose3DQuat& init_Mean, const math::CMatrixFixed<double, 7, 7>& init_Cov)
      : mean(init_Mean), cov(init_Cov) {}
  /** From a YPR-pose Gaussian, linearized (MRPT's default). */
  explicit CPose3DQuatPDFGaussian(const CPose3DPDFGaussian& o) { copyFrom(o); }
  /** From a YPR-pose Gaussian, linearized (`rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian`). */
  void copyFrom(const CPose3DPDFGaussian& o) {
    check(rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian(o.cp(), RIGID_CONVERSION_LINEAR, nullptr, cp()));
  }
  /** The mean. */
  void getMean(CPose3DQuat& p) const { p = mean; }
  /** The mean. */
  CPose3DQuat getMeanVal() const { return mean; }
  /** `this = this ⊕ Ap` for a fixed pose (`rigid_pose3d_quat_pdf_gaussian_compose_pose`). */
  void operator+=(const CPose3DQuat& Ap) { check(rigid_pose3d_quat_pdf_gaussian_compose_pose(cp(), Ap.cp(), cp())); }
  /** `this = this ⊕ Ap`, independent (`rigid_pose3d_quat_pdf_gaussian_compose`). */
  void operator+=(const CPose3DQuatPDFGaussian& Ap) {
    check(rigid_pose3d_quat_pdf_gaussian_compose(cp(), Ap.cp(), cp()));
  }
  /** `this = this ⊖ Ap`, independent (`rigid_pose3d_quat_pdf_gaussian_inverse_compose`). */
  void operator-=(const CPose3DQuatPDFGaussian& Ap) {
    check(rigid_pose3d_quat_pdf_gaussian_inverse_compose(cp(), Ap.cp(), cp()));
  }
  /** `o = this⁻¹` (`rigid_pose3d_quat_pdf_gaussian_inverse`). */
  void inverse(CPose3DQuatPDFGaussian& o) const { check(rigid_pose3d_quat_pdf_gaussian_inverse(cp(), o.cp())); }
  /** `this⁻¹`. */
  CPose3DQuatPDFGaussian operator-() const {
    CPose3DQuatPDFGaussian o;
    inverse(o);
    return o;
  }
  /** The 7x7 Jacobian of the inverse at the mean (`rigid_pose3d_quat_pdf_inverse_jacobian`). */
  math::CMatrixFixed<double, 7, 7> inverseJacobian() const {
    math::CMatrixFixed<double, 7, 7> j(math::UNINITIALIZED_MATRIX);
    check(rigid_pose3d_quat_pdf_inverse_jacobian(mean.cp(), j.data()));
    return j;
  }
  /** `this = base ⊕ this` (`rigid_pose3d_quat_pdf_gaussian_change_coordinates_reference`). */
  void changeCoordinatesReference(const CPose3DQuat& base) {
    check(rigid_pose3d_quat_pdf_gaussian_change_coordinates_reference(cp(), base.cp(), cp()));
  }
  /** `this = base ⊕ this`, base a YPR pose. */
  void changeCoordinatesReference(const CPose3D& base) { changeCoordinatesReference(CPose3DQuat(base)); }
  /** The mean. */
  const CPose3DQuat& getPoseMean() const { return mean; }
  /** (covariance, mean). */
  std::tuple<math::CMatrixFixed<double, 7, 7>, CPose3DQuat> getCovarianceAndMean() const { return {cov, mean}; }
  /** The covariance and the mean. */
  void getCovarianceAndMean(math::CMatrixFixed<double, 7, 7>& c, CPose3DQuat& m) const { c = cov, m = mean; }
  /** The covariance. */
  void getCovariance(math::CMatrixFixed<double, 7, 7>& c) const { c = cov; }
  /** The information matrix, `cov⁺` (`rigid_pose3d_quat_pdf_gaussian_inf_from_pose3d_quat_pdf_gaussian`). */
  void getInformationMatrix(math::CMatrixFixed<double, 7, 7>& inf) const {
    rigid_pose3d_quat_pdf_gaussian_inf g;
    check(rigid_pose3d_quat_pdf_gaussian_inf_from_pose3d_quat_pdf_gaussian(cp(), &g));
    std::copy(g.cov_inv, g.cov_inv + 49, inf.data());
  }
  /** 7. */
  static constexpr std::size_t state_length = 7;
  /** ∂(x ⊕ u)/∂x, ∂(x ⊕ u)/∂u and optionally x ⊕ u (`rigid_pose3d_quat_pdf_jacobians_pose_composition`). */
  static void jacobiansPoseComposition(const CPose3DQuat& x, const CPose3DQuat& u,
                                       math::CMatrixFixed<double, 7, 7>& df_dx, math::CMatrixFixed<double, 7, 7>& df_du,
                                       CPose3DQuat* out_x_oplus_u = nullptr) {
    check(rigid_pose3d_quat_pdf_jacobians_pose_composition(x.cp(), u.cp(), df_dx.data(), df_du.data(),
                                                           out_x_oplus_u ? out_x_oplus_u->cp() : nullptr));
  }
  /** A covariance form: false. */
  static constexpr bool isInfType() { return false; }
  /** Mahalanobis distance (`rigid_pose3d_quat_pdf_gaussian_mahalanobis_distance_to`). */
  double mahalanobisDistanceTo(const CPose3DQuatPDFGaussian& theOther) const {
    double d;
    check(rigid_pose3d_quat_pdf_gaussian_mahalanobis_distance_to(cp(), theOther.cp(), &d));
    return d;
  }
  /** `out = this⁻¹ ⊕ pose_to`, correlated through `pose_to = this ⊕ out`
   * (`rigid_pose3d_quat_pdf_gaussian_inverse_composition_cross_correlation`). */
  void inverseCompositionCrossCorrelation(const CPose3DQuatPDFGaussian& pose_to, CPose3DQuatPDFGaussian& out) const {
    check(rigid_pose3d_quat_pdf_gaussian_inverse_composition_cross_correlation(cp(), pose_to.cp(), out.cp()));
  }
  /** The density at `x` over the raw 7-vector (`rigid_pose3d_quat_pdf_gaussian_evaluate_pdf`). */
  double evaluatePDF(const CPose3DQuat& x) const { return density(x, 0); }
  /** `exp(−½ dᵀC⁻¹d)` at `x` (`rigid_pose3d_quat_pdf_gaussian_evaluate_pdf`, normalized). */
  double evaluateNormalizedPDF(const CPose3DQuat& x) const { return density(x, 1); }
  /** `½(7 + 7 ln 2π + ln det C)` (`rigid_pose3d_quat_pdf_gaussian_get_covariance_entropy`). */
  double getCovarianceEntropy() const {
    double e;
    check(rigid_pose3d_quat_pdf_gaussian_get_covariance_entropy(cp(), &e));
    return e;
  }
  /** A sample with draws from `rigid::random_engine()` (`rigid_pose3d_quat_pdf_gaussian_draw_single_sample`). */
  void drawSingleSample(CPose3DQuat& outPart) const {
    const auto z = normal_draws<7>();
    check(rigid_pose3d_quat_pdf_gaussian_draw_single_sample(cp(), z.data(), outPart.cp()));
  }
  /** `N` samples as 7-vectors (`rigid_pose3d_quat_pdf_gaussian_draw_many_samples`). */
  void drawManySamples(std::size_t N, std::vector<math::CVectorDouble>& outSamples) const {
    std::vector<double> z(7 * N);
    std::normal_distribution<double> d(0.0, 1.0);
    for (double& v : z) v = d(random_engine());
    std::vector<rigid_pose3d_quat> p(N);
    check(rigid_pose3d_quat_pdf_gaussian_draw_many_samples(cp(), z.data(), N, p.data()));
    outSamples.assign(N, math::CVectorDouble(7));
    for (std::size_t k = 0; k < N; k++) std::copy(&p[k].x, &p[k].x + 7, outSamples[k].begin());
  }
  /** The C record in place: this class has its layout (asserted below). */
  const rigid_pose3d_quat_pdf_gaussian* cp() const {
    return reinterpret_cast<const rigid_pose3d_quat_pdf_gaussian*>(this);
  }
  /** The C record in place, writable (rigid's functions write it only on success). */
  rigid_pose3d_quat_pdf_gaussian* cp() { return reinterpret_cast<rigid_pose3d_quat_pdf_gaussian*>(this); }
  /** The C record. */
  rigid_pose3d_quat_pdf_gaussian c() const {
    rigid_pose3d_quat_pdf_gaussian g;
    g.mean = mean.c();
    for (int i = 0; i < 49; i++) g.cov[i] = cov.data()[i];
    return g;
  }

 private:
  double density(const CPose3DQuat& x, int32_t normalized) const {
    double v;
    check(rigid_pose3d_quat_pdf_gaussian_evaluate_pdf(cp(), x.cp(), normalized, &v));
    return v;
  }
  friend class CPose3DPDFGaussian;
};

/** `x ⊕ u`, independent. */
inline CPose3DQuatPDFGaussian operator+(const CPose3DQuatPDFGaussian& x, const CPose3DQuatPDFGaussian& u) {
  CPose3DQuatPDFGaussian r;
  check(rigid_pose3d_quat_pdf_gaussian_compose(x.cp(), u.cp(), r.cp()));
  return r;
}
/** `x ⊖ u`, independent. */
inline CPose3DQuatPDFGaussian operator-(const CPose3DQuatPDFGaussian& x, const CPose3DQuatPDFGaussian& u) {
  CPose3DQuatPDFGaussian r;
  check(rigid_pose3d_quat_pdf_gaussian_inverse_compose(x.cp(), u.cp(), r.cp()));
  return r;
}

inline void CPose3DPDFGaussian::copyFrom(const CPose3DQuatPDFGaussian& o) {
  check(rigid_pose3d_pdf_gaussian_from_pose3d_quat_pdf_gaussian(o.cp(), RIGID_CONVERSION_LINEAR, nullptr, cp()));
}

/** MRPT `CPose3DPDFGaussianInf`: a Gaussian pose in information form over
 * `rigid_pose3d_pdf_gaussian_inf` (same layout). */
class CPose3DPDFGaussianInf {
 public:
  /** The mean. */
  CPose3D mean;
  /** The information matrix (inverse covariance). */
  math::CMatrixDouble66 cov_inv;

  /** Identity mean, zero information. */
  CPose3DPDFGaussianInf() = default;
  /** `init_Mean`, zero information. */
  explicit CPose3DPDFGaussianInf(const CPose3D& init_Mean) : mean(init_Mean) {}
  /** `init_Mean` and `init_CovInv`. */
  CPose3DPDFGaussianInf(const CPose3D& init_Mean, const math::CMatrixDouble66& init_CovInv)
      : mean(init_Mean), cov_inv(init_CovInv) {}
  /** The mean. */
  void getMean(CPose3D& p) const { p = mean; }
  /** The mean. */
  const CPose3D& getPoseMean() const { return mean; }
  /** (covariance, mean) (`rigid_pose3d_pdf_gaussian_inf_to_pose3d_pdf_gaussian`). */
  std::tuple<math::CMatrixDouble66, CPose3D> getCovarianceAndMean() const {
    const CPose3DPDFGaussian g = covariance_form();
    return {g.cov, g.mean};
  }
  /** The covariance and the mean. */
  void getCovarianceAndMean(math::CMatrixDouble66& c, CPose3D& m) const { std::tie(c, m) = getCovarianceAndMean(); }
  /** The information matrix. */
  void getInformationMatrix(math::CMatrixDouble66& inf) const { inf = cov_inv; }
  /** From a covariance form (`rigid_pose3d_pdf_gaussian_inf_from_pose3d_pdf_gaussian`). */
  void copyFrom(const CPose3DPDFGaussian& o) { check(rigid_pose3d_pdf_gaussian_inf_from_pose3d_pdf_gaussian(o.cp(), cp())); }
  /** From a quaternion-pose Gaussian, through the 6D covariance form. */
  void copyFrom(const CPose3DQuatPDFGaussian& o) { copyFrom(CPose3DPDFGaussian(o)); }
  /** `this = this ⊕ Ap`, Ap fixed (`rigid_pose3d_pdf_gaussian_inf_compose_pose`). */
  void operator+=(const CPose3D& Ap) { check(rigid_pose3d_pdf_gaussian_inf_compose_pose(cp(), &Ap.c(), cp())); }
  /** `this = this ⊕ Ap`, independent (`rigid_pose3d_pdf_gaussian_inf_compose`). */
  void operator+=(const CPose3DPDFGaussianInf& Ap) { check(rigid_pose3d_pdf_gaussian_inf_compose(cp(), Ap.cp(), cp())); }
  /** `this = this ⊖ Ap`, independent (`rigid_pose3d_pdf_gaussian_inf_inverse_compose`). */
  void operator-=(const CPose3DPDFGaussianInf& Ap) {
    check(rigid_pose3d_pdf_gaussian_inf_inverse_compose(cp(), Ap.cp(), cp()));
  }
  /** `o = this⁻¹` (`rigid_pose3d_pdf_gaussian_inf_inverse`). */
  void inverse(CPose3DPDFGaussianInf& o) const { check(rigid_pose3d_pdf_gaussian_inf_inverse(cp(), o.cp())); }
  /** `this = base ⊕ this` (`rigid_pose3d_pdf_gaussian_inf_change_coordinates_reference`). */
  void changeCoordinatesReference(const CPose3D& base) {
    check(rigid_pose3d_pdf_gaussian_inf_change_coordinates_reference(cp(), &base.c(), cp()));
  }
  /** The covariance, through the covariance form. */
  void getCovariance(math::CMatrixDouble66& c) const { c = covariance_form().cov; }
  /** The entropy, through the covariance form. */
  double getCovarianceEntropy() const { return covariance_form().getCovarianceEntropy(); }
  /** The mean. */
  CPose3D getMeanVal() const { return mean; }
  /** 6. */
  static constexpr std::size_t state_length = 6;
  /** A 3D PDF: true. */
  static constexpr bool is_3D() { return true; }
  /** A PDF: true. */
  static constexpr bool is_PDF() { return true; }
  /** As `CPose3DPDFGaussian::jacobiansPoseComposition`. */
  static void jacobiansPoseComposition(const CPose3D& x, const CPose3D& u, math::CMatrixDouble66& df_dx,
                                       math::CMatrixDouble66& df_du) {
    CPose3DPDFGaussian::jacobiansPoseComposition(x, u, df_dx, df_du);
  }
  /** An information form: true. */
  static constexpr bool isInfType() { return true; }
  /** The 3x3 information of (x, y, yaw) (MRPT `getInvCovSubmatrix2D`). */
  void getInvCovSubmatrix2D(math::CMatrixFixed<double, 3, 3>& out_cov) const {
    const int k[3] = {0, 1, 3};
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) out_cov(i, j) = cov_inv(k[i], k[j]);
  }
  /** A sample, through the covariance form. */
  void drawSingleSample(CPose3D& outPart) const { covariance_form().drawSingleSample(outPart); }
  /** `N` samples, through the covariance form. */
  void drawManySamples(std::size_t N, std::vector<math::CVectorDouble>& outSamples) const {
    covariance_form().drawManySamples(N, outSamples);
  }
  /** `this⁻¹`. */
  CPose3DPDFGaussianInf operator-() const {
    CPose3DPDFGaussianInf o;
    inverse(o);
    return o;
  }
  /** The density at `x`, through the covariance form. */
  double evaluatePDF(const CPose3D& x) const { return covariance_form().evaluatePDF(x); }
  /** `exp(−½ dᵀΛd)` at `x`, through the covariance form. */
  double evaluateNormalizedPDF(const CPose3D& x) const { return covariance_form().evaluateNormalizedPDF(x); }
  /** Mahalanobis distance, through the covariance forms. */
  double mahalanobisDistanceTo(const CPose3DPDFGaussianInf& o) const {
    return covariance_form().mahalanobisDistanceTo(o.covariance_form());
  }
  /** The C record in place. */
  const rigid_pose3d_pdf_gaussian_inf* cp() const { return reinterpret_cast<const rigid_pose3d_pdf_gaussian_inf*>(this); }
  /** The C record in place, writable. */
  rigid_pose3d_pdf_gaussian_inf* cp() { return reinterpret_cast<rigid_pose3d_pdf_gaussian_inf*>(this); }

 private:
  CPose3DPDFGaussian covariance_form() const {
    CPose3DPDFGaussian g;
    check(rigid_pose3d_pdf_gaussian_inf_to_pose3d_pdf_gaussian(cp(), g.cp()));
    return g;
  }
};

/** MRPT `CPose3DQuatPDFGaussianInf`: a Gaussian quaternion pose in
 * information form over `rigid_pose3d_quat_pdf_gaussian_inf`. rigid's
 * conversions use the pseudo-inverse (a converted 7x7 has rank 6). */
class CPose3DQuatPDFGaussianInf {
 public:
  /** The mean. */
  CPose3DQuat mean;
  /** The information matrix. */
  math::CMatrixFixed<double, 7, 7> cov_inv;

  /** Identity mean, zero information. */
  CPose3DQuatPDFGaussianInf() = default;
  /** `init_Mean` and `init_CovInv`. */
  CPose3DQuatPDFGaussianInf(const CPose3DQuat& init_Mean, const math::CMatrixFixed<double, 7, 7>& init_CovInv)
      : mean(init_Mean), cov_inv(init_CovInv) {}
  /** The mean. */
  void getMean(CPose3DQuat& p) const { p = mean; }
  /** (covariance, mean) (`rigid_pose3d_quat_pdf_gaussian_inf_to_pose3d_quat_pdf_gaussian`). */
  std::tuple<math::CMatrixFixed<double, 7, 7>, CPose3DQuat> getCovarianceAndMean() const {
    const CPose3DQuatPDFGaussian g = covariance_form();
    return {g.cov, g.mean};
  }
  /** The covariance and the mean. */
  void getCovarianceAndMean(math::CMatrixFixed<double, 7, 7>& c, CPose3DQuat& m) const {
    std::tie(c, m) = getCovarianceAndMean();
  }
  /** The information matrix. */
  void getInformationMatrix(math::CMatrixFixed<double, 7, 7>& inf) const { inf = cov_inv; }
  /** From a covariance form (`rigid_pose3d_quat_pdf_gaussian_inf_from_pose3d_quat_pdf_gaussian`). */
  void copyFrom(const CPose3DQuatPDFGaussian& o) {
    check(rigid_pose3d_quat_pdf_gaussian_inf_from_pose3d_quat_pdf_gaussian(o.cp(), cp()));
  }
  /** `this = this ⊕ Ap`, Ap fixed (`rigid_pose3d_quat_pdf_gaussian_inf_compose_pose`). */
  void operator+=(const CPose3DQuat& Ap) { check(rigid_pose3d_quat_pdf_gaussian_inf_compose_pose(cp(), Ap.cp(), cp())); }
  /** `this = this ⊕ Ap`, independent (`rigid_pose3d_quat_pdf_gaussian_inf_compose`). */
  void operator+=(const CPose3DQuatPDFGaussianInf& Ap) {
    check(rigid_pose3d_quat_pdf_gaussian_inf_compose(cp(), Ap.cp(), cp()));
  }
  /** `this = this ⊖ Ap`, independent (`rigid_pose3d_quat_pdf_gaussian_inf_inverse_compose`). */
  void operator-=(const CPose3DQuatPDFGaussianInf& Ap) {
    check(rigid_pose3d_quat_pdf_gaussian_inf_inverse_compose(cp(), Ap.cp(), cp()));
  }
  /** `o = this⁻¹` (`rigid_pose3d_quat_pdf_gaussian_inf_inverse`). */
  void inverse(CPose3DQuatPDFGaussianInf& o) const { check(rigid_pose3d_quat_pdf_gaussian_inf_inverse(cp(), o.cp())); }
  /** `this = base ⊕ this` (`rigid_pose3d_quat_pdf_gaussian_inf_change_coordinates_reference`). */
  void changeCoordinatesReference(const CPose3DQuat& base) {
    check(rigid_pose3d_quat_pdf_gaussian_inf_change_coordinates_reference(cp(), base.cp(), cp()));
  }
  /** The mean. */
  const CPose3DQuat& getPoseMean() const { return mean; }
  /** The covariance, through the covariance form. */
  void getCovariance(math::CMatrixFixed<double, 7, 7>& c) const { c = covariance_form().cov; }
  /** The entropy, through the covariance form. */
  double getCovarianceEntropy() const { return covariance_form().getCovarianceEntropy(); }
  /** The mean. */
  CPose3DQuat getMeanVal() const { return mean; }
  /** 7. */
  static constexpr std::size_t state_length = 7;
  /** As `CPose3DQuatPDFGaussian::jacobiansPoseComposition`. */
  static void jacobiansPoseComposition(const CPose3DQuat& x, const CPose3DQuat& u,
                                       math::CMatrixFixed<double, 7, 7>& df_dx, math::CMatrixFixed<double, 7, 7>& df_du,
                                       CPose3DQuat* out_x_oplus_u = nullptr) {
    CPose3DQuatPDFGaussian::jacobiansPoseComposition(x, u, df_dx, df_du, out_x_oplus_u);
  }
  /** An information form: true. */
  static constexpr bool isInfType() { return true; }
  /** A sample, through the covariance form. */
  void drawSingleSample(CPose3DQuat& outPart) const { covariance_form().drawSingleSample(outPart); }
  /** `N` samples, through the covariance form. */
  void drawManySamples(std::size_t N, std::vector<math::CVectorDouble>& outSamples) const {
    covariance_form().drawManySamples(N, outSamples);
  }
  /** `this⁻¹`. */
  CPose3DQuatPDFGaussianInf operator-() const {
    CPose3DQuatPDFGaussianInf o;
    inverse(o);
    return o;
  }
  /** The density at `x`, through the covariance form. */
  double evaluatePDF(const CPose3DQuat& x) const { return covariance_form().evaluatePDF(x); }
  /** `exp(−½ dᵀΛd)` at `x`, through the covariance form. */
  double evaluateNormalizedPDF(const CPose3DQuat& x) const { return covariance_form().evaluateNormalizedPDF(x); }
  /** The C record in place. */
  const rigid_pose3d_quat_pdf_gaussian_inf* cp() const {
    return reinterpret_cast<const rigid_pose3d_quat_pdf_gaussian_inf*>(this);
  }
  /** The C record in place, writable. */
  rigid_pose3d_quat_pdf_gaussian_inf* cp() { return reinterpret_cast<rigid_pose3d_quat_pdf_gaussian_inf*>(this); }

 private:
  CPose3DQuatPDFGaussian covariance_form() const {
    CPose3DQuatPDFGaussian g;
    check(rigid_pose3d_quat_pdf_gaussian_inf_to_pose3d_quat_pdf_gaussian(cp(), g.cp()));
    return g;
  }
};

// The classes handed to the C functions in place have the C records' layout.
static_assert(std::is_standard_layout<CPose3DQuat>::value && sizeof(CPose3DQuat) == sizeof(rigid_pose3d_quat),
              "CPose3DQuat is laid out as rigid_pose3d_quat");
static_assert(std::is_standard_layout<CPose3DPDFGaussian>::value &&
                  sizeof(CPose3DPDFGaussian) == sizeof(rigid_pose3d_pdf_gaussian) &&
                  offsetof(CPose3DPDFGaussian, cov) == offsetof(rigid_pose3d_pdf_gaussian, cov),
              "CPose3DPDFGaussian is laid out as rigid_pose3d_pdf_gaussian");
static_assert(std::is_standard_layout<CPose3DQuatPDFGaussian>::value &&
                  sizeof(CPose3DQuatPDFGaussian) == sizeof(rigid_pose3d_quat_pdf_gaussian) &&
                  offsetof(CPose3DQuatPDFGaussian, cov) == offsetof(rigid_pose3d_quat_pdf_gaussian, cov),
              "CPose3DQuatPDFGaussian is laid out as rigid_pose3d_quat_pdf_gaussian");
static_assert(std::is_standard_layout<CPose3DPDFGaussianInf>::value &&
                  sizeof(CPose3DPDFGaussianInf) == sizeof(rigid_pose3d_pdf_gaussian_inf) &&
                  offsetof(CPose3DPDFGaussianInf, cov_inv) == offsetof(rigid_pose3d_pdf_gaussian_inf, cov_inv),
              "CPose3DPDFGaussianInf is laid out as rigid_pose3d_pdf_gaussian_inf");
static_assert(std::is_standard_layout<CPose3DQuatPDFGaussianInf>::value &&
                  sizeof(CPose3DQuatPDFGaussianInf) == sizeof(rigid_pose3d_quat_pdf_gaussian_inf) &&
                  offsetof(CPose3DQuatPDFGaussianInf, cov_inv) == offsetof(rigid_pose3d_quat_pdf_gaussian_inf, cov_inv),
              "CPose3DQuatPDFGaussianInf is laid out as rigid_pose3d_quat_pdf_gaussian_inf");

/** MRPT's Lie groups (`mrpt::poses::Lie`). */
namespace Lie {

/** SO(N); rigid has N = 3. */
template <unsigned int N>
struct SO;
/** SE(N); rigid has N = 3. */
template <unsigned int N>
struct SE;

/** SO(3) (MRPT `Lie::SO<3>`): rotation matrices, tangent ω. */
template <>
struct SO<3> {
  /** Degrees of freedom. */
  static constexpr std::size_t DOFs = 3;
  /** A rotation matrix. */
  using type = math::CMatrixDouble33;
  /** ω. */
  using tangent_vector = math::CVectorFixedDouble<3>;
  /** 9x3, rows vec(R) column-major. */
  using tang2mat_jacob = math::CMatrixFixed<double, 9, 3>;
  /** 3x9, columns vec(R) column-major. */
  using mat2tang_jacob = math::CMatrixFixed<double, 3, 9>;

  /** e^[x]× (`rigid_so3_exp`). */
  static type exp(const tangent_vector& x) {
    type r(math::UNINITIALIZED_MATRIX);
    check(rigid_so3_exp(x.data(), r.data()));
    return r;
  }
  /** The rotation vector of R, ‖ω‖ in [0, π] (`rigid_so3_log`; MRPT snaps to π within 2e-7). */
  static tangent_vector log(const type& R) {
    tangent_vector w(math::UNINITIALIZED_MATRIX);
    check(rigid_so3_log(R.data(), w.data()));
    return w;
  }
  /** Rz(yaw)·Ry(pitch)·Rx(roll). */
  static type fromYPR(double yaw, double pitch, double roll) { return CPose3D(0, 0, 0, yaw, pitch, roll).getRotationMatrix(); }
  /** vee(R − Rᵀ) (`rigid_so3_vee_rmrt`). */
  static tangent_vector vee_RmRt(const type& R) {
    tangent_vector w(math::UNINITIALIZED_MATRIX);
    check(rigid_so3_vee_rmrt(R.data(), w.data()));
    return w;
  }
  /** ∂vec(e^[x]×)/∂x at x (`rigid_so3_jacob_dexpe_de`; MRPT's is the x = 0 value for every x). */
  static tang2mat_jacob jacob_dexpe_de(const tangent_vector& x) {
    tang2mat_jacob j(math::UNINITIALIZED_MATRIX);
    check(rigid_so3_jacob_dexpe_de(x.data(), j.data()));
    return j;
  }
  /** ∂log(R)/∂vec(R) (`rigid_so3_jacob_dlogv_dv`, tutorial eq. 10.11 as corrected). */
  static mat2tang_jacob jacob_dlogv_dv(const type& R) {
    mat2tang_jacob j(math::UNINITIALIZED_MATRIX);
    check(rigid_so3_jacob_dlogv_dv(R.data(), j.data()));
    return j;
  }
};

/** SE(3) (MRPT `Lie::SE<3>`): poses, tangent (t, ω); MRPT's pseudo exp/log. */
template <>
struct SE<3> {
  /** Degrees of freedom. */
  static constexpr std::size_t DOFs = 6;
  /** A pose. */
  using type = CPose3D;
  /** (t, ω). */
  using tangent_vector = math::CVectorFixedDouble<6>;
  /** 12x6, rows vec([R | t]) column-major. */
  using tang2mat_jacob = math::CMatrixFixed<double, 12, 6>;
  /** 6x12. */
  using mat2tang_jacob = math::CMatrixFixed<double, 6, 12>;
  /** 6x6. */
  using matrix_TxT = math::CMatrixDouble66;
  /** 12x12. */
  using matrix_MxM = math::CMatrixFixed<double, 12, 12>;
  /** Entries of [R | t]. */
  static constexpr std::size_t MANIFOLD_DIM = 12;
  /** vec([R | t]), column-major. */
  using manifold_vector = math::CVectorFixedDouble<12>;
  /** vec([R | t]) column-major (`rigid_pose3d_get_as_12_vector`). */
  static manifold_vector asManifoldVector(const type& pose) {
    manifold_vector v;
    pose.getAs12Vector(v);
    return v;
  }
  /** The pose of vec([R | t]) (`rigid_pose3d_from_12_vector`; rejects a non-rotation). */
  static type fromManifoldVector(const manifold_vector& v) { return type(v); }

  /** (e^[ω]×, t), translation passed through (`rigid_se3_pseudo_exp`). */
  static type exp(const tangent_vector& x);
  /** (t, log R) (`rigid_se3_pseudo_log`). */
  static tangent_vector log(const type& P);
  /** ∂vec(e^ε)/∂ε at 0 (`rigid_se3_jacob_dexpe_de`); MRPT's ignores x the same way. */
  static tang2mat_jacob jacob_dexpe_de(const tangent_vector& /*x*/) {
    tang2mat_jacob j(math::UNINITIALIZED_MATRIX);
    check(rigid_se3_jacob_dexpe_de(j.data()));
    return j;
  }
  /** ∂vec(e^ε·D)/∂ε at 0 (`rigid_se3_jacob_dexped_de`). */
  static tang2mat_jacob jacob_dexpeD_de(const CPose3D& D);
  /** ∂vec(D·e^ε)/∂ε at 0 (`rigid_se3_jacob_ddexpe_de`). */
  static tang2mat_jacob jacob_dDexpe_de(const CPose3D& D);
  /** ∂vec(A·e^ε·D)/∂ε at 0 (`rigid_se3_jacob_daexped_de`). */
  static tang2mat_jacob jacob_dAexpeD_de(const CPose3D& A, const CPose3D& D);
  /** ∂vec(A·B)/∂vec(A) (`rigid_se3_jacob_dab_da`). */
  static matrix_MxM jacob_dAB_dA(const type& A, const type& B);
  /** ∂vec(A·B)/∂vec(B) (`rigid_se3_jacob_dab_db`). */
  static matrix_MxM jacob_dAB_dB(const type& A, const type& B);
  /** ∂ pseudo-log(P)/∂vec(P) (`rigid_se3_jacob_dlogv_dv`). */
  static mat2tang_jacob jacob_dlogv_dv(const type& P);
  /** ∂ pseudo-log(Dinv·(P1·e^ε₁)⁻¹·(P2·e^ε₂))/∂ε₁, ∂ε₂ at 0 (`rigid_se3_jacob_ddinvp1invp2_de1e2`). */
  static void jacob_dDinvP1invP2_de1e2(const type& Dinv, const type& P1, const type& P2,
                                       optional_ref<matrix_TxT> df_de1 = std::nullopt,
                                       optional_ref<matrix_TxT> df_de2 = std::nullopt) {
    check(rigid_se3_jacob_ddinvp1invp2_de1e2(&Dinv.c(), &P1.c(), &P2.c(), df_de1 ? df_de1->get().data() : nullptr,
                                             df_de2 ? df_de2->get().data() : nullptr));
  }
};

inline CPose3D SE<3>::exp(const tangent_vector& x) {
  CPose3D p(UNINITIALIZED_POSE);
  check(rigid_se3_pseudo_exp(x.data(), p.cp()));
  return p;
}
inline SE<3>::tangent_vector SE<3>::log(const type& P) {
  tangent_vector v(math::UNINITIALIZED_MATRIX);
  check(rigid_se3_pseudo_log(&P.c(), v.data()));
  return v;
}
inline SE<3>::tang2mat_jacob SE<3>::jacob_dexpeD_de(const CPose3D& D) {
  tang2mat_jacob j(math::UNINITIALIZED_MATRIX);
  check(rigid_se3_jacob_dexped_de(&D.c(), j.data()));
  return j;
}
inline SE<3>::tang2mat_jacob SE<3>::jacob_dDexpe_de(const CPose3D& D) {
  tang2mat_jacob j(math::UNINITIALIZED_MATRIX);
  check(rigid_se3_jacob_ddexpe_de(&D.c(), j.data()));
  return j;
}
inline SE<3>::tang2mat_jacob SE<3>::jacob_dAexpeD_de(const CPose3D& A, const CPose3D& D) {
  tang2mat_jacob j(math::UNINITIALIZED_MATRIX);
  check(rigid_se3_jacob_daexped_de(&A.c(), &D.c(), j.data()));
  return j;
}
inline SE<3>::matrix_MxM SE<3>::jacob_dAB_dA(const type& A, const type& B) {
  matrix_MxM j(math::UNINITIALIZED_MATRIX);
  check(rigid_se3_jacob_dab_da(&A.c(), &B.c(), j.data()));
  return j;
}
inline SE<3>::matrix_MxM SE<3>::jacob_dAB_dB(const type& A, const type& B) {
  matrix_MxM j(math::UNINITIALIZED_MATRIX);
  check(rigid_se3_jacob_dab_db(&A.c(), &B.c(), j.data()));
  return j;
}
inline SE<3>::mat2tang_jacob SE<3>::jacob_dlogv_dv(const type& P) {
  mat2tang_jacob j(math::UNINITIALIZED_MATRIX);
  check(rigid_se3_jacob_dlogv_dv(&P.c(), j.data()));
  return j;
}

}  // namespace Lie
}  // namespace poses
}  // namespace rigid

#endif  // RIGID_HPP

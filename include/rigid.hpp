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

/* The C call behind an inline member's fast path: kept out of line, so that
 * the fast path needs no stack frame. */
#if defined(__GNUC__) || defined(__clang__)
#define RIGID_HPP_COLD __attribute__((noinline, cold))
#else
#define RIGID_HPP_COLD
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <iomanip>
#include <limits>
#include <optional>
#include <ostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include <Eigen/Dense>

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

/** MRPT's angle and number helpers (`mrpt/core/bits_math.h`). */
namespace detail {
template <class V, class = void>
struct has_resize1 : std::false_type {};
template <class V>
struct has_resize1<V, std::void_t<decltype(std::declval<V&>().resize(std::size_t(1)))>> : std::true_type {};
template <class V, class = void>
struct has_size : std::false_type {};
template <class V>
struct has_size<V, std::void_t<decltype(std::declval<const V&>().size())>> : std::true_type {};
template <class M, class = void>
struct has_resize2 : std::false_type {};
template <class M>
struct has_resize2<M, std::void_t<decltype(std::declval<M&>().resize(std::size_t(1), std::size_t(1)))>>
    : std::true_type {};

/** Makes an out-vector hold n entries: resized where it can be (a fixed one
 * throws unless it has n), else checked to have at least n (a C array by its
 * extent at compile time). */
template <std::size_t N, class V>
void fit_vector(V& v) {
  if constexpr (std::is_array<V>::value) {
    static_assert(std::extent<V>::value >= N, "the output array is too short");
  } else if constexpr (has_resize1<V>::value) {
    v.resize(N);
  } else if constexpr (has_size<V>::value) {
    if (std::size_t(v.size()) < N) throw std::length_error("rigid: the output vector is too short");
  }
}
/** Makes an out-matrix R x C: resized where it can be (a fixed one throws
 * unless it is R x C), else checked to be at least R x C. */
template <std::size_t R, std::size_t C, class M>
void fit_matrix(M& m) {
  if constexpr (has_resize2<M>::value) {
    m.resize(R, C);
  } else {
    if (std::size_t(m.rows()) < R || std::size_t(m.cols()) < C)
      throw std::length_error("rigid: the output matrix is too small");
  }
}
/** a² + b² + c², summed left to right as the C functions sum. */
inline double sqr3(double a, double b, double c) { return a * a + b * b + c * c; }
/** Whether √s, s = Σ d², is the C functions' norm: they take √s where it is
 * finite and above 1e-150 and rescale beyond (src/geometry/scale.rs,
 * `euclidean_norm`); s above 1.0000001e-300 (√s > 1e-150) and finite is
 * within that, and tested before the root, so that the root is the last step. */
inline bool plain_square(double s) { return s > 1.0000001e-300 && s <= std::numeric_limits<double>::max(); }
/** `f(a…, &d)`'s d, its status thrown: the C call behind an inline member. */
template <class F, class... A>
RIGID_HPP_COLD double scalar_call(F f, A... a) {
  double d;
  check(f(a..., &d));
  return d;
}
/** `f(a…, &e)`'s flag e, its status thrown (as `scalar_call`). */
template <class F, class... A>
RIGID_HPP_COLD bool flag_call(F f, A... a) {
  int32_t e = 0;
  check(f(a..., &e));
  return e != 0;
}
}  // namespace detail

/** Degrees to radians (MRPT `DEG2RAD`). */
constexpr double DEG2RAD(double deg) { return deg * (M_PI / 180.0); }
/** Degrees to radians (MRPT `DEG2RAD`). */
constexpr float DEG2RAD(float deg) { return deg * float(M_PI / 180.0); }
/** Degrees to radians (MRPT `DEG2RAD`). */
constexpr double DEG2RAD(int deg) { return deg * (M_PI / 180.0); }
/** Radians to degrees (MRPT `RAD2DEG`). */
constexpr double RAD2DEG(double rad) { return rad * (180.0 / M_PI); }
/** Radians to degrees (MRPT `RAD2DEG`). */
constexpr float RAD2DEG(float rad) { return rad * float(180.0 / M_PI); }
/** Radians to degrees (MRPT `RAD2DEG`). */
constexpr double RAD2DEG(int rad) { return rad * (180.0 / M_PI); }
/** MRPT's literals (`mrpt::literals`), also visible in `rigid`. */
namespace literals {
/** `45.0_deg`: degrees to radians (MRPT `operator""_deg`). */
constexpr double operator"" _deg(long double v) { return static_cast<double>(v) * (M_PI / 180.0); }
/** `45_deg`: degrees to radians (beyond MRPT, which takes only `45.0_deg`). */
constexpr double operator"" _deg(unsigned long long v) { return static_cast<double>(v) * (M_PI / 180.0); }
}  // namespace literals
using namespace literals;
/** x² (MRPT `square`). */
template <class T>
constexpr T square(const T x) {
  return x * x;
}
/** x·x as `RET` (MRPT `square`'s two-type form). */
template <class T, class RET>
constexpr RET square(const T x) {
  return static_cast<RET>(x) * static_cast<RET>(x);
}
/** The sign of x, 1 for 0 (MRPT `sign`). */
template <typename T>
int sign(T x) {
  return x < 0 ? -1 : 1;
}

namespace math {

/** MRPT's flag for an uninitialized matrix. */
enum TConstructorFlags_Matrices { UNINITIALIZED_MATRIX = 0 };

template <typename T>
class CMatrixDynamic;

/** Members MRPT's matrices and vectors share (MRPT `MatrixVectorBase`,
 * `MatrixBase`) beyond Eigen's, for each rigid matrix type `D` (an Eigen
 * matrix). */
template <class D, typename T>
class MatrixOps {
  D& self() { return static_cast<D&>(*this); }
  const D& self() const { return static_cast<const D&>(*this); }

 public:
  /** Σ|aᵢⱼ| (MRPT `sum_abs`). */
  auto sum_abs() const { return self().array().abs().sum(); }
  /** max |aᵢⱼ| (MRPT `norm_inf`). */
  auto norm_inf() const { return self().array().abs().maxCoeff(); }
  /** No entries (MRPT `empty`). */
  bool empty() const { return self().size() == 0; }
  /** Rows equal columns (MRPT `isSquare`). */
  bool isSquare() const { return self().rows() == self().cols(); }
  /** The entries of `m` into rows r… and columns c… (MRPT `insertMatrix`). */
  template <class M>
  void insertMatrix(int r, int c, const M& m) {
    check_block(r, c, m.rows(), m.cols());
    for (int i = 0; i < int(m.rows()); i++)
      for (int j = 0; j < int(m.cols()); j++) self()(r + i, c + j) = m(i, j);
  }
  /** mᵀ into rows r… and columns c… (MRPT `insertMatrixTransposed`). */
  template <class M>
  void insertMatrixTransposed(int r, int c, const M& m) {
    check_block(r, c, m.cols(), m.rows());
    for (int i = 0; i < int(m.cols()); i++)
      for (int j = 0; j < int(m.rows()); j++) self()(r + i, c + j) = m(j, i);
  }
  /** The BR x BC block at (r, c) (MRPT `extractMatrix`). */
  template <std::size_t BR, std::size_t BC>
  auto extractMatrix(int r = 0, int c = 0) const;
  /** The BR x BC block at (r, c) (MRPT `blockCopy`). */
  template <std::size_t BR, std::size_t BC>
  auto blockCopy(int r = 0, int c = 0) const {
    return extractMatrix<BR, BC>(r, c);
  }
  /** The br x bc block at (r, c) (MRPT `extractMatrix`). */
  CMatrixDynamic<T> extractMatrix(int br, int bc, int r, int c) const;
  /** Row `i` into `v`, resized (MRPT `extractRow`). */
  template <class V>
  void extractRow(int i, V& v) const {
    v.resize(self().cols());
    for (int j = 0; j < int(self().cols()); j++) v[j] = self()(i, j);
  }
  /** Column `j` into `v`, resized (MRPT `extractColumn`). */
  template <class V>
  void extractColumn(int j, V& v) const {
    v.resize(self().rows());
    for (int i = 0; i < int(self().rows()); i++) v[i] = self()(i, j);
  }
  /** this = A·Aᵀ (MRPT `matProductOf_AAt`). */
  template <class A>
  void matProductOf_AAt(const A& a) {
    self() = a * a.transpose();
  }
  /** this = Aᵀ·A (MRPT `matProductOf_AtA`). */
  template <class A>
  void matProductOf_AtA(const A& a) {
    self() = a.transpose() * a;
  }
  /** this = A·B (MRPT `matProductOf_AB`). */
  template <class A, class B>
  void matProductOf_AB(const A& a, const B& b) {
    self() = a * b;
  }
  /** this = A·b (MRPT `matProductOf_Ab`). */
  template <class A, class B>
  void matProductOf_Ab(const A& a, const B& b) {
    self() = a * b;
  }
  /** this = Aᵀ·b (MRPT `matProductOf_Atb`). */
  template <class A, class B>
  void matProductOf_Atb(const A& a, const B& b) {
    self() = a.transpose() * b;
  }
  /** Every diagonal entry `v`, the rest 0 (MRPT `setDiagonal`). */
  void setDiagonal(T v) {
    self().setZero();
    self().diagonal().setConstant(v);
  }
  /** The largest diagonal entry (MRPT `maximumDiagonal`). */
  auto maximumDiagonal() const { return self().diagonal().maxCoeff(); }
  /** The smallest diagonal entry (MRPT `minimumDiagonal`). */
  auto minimumDiagonal() const { return self().diagonal().minCoeff(); }
  /** The determinant (MRPT `det`). */
  auto det() const { return self().determinant(); }
  /** The upper factor U of this = UᵀU; false if not positive definite (MRPT `chol`). */
  bool chol(D& U) const {
    Eigen::LLT<typename D::PlainObject> llt(self());
    if (llt.info() != Eigen::Success) return false;
    U = llt.matrixU();
    return true;
  }
  /** The inverse of a positive-definite matrix by Cholesky (MRPT `inverse_LLt`). */
  D inverse_LLt() const {
    D out = self();
    out = Eigen::LLT<typename D::PlainObject>(self()).solve(D::PlainObject::Identity(self().rows(), self().cols()));
    return out;
  }
  /** This matrix (MRPT's CRTP accessor). */
  D& mvbDerived() { return self(); }
  /** This matrix (MRPT's CRTP accessor). */
  const D& mvbDerived() const { return self(); }
  /** This matrix (MRPT's CRTP accessor). */
  D& mbDerived() { return self(); }
  /** This matrix (MRPT's CRTP accessor). */
  const D& mbDerived() const { return self(); }
  /** n entries, each `v` (MRPT `assign`: resize, then fill). */
  void assign(std::size_t n, T v) {
    self().resize(n);
    self().fill(v);
  }
  /** this += Aᵀ for a square matrix (MRPT `sum_At`). */
  template <class A>
  void sum_At(const A& a) {
    if (self().rows() != self().cols()) throw std::logic_error("sum_At(): matrix must be square.");
    self() += a.transpose();
  }
  /** The entries of any matrix with `(i, j)`, `rows()`, `cols()`, resized (MRPT `setFromMatrixLike`). */
  template <class M>
  void setFromMatrixLike(const M& m) {
    self().resize(std::size_t(m.rows()), std::size_t(m.cols()));
    for (int i = 0; i < int(m.rows()); i++)
      for (int j = 0; j < int(m.cols()); j++) self()(i, j) = m(i, j);
  }
  /** The rank by full-pivoting LU, pivots ≤ `threshold` (if > 0) counted as zero (MRPT `rank`). */
  int rank(T threshold = 0) const {
    Eigen::FullPivLU<Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>> lu(self());
    if (threshold > 0) lu.setThreshold(threshold);
    return int(lu.rank());
  }
  /** Eigenvectors (columns of `eVecs`) and eigenvalues of a matrix with a real
   * spectrum, ascending if `sorted`; false if they are not real (MRPT `eig`). */
  bool eig(D& eVecs, std::vector<T>& eVals, bool sorted = true) const {
    Eigen::EigenSolver<Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>> es(self());
    if (es.info() != Eigen::Success || (es.eigenvalues().imag().array().abs() > 0).any()) return false;
    return spectrum(es.eigenvalues().real(), es.eigenvectors().real(), eVecs, eVals, sorted);
  }
  /** As `eig` for a symmetric matrix, reading its lower triangle; sorted, a
   * negative smallest eigenvalue from rounding is set to 0 (MRPT `eig_symmetric`). */
  bool eig_symmetric(D& eVecs, std::vector<T>& eVals, bool sorted = true) const {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>> es(self());
    if (es.info() != Eigen::Success) return false;
    if (!spectrum(es.eigenvalues(), es.eigenvectors(), eVecs, eVals, sorted)) return false;
    if (sorted && !eVals.empty() && eVals[0] < 0) eVals[0] = 0;
    return true;
  }
  /** Eigen's text of the entries, rows by line (MRPT `asString`). */
  std::string asString() const {
    std::ostringstream ss;
    ss << self();
    return ss.str();
  }
  /** `[a b ;c d ]`, each entry `%.{decimal_digits}e` and a space, rows ended by `;`
   * but the last (MRPT `inMatlabFormat`). */
  std::string inMatlabFormat(std::size_t decimal_digits = 6) const {
    std::string out = "[";
    char b[64];
    for (int i = 0; i < int(self().rows()); i++) {
      for (int j = 0; j < int(self().cols()); j++) {
        std::snprintf(b, sizeof b, "%.*e ", int(decimal_digits), double(self()(i, j)));
        out += b;
      }
      if (i + 1 < int(self().rows())) out += ";";
    }
    return out + "]";
  }
  /** From `[a b; c d]` (rows by `;`, entries by spaces, tabs or commas); false on a
   * malformed text or a size a fixed matrix cannot take, the matrix then untouched
   * (MRPT `fromMatlabStringFormat`). */
  bool fromMatlabStringFormat(const std::string& s, optional_ref<std::ostream> dump_errors = std::nullopt) {
    std::vector<std::vector<double>> rows;
    const auto a = s.find('['), b = s.rfind(']');
    if (a == std::string::npos || b == std::string::npos || b < a) return fail(dump_errors, "missing [ or ]");
    std::string body = s.substr(a + 1, b - a - 1);
    std::size_t p = 0;
    while (true) {
      const std::size_t q = body.find(';', p);
      std::string row = body.substr(p, q == std::string::npos ? std::string::npos : q - p);
      for (char& ch : row)
        if (ch == ',' || ch == '\t') ch = ' ';
      std::istringstream rs(row);
      std::vector<double> vals;
      std::string tok;
      while (rs >> tok) {
        char* end = nullptr;
        const double v = std::strtod(tok.c_str(), &end);
        if (end == tok.c_str() || *end != '\0') return fail(dump_errors, "not a number: " + tok);
        vals.push_back(v);
      }
      if (!vals.empty() || q != std::string::npos) rows.push_back(vals);
      if (q == std::string::npos) break;
      p = q + 1;
    }
    const std::size_t nr = rows.size(), nc = nr ? rows[0].size() : 0;
    for (const auto& r : rows)
      if (r.size() != nc) return fail(dump_errors, "rows of different lengths");
    constexpr int RC = D::RowsAtCompileTime, CC = D::ColsAtCompileTime;
    const bool vec = RC == 1 || CC == 1;
    if (vec && (nr == 1 || nc == 1)) {
      const std::size_t n = nr * nc;
      if ((RC != Eigen::Dynamic && CC != Eigen::Dynamic && std::size_t(RC * CC) != n)) return fail(dump_errors, "size");
      self().resize(RC == 1 ? 1 : Eigen::Index(n), RC == 1 ? Eigen::Index(n) : 1);
      for (std::size_t k = 0; k < n; k++) self()(Eigen::Index(k)) = nr == 1 ? rows[0][k] : rows[k][0];
      return true;
    }
    if ((RC != Eigen::Dynamic && std::size_t(RC) != nr) || (CC != Eigen::Dynamic && std::size_t(CC) != nc))
      return fail(dump_errors, "size");
    self().resize(Eigen::Index(nr), Eigen::Index(nc));
    for (std::size_t i = 0; i < nr; i++)
      for (std::size_t j = 0; j < nc; j++) self()(Eigen::Index(i), Eigen::Index(j)) = rows[i][j];
    return true;
  }
  /** Adds `s` to every entry (MRPT `operator+=(Scalar)`). */
  void add_scalar(T s) { self().array() += s; }

 private:
  template <class VALS, class VECS>
  static bool spectrum(const VALS& vals, const VECS& vecs, D& eVecs, std::vector<T>& eVals, bool sorted) {
    const Eigen::Index n = vals.size();
    std::vector<Eigen::Index> order(std::size_t(n), 0);
    for (Eigen::Index i = 0; i < n; i++) order[std::size_t(i)] = i;
    if (sorted) std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return vals[a] < vals[b]; });
    eVecs.resize(std::size_t(n), std::size_t(n));
    eVals.resize(std::size_t(n));
    for (Eigen::Index k = 0; k < n; k++) {
      eVals[std::size_t(k)] = vals[order[std::size_t(k)]];
      for (Eigen::Index i = 0; i < n; i++) eVecs(i, k) = vecs(i, order[std::size_t(k)]);
    }
    return true;
  }
  void check_block(int r, int c, Eigen::Index nr, Eigen::Index nc) const {
    if (r < 0 || c < 0 || r + nr > Eigen::Index(self().rows()) || c + nc > Eigen::Index(self().cols()))
      throw std::logic_error("block out of the matrix");
  }
  static bool fail(optional_ref<std::ostream> e, const std::string& why) {
    if (e) e->get() << "fromMatlabStringFormat: " << why << "\n";
    return false;
  }
};

namespace detail {
/** Eigen's options for an R x C rigid matrix: row-major (as the C ABI), column
 * vectors column-major, never over-aligned (so records keep their C layout). */
constexpr int options_of(std::size_t R, std::size_t C) {
  return ((C == 1 && R != 1) ? Eigen::ColMajor : Eigen::RowMajor) | Eigen::DontAlign;
}
}  // namespace detail

/** A fixed-size matrix, row-major (MRPT `CMatrixFixed<T, R, C>`): an Eigen
 * matrix with MRPT's members; zero-initialized. */
template <typename T, std::size_t R, std::size_t C>
class CMatrixFixed : public Eigen::Matrix<T, int(R), int(C), detail::options_of(R, C)>,
                     public MatrixOps<CMatrixFixed<T, R, C>, T> {
 public:
  /** The Eigen matrix it is. */
  using Base = Eigen::Matrix<T, int(R), int(C), detail::options_of(R, C)>;
  /** MRPT's name for it. */
  using eigen_t = Base;
  /** The entry type. */
  using value_type = T;
  /** MRPT's compile-time rows. */
  static constexpr std::size_t RowsAtCompileTime = R;
  /** MRPT's compile-time columns. */
  static constexpr std::size_t ColsAtCompileTime = C;
  /** MRPT's compile-time entries. */
  static constexpr std::size_t SizeAtCompileTime = R * C;
  /** Eigen's storage order of the entries (row-major but for column vectors). */
  static constexpr int StorageOrder = (C == 1 && R != 1) ? Eigen::ColMajor : Eigen::RowMajor;
  /** An MRPT matrix type: 1 (MRPT `is_mrpt_type`). */
  static constexpr int is_mrpt_type = 1;
  /** Zeros. */
  CMatrixFixed() { Base::setZero(); }
  /** Uninitialized (MRPT's `UNINITIALIZED_MATRIX`). */
  explicit CMatrixFixed(TConstructorFlags_Matrices) {}
  /** R·C values, row by row (MRPT's constructor from a C array). */
  template <std::size_t N>
  explicit CMatrixFixed(const T (&vals)[N]) {
    static_assert(N == R * C, "R*C values");
    loadFromArray(vals);
  }
  /** R·C values, row by row, from `vals` (MRPT's constructor from a pointer). */
  explicit CMatrixFixed(const T* vals) { loadFromArray(vals); }
  /** Zeros; the sizes must be R and C (MRPT). */
  CMatrixFixed(std::size_t rows, std::size_t cols) {
    if (rows != R || cols != C) throw std::logic_error("CMatrixFixed: wrong size");
    Base::setZero();
  }
  /** From any Eigen expression of R x C. */
  template <class O>
  CMatrixFixed(const Eigen::MatrixBase<O>& o) : Base(o) {}
  /** From another R x C matrix type with `(i, j)` (MRPT's converting constructor). */
  template <class M, class = decltype(std::declval<const M&>()(0, 0)),
            class = std::enable_if_t<!std::is_base_of<Eigen::EigenBase<M>, M>::value>>
  explicit CMatrixFixed(const M& m) {
    for (std::size_t i = 0; i < R; i++)
      for (std::size_t j = 0; j < C; j++) (*this)(i, j) = m(i, j);
  }
  /** Assigns an Eigen expression of R x C. */
  template <class O>
  CMatrixFixed& operator=(const Eigen::MatrixBase<O>& o) {
    Base::operator=(o);
    return *this;
  }
  /** A view of the entries as Eigen's matrix (MRPT `asEigen`: `auto` keeps the view). */
  Eigen::Map<Base> asEigen() { return Eigen::Map<Base>(this->data()); }
  /** A view of the entries as Eigen's matrix. */
  Eigen::Map<const Base> asEigen() const { return Eigen::Map<const Base>(this->data()); }
  /** The identity (MRPT `Identity`, a matrix, not Eigen's expression). */
  static CMatrixFixed Identity() { return CMatrixFixed(Base::Identity()); }
  /** The identity; n must be R (MRPT). */
  static CMatrixFixed Identity(std::size_t n) {
    if (n != R) throw std::logic_error("CMatrixFixed::Identity: wrong size");
    return Identity();
  }
  /** Zeros (MRPT `Zero`). */
  static CMatrixFixed Zero() { return CMatrixFixed(); }
  /** Zeros; the sizes must be R and C (MRPT). */
  static CMatrixFixed Zero(std::size_t rows, std::size_t cols) { return CMatrixFixed(rows, cols); }
  using Base::setIdentity;
  /** The identity; n must be R (MRPT `setIdentity(N)`). */
  void setIdentity(std::size_t n) {
    if (n != R) throw std::logic_error("CMatrixFixed::setIdentity: wrong size");
    Base::setIdentity();
  }
  /** Only R·C fits (MRPT asserts it). */
  void resize(std::size_t n) {
    if (n != R * C) throw std::logic_error("CMatrixFixed::resize: wrong size");
  }
  /** Only R x C fits (MRPT asserts it). */
  void resize(std::size_t rows, std::size_t cols) { setSize(rows, cols); }
  /** Only R x C fits (MRPT asserts it). */
  void setSize(std::size_t rows, std::size_t cols, bool /*zero_new*/ = false) {
    if (rows != R || cols != C) throw std::logic_error("CMatrixFixed::setSize: wrong size");
  }
  /** R·C values, row by row (MRPT `loadFromArray`). */
  void loadFromArray(const T* vals) { loadFromRawPointer(vals); }
  /** R·C values, row by row, from a buffer of at least R·C (MRPT `loadFromRawPointer`). */
  void loadFromRawPointer(const T* vals) {
    for (std::size_t i = 0; i < R; i++)
      for (std::size_t j = 0; j < C; j++) (*this)(i, j) = vals[i * C + j];
  }
  /** Only R x C fits (MRPT `conservativeResize` asserts it). */
  void conservativeResize(std::size_t rows, std::size_t cols) { setSize(rows, cols); }
  /** The first entry; the R·C entries are contiguous in storage order (MRPT `begin`). */
  T* begin() { return this->data(); }
  /** Past the last entry (MRPT `end`). */
  T* end() { return this->data() + R * C; }
  /** The first entry (MRPT `begin`). */
  const T* begin() const { return this->data(); }
  /** Past the last entry (MRPT `end`). */
  const T* end() const { return this->data() + R * C; }
  /** The first entry (MRPT `cbegin`). */
  const T* cbegin() const { return this->data(); }
  /** Past the last entry (MRPT `cend`). */
  const T* cend() const { return this->data() + R * C; }
  /** The entries as doubles (MRPT `cast_double`). */
  CMatrixFixed<double, R, C> cast_double() const { return CMatrixFixed<double, R, C>(this->template cast<double>()); }
  /** The entries as floats (MRPT `cast_float`). */
  CMatrixFixed<float, R, C> cast_float() const { return CMatrixFixed<float, R, C>(this->template cast<float>()); }
  /** x with this·x = b by Cholesky, this positive definite (MRPT `llt_solve`). */
  CMatrixFixed<T, R, 1> llt_solve(const CMatrixFixed<T, R, 1>& b) const {
    return CMatrixFixed<T, R, 1>(typename CMatrixFixed<T, R, 1>::Base(this->llt().solve(b.asEigen())));
  }
  /** x with this·x = b by partial-pivoting LU (MRPT `lu_solve`). */
  CMatrixFixed<T, R, 1> lu_solve(const CMatrixFixed<T, R, 1>& b) const {
    return CMatrixFixed<T, R, 1>(typename CMatrixFixed<T, R, 1>::Base(this->lu().solve(b.asEigen())));
  }
  /** Number of entries. */
  static constexpr std::size_t size() { return R * C; }
  /** Number of rows. */
  static constexpr std::size_t rows() { return R; }
  /** Number of columns. */
  static constexpr std::size_t cols() { return C; }
  using Base::operator+;
  using Base::operator-;
  using Base::operator*;
  using Base::operator+=;
  using Base::operator-=;
  using Base::operator*=;
  /** this + b, a matrix (MRPT). */
  CMatrixFixed operator+(const CMatrixFixed& b) const { return CMatrixFixed(Base(asEigen() + b.asEigen())); }
  /** this − b, a matrix (MRPT). */
  CMatrixFixed operator-(const CMatrixFixed& b) const { return CMatrixFixed(Base(asEigen() - b.asEigen())); }
  /** Adds `s` to every entry (MRPT). */
  void operator+=(T s) { this->add_scalar(s); }
  /** Subtracts `s` from every entry (MRPT). */
  void operator-=(T s) { this->add_scalar(-s); }
};

template <class D, typename T>
template <std::size_t BR, std::size_t BC>
auto MatrixOps<D, T>::extractMatrix(int r, int c) const {
  CMatrixFixed<T, BR, BC> out(UNINITIALIZED_MATRIX);
  if (r < 0 || c < 0 || r + int(BR) > int(self().rows()) || c + int(BC) > int(self().cols()))
    throw std::logic_error("block out of the matrix");
  for (std::size_t i = 0; i < BR; i++)
    for (std::size_t j = 0; j < BC; j++) out(i, j) = self()(r + int(i), c + int(j));
  return out;
}

/** A dynamic-size matrix, row-major (MRPT `CMatrixDynamic<T>`): an Eigen
 * matrix with MRPT's members; new entries zero. */
template <typename T>
class CMatrixDynamic : public Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>,
                       public MatrixOps<CMatrixDynamic<T>, T> {
 public:
  /** The Eigen matrix it is. */
  using Base = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  /** MRPT's name for it. */
  using eigen_t = Base;
  /** The entry type. */
  using value_type = T;
  /** Empty. */
  CMatrixDynamic() = default;
  /** rows x cols zeros. */
  CMatrixDynamic(std::size_t rows, std::size_t cols) : Base(Base::Zero(Eigen::Index(rows), Eigen::Index(cols))) {}
  /** rows x cols, row by row from `vals`. */
  CMatrixDynamic(std::size_t rows, std::size_t cols, const T* vals) : CMatrixDynamic(rows, cols) {
    for (std::size_t i = 0; i < rows * cols; i++) this->data()[i] = vals[i];
  }
  /** From any Eigen expression. */
  template <class O>
  CMatrixDynamic(const Eigen::MatrixBase<O>& o) : Base(o) {}
  /** Assigns an Eigen expression. */
  template <class O>
  CMatrixDynamic& operator=(const Eigen::MatrixBase<O>& o) {
    Base::operator=(o);
    return *this;
  }
  /** A view of the entries as Eigen's matrix (MRPT `asEigen`: `auto` keeps the view). */
  Eigen::Map<Base> asEigen() { return Eigen::Map<Base>(this->data(), this->rows(), this->cols()); }
  /** A view of the entries as Eigen's matrix. */
  Eigen::Map<const Base> asEigen() const { return Eigen::Map<const Base>(this->data(), this->rows(), this->cols()); }
  /** The n x n identity. */
  static CMatrixDynamic Identity(std::size_t n) { return CMatrixDynamic(Base::Identity(Eigen::Index(n), Eigen::Index(n))); }
  /** rows x cols zeros. */
  static CMatrixDynamic Zero(std::size_t rows, std::size_t cols) { return CMatrixDynamic(rows, cols); }
  using Base::setIdentity;
  /** The n x n identity (MRPT `setIdentity(N)`). */
  void setIdentity(std::size_t n) { *this = Identity(n); }
  /** Resizes keeping the entries that stay, new ones zero (MRPT `setSize`, `resize`). */
  void setSize(std::size_t rows, std::size_t cols, bool /*zero_new*/ = true) {
    CMatrixDynamic m(rows, cols);
    const Eigen::Index r = std::min<Eigen::Index>(this->rows(), Eigen::Index(rows));
    const Eigen::Index c = std::min<Eigen::Index>(this->cols(), Eigen::Index(cols));
    m.topLeftCorner(r, c) = this->topLeftCorner(r, c);
    Base::swap(m);
  }
  /** As `setSize`. */
  void resize(std::size_t rows, std::size_t cols) { setSize(rows, cols); }
  using Base::operator+;
  using Base::operator-;
  using Base::operator*;
  using Base::operator+=;
  using Base::operator-=;
  /** this + b, a matrix (MRPT). */
  CMatrixDynamic operator+(const CMatrixDynamic& b) const { return CMatrixDynamic(Base(asEigen() + b.asEigen())); }
  /** this − b, a matrix (MRPT). */
  CMatrixDynamic operator-(const CMatrixDynamic& b) const { return CMatrixDynamic(Base(asEigen() - b.asEigen())); }
  /** Adds `s` to every entry (MRPT). */
  void operator+=(T s) { this->add_scalar(s); }
  /** Subtracts `s` from every entry (MRPT). */
  void operator-=(T s) { this->add_scalar(-s); }
};

template <class D, typename T>
CMatrixDynamic<T> MatrixOps<D, T>::extractMatrix(int br, int bc, int r, int c) const {
  if (r < 0 || c < 0 || br < 0 || bc < 0 || r + br > int(self().rows()) || c + bc > int(self().cols()))
    throw std::logic_error("block out of the matrix");
  return CMatrixDynamic<T>(self().block(r, c, br, bc));
}

/** A dynamic-size column vector (MRPT `CVectorDynamic<T>`): an Eigen vector
 * with MRPT's members; new entries zero. */
template <typename T>
class CVectorDynamic : public Eigen::Matrix<T, Eigen::Dynamic, 1>, public MatrixOps<CVectorDynamic<T>, T> {
 public:
  /** The Eigen vector it is. */
  using Base = Eigen::Matrix<T, Eigen::Dynamic, 1>;
  /** MRPT's name for it. */
  using eigen_t = Base;
  /** The entry type. */
  using value_type = T;
  /** Empty. */
  CVectorDynamic() = default;
  /** n entries, each `init`. */
  explicit CVectorDynamic(std::size_t n, T init = T(0)) : Base(Base::Constant(Eigen::Index(n), init)) {}
  /** From any Eigen expression. */
  template <class O>
  CVectorDynamic(const Eigen::MatrixBase<O>& o) : Base(o) {}
  /** From a std::vector. */
  explicit CVectorDynamic(const std::vector<T>& v) : Base(Eigen::Map<const Base>(v.data(), Eigen::Index(v.size()))) {}
  /** Assigns an Eigen expression. */
  template <class O>
  CVectorDynamic& operator=(const Eigen::MatrixBase<O>& o) {
    Base::operator=(o);
    return *this;
  }
  /** A view of the entries as Eigen's vector (MRPT `asEigen`). */
  Eigen::Map<Base> asEigen() { return Eigen::Map<Base>(this->data(), this->size()); }
  /** A view of the entries as Eigen's vector. */
  Eigen::Map<const Base> asEigen() const { return Eigen::Map<const Base>(this->data(), this->size()); }
  /** n entries, the old ones kept, new ones zero (MRPT `resize`). */
  void resize(std::size_t n) {
    const Eigen::Index old = this->size();
    this->conservativeResize(Eigen::Index(n));
    if (Eigen::Index(n) > old) this->tail(Eigen::Index(n) - old).setZero();
  }
  /** Only one column fits. */
  void resize(std::size_t rows, std::size_t cols) {
    if (cols != 1) throw std::logic_error("CVectorDynamic: one column");
    resize(rows);
  }
  /** Appends `v` (MRPT `push_back`). */
  void push_back(T v) {
    resize(std::size_t(this->size()) + 1);
    (*this)[this->size() - 1] = v;
  }
  using Base::operator+;
  using Base::operator-;
  using Base::operator*;
  using Base::operator+=;
  using Base::operator-=;
  /** this + b, a vector (MRPT). */
  CVectorDynamic operator+(const CVectorDynamic& b) const { return CVectorDynamic(Base(asEigen() + b.asEigen())); }
  /** this − b, a vector (MRPT). */
  CVectorDynamic operator-(const CVectorDynamic& b) const { return CVectorDynamic(Base(asEigen() - b.asEigen())); }
};

/** MRPT's matrix and vector names. */
using CMatrixDouble = CMatrixDynamic<double>;             /**< MRPT `CMatrixDouble`. */
using CMatrixFloat = CMatrixDynamic<float>;               /**< MRPT `CMatrixFloat`. */
using CVectorDouble = CVectorDynamic<double>;             /**< MRPT `CVectorDouble`. */
using CVectorFloat = CVectorDynamic<float>;               /**< MRPT `CVectorFloat`. */
/** A fixed-size column vector (MRPT `CVectorFixed<T, N>`). */
template <typename T, std::size_t N>
using CVectorFixed = CMatrixFixed<T, N, 1>;
/** A fixed-size column vector of doubles (MRPT `CVectorFixedDouble<N>`). */
template <std::size_t N>
using CVectorFixedDouble = CVectorFixed<double, N>;
/** A fixed-size column vector of floats (MRPT `CVectorFixedFloat<N>`). */
template <std::size_t N>
using CVectorFixedFloat = CVectorFixed<float, N>;
using CMatrixDouble22 = CMatrixFixed<double, 2, 2>;       /**< MRPT's name. */
using CMatrixDouble23 = CMatrixFixed<double, 2, 3>;       /**< MRPT's name. */
using CMatrixDouble32 = CMatrixFixed<double, 3, 2>;       /**< MRPT's name. */
using CMatrixDouble33 = CMatrixFixed<double, 3, 3>;       /**< MRPT's name. */
using CMatrixDouble44 = CMatrixFixed<double, 4, 4>;       /**< MRPT's name. */
using CMatrixDouble66 = CMatrixFixed<double, 6, 6>;       /**< MRPT's name. */
using CMatrixDouble77 = CMatrixFixed<double, 7, 7>;       /**< MRPT's name. */
using CMatrixDouble13 = CMatrixFixed<double, 1, 3>;       /**< MRPT's name. */
using CMatrixDouble31 = CMatrixFixed<double, 3, 1>;       /**< MRPT's name. */
using CMatrixDouble34 = CMatrixFixed<double, 3, 4>;       /**< MRPT's name. */
using CMatrixDouble36 = CMatrixFixed<double, 3, 6>;       /**< MRPT's name. */
using CMatrixDouble12 = CMatrixFixed<double, 1, 2>;       /**< MRPT's name. */
using CMatrixDouble21 = CMatrixFixed<double, 2, 1>;       /**< MRPT's name. */
using CMatrixDouble61 = CMatrixFixed<double, 6, 1>;       /**< MRPT's name. */
using CMatrixDouble16 = CMatrixFixed<double, 1, 6>;       /**< MRPT's name. */
using CMatrixDouble71 = CMatrixFixed<double, 7, 1>;       /**< MRPT's name. */
using CMatrixDouble17 = CMatrixFixed<double, 1, 7>;       /**< MRPT's name. */
using CMatrixDouble51 = CMatrixFixed<double, 5, 1>;       /**< MRPT's name. */
using CMatrixDouble15 = CMatrixFixed<double, 1, 5>;       /**< MRPT's name. */
using CMatrixDouble41 = CMatrixFixed<double, 4, 1>;       /**< MRPT's name. */
using CMatrixDouble43 = CMatrixFixed<double, 4, 3>;       /**< MRPT's name. */
using CMatrixDouble6_12 = CMatrixFixed<double, 6, 12>;    /**< MRPT's name. */
using CMatrixDouble12_6 = CMatrixFixed<double, 12, 6>;    /**< MRPT's name. */
using CMatrixDouble39 = CMatrixFixed<double, 3, 9>;       /**< MRPT's name. */
using CMatrixDouble93 = CMatrixFixed<double, 9, 3>;       /**< MRPT's name. */

/** `a` wrapped to [0, 2π]: fmod(a, 2π), plus 2π where a < 0 (MRPT `wrapTo2Pi`,
 * the same operations). */
template <class T>
T wrapTo2Pi(T a) {
  const bool was_neg = a < 0;
  T r = T(std::fmod(a, T(2.0 * M_PI)));
  if (was_neg) r += T(2.0 * M_PI);
  return r;
}
/** `wrapTo2Pi(a + π) − π`, in [−π, π) (MRPT `wrapToPi`, the same operations; the
 * rule by which rigid wraps the angles it stores). */
template <class T>
T wrapToPi(T a) {
  return wrapTo2Pi(a + T(M_PI)) - T(M_PI);
}
/** `a = wrapToPi(a)` (MRPT `wrapToPiInPlace`). */
template <class T>
void wrapToPiInPlace(T& a) {
  a = wrapToPi(a);
}

/** The Jacobian of `functor(x, userParam, out)` at `x` by central differences,
 * `(f(x + hⱼeⱼ) − f(x − hⱼeⱼ)) / 2hⱼ`, hⱼ = `increments[j]` > 0; `out_Jacobian`
 * resized to m x n (MRPT `estimateJacobian`). */
template <class VECTORLIKE, class VECTORLIKE2, class VECTORLIKE3, class MATRIXLIKE, class USERPARAM>
void estimateJacobian(const VECTORLIKE& x,
                      const std::function<void(const VECTORLIKE& x, const USERPARAM& y, VECTORLIKE3& out)>& functor,
                      const VECTORLIKE2& increments, const USERPARAM& userParam, MATRIXLIKE& out_Jacobian) {
  const std::size_t n = std::size_t(x.size());
  if (n == 0 || std::size_t(increments.size()) != n) throw std::logic_error("estimateJacobian: sizes");
  for (std::size_t j = 0; j < n; j++)
    if (!(increments[j] > 0)) throw std::logic_error("estimateJacobian: increments must be > 0");
  VECTORLIKE xj(x);
  VECTORLIKE3 fp, fm;
  for (std::size_t j = 0; j < n; j++) {
    xj[j] = x[j] + increments[j];
    functor(xj, userParam, fp);
    xj[j] = x[j] - increments[j];
    functor(xj, userParam, fm);
    xj[j] = x[j];
    if (j == 0) out_Jacobian.resize(std::size_t(fp.size()), n);
    for (std::size_t i = 0; i < std::size_t(fp.size()); i++)
      out_Jacobian(i, j) = (fp[i] - fm[i]) / (2 * increments[j]);
  }
}

/** y = f(x) and its covariance H·Σ·Hᵀ, H by `estimateJacobian` with steps
 * `x_increments` (MRPT `transform_gaussian_linear`). */
template <class VECTORLIKE1, class MATLIKE1, class USERPARAM, class VECTORLIKE2, class VECTORLIKE3, class MATLIKE2>
void transform_gaussian_linear(const VECTORLIKE1& x_mean, const MATLIKE1& x_cov,
                               void (*functor)(const VECTORLIKE1& x, const USERPARAM& fixed_param, VECTORLIKE3& y),
                               const USERPARAM& fixed_param, VECTORLIKE2& y_mean, MATLIKE2& y_cov,
                               const VECTORLIKE1& x_increments) {
  functor(x_mean, fixed_param, y_mean);
  CMatrixDynamic<double> H;
  estimateJacobian(x_mean, std::function<void(const VECTORLIKE1&, const USERPARAM&, VECTORLIKE3&)>(functor),
                   x_increments, fixed_param, H);
  y_cov = H.asEigen() * x_cov.asEigen() * H.asEigen().transpose();
}

/** The scaled unscented transform of y = f(x): 2n + 1 sigma points x̄ ± (√((n+λ)Σ))ᵢ,
 * λ = α²(n + κ) − n, weights w₀ = λ/(n+λ) for the mean and w₀ + 1 − α² + β for the
 * covariance, 1/2(n+λ) else (MRPT `transform_gaussian_unscented`). Components
 * flagged in `elem_do_wrap2pi` are averaged as angles, atan2 of the weighted
 * sines and cosines, and their deviations wrapped each by its own flag: MRPT
 * averages by half-planes and wraps both factors by the row's flag
 * (docs/deviations.md). */
template <class VECTORLIKE1, class MATLIKE1, class USERPARAM, class VECTORLIKE2, class VECTORLIKE3, class MATLIKE2>
void transform_gaussian_unscented(const VECTORLIKE1& x_mean, const MATLIKE1& x_cov,
                                  void (*functor)(const VECTORLIKE1& x, const USERPARAM& fixed_param, VECTORLIKE3& y),
                                  const USERPARAM& fixed_param, VECTORLIKE2& y_mean, MATLIKE2& y_cov,
                                  const bool* elem_do_wrap2pi = nullptr, const double alpha = 1e-3,
                                  const double K = 0, const double beta = 2.0) {
  const std::size_t n = std::size_t(x_mean.size());
  const double lambda = alpha * alpha * (double(n) + K) - double(n), c = double(n) + lambda;
  Eigen::LLT<Eigen::MatrixXd> llt((c * x_cov.asEigen()).template cast<double>());
  if (llt.info() != Eigen::Success) throw std::logic_error("transform_gaussian_unscented: covariance not positive definite");
  const Eigen::MatrixXd L = llt.matrixU();
  std::vector<VECTORLIKE3> ys(2 * n + 1);
  functor(x_mean, fixed_param, ys[0]);
  for (std::size_t i = 0; i < n; i++) {
    VECTORLIKE1 xp(x_mean), xm(x_mean);
    for (std::size_t k = 0; k < n; k++) xp[k] += L(Eigen::Index(i), Eigen::Index(k)), xm[k] -= L(Eigen::Index(i), Eigen::Index(k));
    functor(xm, fixed_param, ys[1 + 2 * i]);
    functor(xp, fixed_param, ys[2 + 2 * i]);
  }
  const std::size_t m = std::size_t(ys[0].size());
  const double w0m = lambda / c, w0c = w0m + 1 - alpha * alpha + beta, wi = 0.5 / c;
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(Eigen::Index(m));
  for (std::size_t k = 0; k < m; k++) {
    if (elem_do_wrap2pi && elem_do_wrap2pi[k]) {
      double s = w0m * std::sin(ys[0][k]), co = w0m * std::cos(ys[0][k]);
      for (std::size_t j = 1; j < ys.size(); j++) s += wi * std::sin(ys[j][k]), co += wi * std::cos(ys[j][k]);
      mean[Eigen::Index(k)] = std::atan2(s, co);
    } else {
      double s = w0m * ys[0][k];
      for (std::size_t j = 1; j < ys.size(); j++) s += wi * ys[j][k];
      mean[Eigen::Index(k)] = s;
    }
  }
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(Eigen::Index(m), Eigen::Index(m));
  for (std::size_t j = 0; j < ys.size(); j++) {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(Eigen::Index(m));
    for (std::size_t k = 0; k < m; k++) {
      d[Eigen::Index(k)] = ys[j][k] - mean[Eigen::Index(k)];
      if (elem_do_wrap2pi && elem_do_wrap2pi[k]) d[Eigen::Index(k)] = wrapToPi(d[Eigen::Index(k)]);
    }
    cov += (j == 0 ? w0c : wi) * d * d.transpose();
  }
  y_mean.resize(m);
  for (std::size_t k = 0; k < m; k++) y_mean[k] = mean[Eigen::Index(k)];
  y_cov = cov;
}

namespace detail {
/** What MRPT's `TPoint3D` and `TPose3D` share: their N components as a
 * vector and their text (`D` has `operator[]` and `fromString`). */
template <class D, std::size_t N>
struct VectorForm {
  /** The N components into `v`, resized to N (MRPT `asVector`). */
  template <class Vector>
  void asVector(Vector& v) const {
    v.resize(N);
    for (std::size_t i = 0; i < N; i++) v[i] = static_cast<const D&>(*this)[i];
  }
  /** The N components (MRPT `asVector`). */
  template <class Vector>
  Vector asVector() const {
    Vector v;
    asVector(v);
    return v;
  }
  /** The value of `D::fromString(s)` (MRPT `FromString`). */
  static D FromString(const std::string& s) {
    D p;
    p.fromString(s);
    return p;
  }
};
}  // namespace detail

/** A 3D point (MRPT `TPoint3D`): x, y, z with vector arithmetic. */
struct TPoint3D : detail::VectorForm<TPoint3D, 3> {
  double x = 0; /**< x coordinate. */
  double y = 0; /**< y coordinate. */
  double z = 0; /**< z coordinate. */
  constexpr TPoint3D() = default;
  /** (x, y, z). */
  constexpr TPoint3D(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}
  /** Coordinate i (0, 1, 2); throws otherwise (MRPT). */
  double& operator[](std::size_t i) { return i == 0 ? x : i == 1 ? y : i == 2 ? z : out_of_range(); }
  /** Coordinate i (0, 1, 2); throws otherwise (MRPT). */
  double operator[](std::size_t i) const { return i == 0 ? x : i == 1 ? y : i == 2 ? z : out_of_range(); }
  /** Number of coordinates, 3. */
  static constexpr std::size_t size() { return 3; }
  /** ‖p‖ (MRPT `norm`). */
  double norm() const { return std::sqrt(sqrNorm()); }
  /** ‖p‖² (MRPT `sqrNorm`). */
  constexpr double sqrNorm() const { return x * x + y * y + z * z; }
  /** ‖p − o‖ (MRPT `distanceTo`). */
  double distanceTo(const TPoint3D& o) const { return (*this - o).norm(); }
  /** ‖p − o‖² (MRPT `sqrDistanceTo`). */
  constexpr double sqrDistanceTo(const TPoint3D& o) const { return (*this - o).sqrNorm(); }
  /** p/‖p‖ (MRPT `unitarize`; throws at 0). */
  TPoint3D unitarize() const {
    const double n = norm();
    if (!(n > 0)) throw std::logic_error("TPoint3D::unitarize of a zero vector");
    return {x / n, y / n, z / n};
  }
  /** `[x y z]`, `%f` (MRPT `asString`). */
  std::string asString() const {
    char b[128];
    std::snprintf(b, sizeof b, "[%f %f %f]", x, y, z);
    return b;
  }
  /** From `v[0..2]` (MRPT `FromVector`). */
  template <class Vector>
  static TPoint3D FromVector(const Vector& v) {
    return {double(v[0]), double(v[1]), double(v[2])};
  }
  /** From `"[x y z]"`; throws on a malformed text (MRPT `fromString`). */
  void fromString(const std::string& s);
  /** The same point in type U; rigid's points hold doubles, so U is double (MRPT `cast`). */
  template <typename U>
  TPoint3D cast() const {
    static_assert(std::is_same<U, double>::value, "rigid's TPoint3D holds doubles");
    return *this;
  }
  /** p + o. */
  constexpr TPoint3D operator+(const TPoint3D& o) const { return {x + o.x, y + o.y, z + o.z}; }
  /** p − o. */
  constexpr TPoint3D operator-(const TPoint3D& o) const { return {x - o.x, y - o.y, z - o.z}; }
  /** −p. */
  constexpr TPoint3D operator-() const { return {-x, -y, -z}; }
  /** s·p. */
  constexpr TPoint3D operator*(double s) const { return {x * s, y * s, z * s}; }
  /** p/s. */
  constexpr TPoint3D operator/(double s) const { return {x / s, y / s, z / s}; }
  /** p += o. */
  TPoint3D& operator+=(const TPoint3D& o) { return *this = *this + o; }
  /** p −= o. */
  TPoint3D& operator-=(const TPoint3D& o) { return *this = *this - o; }
  /** p *= s. */
  TPoint3D& operator*=(double s) { return *this = *this * s; }
  /** Exactly equal coordinates. */
  constexpr bool operator==(const TPoint3D& o) const { return x == o.x && y == o.y && z == o.z; }
  /** Not `==`. */
  constexpr bool operator!=(const TPoint3D& o) const { return !(*this == o); }
  /** Lexicographic order (MRPT `operator<`). */
  constexpr bool operator<(const TPoint3D& o) const {
    return x != o.x ? x < o.x : y != o.y ? y < o.y : z < o.z;
  }

 private:
  [[noreturn]] static double& out_of_range() { throw std::out_of_range("TPoint3D: index out of range"); }
};
/** s·p. */
constexpr TPoint3D operator*(double s, const TPoint3D& p) { return p * s; }
/** `[x y z]`. */
inline std::ostream& operator<<(std::ostream& o, const TPoint3D& p) { return o << p.asString(); }
/** A 3D vector (MRPT `TVector3D`). */
using TVector3D = TPoint3D;

/** A pose as x, y, z, yaw, pitch, roll (MRPT `TPose3D`; angles in rad, stored as given). */
struct TPose3D : detail::VectorForm<TPose3D, 6> {
  double x = 0;     /**< x coordinate. */
  double y = 0;     /**< y coordinate. */
  double z = 0;     /**< z coordinate. */
  double yaw = 0;   /**< Yaw, rad. */
  double pitch = 0; /**< Pitch, rad. */
  double roll = 0;  /**< Roll, rad. */
  constexpr TPose3D() = default;
  /** (x, y, z, yaw, pitch, roll). */
  constexpr TPose3D(double x_, double y_, double z_, double yaw_, double pitch_, double roll_)
      : x(x_), y(y_), z(z_), yaw(yaw_), pitch(pitch_), roll(roll_) {}
  /** The identity. */
  static constexpr TPose3D Identity() { return TPose3D(); }
  /** Component i of `[x y z yaw pitch roll]`; throws past 5 (MRPT). */
  double& operator[](std::size_t i) { return const_cast<double&>(at(i)); }
  /** Component i of `[x y z yaw pitch roll]`; throws past 5 (MRPT). */
  double operator[](std::size_t i) const { return at(i); }
  /** Number of components, 6. */
  static constexpr std::size_t size() { return 6; }
  /** The translation. */
  constexpr TPoint3D translation() const { return {x, y, z}; }
  /** ‖t‖ (MRPT `norm`). */
  double norm() const { return std::sqrt(x * x + y * y + z * z); }
  /** `[x y z yaw pitch roll]`, `%f`, angles in degrees as stored (MRPT `asString`). */
  std::string asString() const {
    char b[256];
    std::snprintf(b, sizeof b, "[%f %f %f %f %f %f]", x, y, z, RAD2DEG(yaw), RAD2DEG(pitch), RAD2DEG(roll));
    return b;
  }
  /** R of yaw, pitch, roll (MRPT `getRotationMatrix`; `rigid_pose3d_from_xyz_yaw_pitch_roll`). */
  void getRotationMatrix(CMatrixDouble33& R) const;
  /** R of yaw, pitch, roll. */
  CMatrixDouble33 getRotationMatrix() const {
    CMatrixDouble33 R;
    getRotationMatrix(R);
    return R;
  }
  /** `[R | t]` (MRPT `getHomogeneousMatrix`). */
  void getHomogeneousMatrix(CMatrixDouble44& HG) const;
  /** `[R | t]`. */
  CMatrixDouble44 getHomogeneousMatrix() const {
    CMatrixDouble44 HG;
    getHomogeneousMatrix(HG);
    return HG;
  }
  /** `[Rᵀ | −Rᵀt]` (MRPT `getInverseHomogeneousMatrix`). */
  void getInverseHomogeneousMatrix(CMatrixDouble44& HG) const;
  /** `g = R l + t` (MRPT `composePoint`). */
  void composePoint(const TPoint3D& l, TPoint3D& g) const;
  /** `R l + t`. */
  TPoint3D composePoint(const TPoint3D& l) const {
    TPoint3D g;
    composePoint(l, g);
    return g;
  }
  /** `l = Rᵀ(g − t)` (MRPT `inverseComposePoint`). */
  void inverseComposePoint(const TPoint3D& g, TPoint3D& l) const;
  /** `Rᵀ(g − t)`. */
  TPoint3D inverseComposePoint(const TPoint3D& g) const {
    TPoint3D l;
    inverseComposePoint(g, l);
    return l;
  }
  /** From `v[0..5]` = x, y, z, yaw, pitch, roll (MRPT `FromVector`). */
  template <class Vector>
  static TPose3D FromVector(const Vector& v) {
    return TPose3D(v[0], v[1], v[2], v[3], v[4], v[5]);
  }
  /** From `"[x y z yaw pitch roll]"`, angles in degrees, stored as given; throws on
   * a malformed text (MRPT `fromString`). */
  void fromString(const std::string& s);
  /** yaw, pitch, roll of a rotation (MRPT `SO3_to_yaw_pitch_roll`; rigid rejects a non-rotation,
   * `rigid_pose3d_from_rotation_and_translation`, `rigid_pose3d_get_yaw_pitch_roll`). */
  static void SO3_to_yaw_pitch_roll(const CMatrixDouble33& R, double& yaw, double& pitch, double& roll);
  /** From `[R | t]` (MRPT `fromHomogeneousMatrix`; `rigid_pose3d_from_homogeneous_matrix`, rejects a non-rotation). */
  void fromHomogeneousMatrix(const CMatrixDouble44& HG);
  /** `result = this ⊕ other` (MRPT `composePose`; `rigid_pose3d_compose_from`). */
  void composePose(const TPose3D other, TPose3D& result) const;
  /** `this ⊕ b` (MRPT `operator+`). */
  TPose3D operator+(const TPose3D& b) const {
    TPose3D r;
    composePose(b, r);
    return r;
  }
  /** The quaternion of yaw, pitch, roll and the optional 4x3 Jacobian (MRPT
   * `getAsQuaternion`; `rigid_pose3d_get_as_quaternion`). Defined after CQuaternion. */
  template <class QUAT>
  void getAsQuaternion(QUAT& q, optional_ref<CMatrixFixed<double, 4, 3>> out_dq_dr = std::nullopt) const;
  /** Exactly equal components. */
  constexpr bool operator==(const TPose3D& o) const {
    return x == o.x && y == o.y && z == o.z && yaw == o.yaw && pitch == o.pitch && roll == o.roll;
  }
  /** Not `==`. */
  constexpr bool operator!=(const TPose3D& o) const { return !(*this == o); }

 private:
  const double& at(std::size_t i) const {
    switch (i) {
      case 0: return x;
      case 1: return y;
      case 2: return z;
      case 3: return yaw;
      case 4: return pitch;
      case 5: return roll;
      default: throw std::out_of_range("TPose3D: index out of range");
    }
  }
};
/** `[x y z yaw pitch roll]`. */
inline std::ostream& operator<<(std::ostream& o, const TPose3D& p) { return o << p.asString(); }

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

inline void TPoint3D::fromString(const std::string& s) {
  CMatrixFixed<double, 1, 3> v;
  if (!v.fromMatlabStringFormat(s)) throw std::logic_error("TPoint3D::fromString: malformed \"" + s + "\"");
  *this = FromVector(v);
}
inline void TPose3D::fromString(const std::string& s) {
  CMatrixFixed<double, 1, 6> v;
  if (!v.fromMatlabStringFormat(s)) throw std::logic_error("TPose3D::fromString: malformed \"" + s + "\"");
  *this = TPose3D(v[0], v[1], v[2], DEG2RAD(v[3]), DEG2RAD(v[4]), DEG2RAD(v[5]));
}
inline void TPose3D::SO3_to_yaw_pitch_roll(const CMatrixDouble33& R, double& yaw, double& pitch, double& roll) {
  const double t[3] = {0, 0, 0};
  rigid_pose3d p;
  check(rigid_pose3d_from_rotation_and_translation(R.data(), t, &p));
  check(rigid_pose3d_get_yaw_pitch_roll(&p, &yaw, &pitch, &roll));
}
inline void TPose3D::fromHomogeneousMatrix(const CMatrixDouble44& HG) {
  rigid_pose3d p;
  check(rigid_pose3d_from_homogeneous_matrix(HG.data(), &p));
  *this = tpose_of(p);
}
inline void TPose3D::composePose(const TPose3D other, TPose3D& result) const {
  const rigid_pose3d a = pose_of(*this), b = pose_of(other);
  rigid_pose3d r;
  check(rigid_pose3d_compose_from(&a, &b, &r));
  result = tpose_of(r);
}
inline void TPose3D::getRotationMatrix(CMatrixDouble33& R) const {
  const rigid_pose3d p = pose_of(*this);
  for (int i = 0; i < 9; i++) R.data()[i] = p.rot[i];
}
inline void TPose3D::getHomogeneousMatrix(CMatrixDouble44& HG) const {
  const rigid_pose3d p = pose_of(*this);
  check(rigid_pose3d_get_homogeneous_matrix(&p, HG.data()));
}
inline void TPose3D::getInverseHomogeneousMatrix(CMatrixDouble44& HG) const {
  const rigid_pose3d p = pose_of(*this);
  check(rigid_pose3d_get_inverse_homogeneous_matrix(&p, HG.data()));
}
inline void TPose3D::composePoint(const TPoint3D& l, TPoint3D& g) const {
  const rigid_pose3d p = pose_of(*this);
  const rigid_point3d a = {l.x, l.y, l.z};
  rigid_point3d b;
  check(rigid_pose3d_compose_point(&p, &a, &b, nullptr, nullptr, nullptr, 0));
  g = {b.x, b.y, b.z};
}
inline void TPose3D::inverseComposePoint(const TPoint3D& g, TPoint3D& l) const {
  const rigid_pose3d p = pose_of(*this);
  const rigid_point3d a = {g.x, g.y, g.z};
  rigid_point3d b;
  check(rigid_pose3d_inverse_compose_point(&p, &a, &b, nullptr, nullptr, nullptr));
  l = {b.x, b.y, b.z};
}

/** MRPT's flag for an uninitialized quaternion. */
enum TConstructorFlags_Quaternions { UNINITIALIZED_QUATERNION = 0 };

/** A quaternion `r + x i + y j + z k` (MRPT `CQuaternion<double>`): a 4-vector
 * `[r x y z]` (MRPT's order) with the quaternion members. */
template <typename T>
class CQuaternion : public CVectorFixed<T, 4> {
  static_assert(std::is_same<T, double>::value, "rigid's quaternions hold doubles");
  using V = CVectorFixed<T, 4>;

 public:
  /** The identity (1, 0, 0, 0). */
  CQuaternion() : V(UNINITIALIZED_MATRIX) { set({1, 0, 0, 0}); }
  /** Uninitialized, as MRPT's (here zero). */
  explicit CQuaternion(TConstructorFlags_Quaternions) {}
  /** (r, x, y, z), flipped to r ≥ 0; throws unless |‖q‖² − 1| < 1e-3, as MRPT. */
  CQuaternion(double r_, double x_, double y_, double z_) : V(UNINITIALIZED_MATRIX) {
    set({r_, x_, y_, z_});
    ensurePositiveRealPart();
    if (!(std::fabs(normSqr() - 1.0) < 1e-3))
      throw std::logic_error("Initialization data for quaternion is not normalized");
  }
  /** From a 4-vector `[r x y z]`, as it is. */
  template <class O>
  CQuaternion(const Eigen::MatrixBase<O>& v) : V(v) {}
  /** Assigns a 4-vector `[r x y z]`. */
  template <class O>
  CQuaternion& operator=(const Eigen::MatrixBase<O>& v) {
    V::operator=(v);
    return *this;
  }
  /** Scalar part. */
  T r() const { return (*this)[0]; }
  /** Scalar part (MRPT's alias). */
  T w() const { return (*this)[0]; }
  /** i component. */
  T x() const { return (*this)[1]; }
  /** j component. */
  T y() const { return (*this)[2]; }
  /** k component. */
  T z() const { return (*this)[3]; }
  /** Scalar part, writable. */
  T& r() { return (*this)[0]; }
  /** Scalar part, writable. */
  T& w() { return (*this)[0]; }
  /** i component, writable. */
  T& x() { return (*this)[1]; }
  /** j component, writable. */
  T& y() { return (*this)[2]; }
  /** k component, writable. */
  T& z() { return (*this)[3]; }
  /** Sets the scalar part. */
  void r(T v) { (*this)[0] = v; }
  /** Sets the scalar part. */
  void w(T v) { (*this)[0] = v; }
  /** Sets the i component. */
  void x(T v) { (*this)[1] = v; }
  /** Sets the j component. */
  void y(T v) { (*this)[2] = v; }
  /** Sets the k component. */
  void z(T v) { (*this)[3] = v; }
  /** Negates every component if r < 0 (r = 0 left alone). */
  void ensurePositiveRealPart() {
    if (r() < 0) *this = CQuaternion(-this->asEigen());
  }
  /** ‖q‖². */
  double normSqr() const { return this->asEigen().squaredNorm(); }
  /** q/‖q‖ with r ≥ 0 (`rigid_quaternion_normalize`). */
  void normalize() { apply(rigid_quaternion_normalize); }
  /** `this = normalize(q1 ⊗ q2)`, r ≥ 0 (`rigid_quaternion_cross_product`). */
  void crossProduct(const CQuaternion& q1, const CQuaternion& q2) {
    const rigid_quaternion a = q1.c(), b = q2.c();
    rigid_quaternion o;
    check(rigid_quaternion_cross_product(&a, &b, &o));
    set(o);
  }
  /** `g = R(q/‖q‖) l` (`rigid_quaternion_rotate_point`). */
  void rotatePoint(double lx, double ly, double lz, double& gx, double& gy, double& gz) const {
    const rigid_quaternion q = c();
    rigid_point3d l = {lx, ly, lz}, g;
    check(rigid_quaternion_rotate_point(&q, &l, &g));
    gx = g.x, gy = g.y, gz = g.z;
  }
  /** `l = R(q/‖q‖)ᵀ g` (`rigid_quaternion_inverse_rotate_point`). */
  void inverseRotatePoint(double gx, double gy, double gz, double& lx, double& ly, double& lz) const {
    const rigid_quaternion q = c();
    rigid_point3d g = {gx, gy, gz}, l;
    check(rigid_quaternion_inverse_rotate_point(&q, &g, &l));
    lx = l.x, ly = l.y, lz = l.z;
  }
  /** R(q/‖q‖) (`rigid_quaternion_rotation_matrix`). */
  void rotationMatrix(CMatrixDouble33& m) const {
    const rigid_quaternion q = c();
    check(rigid_quaternion_rotation_matrix(&q, m.data()));
  }
  /** R(q/‖q‖) (`rigid_quaternion_rotation_matrix`). */
  template <class MATRIX = CMatrixDouble33>
  MATRIX rotationMatrix() const {
    CMatrixDouble33 m(UNINITIALIZED_MATRIX);
    rotationMatrix(m);
    return MATRIX(m);
  }
  /** (r, −x, −y, −z), inline as MRPT's where the four numbers are finite
   * (`rigid_quaternion_conj`, called otherwise for its status). */
  void conj(CQuaternion& out) const {
    const double r = (*this)[0], x = (*this)[1], y = (*this)[2], z = (*this)[3];
    // Finite only where each is (a sum that overflows takes the C path).
    if (std::fabs(r) + std::fabs(x) + std::fabs(y) + std::fabs(z) <= std::numeric_limits<double>::max())
      out.set({r, -x, -y, -z});
    else
      conj_checked(*this, out);
  }
  /** (r, −x, −y, −z). */
  CQuaternion conj() const {
    CQuaternion out(UNINITIALIZED_QUATERNION);
    conj(out);
    return out;
  }
  /** roll, pitch, yaw of q/‖q‖, MRPT's argument order (`rigid_quaternion_rpy_and_jacobian`). */
  void rpy(double& roll, double& pitch, double& yaw) const {
    const rigid_quaternion q = c();
    check(rigid_quaternion_rpy_and_jacobian(&q, &roll, &pitch, &yaw, nullptr));
  }
  /** roll, pitch, yaw and the 3x4 Jacobian, rows (yaw, pitch, roll) (`rigid_quaternion_rpy_and_jacobian`). */
  template <class MATRIX = CMatrixFixed<double, 3, 4>>
  void rpy_and_jacobian(double& roll, double& pitch, double& yaw, MATRIX* out_dr_dq = nullptr,
                        bool resize_out_dr_dq_to3x4 = true) const {
    const rigid_quaternion q = c();
    CMatrixFixed<double, 3, 4> J(UNINITIALIZED_MATRIX);
    check(rigid_quaternion_rpy_and_jacobian(&q, &roll, &pitch, &yaw, out_dr_dq ? J.data() : nullptr));
    if (out_dr_dq) {
      if (resize_out_dr_dq_to3x4) out_dr_dq->resize(3, 4);
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++) (*out_dr_dq)(i, j) = J(i, j);
    }
  }
  /** The rotation vector θu into `out`, resized to 3 as MRPT's (`rigid_quaternion_ln`). */
  template <class ARRAYLIKE3>
  void ln(ARRAYLIKE3& out) const {
    rigid::detail::fit_vector<3>(out);
    ln_noresize(out);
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
    const double w[3] = {double(v[0]), double(v[1]), double(v[2])};
    rigid_quaternion o;
    check(rigid_quaternion_exp(w, &o));
    set(o);
  }
  /** exp(v) (`rigid_quaternion_exp`). */
  template <class ARRAYLIKE3>
  static CQuaternion exp(const ARRAYLIKE3& v) {
    CQuaternion q(UNINITIALIZED_QUATERNION);
    q.fromRodriguesVector(v);
    return q;
  }
  /** `this = exp(v)` into `out` (MRPT's static-into form). */
  template <class ARRAYLIKE3>
  static void exp(const ARRAYLIKE3& v, CQuaternion& out) {
    out.fromRodriguesVector(v);
  }
  /** `ln` into the first three entries of `out`, not resized (MRPT `ln_noresize`;
   * throws if `out` has fewer than 3). */
  template <class ARRAYLIKE3>
  void ln_noresize(ARRAYLIKE3& out) const {
    if constexpr (rigid::detail::has_size<ARRAYLIKE3>::value) {
      if (std::size_t(out.size()) < 3) throw std::length_error("rigid: the output vector is too short");
    }
    const rigid_quaternion q = c();
    double w[3];
    check(rigid_quaternion_ln(&q, w));
    out[0] = w[0], out[1] = w[1], out[2] = w[2];
  }
  /** R(q/‖q‖) into `m` (MRPT's non-resizing variant). */
  template <class MATRIXLIKE>
  void rotationMatrixNoResize(MATRIXLIKE& m) const {
    if (std::size_t(m.rows()) < 3 || std::size_t(m.cols()) < 3)
      throw std::length_error("rigid: the output matrix is too small");
    CMatrixDouble33 r(UNINITIALIZED_MATRIX);
    rotationMatrix(r);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) m(i, j) = r(i, j);
  }
  /** The components times `s` (MRPT `operator*`). */
  CQuaternion operator*(double s) const { return CQuaternion(typename V::Base(this->asEigen() * s)); }
  /** q − o, as 4-vectors (MRPT). */
  CQuaternion operator-(const CQuaternion& o) const { return CQuaternion(typename V::Base(this->asEigen() - o.asEigen())); }
  /** q + o, as 4-vectors (MRPT). */
  CQuaternion operator+(const CQuaternion& o) const { return CQuaternion(typename V::Base(this->asEigen() + o.asEigen())); }
  /** ∂(q/‖q‖)/∂q, 4x4 (`rigid_quaternion_normalization_jacobian`). */
  template <class MATRIX>
  void normalizationJacobian(MATRIX& J) const {
    const rigid_quaternion q = c();
    CMatrixFixed<double, 4, 4> j(UNINITIALIZED_MATRIX);
    check(rigid_quaternion_normalization_jacobian(&q, j.data()));
    rigid::detail::fit_matrix<4, 4>(J);
    for (int r = 0; r < 4; r++)
      for (int k = 0; k < 4; k++) J(r, k) = j(r, k);
  }
  /** The C record. */
  rigid_quaternion c() const { return {(*this)[0], (*this)[1], (*this)[2], (*this)[3]}; }
  /** From the C record, as it is. */
  static CQuaternion from_c(const rigid_quaternion& q) {
    CQuaternion out(UNINITIALIZED_QUATERNION);
    out.set(q);
    return out;
  }

 private:
  void set(const rigid_quaternion& q) {
    (*this)[0] = q.qr, (*this)[1] = q.qx, (*this)[2] = q.qy, (*this)[3] = q.qz;
  }
  RIGID_HPP_COLD static void conj_checked(const CQuaternion& in, CQuaternion& out) {
    const rigid_quaternion q = in.c();
    rigid_quaternion o;
    check(rigid_quaternion_conj(&q, &o));
    out.set(o);
  }
  void apply(rigid_status (*f)(const rigid_quaternion*, rigid_quaternion*)) {
    const rigid_quaternion q = c();
    rigid_quaternion o;
    check(f(&q, &o));
    set(o);
  }
};

template <class QUAT>
void TPose3D::getAsQuaternion(QUAT& q, optional_ref<CMatrixFixed<double, 4, 3>> out_dq_dr) const {
  const rigid_pose3d p = pose_of(*this);
  rigid_quaternion c;
  check(rigid_pose3d_get_as_quaternion(&p, &c, out_dq_dr ? out_dq_dr->get().data() : nullptr));
  q = QUAT::from_c(c);
}

/** MRPT `CQuaternionDouble`. */
using CQuaternionDouble = CQuaternion<double>;

/** MRPT `mrpt::math::slerp(q0, q1, t, q)`, t ∈ [0, 1] (`rigid_quaternion_slerp`). */
template <typename T>
void slerp(const CQuaternion<T>& q0, const CQuaternion<T>& q1, double t, CQuaternion<T>& q) {
  const rigid_quaternion a = q0.c(), b = q1.c();
  rigid_quaternion r;
  check(rigid_quaternion_slerp(&a, &b, t, &r));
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

/** MRPT's random-number API (`mrpt::random`), over `rigid::random_engine()`. */
namespace random {

/** A pseudo-random generator with MRPT's draws (MRPT `CRandomGenerator`; any
 * good generator: MRPT's own sequence is not reproduced). The one of
 * `getRandomGenerator()` draws from this thread's `rigid::random_engine()`, as
 * the PDFs' samplers do. */
class CRandomGenerator {
 public:
  /** A generator of its own, seeded with 5489. */
  CRandomGenerator() : m_own(5489u) {}
  /** A generator of its own, seeded with `seed`. */
  explicit CRandomGenerator(uint64_t seed) : m_own(seed) {}
  /** Reseeds (MRPT `randomize(seed)`). */
  void randomize(uint64_t seed) { engine().seed(seed); }
  /** Reseeds from the clock (MRPT `randomize()`). */
  void randomize() { randomize(uint64_t(std::chrono::steady_clock::now().time_since_epoch().count())); }
  /** A uniform 32-bit integer (MRPT `drawUniform32bit`). */
  uint32_t drawUniform32bit() { return uint32_t(engine()() >> 32); }
  /** A uniform draw in [min, max) (MRPT `drawUniform`). */
  template <typename T, typename U, typename V>
  T drawUniform(U min_val, V max_val) {
    return T(std::uniform_real_distribution<double>(double(min_val), double(max_val))(engine()));
  }
  /** A uniform draw in [min, max) (MRPT `drawUniform`). */
  double drawUniform(double min_val, double max_val) {
    return std::uniform_real_distribution<double>(min_val, max_val)(engine());
  }
  /** A standard-normal draw (MRPT `drawGaussian1D_normalized`). */
  double drawGaussian1D_normalized() { return std::normal_distribution<double>(0.0, 1.0)(engine()); }
  /** A normal draw (MRPT `drawGaussian1D`). */
  double drawGaussian1D(double mean, double std) { return mean + std * drawGaussian1D_normalized(); }
  /** Every entry of `m` a normal draw (MRPT `drawGaussian1DMatrix`). */
  template <class MAT>
  void drawGaussian1DMatrix(MAT& m, double mean = 0, double std = 1) {
    for (Eigen::Index i = 0; i < Eigen::Index(m.rows()); i++)
      for (Eigen::Index j = 0; j < Eigen::Index(m.cols()); j++) m(i, j) = drawGaussian1D(mean, std);
  }
  /** Every entry of `v` a normal draw (MRPT `drawGaussian1DVector`). */
  template <class VEC>
  void drawGaussian1DVector(VEC& v, double mean = 0, double std = 1) {
    for (std::size_t i = 0; i < std::size_t(v.size()); i++) v[i] = drawGaussian1D(mean, std);
  }
  /** Every entry of `m` a uniform draw in [min, max) (MRPT `drawUniformMatrix`). */
  template <class MAT>
  void drawUniformMatrix(MAT& m, double min_val = 0, double max_val = 1) {
    for (Eigen::Index i = 0; i < Eigen::Index(m.rows()); i++)
      for (Eigen::Index j = 0; j < Eigen::Index(m.cols()); j++) m(i, j) = drawUniform(min_val, max_val);
  }
  /** A draw of N(mean, cov) by the Cholesky factor of `cov` (positive
   * semi-definite: LDLᵀ); zero mean without `mean` (MRPT `drawGaussianMultivariate`). */
  template <class VEC, class COV>
  void drawGaussianMultivariate(VEC& out, const COV& cov, const VEC* mean = nullptr) {
    const Eigen::Index n = Eigen::Index(cov.rows());
    const Eigen::MatrixXd L = factor(cov);
    Eigen::VectorXd z(n);
    for (Eigen::Index i = 0; i < n; i++) z[i] = drawGaussian1D_normalized();
    const Eigen::VectorXd y = L * z;
    out.resize(std::size_t(n));
    for (Eigen::Index i = 0; i < n; i++) out[std::size_t(i)] = y[i] + (mean ? double((*mean)[std::size_t(i)]) : 0.0);
  }
  /** N draws of N(mean, cov) (MRPT `drawGaussianMultivariateMany`). */
  template <class VEC, class COV>
  void drawGaussianMultivariateMany(std::vector<VEC>& out, std::size_t N, const COV& cov, const VEC* mean = nullptr) {
    out.resize(N);
    for (auto& v : out) drawGaussianMultivariate(v, cov, mean);
  }
  /** The engine the draws come from. */
  std::mt19937_64& engine() { return m_global ? random_engine() : m_own; }

 private:
  template <class COV>
  static Eigen::MatrixXd factor(const COV& cov) {
    const Eigen::MatrixXd c = cov;
    Eigen::LDLT<Eigen::MatrixXd> ldlt(c);
    if (ldlt.info() != Eigen::Success || (ldlt.vectorD().array() < -1e-12 * c.diagonal().cwiseAbs().maxCoeff()).any())
      throw std::logic_error("drawGaussianMultivariate: covariance not positive semi-definite");
    const Eigen::VectorXd d = ldlt.vectorD().cwiseMax(0.0).cwiseSqrt();
    Eigen::MatrixXd L = ldlt.matrixL();
    L = ldlt.transpositionsP().transpose() * (L * d.asDiagonal());
    return L;
  }
  friend CRandomGenerator& getRandomGenerator();
  struct global_tag {};
  explicit CRandomGenerator(global_tag) : m_global(true) {}
  bool m_global = false;
  std::mt19937_64 m_own;
};

/** This thread's generator, over `rigid::random_engine()` (MRPT `getRandomGenerator`). */
inline CRandomGenerator& getRandomGenerator() {
  thread_local CRandomGenerator g{CRandomGenerator::global_tag{}};
  return g;
}
/** Reseeds this thread's generator (MRPT `mrpt::random::Randomize`). */
inline void Randomize(uint32_t seed) { getRandomGenerator().randomize(seed); }

}  // namespace random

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
    const rigid_quaternion c = q.c();
    check(rigid_pose3d_from_quaternion_and_translation(&c, x, y, z, &m_p));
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
  /** `[r11 r21 r31 r12 … r33 tx ty tz]`, R by columns: the record's numbers
   * copied inline, as MRPT's (those of `rigid_pose3d_get_as_12_vector`). */
  template <class ARRAYORVECTOR>
  void getAs12Vector(ARRAYORVECTOR& vec12) const {
    rigid::detail::fit_vector<12>(vec12);
    const double* r = m_p.rot;  // row-major; written by columns, unrolled as MRPT's
    vec12[0] = r[0], vec12[1] = r[3], vec12[2] = r[6];
    vec12[3] = r[1], vec12[4] = r[4], vec12[5] = r[7];
    vec12[6] = r[2], vec12[7] = r[5], vec12[8] = r[8];
    vec12[9] = m_p.x, vec12[10] = m_p.y, vec12[11] = m_p.z;
  }
  /** From a 12-vector in `getAs12Vector`'s order, R stored as given, as MRPT
   * (its numeric Jacobians perturb single entries): only finiteness is checked;
   * the C function `rigid_pose3d_from_12_vector` also checks R. */
  template <class ARRAYORVECTOR>
  void setFrom12Vector(const ARRAYORVECTOR& vec12) {
    rigid_pose3d p = RIGID_POSE3D_IDENTITY_VALUE();
    for (int k = 0; k < 12; k++)
      if (!std::isfinite(double(vec12[k]))) throw status_error(RIGID_STATUS_NON_FINITE);
    for (int c = 0; c < 3; c++)
      for (int r = 0; r < 3; r++) p.rot[r * 3 + c] = vec12[c * 3 + r];
    p.x = vec12[9], p.y = vec12[10], p.z = vec12[11];
    m_p = p;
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
    const rigid_quaternion c = q.c();
    check(rigid_pose3d_from_quaternion_and_translation(&c, v[0], v[1], v[2], &m_p));
  }
  /** The translation. */
  TPoint3D translation() const { return TPoint3D(m_p.x, m_p.y, m_p.z); }
  /** This pose (MRPT's interface shared with the PDFs). */
  const CPose3D& getPoseMean() const { return *this; }
  /** A 3D pose: true. */
  static constexpr bool is_3D() { return true; }
  /** Rotation parameters, 3 (MRPT `rotation_dimensions`). */
  static constexpr std::size_t rotation_dimensions = 3;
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
  /** ‖t − b.t‖², inline as MRPT's: the formula of `rigid_pose3d_sqr_distance_to`,
   * which it calls where the result is not finite (a status then). */
  double sqrDistanceTo(const CPose3D& b) const {
    const double d = detail::sqr3(m_p.x - b.m_p.x, m_p.y - b.m_p.y, m_p.z - b.m_p.z);
    return std::isfinite(d) ? d : detail::scalar_call(rigid_pose3d_sqr_distance_to, &m_p, &b.m_p);
  }
  /** ‖t − b.t‖, inline as MRPT's: the formula of `rigid_pose3d_distance_to`,
   * which it calls for the rescaled norm beyond the plain one's range. */
  double distanceTo(const CPose3D& b) const {
    const double s = detail::sqr3(m_p.x - b.m_p.x, m_p.y - b.m_p.y, m_p.z - b.m_p.z);
    return detail::plain_square(s) ? std::sqrt(s) : detail::scalar_call(rigid_pose3d_distance_to, &m_p, &b.m_p);
  }
  /** ‖t − (ax, ay, az)‖, inline as MRPT's (`rigid_pose3d_distance3d_to` beyond the plain range). */
  double distance3DTo(double ax, double ay, double az) const {
    const double s = detail::sqr3(m_p.x - ax, m_p.y - ay, m_p.z - az);
    return detail::plain_square(s) ? std::sqrt(s) : detail::scalar_call(rigid_pose3d_distance3d_to, &m_p, ax, ay, az);
  }
  /** ‖t‖, inline (`rigid_pose3d_norm` beyond the plain range). */
  double norm() const {
    const double s = detail::sqr3(m_p.x, m_p.y, m_p.z);
    return detail::plain_square(s) ? std::sqrt(s) : detail::scalar_call(rigid_pose3d_norm, &m_p);
  }
  /** The distance of the 6-vectors `[x y z yaw pitch roll]`, each angle
   * difference by `wrapToPi`: inline as MRPT's where both poses have cached
   * angles (the formula of `rigid_pose3d_distance_euclidean_6d`, which it
   * calls otherwise and for the rescaled norm beyond the plain range). */
  double distanceEuclidean6D(const CPose3D& o) const {
    if (m_p.ypr_cached == 1 && o.m_p.ypr_cached == 1) {
      const double a = math::wrapToPi(o.m_p.yaw - m_p.yaw), b = math::wrapToPi(o.m_p.pitch - m_p.pitch),
                   c = math::wrapToPi(o.m_p.roll - m_p.roll);
      const double s = detail::sqr3(o.m_p.x - m_p.x, o.m_p.y - m_p.y, o.m_p.z - m_p.z) + a * a + b * b + c * c;
      if (detail::plain_square(s)) return std::sqrt(s);
    }
    return detail::scalar_call(rigid_pose3d_distance_euclidean_6d, &m_p, &o.m_p);
  }
  /** Range, yaw and pitch of `point` seen from this pose (`rigid_pose3d_spherical_coordinates`). */
  void sphericalCoordinates(const TPoint3D& point, double& out_range, double& out_yaw, double& out_pitch) const {
    const rigid_point3d g = {point.x, point.y, point.z};
    check(rigid_pose3d_spherical_coordinates(&m_p, &g, &out_range, &out_yaw, &out_pitch));
  }
  /** Pitch and roll within `tolerance` of 0 or ±π: inline on cached angles, as
   * MRPT's (the formula of `rigid_pose3d_is_horizontal`, called otherwise). */
  bool isHorizontal(double tolerance = 0) const {
    if (m_p.ypr_cached == 1 && std::isfinite(tolerance)) {
      const double p = std::fabs(m_p.pitch), r = m_p.roll;
      return (p <= tolerance || M_PI - p <= tolerance) &&
             (std::fabs(r) <= tolerance || std::fabs(math::wrapToPi(r - M_PI)) <= tolerance);
    }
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
  /** From a C record, as it is: a valid one (as rigid's functions write them),
   * which the inline members trust. */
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
  template <class M>
  static double* data_of(optional_ref<M>& m) {
    return m ? m->get().data() : nullptr;
  }
  double ypr(int i) const {
    if (m_p.ypr_cached == 1) return i == 0 ? m_p.yaw : i == 1 ? m_p.pitch : m_p.roll;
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

/** MRPT's equality: translations exactly equal, rotations within 1e-6
 * entry-wise; inline as MRPT's (`rigid_pose3d_equal`'s rule, called where a
 * translation is not finite, for its status; the rotation, which only rigid's
 * functions write, is trusted). */
inline bool operator==(const CPose3D& a, const CPose3D& b) {
  const rigid_pose3d &p = a.c(), &q = b.c();
  if (p.x == q.x && p.y == q.y && p.z == q.z) {
    if (std::isfinite(p.x + p.y + p.z)) {
      double largest = 0;
      for (int k = 0; k < 9; k++) {
        const double d = std::fabs(p.rot[k] - q.rot[k]);
        largest = d > largest ? d : largest;
      }
      return largest < 1e-6;
    }
  } else if (std::isfinite((p.x - q.x) + (p.y - q.y) + (p.z - q.z))) {
    return false;  // each difference finite (a non-finite one makes the sum non-finite)
  }
  return detail::flag_call(rigid_pose3d_equal, &p, &q, 0.0, 1e-6);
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
    const rigid_quaternion c = q.c();
    check(rigid_pose3d_quat_from_xyz_quaternion(x, y, z, &c, cp()));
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
  /** Rotation parameters as MRPT counts them, 3 (MRPT `rotation_dimensions`). */
  static constexpr std::size_t rotation_dimensions = 3;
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
  /** ‖t − b.t‖², inline on the translations as MRPT's (`rigid_pose3d_quat_sqr_distance_to`
   * where the result is not finite). */
  double sqrDistanceTo(const CPose3DQuat& b) const {
    const double d = detail::sqr3(m_x - b.m_x, m_y - b.m_y, m_z - b.m_z);
    return std::isfinite(d) ? d : detail::scalar_call(rigid_pose3d_quat_sqr_distance_to, cp(), b.cp());
  }
  /** ‖t − b.t‖, inline as MRPT's (`rigid_pose3d_quat_distance_to` beyond the plain range). */
  double distanceTo(const CPose3DQuat& b) const {
    const double s = detail::sqr3(m_x - b.m_x, m_y - b.m_y, m_z - b.m_z);
    return detail::plain_square(s) ? std::sqrt(s) : detail::scalar_call(rigid_pose3d_quat_distance_to, cp(), b.cp());
  }
  /** ‖t − (ax, ay, az)‖, inline as MRPT's (`rigid_pose3d_quat_distance3d_to` beyond the plain range). */
  double distance3DTo(double ax, double ay, double az) const {
    const double s = detail::sqr3(m_x - ax, m_y - ay, m_z - az);
    return detail::plain_square(s) ? std::sqrt(s) : detail::scalar_call(rigid_pose3d_quat_distance3d_to, cp(), ax, ay, az);
  }
  /** ‖t‖, inline (`rigid_pose3d_quat_norm` beyond the plain range). */
  double norm() const {
    const double s = detail::sqr3(m_x, m_y, m_z);
    return detail::plain_square(s) ? std::sqrt(s) : detail::scalar_call(rigid_pose3d_quat_norm, cp());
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
  double m_x, m_y, m_z;
  CQuaternionDouble m_quat;
};

/** `−p`, the inverse pose. */
inline CPose3DQuat operator-(const CPose3DQuat& p) {
  CPose3DQuat out = p;
  out.inverse();
  return out;
}

/** MRPT's equality: all 7 numbers exactly equal (`rigid_pose3d_quat_equal`,
 * tolerance 0), inline where the C function would return OK (every number
 * finite, no zero quaternion); the C function otherwise, which throws its
 * status. */
inline bool operator==(const CPose3DQuat& a, const CPose3DQuat& b) {
  const rigid_pose3d_quat &p = *a.cp(), &q = *b.cp();
  // Σ|Δ| is finite only where all 14 numbers are (∞ − ∞ and NaN give NaN,
  // ∞ − x gives ∞; a difference that overflows takes the C path), and then 0
  // only where each pair is equal (with subnormals, x − y = 0 only for x = y).
  const double d = std::fabs(p.x - q.x) + std::fabs(p.y - q.y) + std::fabs(p.z - q.z) + std::fabs(p.qr - q.qr) +
                   std::fabs(p.qx - q.qx) + std::fabs(p.qy - q.qy) + std::fabs(p.qz - q.qz);
  const double np = std::fabs(p.qr) + std::fabs(p.qx) + std::fabs(p.qy) + std::fabs(p.qz);
  const double nq = std::fabs(q.qr) + std::fabs(q.qx) + std::fabs(q.qy) + std::fabs(q.qz);
  // Bitwise, not short-circuit: no branch on the data but this one.
  if ((d <= std::numeric_limits<double>::max()) & (np > 0) & (nq > 0)) return d == 0;
  return detail::flag_call(rigid_pose3d_quat_equal, a.cp(), b.cp(), 0.0);
}
/** Not `==`. */
inline bool operator!=(const CPose3DQuat& a, const CPose3DQuat& b) { return !(a == b); }

inline CPose3D::CPose3D(const CPose3DQuat& p) { check(rigid_pose3d_from_pose3d_quat(p.cp(), &m_p)); }

/** A 3D point (MRPT `CPoint3D`): its coordinates in `m_coords`, composed with
 * poses by `+` and `-`. */
class CPoint3D {
 public:
  /** (x, y, z). */
  CPoint3D(double x = 0, double y = 0, double z = 0) : m_coords(std::array<double, 3>{x, y, z}.data()) {}
  /** From a `TPoint3D`. */
  explicit CPoint3D(const TPoint3D& p) : CPoint3D(p.x, p.y, p.z) {}
  /** The translation of a pose (MRPT). */
  explicit CPoint3D(const CPose3D& p) : CPoint3D(p.x(), p.y(), p.z()) {}
  /** x. */
  double x() const { return m_coords[0]; }
  /** y. */
  double y() const { return m_coords[1]; }
  /** z. */
  double z() const { return m_coords[2]; }
  /** x, writable. */
  double& x() { return m_coords[0]; }
  /** y, writable. */
  double& y() { return m_coords[1]; }
  /** z, writable. */
  double& z() { return m_coords[2]; }
  /** Sets x. */
  void x(double v) { m_coords[0] = v; }
  /** Sets y. */
  void y(double v) { m_coords[1] = v; }
  /** Sets z. */
  void z(double v) { m_coords[2] = v; }
  /** Coordinate i (0, 1, 2). */
  double& operator[](std::size_t i) { return m_coords[Eigen::Index(at(i))]; }
  /** Coordinate i (0, 1, 2). */
  double operator[](std::size_t i) const { return m_coords[Eigen::Index(at(i))]; }
  /** Number of coordinates, 3. */
  static constexpr std::size_t size() { return 3; }
  /** A 3D point: true. */
  static constexpr bool is3DPoseOrPoint() { return true; }
  /** Not a PDF: false. */
  static constexpr bool is_PDF() { return false; }
  /** `[x y z]` (MRPT `asVectorVal`). */
  math::CVectorFixedDouble<3> asVectorVal() const { return m_coords; }
  /** `[x y z]` into `v` (MRPT `asVector`). */
  void asVector(math::CVectorFixedDouble<3>& v) const { v = m_coords; }
  /** As a `TPoint3D`. */
  TPoint3D asTPoint() const { return {x(), y(), z()}; }
  /** ‖p‖. */
  double norm() const { return m_coords.norm(); }
  /** ‖p − o‖ (MRPT `distanceTo`). */
  double distanceTo(const CPoint3D& o) const { return (m_coords - o.m_coords).norm(); }
  /** ‖p − o‖ to a pose's translation (MRPT `distanceTo`). */
  double distanceTo(const CPose3D& o) const { return std::sqrt(distance3DToSquare(o.x(), o.y(), o.z())); }
  /** ‖p − (ax, ay, az)‖ (MRPT `distance3DTo`). */
  double distance3DTo(double ax, double ay, double az) const { return std::sqrt(distance3DToSquare(ax, ay, az)); }
  /** ‖p − (ax, ay, az)‖² (MRPT `distance3DToSquare`). */
  double distance3DToSquare(double ax, double ay, double az) const {
    return square(x() - ax) + square(y() - ay) + square(z() - az);
  }
  /** ‖(x, y) − (ax, ay)‖ (MRPT `distance2DTo`). */
  double distance2DTo(double ax, double ay) const { return std::hypot(x() - ax, y() - ay); }
  /** ‖p − o‖² (MRPT `sqrDistanceTo`). */
  double sqrDistanceTo(const CPoint3D& o) const { return (m_coords - o.m_coords).squaredNorm(); }
  /** Δx² + Δy² to (ax, ay) (MRPT `distance2DToSquare`). */
  double distance2DToSquare(double ax, double ay) const { return square(x() - ax) + square(y() - ay); }
  /** Adds `b`'s x, y, z (MRPT `AddComponents`). */
  template <class OTHER>
  void AddComponents(const OTHER& b) {
    x() += b.x(), y() += b.y(), z() += b.z();
  }
  /** Scales the coordinates (MRPT `operator*=`). */
  void operator*=(double s) { m_coords *= s; }
  /** x += v. */
  void x_incr(double v) { x() += v; }
  /** y += v. */
  void y_incr(double v) { y() += v; }
  /** A 3D point: true. */
  static constexpr bool is_3D() { return true; }
  /** Never empty. */
  static constexpr bool empty() { return false; }
  /** 3. */
  static constexpr std::size_t max_size() { return 3; }
  /** Only 3 is valid (MRPT asserts it). */
  static void resize(std::size_t n) {
    if (n != 3) throw std::logic_error("CPoint3D has 3 components");
  }
  /** This object (MRPT's CRTP accessor). */
  const CPoint3D& derived() const { return *this; }
  /** `[I | p]` (MRPT `getHomogeneousMatrix`). */
  void getHomogeneousMatrix(math::CMatrixDouble44& m) const {
    m.setIdentity();
    m(0, 3) = x(), m(1, 3) = y(), m(2, 3) = z();
  }
  /** `[I | p]`. */
  template <class MATRIX44 = math::CMatrixDouble44>
  MATRIX44 getHomogeneousMatrixVal() const {
    MATRIX44 m;
    getHomogeneousMatrix(m);
    return m;
  }
  /** `[I | −p]` (MRPT `getInverseHomogeneousMatrix`). */
  void getInverseHomogeneousMatrix(math::CMatrixDouble44& m) const {
    m.setIdentity();
    m(0, 3) = -x(), m(1, 3) = -y(), m(2, 3) = -z();
  }
  /** `[I | −p]`. */
  template <class MATRIX44 = math::CMatrixDouble44>
  MATRIX44 getInverseHomogeneousMatrixVal() const {
    MATRIX44 m;
    getInverseHomogeneousMatrix(m);
    return m;
  }
  /** p + o. */
  CPoint3D operator+(const CPoint3D& o) const { return {x() + o.x(), y() + o.y(), z() + o.z()}; }
  /** p − o. */
  CPoint3D operator-(const CPoint3D& o) const { return {x() - o.x(), y() - o.y(), z() - o.z()}; }
  /** The point in the frame of pose `b`: `b⁻¹ ⊕ p` (MRPT `CPoint3D - CPose3D`; `rigid_pose3d_inverse_compose_point`). */
  CPoint3D operator-(const CPose3D& b) const {
    CPoint3D l;
    b.inverseComposePoint(x(), y(), z(), l.x(), l.y(), l.z());
    return l;
  }
  /** `b⁻¹ ⊕ p` for a quaternion pose (`rigid_pose3d_quat_inverse_compose_point`). */
  CPoint3D operator-(const CPose3DQuat& b) const;
  /** The pose (x, y, z) + b's translation, b's rotation (MRPT `CPoint3D + CPose3D`). */
  CPose3D operator+(const CPose3D& b) const {
    CPose3D out = b;
    out.x() += x(), out.y() += y(), out.z() += z();
    return out;
  }
  /** Exactly equal coordinates. */
  bool operator==(const CPoint3D& o) const { return x() == o.x() && y() == o.y() && z() == o.z(); }
  /** Not `==`. */
  bool operator!=(const CPoint3D& o) const { return !(*this == o); }
  /** `[x y z]`, `%f` (MRPT `asString`). */
  std::string asString() const { return asTPoint().asString(); }
  /** From `"[x y z]"` (MRPT `fromString`; throws on a malformed text). */
  void fromString(const std::string& s) {
    math::CMatrixFixed<double, 1, 3> v;
    if (!v.fromMatlabStringFormat(s)) throw std::logic_error("CPoint3D::fromString: malformed \"" + s + "\"");
    m_coords = v.transpose();
  }
  /** The coordinates (MRPT's public member). */
  math::CVectorFixedDouble<3> m_coords;

 private:
  static std::size_t at(std::size_t i) {
    if (i > 2) throw std::out_of_range("CPoint3D: index out of range");
    return i;
  }
};

/** `a ⊕ p`: p in the world frame (MRPT `CPose3D + CPoint3D`; `rigid_pose3d_compose_point`). */
inline CPoint3D operator+(const CPose3D& a, const CPoint3D& p) {
  CPoint3D g;
  a.composePoint(p.x(), p.y(), p.z(), g.x(), g.y(), g.z());
  return g;
}
/** `a ⊕ p` for a quaternion pose (`rigid_pose3d_quat_compose_point`). */
inline CPoint3D operator+(const CPose3DQuat& a, const CPoint3D& p) {
  CPoint3D g;
  a.composePoint(p.x(), p.y(), p.z(), g.x(), g.y(), g.z());
  return g;
}
inline CPoint3D CPoint3D::operator-(const CPose3DQuat& b) const {
  CPoint3D l;
  b.inverseComposePoint(x(), y(), z(), l.x(), l.y(), l.z());
  return l;
}
/** `(x,y,z)` in the stream's format, as MRPT's. */
inline std::ostream& operator<<(std::ostream& o, const CPoint3D& p) {
  return o << "(" << p[0] << "," << p[1] << "," << p[2] << ")";
}
/** `(x,y,z,yaw,pitch,roll)=(%.4f,%.4f,%.4f,%.2fdeg,%.2fdeg,%.2fdeg)`, as MRPT's. */
inline std::ostream& operator<<(std::ostream& o, const CPose3D& p) {
  char b[256];
  std::snprintf(b, sizeof b, "(x,y,z,yaw,pitch,roll)=(%.4f,%.4f,%.4f,%.2fdeg,%.2fdeg,%.2fdeg)", p.x(), p.y(), p.z(),
                RAD2DEG(p.yaw()), RAD2DEG(p.pitch()), RAD2DEG(p.roll()));
  return o << b;
}
/** `(x,y,z,qr,qx,qy,qz)=(%.4f,…)`, as MRPT's. */
inline std::ostream& operator<<(std::ostream& o, const CPose3DQuat& p) {
  char b[256];
  std::snprintf(b, sizeof b, "(x,y,z,qr,qx,qy,qz)=(%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f)", p.x(), p.y(), p.z(),
                p.quat().r(), p.quat().x(), p.quat().y(), p.quat().z());
  return o << b;
}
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

/** The base of the 6D pose PDFs (MRPT `CPose3DPDF`): what they share. */
class CPose3DPDF {
 public:
  /** ∂(x ⊕ u)/∂x and ∂(x ⊕ u)/∂u (`rigid_pose3d_pdf_jacobians_pose_composition`). */
  static void jacobiansPoseComposition(const CPose3D& x, const CPose3D& u, math::CMatrixDouble66& df_dx,
                                       math::CMatrixDouble66& df_du) {
    check(rigid_pose3d_pdf_jacobians_pose_composition(&x.c(), &u.c(), df_dx.data(), df_du.data()));
  }
  /** A 3D PDF: true. */
  static constexpr bool is_3D() { return true; }
  /** A PDF: true. */
  static constexpr bool is_PDF() { return true; }
};

/** The base of the 7D pose PDFs (MRPT `CPose3DQuatPDF`): what they share. */
class CPose3DQuatPDF {
 public:
  /** ∂(x ⊕ u)/∂x, ∂(x ⊕ u)/∂u and optionally x ⊕ u (`rigid_pose3d_quat_pdf_jacobians_pose_composition`). */
  static void jacobiansPoseComposition(const CPose3DQuat& x, const CPose3DQuat& u, math::CMatrixDouble77& df_dx,
                                       math::CMatrixDouble77& df_du, CPose3DQuat* out_x_oplus_u = nullptr) {
    check(rigid_pose3d_quat_pdf_jacobians_pose_composition(x.cp(), u.cp(), df_dx.data(), df_du.data(),
                                                           out_x_oplus_u ? out_x_oplus_u->cp() : nullptr));
  }
  /** A 3D PDF: true. */
  static constexpr bool is_3D() { return true; }
  /** A PDF: true. */
  static constexpr bool is_PDF() { return true; }
};

/** A Gaussian 3D pose (MRPT `CPose3DPDFGaussian`): `mean` and the 6x6 `cov` over
 * `x y z yaw pitch roll`; first-order propagation over the C functions. */
class CPose3DPDFGaussian : public CPose3DPDF {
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
class CPose3DQuatPDFGaussian : public CPose3DQuatPDF {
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
  CPose3DQuatPDFGaussian inverseCompositionCrossCorrelation(const CPose3DQuatPDFGaussian& pose_to) const {
    CPose3DQuatPDFGaussian out;
    check(rigid_pose3d_quat_pdf_gaussian_inverse_composition_cross_correlation(cp(), pose_to.cp(), out.cp()));
    return out;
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
class CPose3DPDFGaussianInf : public CPose3DPDF {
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
class CPose3DQuatPDFGaussianInf : public CPose3DQuatPDF {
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
/** The mean and the covariance, as MRPT's `operator<<`. */
inline std::ostream& operator<<(std::ostream& o, const CPose3DPDFGaussian& p) {
  return o << "Mean: " << p.mean << "\nCovariance:\n" << p.cov << "\n";
}
/** The mean and the covariance, as MRPT's `operator<<`. */
inline std::ostream& operator<<(std::ostream& o, const CPose3DQuatPDFGaussian& p) {
  return o << "Mean: " << p.mean << "\nCovariance:\n" << p.cov << "\n";
}
/** The mean and the information matrix, as MRPT's `operator<<`. */
inline std::ostream& operator<<(std::ostream& o, const CPose3DPDFGaussianInf& p) {
  return o << "Mean: " << p.mean << "\nInformation:\n" << p.cov_inv << "\n";
}
/** The mean and the information matrix, as MRPT's `operator<<`. */
inline std::ostream& operator<<(std::ostream& o, const CPose3DQuatPDFGaussianInf& p) {
  return o << "Mean: " << p.mean << "\nInformation:\n" << p.cov_inv << "\n";
}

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
  /** The pose of vec([R | t]), R stored as given (`CPose3D::setFrom12Vector`). */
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

/** The least-squares solver of tutorial §10 (rigid's C handle `rigid_problem`)
 * as C++ values: `Problem` owns the handle (move-only), `Options` and
 * `Summary` are the C structs with their defaults. A status other than OK
 * throws `status_error`; a malformed file throws `read_error`. */
namespace solver {

/** The solver's options with their defaults (`rigid_solver_options_default`);
 * the fields are the C struct's (`method`, `robust`, `robust_width`,
 * `max_iterations`, `cost_tolerance`, …). */
struct Options : rigid_solver_options {
  Options() : rigid_solver_options() { check(rigid_solver_options_default(this)); }
};

/** What a solve did (the C struct's fields: `initial_cost`, `final_cost`,
 * `iterations`, `accepted`, `stop`, the times, …) and its per-iteration
 * records. */
struct Summary : rigid_solver_summary {
  Summary() : rigid_solver_summary() {}
  /** One record per iteration, in order. */
  std::vector<rigid_solver_iteration> records;
  /** Why the solve stopped, as a word (`RIGID_STOP_*`). */
  const char* stop_reason() const {
    static const char* const names[] = {"gradient", "step", "cost", "max iterations", "nothing to do",
                                        "singular", "interrupted", "no decrease"};
    return stop >= 0 && stop < 8 ? names[stop] : "unknown";
  }
};

/** A file that does not parse: its status, 1-based line and message. */
class read_error : public status_error {
 public:
  /** The error `e` of status `s`. */
  read_error(rigid_status s, const rigid_read_error& e)
      : status_error(s), line_(e.line), message_(e.message, strnlen(e.message, sizeof e.message)) {}
  /** The 1-based line (0: not a line's fault). */
  std::size_t line() const noexcept { return line_; }
  /** The reader's message. */
  const std::string& message() const noexcept { return message_; }
  /** `line N: message`. */
  const char* what() const noexcept override {
    if (text_.empty()) text_ = "line " + std::to_string(line_) + ": " + message_;
    return text_.c_str();
  }

 private:
  std::size_t line_;
  std::string message_;
  mutable std::string text_;
};

/** The information Ω = diag(1/σᵢ²) of N (1 to 6) standard deviations σᵢ > 0
 * (`rigid_information_from_sigmas`). */
template <std::size_t N>
math::CMatrixFixed<double, N, N> information_from_sigmas(const std::array<double, N>& sigma) {
  static_assert(N >= 1 && N <= 6, "1 to 6 standard deviations");
  math::CMatrixFixed<double, N, N> info(math::UNINITIALIZED_MATRIX);
  check(rigid_information_from_sigmas(sigma.data(), N, info.data()));
  return info;
}
/** The 6x6 information of a relative pose from σ of x, y, z (m) and of the rotation (rad). */
inline math::CMatrixDouble66 information_from_sigmas(double sigma_t, double sigma_r) {
  return information_from_sigmas<6>({sigma_t, sigma_t, sigma_t, sigma_r, sigma_r, sigma_r});
}
/** Ω = C⁻¹ of a positive-definite N x N covariance (`rigid_information_from_covariance`). */
template <std::size_t N>
math::CMatrixFixed<double, N, N> information_from_covariance(const math::CMatrixFixed<double, N, N>& cov) {
  static_assert(N >= 1 && N <= 6, "1 to 6 rows");
  math::CMatrixFixed<double, N, N> info(math::UNINITIALIZED_MATRIX);
  check(rigid_information_from_covariance(cov.data(), N, info.data()));
  return info;
}

/** Marginal covariances of several variables from one factorization
 * (`rigid_problem_marginals`): `at(id)` is the block of variable `id`. */
class Marginals {
 public:
  /** The block of variable `id` (6x6 for a pose over (t, ω), 3x3 for a point, d x d for a vector). */
  const math::CMatrixDouble& at(std::size_t id) const {
    for (std::size_t k = 0; k < ids_.size(); k++)
      if (ids_[k] == id) return blocks_[k];
    throw status_error(RIGID_STATUS_UNKNOWN_VARIABLE);
  }
  /** The ids, in the order asked. */
  const std::vector<std::size_t>& ids() const { return ids_; }

 private:
  friend class Problem;
  std::vector<std::size_t> ids_;
  std::vector<math::CMatrixDouble> blocks_;
};

/** A least-squares problem over poses, points and vectors (`rigid_problem`):
 * variables and factors are numbered from 0 in the order they are added.
 * Move-only; the handle is freed with the object. */
class Problem {
 public:
  /** An empty problem (`rigid_problem_new`). */
  Problem() { check(rigid_problem_new(&p_)); }
  /** Frees the handle (`rigid_problem_free`). */
  ~Problem() { rigid_problem_free(p_); }
  Problem(const Problem&) = delete;
  Problem& operator=(const Problem&) = delete;
  /** Takes `o`'s handle; `o` is left empty (every call on it throws NULL_ARGUMENT). */
  Problem(Problem&& o) noexcept : p_(o.p_) { o.p_ = nullptr; }
  /** Takes `o`'s handle, freeing this one's. */
  Problem& operator=(Problem&& o) noexcept {
    if (this != &o) {
      rigid_problem_free(p_);
      p_ = o.p_;
      o.p_ = nullptr;
    }
    return *this;
  }

  /** The problem of a g2o or TORO text (`RIGID_FORMAT_*`; `rigid_problem_read`). */
  static Problem read(const std::string& text, int32_t format = RIGID_FORMAT_G2O) {
    rigid_read_error e{};
    rigid_problem* p = nullptr;
    const rigid_status s = rigid_problem_read(text.data(), text.size(), format, &p, &e);
    if (s != RIGID_STATUS_OK) throw read_error(s, e);
    return Problem(p);
  }
  /** The problem's poses and relative-pose factors as a g2o or TORO text (`rigid_problem_write`). */
  std::string write(int32_t format = RIGID_FORMAT_G2O) const {
    std::size_t n = 0;
    check(rigid_problem_write(p_, format, nullptr, 0, &n));
    std::string out(n + 1, '\0');
    check(rigid_problem_write(p_, format, &out[0], out.size(), &n));
    out.resize(n);
    return out;
  }

  /** A pose variable, free unless `fixed`; its id (`rigid_problem_add_pose`). */
  std::size_t add_pose(const poses::CPose3D& initial, bool fixed = false) {
    std::size_t id = 0;
    check(rigid_problem_add_pose(p_, &initial.c(), fixed ? 1 : 0, &id));
    return id;
  }
  /** A 3D point variable; its id (`rigid_problem_add_point`). */
  std::size_t add_point(const math::TPoint3D& initial, bool fixed = false) {
    const double xyz[3] = {initial.x, initial.y, initial.z};
    std::size_t id = 0;
    check(rigid_problem_add_point(p_, xyz, fixed ? 1 : 0, &id));
    return id;
  }
  /** A vector variable of `values.size()` entries (intrinsics, …); its id (`rigid_problem_add_vector`). */
  std::size_t add_vector(const std::vector<double>& values, bool fixed = false) {
    std::size_t id = 0;
    check(rigid_problem_add_vector(p_, values.data(), values.size(), fixed ? 1 : 0, &id));
    return id;
  }
  /** Fixes or frees variable `id` (`rigid_problem_set_fixed`). */
  void set_fixed(std::size_t id, bool fixed = true) { check(rigid_problem_set_fixed(p_, id, fixed ? 1 : 0)); }

  /** The relative-pose factor `from ⊖ to = z` with the 6x6 information over
   * (t, ω); its factor id (`rigid_problem_add_between`). */
  std::size_t add_between(std::size_t from, std::size_t to, const poses::CPose3D& z, const math::CMatrixDouble66& info) {
    check(rigid_problem_add_between(p_, from, to, &z.c(), info.data()));
    return last_factor();
  }
  /** A prior `pose = z` (`rigid_problem_add_prior`); its factor id. */
  std::size_t add_prior(std::size_t pose, const poses::CPose3D& z, const math::CMatrixDouble66& info) {
    check(rigid_problem_add_prior(p_, pose, &z.c(), info.data()));
    return last_factor();
  }
  /** Point `point` seen at `z` in the frame of `pose` (`rigid_problem_add_point_observation`); its factor id. */
  std::size_t add_point_observation(std::size_t pose, std::size_t point, const math::TPoint3D& z,
                                    const math::CMatrixDouble33& info) {
    const double zz[3] = {z.x, z.y, z.z};
    check(rigid_problem_add_point_observation(p_, pose, point, zz, info.data()));
    return last_factor();
  }
  /** Point `point` on the plane n·p = offset of `pose`'s frame (`rigid_problem_add_point_on_plane`); its factor id. */
  std::size_t add_point_on_plane(std::size_t pose, std::size_t point, const math::TPoint3D& normal, double offset,
                                 double info) {
    const double n[3] = {normal.x, normal.y, normal.z};
    check(rigid_problem_add_point_on_plane(p_, pose, point, n, offset, &info));
    return last_factor();
  }
  /** Point `point` projected by `camera` at `pose` to pixel `uv` (`rigid_problem_add_projection`); its factor id. */
  std::size_t add_projection(std::size_t pose, std::size_t point, const rigid_pinhole& camera,
                             const std::array<double, 2>& uv, const math::CMatrixDouble22& info) {
    check(rigid_problem_add_projection(p_, pose, point, &camera, uv.data(), info.data()));
    return last_factor();
  }
  /** A prior `vector id = z` with the d x d information (`rigid_problem_add_vector_prior`); its factor id. */
  std::size_t add_vector_prior(std::size_t id, const std::vector<double>& z, const math::CMatrixDouble& info) {
    if (std::size_t(info.rows()) != z.size() || std::size_t(info.cols()) != z.size())
      throw status_error(RIGID_STATUS_INVALID_ARGUMENT);
    check(rigid_problem_add_vector_prior(p_, id, z.data(), z.size(), info.data()));
    return last_factor();
  }
  /** The robust kernel of factor `factor` (`RIGID_ROBUST_*`; width 0: its χ² quantile) (`rigid_problem_set_robust`). */
  void set_robust(std::size_t factor, int32_t robust, double width = 0) {
    check(rigid_problem_set_robust(p_, factor, robust, width));
  }

  /** Number of variables. */
  std::size_t num_variables() const { return counts().first; }
  /** Number of factors. */
  std::size_t num_factors() const { return counts().second; }
  /** The current value of pose `id` (`rigid_problem_pose`). */
  poses::CPose3D pose(std::size_t id) const {
    rigid_pose3d out;
    check(rigid_problem_pose(p_, id, &out));
    return poses::CPose3D::from_c(out);
  }
  /** Sets pose `id` (`rigid_problem_set_pose`). */
  void set_pose(std::size_t id, const poses::CPose3D& value) { check(rigid_problem_set_pose(p_, id, &value.c())); }
  /** The current value of point `id` (`rigid_problem_point`). */
  math::TPoint3D point(std::size_t id) const {
    double xyz[3];
    check(rigid_problem_point(p_, id, xyz));
    return {xyz[0], xyz[1], xyz[2]};
  }
  /** Sets point `id` (`rigid_problem_set_point`). */
  void set_point(std::size_t id, const math::TPoint3D& value) {
    const double xyz[3] = {value.x, value.y, value.z};
    check(rigid_problem_set_point(p_, id, xyz));
  }
  /** The current value of vector `id`, of `dim` entries (`rigid_problem_vector`). */
  std::vector<double> vector(std::size_t id, std::size_t dim) const {
    std::vector<double> out(dim);
    check(rigid_problem_vector(p_, id, out.data(), dim));
    return out;
  }
  /** Sets vector `id` (`rigid_problem_set_vector`). */
  void set_vector(std::size_t id, const std::vector<double>& values) {
    check(rigid_problem_set_vector(p_, id, values.data(), values.size()));
  }
  /** The first free variable nothing holds, or none (`rigid_problem_unconstrained`). */
  std::optional<std::size_t> unconstrained() const {
    std::size_t id = 0;
    check(rigid_problem_unconstrained(p_, &id));
    return id == SIZE_MAX ? std::nullopt : std::optional<std::size_t>(id);
  }

  /** F = ½Σρ(rᵀΩr) at the current values (`rigid_problem_cost`). */
  double cost(const Options& options = Options()) const {
    double f = 0;
    check(rigid_problem_cost(p_, &options, &f));
    return f;
  }
  /** Minimizes the cost in place (`rigid_problem_optimize`). `progress`, if
   * given, is called after each iteration; returning false stops the solve
   * (`RIGID_STOP_INTERRUPTED`). An exception it throws stops the solve and is
   * rethrown here, the problem holding the last accepted estimate. */
  Summary optimize(const Options& options = Options(),
                   const std::function<bool(const rigid_solver_iteration&)>& progress = nullptr) {
    Summary s;
    Trampoline t{&progress, &s.records, nullptr};
    const rigid_status st = rigid_problem_optimize(p_, &options, &s, nullptr, 0, &Trampoline::call, &t);
    if (t.error) std::rethrow_exception(t.error);
    check(st);
    return s;
  }
  /** The marginal covariance of variable `id` (`rigid_problem_marginal`). */
  math::CMatrixDouble marginal(std::size_t id, const Options& options = Options()) const {
    return marginals({id}, options).at(id);
  }
  /** The marginal covariances of `ids` from one factorization (`rigid_problem_marginals`). */
  Marginals marginals(const std::vector<std::size_t>& ids, const Options& options = Options()) const {
    Marginals m;
    std::size_t total = 0;
    std::vector<std::size_t> dims;
    for (std::size_t id : ids) {
      dims.push_back(dim_of(id));
      total += dims.back() * dims.back();
    }
    std::vector<double> out(total);
    check(rigid_problem_marginals(p_, &options, ids.data(), ids.size(), out.data(), out.size()));
    std::size_t at = 0;
    for (std::size_t k = 0; k < ids.size(); k++) {
      m.ids_.push_back(ids[k]);
      m.blocks_.emplace_back(dims[k], dims[k], out.data() + at);
      at += dims[k] * dims[k];
    }
    return m;
  }
  /** The C handle (for the C functions; still owned by this object). */
  rigid_problem* get() noexcept { return p_; }
  /** The C handle. */
  const rigid_problem* get() const noexcept { return p_; }

 private:
  explicit Problem(rigid_problem* p) : p_(p) {}
  std::pair<std::size_t, std::size_t> counts() const {
    std::size_t v = 0, f = 0;
    check(rigid_problem_counts(p_, &v, &f));
    return {v, f};
  }
  std::size_t last_factor() const { return counts().second - 1; }
  std::size_t dim_of(std::size_t id) const {
    int32_t kind = 0, fixed = 0;
    uint64_t file_id = 0;
    check(rigid_problem_variable(p_, id, &kind, &fixed, &file_id));
    if (kind == RIGID_VARIABLE_POSE) return 6;
    if (kind == RIGID_VARIABLE_POINT) return 3;
    // A vector (1 to 6 entries): the length rigid_problem_vector accepts.
    for (std::size_t d = 1; d <= 6; d++) {
      std::vector<double> v(d);
      if (rigid_problem_vector(p_, id, v.data(), d) == RIGID_STATUS_OK) return d;
    }
    throw status_error(RIGID_STATUS_INVALID_ARGUMENT);
  }
  struct Trampoline {
    const std::function<bool(const rigid_solver_iteration&)>* progress;
    std::vector<rigid_solver_iteration>* records;
    std::exception_ptr error;
    static int32_t call(const rigid_solver_iteration* it, void* user) noexcept {
      auto* t = static_cast<Trampoline*>(user);
      try {
        t->records->push_back(*it);
        return (*t->progress && !(*t->progress)(*it)) ? 1 : 0;
      } catch (...) {
        t->error = std::current_exception();
        return 1;
      }
    }
  };
  rigid_problem* p_ = nullptr;
};

}  // namespace solver

/** rigid's solver classes under the names the issue and the C calls use. */
using solver::Problem;
}  // namespace rigid

#endif  // RIGID_HPP

// Small fixed-size vectors and matrices, generic over the scalar type.
// The same code runs on double, quad, MPFR and the exact field Q(sqrt2, sqrt3) of theory/exact.
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <utility>

namespace grainproof::math {

template <class T>
struct Vec3 {
  std::array<T, 3> v{T(0), T(0), T(0)};

  Vec3() = default;
  Vec3(T x, T y, T z) : v{std::move(x), std::move(y), std::move(z)} {}

  T& operator[](std::size_t i) { return v[i]; }
  const T& operator[](std::size_t i) const { return v[i]; }

  Vec3& operator+=(const Vec3& o) {
    for (std::size_t i = 0; i < 3; ++i) v[i] += o.v[i];
    return *this;
  }
  Vec3& operator-=(const Vec3& o) {
    for (std::size_t i = 0; i < 3; ++i) v[i] -= o.v[i];
    return *this;
  }
  Vec3& operator*=(const T& s) {
    for (auto& x : v) x *= s;
    return *this;
  }
  Vec3& operator/=(const T& s) {
    for (auto& x : v) x /= s;
    return *this;
  }
  friend Vec3 operator+(Vec3 a, const Vec3& b) { return a += b; }
  friend Vec3 operator-(Vec3 a, const Vec3& b) { return a -= b; }
  friend Vec3 operator-(Vec3 a) {
    for (auto& x : a.v) x = -x;
    return a;
  }
  friend Vec3 operator*(Vec3 a, const T& s) { return a *= s; }
  friend Vec3 operator*(const T& s, Vec3 a) { return a *= s; }
  friend Vec3 operator/(Vec3 a, const T& s) { return a /= s; }
  friend bool operator==(const Vec3& a, const Vec3& b) { return a.v == b.v; }
};

template <class T>
T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

template <class T>
Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

template <class T>
T norm2(const Vec3<T>& a) {
  return dot(a, a);
}

// Dense R x C matrix, row-major.
template <class T, std::size_t R, std::size_t C>
struct Mat {
  std::array<std::array<T, C>, R> m{};

  Mat() {
    for (auto& row : m)
      for (auto& x : row) x = T(0);
  }
  static Mat identity() {
    static_assert(R == C);
    Mat I;
    for (std::size_t i = 0; i < R; ++i) I.m[i][i] = T(1);
    return I;
  }
  T& operator()(std::size_t i, std::size_t j) { return m[i][j]; }
  const T& operator()(std::size_t i, std::size_t j) const { return m[i][j]; }

  Mat& operator+=(const Mat& o) {
    for (std::size_t i = 0; i < R; ++i)
      for (std::size_t j = 0; j < C; ++j) m[i][j] += o.m[i][j];
    return *this;
  }
  Mat& operator-=(const Mat& o) {
    for (std::size_t i = 0; i < R; ++i)
      for (std::size_t j = 0; j < C; ++j) m[i][j] -= o.m[i][j];
    return *this;
  }
  Mat& operator*=(const T& s) {
    for (auto& row : m)
      for (auto& x : row) x *= s;
    return *this;
  }
  friend Mat operator+(Mat a, const Mat& b) { return a += b; }
  friend Mat operator-(Mat a, const Mat& b) { return a -= b; }
  friend Mat operator*(Mat a, const T& s) { return a *= s; }
  friend Mat operator*(const T& s, Mat a) { return a *= s; }
  friend bool operator==(const Mat& a, const Mat& b) { return a.m == b.m; }

  Mat<T, C, R> transpose() const {
    Mat<T, C, R> t;
    for (std::size_t i = 0; i < R; ++i)
      for (std::size_t j = 0; j < C; ++j) t.m[j][i] = m[i][j];
    return t;
  }
};

template <class T, std::size_t R, std::size_t K, std::size_t C>
Mat<T, R, C> operator*(const Mat<T, R, K>& a, const Mat<T, K, C>& b) {
  Mat<T, R, C> out;
  for (std::size_t i = 0; i < R; ++i)
    for (std::size_t j = 0; j < C; ++j) {
      T s(0);
      for (std::size_t k = 0; k < K; ++k) s += a.m[i][k] * b.m[k][j];
      out.m[i][j] = s;
    }
  return out;
}

template <class T>
using Mat3 = Mat<T, 3, 3>;

template <class T>
Vec3<T> operator*(const Mat3<T>& a, const Vec3<T>& x) {
  Vec3<T> y;
  for (std::size_t i = 0; i < 3; ++i) y[i] = a.m[i][0] * x[0] + a.m[i][1] * x[1] + a.m[i][2] * x[2];
  return y;
}

// a (x) b: (a b^T)_ij = a_i b_j
template <class T>
Mat3<T> outer(const Vec3<T>& a, const Vec3<T>& b) {
  Mat3<T> o;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) o.m[i][j] = a[i] * b[j];
  return o;
}

template <class T>
T determinant(const Mat3<T>& a) {
  return a(0, 0) * (a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1)) - a(0, 1) * (a(1, 0) * a(2, 2) - a(1, 2) * a(2, 0)) +
         a(0, 2) * (a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0));
}

template <class T, std::size_t N>
Mat<T, N, N> symmetric_part(const Mat<T, N, N>& a) {
  Mat<T, N, N> s;
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) s.m[i][j] = (a.m[i][j] + a.m[j][i]) / T(2);
  return s;
}

// Solves A X = B by Gaussian elimination with pivoting on the first non-zero entry
// (exact scalars) -- callers with floating scalars should use Eigen instead.
// Throws std::domain_error if A is singular.
template <class T, std::size_t N, std::size_t M>
Mat<T, N, M> solve_exact(Mat<T, N, N> A, Mat<T, N, M> B) {
  for (std::size_t col = 0; col < N; ++col) {
    std::size_t piv = col;
    while (piv < N && A.m[piv][col] == T(0)) ++piv;
    if (piv == N) throw std::domain_error("solve_exact: singular matrix");
    std::swap(A.m[piv], A.m[col]);
    std::swap(B.m[piv], B.m[col]);
    const T inv = T(1) / A.m[col][col];
    for (std::size_t r = 0; r < N; ++r) {
      if (r == col || A.m[r][col] == T(0)) continue;
      const T f = A.m[r][col] * inv;
      for (std::size_t c = col; c < N; ++c) A.m[r][c] -= f * A.m[col][c];
      for (std::size_t c = 0; c < M; ++c) B.m[r][c] -= f * B.m[col][c];
    }
  }
  for (std::size_t r = 0; r < N; ++r) {
    const T inv = T(1) / A.m[r][r];
    for (std::size_t c = 0; c < M; ++c) B.m[r][c] *= inv;
  }
  return B;
}

}  // namespace grainproof::math

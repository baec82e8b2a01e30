// SPDX-License-Identifier: MIT
/// @file
/// Lanes: the arithmetic that lets one pair term serve a scalar and a vector of pairs.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <silt/core/detail/always_inline.hpp>
#include <silt/core/types.hpp>
#include <type_traits>

#if __has_include(<experimental/simd>)
#include <experimental/simd>
#endif

namespace silt::lanes {

#if defined(__cpp_lib_experimental_parallel_simd)
/// Vector lanes are available: std::experimental::simd (Parallelism TS 2, in libstdc++ from
/// GCC 11, also with Clang). Without it every pass uses scalar pair terms.
#define SILT_LANES 1
namespace stdx = std::experimental;
/// The widest vector of Scalar the target has (2 doubles with SSE2, 4 with AVX, 8 with AVX-512).
template <class Scalar>
using Native = stdx::native_simd<Scalar>;
/// A vector of exactly `width` lanes, whatever the target (several registers, or emulated).
template <class Scalar, int width>
using Fixed = stdx::fixed_size_simd<Scalar, width>;
#endif

/// Lane count of T: 1 for a scalar.
template <class T>
inline constexpr int width = [] {
  if constexpr (std::is_arithmetic_v<T>)
    return 1;
  else
    return static_cast<int>(T::size());
}();

/// c ? a : b, lane by lane (for a scalar, c is a bool).
template <class Mask, class T>
[[nodiscard]] SILT_ALWAYS_INLINE T select(const Mask& c, const T& a, const T& b) {
  if constexpr (std::is_arithmetic_v<T>) {
    return c ? a : b;
  } else {
    T r = b;
    where(c, r) = a;
    return r;
  }
}

/// min, max and |x|, lane by lane (std:: for a scalar, found by ADL for a vector).
template <class T>
[[nodiscard]] SILT_ALWAYS_INLINE T min(const T& a, const T& b) {
  using std::min;
  return min(a, b);
}
template <class T>
[[nodiscard]] SILT_ALWAYS_INLINE T max(const T& a, const T& b) {
  using std::max;
  return max(a, b);
}
template <class T>
[[nodiscard]] SILT_ALWAYS_INLINE T abs(const T& a) {
  using std::abs;
  return abs(a);
}
// GCC 12's AVX-512 sqrt intrinsic starts from a deliberately undefined vector, which
// -Wmaybe-uninitialized reports wherever std::experimental::sqrt is inlined (-march=native).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
template <class T>
[[nodiscard]] SILT_ALWAYS_INLINE T sqrt(const T& a) {
  using std::sqrt;
  return sqrt(a);
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

/// A Dim-vector of lanes: component d of lane l is the d-th coordinate of pair l.
template <int Dim, class T>
struct Vector {
  std::array<T, Dim> c{};

  [[nodiscard]] SILT_ALWAYS_INLINE static Vector Zero() { return {}; }
  [[nodiscard]] SILT_ALWAYS_INLINE T& operator[](int d) { return c[static_cast<std::size_t>(d)]; }
  [[nodiscard]] SILT_ALWAYS_INLINE const T& operator[](int d) const {
    return c[static_cast<std::size_t>(d)];
  }
  SILT_ALWAYS_INLINE Vector& operator+=(const Vector& o) {
    for (int d = 0; d < Dim; ++d) (*this)[d] += o[d];
    return *this;
  }
  SILT_ALWAYS_INLINE Vector& operator-=(const Vector& o) {
    for (int d = 0; d < Dim; ++d) (*this)[d] -= o[d];
    return *this;
  }
  [[nodiscard]] SILT_ALWAYS_INLINE friend Vector operator-(const Vector& a, const Vector& b) {
    Vector r = a;
    return r -= b;
  }
  [[nodiscard]] SILT_ALWAYS_INLINE friend Vector operator-(const Vector& a) {
    Vector r;
    for (int d = 0; d < Dim; ++d) r[d] = -a[d];
    return r;
  }
  [[nodiscard]] SILT_ALWAYS_INLINE friend Vector operator*(const T& s, const Vector& a) {
    Vector r;
    for (int d = 0; d < Dim; ++d) r[d] = s * a[d];
    return r;
  }
};

/// a . b for Eigen vectors (a.dot(b)), lane vectors, and a constant Eigen vector with lanes.
template <int Dim, class Scalar>
[[nodiscard]] SILT_ALWAYS_INLINE Scalar dot(const Vec<Dim, Scalar>& a, const Vec<Dim, Scalar>& b) {
  return a.dot(b);
}
template <int Dim, class T>
[[nodiscard]] SILT_ALWAYS_INLINE T dot(const Vector<Dim, T>& a, const Vector<Dim, T>& b) {
  T s = a[0] * b[0];
  for (int d = 1; d < Dim; ++d) s += a[d] * b[d];
  return s;
}
template <int Dim, class Scalar, class T>
[[nodiscard]] SILT_ALWAYS_INLINE T dot(const Vec<Dim, Scalar>& a, const Vector<Dim, T>& b) {
  T s = a[0] * b[0];
  for (int d = 1; d < Dim; ++d) s += a[d] * b[d];
  return s;
}

}  // namespace silt::lanes

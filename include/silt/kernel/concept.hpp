// SPDX-License-Identifier: MIT
/// @file
/// The contract of a smoothing-kernel policy, `silt::KernelPolicy<K, Dim, Scalar>`.
///
/// A kernel policy is an empty struct; the work is done by its nested `Bound<Dim, Scalar>`,
/// an evaluator bound to one smoothing length h with its constants precomputed, which the
/// pair loops call. What a user must provide:
///
/// @code
/// struct MyKernel {
///   using family = silt::family::kernel;
///   static constexpr double support_in_h = 2.0;  // compact support radius / h, > 0
///   template <int Dim, silt::SupportedScalar Scalar>
///     requires silt::SupportedDim<Dim>
///   class Bound {
///    public:
///     explicit Bound(Scalar h);              // throws std::invalid_argument unless h > 0
///     Scalar smoothing_length() const;       // h
///     Scalar support_radius() const;         // support_in_h * h
///     Scalar value(Scalar r) const;          // W(r, h), exactly 0 for r >= support_radius()
///     Scalar derivative(Scalar r) const;     // dW/dr <= 0, exactly 0 for r >= support_radius()
///     Scalar gradient_factor(Scalar r) const;  // (1/r) dW/dr, finite at r = 0, so that
///                                              // grad_i W_ij = gradient_factor(r_ij) * x_ij
///   };
/// };
/// static_assert(silt::KernelPolicy<MyKernel, 3, double>);
/// @endcode
///
/// W must be normalised (its integral over space is 1) and decrease monotonically in r.
#pragma once

#include <charconv>
#include <cmath>
#include <concepts>
#include <silt/core/family.hpp>
#include <silt/core/types.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace silt {

/// `K` is a smoothing-kernel policy usable in `Dim` dimensions with precision `Scalar`: it names
/// the kernel family, states its support radius in units of h as a positive constant, and its
/// `Bound<Dim, Scalar>` is built from h and evaluates W, dW/dr and (1/r) dW/dr in `Scalar`.
template <class K, int Dim, class Scalar>
concept KernelPolicy = SupportedDim<Dim> && SupportedScalar<Scalar> &&
    std::same_as<typename K::family, family::kernel> && requires {
  { K::support_in_h } -> std::convertible_to<double>;
  // Fails (rather than erroring) unless support_in_h is a compile-time constant.
  typename std::bool_constant<(K::support_in_h > 0.0)>;
} &&(K::support_in_h > 0.0) &&
    std::constructible_from<typename K::template Bound<Dim, Scalar>, Scalar>&& requires(
        const typename K::template Bound<Dim, Scalar>& kernel, Scalar r) {
  { kernel.smoothing_length() } -> std::same_as<Scalar>;
  { kernel.support_radius() } -> std::same_as<Scalar>;
  { kernel.value(r) } -> std::same_as<Scalar>;
  { kernel.derivative(r) } -> std::same_as<Scalar>;
  { kernel.gradient_factor(r) } -> std::same_as<Scalar>;
};

}  // namespace silt

namespace silt::kernel::detail {

/// Returns `smoothing_length` if it is finite and > 0; otherwise throws std::invalid_argument
/// with a message naming the kernel, "smoothing_length" and the offending value.
/// Shared by the constructors of every `Bound`; it runs once per evaluator, never in a pair loop.
template <class Scalar>
[[nodiscard]] Scalar checked_smoothing_length(const char* kernel_name, Scalar smoothing_length) {
  if (!(smoothing_length > Scalar(0)) || !std::isfinite(smoothing_length)) {
    char digits[48];
    const auto result = std::to_chars(digits, digits + sizeof(digits), smoothing_length);
    throw std::invalid_argument(std::string(kernel_name) +
                                ": smoothing_length must be finite and > 0, got " +
                                std::string(digits, result.ptr));
  }
  return smoothing_length;
}

// The two helpers below are written as arithmetic rather than `?:` because GCC 12 turns
// `x > 0 ? x : 0` and std::max on scalars into branches, which mispredict in pair loops where
// r / h is effectively random.

/// max(x, 0), the clamp (c - q)_+ that switches a kernel piece off beyond q = c. Branch-free
/// and exact: (x + |x|) is 2x or +0 without rounding, and halving it is exact.
template <class Scalar>
[[nodiscard]] inline Scalar positive_part(Scalar x) {
  using std::abs;              // and, for lanes (core/lanes.hpp), std::experimental::abs
  return (x + abs(x)) * 0.5f;  // a float literal, exact, converts to every lane type
}

/// `mask == 1 ? if_one : if_zero` for a mask that is exactly 0 or 1, branch-free and exact for
/// finite operands (one product is the operand, the other a zero).
template <class Scalar>
[[nodiscard]] inline Scalar blend(Scalar mask, Scalar if_one, Scalar if_zero) {
  return mask * if_one + (Scalar(1) - mask) * if_zero;
}

/// h^Dim, for the dimensional normalisation sigma / h^Dim of a kernel.
template <int Dim>
[[nodiscard]] constexpr double power_dim(double h) {
  if constexpr (Dim == 2) {
    return h * h;
  } else {
    return h * h * h;
  }
}

}  // namespace silt::kernel::detail

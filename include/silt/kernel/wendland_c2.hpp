// SPDX-License-Identifier: MIT
/// @file
/// The Wendland C2 kernel (Wendland 1995), support 2h.
#pragma once

#include <numbers>
#include <silt/core/family.hpp>
#include <silt/core/types.hpp>
#include <silt/kernel/concept.hpp>

namespace silt::kernel {

/// Wendland C2 kernel, Wendland H. (1995), "Piecewise polynomial, positive definite and
/// compactly supported radial functions of minimal degree", Adv. Comput. Math. 4, 389-396,
/// scaled to support 2h. With q = r/h:
///   W = alpha/h^Dim * (1 - q/2)^4 (2q + 1)   for 0 <= q < 2, 0 beyond,
/// alpha = 7/(4 pi) in 2D and 21/(16 pi) in 3D. The function is the same in 2D and 3D
/// (Wendland's psi_{3,1}, positive definite up to three dimensions); only alpha changes.
struct WendlandC2 {
  using family = silt::family::kernel;
  /// Compact support radius divided by h.
  static constexpr double support_in_h = 2.0;

  /// Wendland C2 evaluator bound to one smoothing length h (Wendland 1995), with alpha/h^Dim,
  /// 1/h, 1/(2h) and the support radius precomputed; r must be finite and >= 0.
  ///
  /// Everything is written in t = (1 - q/2)_+ = (2h - r)_+ / (2h), which is exactly 0 for
  /// r >= support_radius(): W = alpha/h^Dim t^4 (5 - 4t) (as 2q + 1 = 5 - 4t), and
  /// dW/dr = -5 alpha/h^(Dim+1) q t^3, so the gradient factor -5 alpha/h^(Dim+2) t^3 is a
  /// polynomial with no division at all.
  template <int Dim, SupportedScalar Scalar>
  requires SupportedDim<Dim>
  class Bound {
   public:
    /// Binds the kernel to smoothing length h; throws std::invalid_argument unless h > 0.
    explicit Bound(Scalar smoothing_length)
        : smoothing_length_(
              detail::checked_smoothing_length("silt::kernel::WendlandC2", smoothing_length)) {
      const double h = double(smoothing_length_);
      const double norm = alpha() / detail::power_dim<Dim>(h);  // alpha / h^Dim
      inv_h_ = Scalar(1.0 / h);
      support_radius_ = Scalar(support_in_h * h);
      inv_support_radius_ = Scalar(1.0 / (support_in_h * h));
      value_norm_ = Scalar(norm);
      derivative_norm_ = Scalar(-5.0 * norm / h);
      gradient_norm_ = Scalar(-5.0 * norm / (h * h));
    }

    /// The smoothing length h.
    [[nodiscard]] Scalar smoothing_length() const { return smoothing_length_; }
    /// The compact support radius 2h: W, dW/dr and the gradient factor vanish beyond it.
    [[nodiscard]] Scalar support_radius() const { return support_radius_; }

    /// W(r, h) of Wendland (1995); exactly 0 for r >= support_radius().
    [[nodiscard]] Scalar value(Scalar r) const {
      const Scalar t = clamped(r);
      const Scalar t2 = t * t;
      return value_norm_ * (t2 * t2) * (Scalar(5) - Scalar(4) * t);
    }

    /// dW/dr of Wendland (1995), <= 0; exactly 0 for r >= support_radius().
    [[nodiscard]] Scalar derivative(Scalar r) const {
      const Scalar t = clamped(r);
      return derivative_norm_ * (r * inv_h_) * (t * t * t);
    }

    /// (1/r) dW/dr of Wendland (1995), finite at r = 0 (-5 alpha/h^(Dim+2)), so that
    /// grad_i W_ij = gradient_factor(|x_ij|) * x_ij; exactly 0 for r >= support_radius().
    /// r a Scalar, or lanes of distances (lanes::Native).
    template <class T>
    [[nodiscard]] T gradient_factor(T r) const {
      const T t = clamped(r);
      return gradient_norm_ * (t * t * t);
    }

   private:
    /// alpha of Wendland C2 with support 2h: 7/(4 pi) in 2D, 21/(16 pi) in 3D.
    static constexpr double alpha() {
      return Dim == 2 ? 7.0 / (4.0 * std::numbers::pi) : 21.0 / (16.0 * std::numbers::pi);
    }
    /// t = (1 - q/2)_+.
    template <class T>
    T clamped(T r) const {
      return detail::positive_part(T((support_radius_ - r) * inv_support_radius_));
    }

    Scalar smoothing_length_;
    Scalar inv_h_{};
    Scalar support_radius_{};
    Scalar inv_support_radius_{};
    Scalar value_norm_{};       // alpha / h^Dim
    Scalar derivative_norm_{};  // -5 alpha / h^(Dim+1)
    Scalar gradient_norm_{};    // -5 alpha / h^(Dim+2)
  };
};

static_assert(KernelPolicy<WendlandC2, 2, float> && KernelPolicy<WendlandC2, 3, double>);

}  // namespace silt::kernel

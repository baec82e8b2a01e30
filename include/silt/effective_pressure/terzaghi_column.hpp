// SPDX-License-Identifier: MIT
/// @file
/// Effective pressure from the water column above each sediment particle (the paper's method).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <silt/core/detail/type_list.hpp>
#include <silt/core/family.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/types.hpp>
#include <silt/core/validate.hpp>
#include <silt/decomposition/single_process.hpp>
#include <silt/effective_pressure/concept.hpp>
#include <span>
#include <vector>

namespace silt::effective_pressure {

/// Terzaghi's effective stress with the pore pressure of the water column, the paper's
/// Eqs. 22-25 in the form of NOTES.md. For a sediment particle at elevation z under a free
/// surface at z_fs of its vertical column,
///   P_pw = rho_w g (z_fs - z) = gamma_w (h1 + h2),   P_eff = P_t - P_pw,
/// which at rest gives P_eff = (rho_sat - rho_w) g h2. The sediment is taken as saturated up to
/// the top of the flow, so z_fs is the top of the fluid (either phase) in the column: the top
/// particle's elevation plus dx/2. Columns are `column_width` particle spacings wide (in 3D
/// square in x and y) and tile the solver's domain; update() rebuilds every column's surface in
/// one pass over the particles at every force evaluation, so the surface follows the flow, and
/// then stores P_eff (effective_pressure::subtract_pore_pressure).
class TerzaghiColumn {
 public:
  using family = silt::family::effective_pressure;
  using fields = detail::TypeList<field::EffectivePressure>;
  static constexpr bool enabled = true;
  static constexpr bool distributes = true;  ///< the surfaces are a maximum over processes

  double column_width = 1.0;  ///< column width in particle spacings

  /// The column surfaces from the particles now, then P_eff of every particle. With a
  /// distributed decomposition `group` (decomposition/concept.hpp), each surface is the highest
  /// over the processes.
  template <class Particles, class Materials, int Dim, class Scalar,
            class Group = decomposition::SingleProcess>
  void update(Particles& particles, const Materials& materials, const Box<Dim, Scalar>& domain,
              Scalar spacing, Scalar gravity, const Group& group = {}) {
    const auto& x = particles.template get<field::Position>();
    const auto& kind = particles.template get<field::ParticleKind>();
    update_surfaces(std::span<const Vec<Dim, Scalar>>(x.data(), x.size()),
                    std::span<const field::Kind>(kind.data(), kind.size()), domain, spacing);
    group.max_each(top_);
    effective_pressure::subtract_pore_pressure(particles, materials, [&](Index i) {
      return pore_pressure(x[i], Scalar(0), materials, gravity);
    });
  }

  /// Finds the free-surface elevation of every column from the fluid particles' positions.
  template <int Dim, class Scalar>
  void update_surfaces(std::span<const Vec<Dim, Scalar>> x, std::span<const field::Kind> kind,
                       const Box<Dim, Scalar>& domain, Scalar spacing) {
    half_spacing_ = 0.5 * static_cast<double>(spacing);
    width_ = column_width * static_cast<double>(spacing);
    std::size_t total = 1;
    for (int d = 0; d + 1 < Dim; ++d) {
      origin_[d] = static_cast<double>(domain.lower[d]);
      const double extent = static_cast<double>(domain.upper[d] - domain.lower[d]);
      count_[d] = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(extent / width_)));
      total *= count_[d];
    }
    top_.assign(total, -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (kind[i] != field::Kind::fluid) continue;
      double& top = top_[column<Dim>(x[i])];
      top = std::max(top, static_cast<double>(x[i][Dim - 1]));
    }
  }

  /// P_pw of a sediment particle at x (Eq. 24: gamma_w (h1 + h2)), Pa; `rho` is not used.
  template <int Dim, class Scalar, class Phases>
  [[nodiscard]] Scalar pore_pressure(const Vec<Dim, Scalar>& x, Scalar /*rho*/,
                                     const Phases& phases, Scalar gravity) const {
    const double depth = surface_elevation<Dim>(x) - static_cast<double>(x[Dim - 1]);
    return static_cast<Scalar>(phases.water_eos.rest_density() * static_cast<double>(gravity) *
                               std::max(0.0, depth));
  }

  /// z_fs of the column holding x after the last update(), m (-inf for an empty column).
  template <int Dim, class Scalar>
  [[nodiscard]] double surface_elevation(const Vec<Dim, Scalar>& x) const {
    return top_[column<Dim>(x)] + half_spacing_;
  }

  void validate() const {
    require_in_range("TerzaghiColumn.column_width", column_width, 0.5, 10.0);
  }

 private:
  template <int Dim, class Scalar>
  [[nodiscard]] std::size_t column(const Vec<Dim, Scalar>& x) const {
    std::size_t index = 0;
    for (int d = Dim - 2; d >= 0; --d) {
      const double k = std::floor((static_cast<double>(x[d]) - origin_[d]) / width_);
      // Outside the domain (or NaN, which the health check reports after the step): the edge.
      const auto clamped =
          static_cast<std::size_t>(k >= 0 ? std::min(k, static_cast<double>(count_[d] - 1)) : 0.0);
      index = index * count_[d] + clamped;
    }
    return index;
  }

  std::array<double, 2> origin_{};
  std::array<std::size_t, 2> count_{1, 1};
  double width_ = 1.0;
  double half_spacing_ = 0.0;
  std::vector<double> top_;
};

}  // namespace silt::effective_pressure

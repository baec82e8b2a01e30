// SPDX-License-Identifier: MIT
/// @file
/// Run parameters of a solver that are not physics policies.
#pragma once

#include <array>
#include <cmath>
#include <silt/core/types.hpp>
#include <silt/core/validate.hpp>
#include <stdexcept>
#include <string>
#include <utility>

namespace silt {

/// Numerical parameters of a simulation (SI units).
template <int Dim>
struct SolverConfig {
  double particle_spacing = 0.0;  ///< dx, m (must match the scene's spacing)
  /// h / dx. 2 by default: on a square lattice the Wendland C2 gradient moment is then close to
  /// one and a tank at rest stays at rest (docs/accuracy-vs-time.md measures the others).
  double smoothing_ratio = 2.0;
  double cfl = 0.2;                           ///< Courant number of the time-step bound, (0, 1]
  Vec<Dim, double> gravity = gravity_down();  ///< m/s^2; the last axis points up
  /// Neighbour-grid extent. Zero (the default): the scene's bounds grown by two support radii.
  /// On periodic axes it is the period and every particle must lie inside it.
  Box<Dim, double> domain{};
  std::array<bool, Dim> periodic{};  ///< periodic along each axis
  /// Open faces of the domain (outflow): open_lower[d] is the face x_d = domain.lower[d],
  /// open_upper[d] the face x_d = domain.upper[d]. A fluid particle that has crossed an open
  /// face at the end of a step is removed and counted (Solver::removed_count()); one that has
  /// crossed a closed face stops the run with SimulationError. Open faces need an explicit
  /// domain and a non-periodic axis.
  std::array<bool, Dim> open_lower{}, open_upper{};
  double fixed_time_step = 0.0;  ///< > 0: use this step instead of the adaptive bound, s
  /// A step below this stops the run with SimulationError (a collapsing step means the state
  /// has gone bad), s.
  double min_time_step = 1e-12;
  /// Skin of the neighbour list, as a fraction of the kernel support radius, [0, 1]. A speed
  /// knob only: the particles are sorted into cells and the list refilled once a particle has
  /// moved more than a quarter of the skin (neighbour::Neighbours::sort_if_moved), so the skin
  /// moves results only in their rounding (the order of the sums). A larger skin means longer
  /// lists and wider cells, refilled less often; 0 sorts at every step.
  double neighbour_skin = 0.2;

  static Vec<Dim, double> gravity_down() {
    Vec<Dim, double> g = Vec<Dim, double>::Zero();
    g[Dim - 1] = -9.81;
    return g;
  }

  void validate() const {
    require_positive("particle_spacing", particle_spacing);
    require_in_range("smoothing_ratio", smoothing_ratio, 1.0, 4.0);
    require_in_range("cfl", cfl, 0.0, 1.0, /*lower_open=*/true);
    for (int d = 0; d < Dim; ++d) require_finite("gravity", gravity[d]);
    require_non_negative("fixed_time_step", fixed_time_step);
    require_non_negative("min_time_step", min_time_step);
    require_in_range("neighbour_skin", neighbour_skin, 0.0, 1.0);
    const bool explicit_domain = ((domain.upper - domain.lower).array() > 0).all();
    for (int d = 0; d < Dim; ++d) {
      for (const auto& [name, open] :
           {std::pair{"open_lower", open_lower[d]}, std::pair{"open_upper", open_upper[d]}}) {
        if (!open) continue;
        const std::string face = std::string(name) + "[" + std::to_string(d) + "]";
        if (!explicit_domain)
          throw std::invalid_argument(face + " needs an explicit SolverConfig::domain");
        if (periodic[d])
          throw std::invalid_argument(face + " is on a periodic axis: a face is open or periodic");
      }
    }
  }

  /// Whether any face of the domain is open.
  [[nodiscard]] bool has_open_faces() const {
    for (int d = 0; d < Dim; ++d)
      if (open_lower[d] || open_upper[d]) return true;
    return false;
  }
};

}  // namespace silt

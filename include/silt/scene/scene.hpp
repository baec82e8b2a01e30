// SPDX-License-Identifier: MIT
/// @file
/// Scene building: fluid blocks on a lattice, walls, tanks and gates of boundary particles.
#pragma once

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <silt/core/fields.hpp>
#include <silt/core/number_text.hpp>
#include <silt/core/types.hpp>
#include <silt/core/validate.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace silt {

/// What a wall's particles show the fluid's viscous terms: the wall's velocity (no slip), or the
/// fluid's own velocity, so that the wall carries pressure only (free slip:
/// boundary::ExtrapolatedSlip).
enum class WallSlip : std::uint8_t { no_slip, free_slip };

/// One particle of a scene, before the solver takes it over.
template <int Dim>
struct SceneParticle {
  Vec<Dim, double> position;
  Vec<Dim, double> velocity;
  field::Kind kind;
  Vec<Dim, double> normal;  ///< wall normal into the fluid (boundary particles), else zero
  std::uint8_t phase = 0;   ///< material index (multi-phase solvers, e.g. phase::sediment)
  /// Grain volume fraction phi (field::SolidFraction, for a dilatancy model); 0 where unset.
  double solid_fraction = 0.0;
  WallSlip slip = WallSlip::no_slip;  ///< boundary particles: the wall's condition
};

/// A list of particles at spacing dx. Fluid fills boxes on a lattice whose points sit dx/2
/// inside the box faces; walls are lines (2D) or planes (3D) of boundary particles.
///
/// Every add_* counts the particles it would add before allocating any, and throws
/// std::invalid_argument (naming the count and the memory it needs) when the scene would then
/// hold more than max_particles(): by default what the machine's physical memory holds at
/// reckoned_bytes_per_particle each, so that a spacing far too fine is refused at once instead
/// of filling the memory.
template <int Dim>
requires SupportedDim<Dim>
class Scene {
 public:
  using Point = Vec<Dim, double>;

  /// Memory reckoned per particle when a scene is checked against the machine: the scene's own
  /// record plus what a solver holds per particle (fields, neighbour grid and list; the
  /// examples' summary.json shows bytes_per_particle of 300-900 in 2D).
  static constexpr std::size_t reckoned_bytes_per_particle = 1024;

  /// A scene at the given particle spacing (> 0) that accepts at most max_particles.
  explicit Scene(double spacing, std::size_t max_particles = default_max_particles())
      : spacing_(spacing), max_particles_(max_particles) {
    require_positive("spacing", spacing);
  }

  /// The machine's physical memory in bytes (sysconf), 0 where it cannot be read.
  [[nodiscard]] static std::size_t physical_memory_bytes() {
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGESIZE)
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long page_size = ::sysconf(_SC_PAGESIZE);
    if (pages > 0 && page_size > 0) {
      const double bytes = static_cast<double>(pages) * static_cast<double>(page_size);
      return bytes < 1.8e19 ? static_cast<std::size_t>(bytes)
                            : std::numeric_limits<std::size_t>::max();
    }
#endif
    return 0;
  }
  /// The default cap: physical_memory_bytes() / reckoned_bytes_per_particle (no cap where the
  /// memory cannot be read).
  [[nodiscard]] static std::size_t default_max_particles() {
    const std::size_t memory = physical_memory_bytes();
    return memory > 0 ? memory / reckoned_bytes_per_particle
                      : std::numeric_limits<std::size_t>::max();
  }
  /// The most particles this scene accepts.
  [[nodiscard]] std::size_t max_particles() const { return max_particles_; }
  /// Sets the most particles this scene accepts (e.g. above the default on a machine whose
  /// solver needs less than reckoned_bytes_per_particle, or below it to share the machine).
  void set_max_particles(std::size_t max_particles) { max_particles_ = max_particles; }

  [[nodiscard]] double spacing() const { return spacing_; }
  [[nodiscard]] const std::vector<SceneParticle<Dim>>& particles() const { return particles_; }
  [[nodiscard]] std::size_t count(field::Kind kind) const {
    std::size_t n = 0;
    for (const auto& p : particles_) n += p.kind == kind ? 1 : 0;
    return n;
  }

  /// Fills `box` with fluid particles at lower + (k + 1/2) dx; returns how many were added.
  std::size_t add_fluid_block(const Box<Dim, double>& box, const Point& velocity = Point::Zero()) {
    return add_lattice(
        box, field::Kind::fluid, velocity, [](const Point&) { return true; }, 0, -1,
        "add_fluid_block");
  }

  /// Fills `box` with fluid particles of material `phase` (for phase::WaterSediment:
  /// phase::water or phase::sediment) on the same lattice; returns how many were added.
  std::size_t add_fluid_block(const Box<Dim, double>& box, std::uint8_t phase,
                              const Point& velocity = Point::Zero()) {
    return add_lattice(
        box, field::Kind::fluid, velocity, [](const Point&) { return true; }, phase, -1,
        "add_fluid_block");
  }

  /// Sets the grain volume fraction phi of every fluid particle of material `phase` inside
  /// `box` (a dilatancy model evolves it from there: effective_pressure::ExcessPorePressure);
  /// phi in (0, 1). Returns how many particles it set.
  std::size_t set_solid_fraction(const Box<Dim, double>& box, std::uint8_t phase,
                                 double solid_fraction) {
    if (!(solid_fraction > 0 && solid_fraction < 1))
      throw_invalid("solid_fraction", solid_fraction, "(0, 1)");
    std::size_t set = 0;
    for (auto& p : particles_) {
      if (p.kind != field::Kind::fluid || p.phase != phase || !box.contains(p.position)) continue;
      p.solid_fraction = solid_fraction;
      ++set;
    }
    return set;
  }

  /// Fills `box` with boundary particles on the same lattice (walls of dynamic particles that
  /// move with `velocity`); returns how many were added.
  std::size_t add_boundary_block(const Box<Dim, double>& box,
                                 const Point& velocity = Point::Zero()) {
    return add_lattice(
        box, field::Kind::boundary, velocity, [](const Point&) { return true; }, 0, -1,
        "add_boundary_block");
  }

  /// Boundary particles on the lattice of add_fluid_block filling `layers` layers around `inner`
  /// (the fluid region): below it and on every side but the top (the last axis points up). The
  /// wall faces are the faces of `inner`; particles sit dx/2, 3dx/2, ... outside them.
  /// For dynamic boundaries use layers >= support radius / dx.
  std::size_t add_tank(const Box<Dim, double>& inner, int layers) {
    if (layers < 1) throw_invalid("layers", layers, "[1, 100]");
    Box<Dim, double> outer = inner;
    outer.lower.array() -= layers * spacing_;
    outer.upper.template head<Dim - 1>().array() += layers * spacing_;
    // The shell: the outer lattice less the inner box's, which fills the top rows of it.
    const double shell = lattice_points(outer) - lattice_points(inner);
    return add_lattice(
        outer, field::Kind::boundary, Point::Zero(),
        [&](const Point& x) { return !inner.contains(x); }, 0, std::max(shell, 0.0), "add_tank");
  }

  /// A wall of boundary particles: `layers` copies, dx apart and stepping against `normal`, of a
  /// lattice of points origin + sum_k n_k spacing e_k covering the edges (one edge in 2D, two in
  /// 3D, endpoints included). `normal` points into the fluid; `velocity` is prescribed (a gate);
  /// a free-slip wall needs a boundary policy that has them (boundary::ExtrapolatedSlip).
  std::size_t add_wall(const Point& origin, const std::array<Point, Dim - 1>& edges,
                       const Point& normal, double wall_spacing, int layers = 1,
                       const Point& velocity = Point::Zero(), WallSlip slip = WallSlip::no_slip) {
    require_positive("wall_spacing", wall_spacing);
    if (layers < 1) throw_invalid("layers", layers, "[1, 100]");
    if (!(normal.norm() > 0)) throw std::invalid_argument("normal must be a non-zero vector");
    const Point unit_normal = normal.normalized();
    double points = layers;
    for (int k = 0; k < Dim - 1; ++k) points *= std::round(edges[k].norm() / wall_spacing) + 1;
    reserve_for("add_wall", points);
    std::array<int, Dim - 1> counts{};
    for (int k = 0; k < Dim - 1; ++k)
      counts[k] = static_cast<int>(std::lround(edges[k].norm() / wall_spacing));
    std::size_t added = 0;
    for (int layer = 0; layer < layers; ++layer) {
      const Point base = origin - layer * spacing_ * unit_normal;
      for (int a = 0; a <= counts[0]; ++a) {
        const int b_end = Dim == 3 ? counts[Dim - 2] : 0;
        for (int b = 0; b <= b_end; ++b) {
          Point x = base + edge_step(edges[0], counts[0], a);
          if constexpr (Dim == 3) x += edge_step(edges[1], counts[1], b);
          particles_.push_back({x, velocity, field::Kind::boundary, unit_normal, 0, 0.0, slip});
          ++added;
        }
      }
    }
    return added;
  }

  /// Smallest box holding every particle.
  [[nodiscard]] Box<Dim, double> bounds() const {
    if (particles_.empty()) throw std::invalid_argument("the scene is empty");
    Box<Dim, double> box{particles_.front().position, particles_.front().position};
    for (const auto& p : particles_) {
      box.lower = box.lower.cwiseMin(p.position);
      box.upper = box.upper.cwiseMax(p.position);
    }
    return box;
  }

 private:
  static Point edge_step(const Point& edge, int count, int k) {
    return count > 0 ? Point(edge * (static_cast<double>(k) / count)) : Point(Point::Zero());
  }

  /// Lattice points (spacing_ apart) that fill box, as a double so that any spacing fits.
  [[nodiscard]] double lattice_points(const Box<Dim, double>& box) const {
    double points = 1;
    for (int d = 0; d < Dim; ++d) {
      if (!(box.upper[d] >= box.lower[d])) throw std::invalid_argument("box upper < lower");
      points *= std::round((box.upper[d] - box.lower[d]) / spacing_);
    }
    return points;
  }

  /// Throws std::invalid_argument if `added` more particles would take the scene past
  /// max_particles(); otherwise reserves room for them. `what` names the call in the message.
  void reserve_for(std::string_view what, double added) {
    const double total = static_cast<double>(particles_.size()) + added;
    if (total > static_cast<double>(max_particles_)) {
      const auto num = [](double value) { return silt::number_text(value, 3); };
      const auto count = [](double value) { return silt::count_text(value); };
      const double gigabytes = 1e-9 * static_cast<double>(reckoned_bytes_per_particle);
      const std::size_t memory = physical_memory_bytes();
      throw std::invalid_argument(
          "Scene: " + std::string(what) + " at spacing " + silt::number_text(spacing_) +
          " m would bring the scene to " + count(total) + " particles, about " +
          num(total * gigabytes) + " GB at " + std::to_string(reckoned_bytes_per_particle) +
          " bytes per particle; the limit is " + count(static_cast<double>(max_particles_)) +
          " particles" +
          (memory > 0 && max_particles_ == default_max_particles()
               ? " (" + num(1e-9 * static_cast<double>(memory)) + " GB of physical memory)"
               : std::string()) +
          ": use a larger spacing (Scene::set_max_particles sets the limit)");
    }
    particles_.reserve(static_cast<std::size_t>(total));
  }

  template <class Keep>
  std::size_t add_lattice(const Box<Dim, double>& box, field::Kind kind, const Point& velocity,
                          Keep keep, std::uint8_t phase, double expected, std::string_view what) {
    const double points = lattice_points(box);
    if (points == 0) return 0;
    reserve_for(what, expected >= 0 ? expected : points);
    std::array<long, Dim> n{};
    for (int d = 0; d < Dim; ++d) n[d] = std::lround((box.upper[d] - box.lower[d]) / spacing_);
    std::size_t added = 0;
    std::array<long, Dim> k{};
    while (true) {
      Point x;
      for (int d = 0; d < Dim; ++d) x[d] = box.lower[d] + (k[d] + 0.5) * spacing_;
      if (keep(x)) {
        particles_.push_back({x, velocity, kind, Point::Zero(), phase});
        ++added;
      }
      int d = 0;
      while (d < Dim && ++k[d] >= n[d]) k[d++] = 0;
      if (d == Dim) break;
    }
    return added;
  }

  double spacing_;
  std::size_t max_particles_;
  std::vector<SceneParticle<Dim>> particles_;
};

}  // namespace silt

// SPDX-License-Identifier: MIT
/// @file
/// Contract of a transport policy: scalars the flow carries, each advanced from its own rate.
#pragma once

#include <concepts>
#include <silt/core/family.hpp>
#include <type_traits>

namespace silt {

/// A transport policy adds per-particle quantities carried by the particles (a dye concentration,
/// a temperature, an age) and gives their rates; the integrator advances them with the flow.
/// examples/02_write_a_policy writes one step by step:
/// ```cpp
/// struct MyScalar {
///   using family = silt::family::transport;
///   using fields = silt::detail::TypeList<MyValue, MyRate>;          // its field tags
///   using integrated = silt::detail::TypeList<silt::Integrated<MyValue, MyRate>>;
///   static constexpr bool neighbour_pass = true;  // whether rates() traverses neighbours
///   template <class System> void rates(System& system) const;  // sets MyRate, every evaluation
///   template <class System> double time_step_bound(const System&) const;  // optional, s
///   void validate() const;
/// };
/// ```
/// rates() runs after the force pass of every force evaluation and may read any field the
/// passes have set (the velocity gradient's results, pressures, accelerations) and traverse the
/// neighbours (system.neighbours()); the step taken is at most every time_step_bound(). A
/// policy of any other family may give either hook too.
template <class T>
concept TransportPolicy = std::is_same_v<typename T::family, family::transport> &&
    requires(const T& t) {
  t.validate();
};

/// Whether policy P's rates() traverses the neighbours (it counts as a pass over them).
template <class P>
inline constexpr bool rates_neighbour_pass_v = requires {
  requires P::neighbour_pass;
};

}  // namespace silt

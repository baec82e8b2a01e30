// SPDX-License-Identifier: MIT
/// @file
/// The rates pass: after the force pass, the rates() and time_step_bound() of every policy
/// that has them.
#pragma once

#include <algorithm>
#include <silt/transport/concept.hpp>
#include <tuple>

namespace silt::detail {

/// After the force pass: each policy's rates(system), where it has one (a policy that keeps a
/// workspace, such as a linear solver's, may write to it there), each after the halo's update;
/// returns dt lowered to each policy's time_step_bound(system), where it has one.
template <class System, class Policies, class Scalar>
Scalar policy_rates(System& system, const Policies& policies, Scalar dt) {
  std::apply(
      [&](auto&... policy) {
        (
            [&] {
              if constexpr (requires { policy.rates(system); }) {
                system.update_halo();
                policy.rates(system);
              }
            }(),
            ...);
        (
            [&] {
              if constexpr (requires { policy.time_step_bound(system); })
                dt = std::min(dt, static_cast<Scalar>(policy.time_step_bound(system)));
            }(),
            ...);
      },
      policies);
  return dt;
}

/// Passes over the neighbours that the policies' rates() make.
template <class... Ps>
inline constexpr int rates_passes_v = (0 + ... + int{rates_neighbour_pass_v<Ps>});

}  // namespace silt::detail

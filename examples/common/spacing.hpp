// SPDX-License-Identifier: MIT
/// @file
/// The examples' rules for the particle spacing dx, each stated once: in the --help text and,
/// with the value that broke it, in the message of the std::invalid_argument it throws. Numbers
/// are written in their shortest form ("0.03 m", never 0.029999999999999999).
#pragma once

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <numeric>
#include <silt/core/number_text.hpp>
#include <stdexcept>
#include <string>

namespace silt::examples {

/// Throws std::invalid_argument "dx = <dx> m is invalid: <rule>".
[[noreturn]] inline void reject_dx(double dx, const std::string& rule) {
  throw std::invalid_argument("dx = " + silt::number_text(dx) + " m is invalid: " + rule);
}

/// The rule "at most <what> / <count>": at least `count` particles across a length.
[[nodiscard]] inline std::string at_most_rule(const std::string& what, double length, int count) {
  // The limit in full (0.161 / 4 = 0.04025, not a rounded 0.0403 that breaks it).
  return "at most " + what + " / " + std::to_string(count) + " = " +
         silt::number_text(length / count, 6) + " m (" + std::to_string(count) +
         " particles across)";
}

/// Throws reject_dx(at_most_rule(...)) unless `count` particles fit across `length`, m.
inline void require_particles_across(double dx, const std::string& what, double length, int count) {
  if (!(dx > 0) || !std::isfinite(dx)) reject_dx(dx, "must be a positive length");
  if (length < count * dx) reject_dx(dx, at_most_rule(what, length, count));
}

/// The largest length of which each of `lengths` is a whole multiple, to 1 nm, m: the spacing
/// that divides it divides all of them (0.05 m for 6, 0.1, 3 and 0.35 m).
[[nodiscard]] inline double common_divisor(std::initializer_list<double> lengths) {
  std::int64_t divisor = 0;
  for (const double length : lengths) divisor = std::gcd(divisor, std::llround(length * 1e9));
  return static_cast<double>(divisor) * 1e-9;
}

/// The rule "must divide <divisor> m" with its first admissible values, divisor / n.
[[nodiscard]] inline std::string divides_rule(double divisor) {
  std::string values;
  for (const int n : {1, 2, 4, 5, 10}) values += silt::number_text(divisor / n, 6) + ", ";
  return "must divide " + silt::number_text(divisor, 6) + " m (" + silt::number_text(divisor, 6) +
         " / n for a whole number n: " + values + "...)";
}

}  // namespace silt::examples

// SPDX-License-Identifier: MIT
/// @file
/// Parameter checks that throw std::invalid_argument naming the parameter, value and valid range.
#pragma once

#include <cmath>
#include <silt/core/number_text.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

namespace silt {

/// Throws std::invalid_argument("<name> = <value> is invalid: valid range is <range>"), the
/// value in its shortest exact text (number_text: 0.03, not 0.029999999999999999).
[[noreturn]] inline void throw_invalid(std::string_view name, double value,
                                       std::string_view range) {
  throw std::invalid_argument(std::string(name) + " = " + number_text(value) +
                              " is invalid: valid range is " + std::string(range));
}

/// value must be finite and > 0.
inline void require_positive(std::string_view name, double value) {
  if (!(value > 0) || !std::isfinite(value)) throw_invalid(name, value, "(0, inf)");
}

/// value must be finite and >= 0.
inline void require_non_negative(std::string_view name, double value) {
  if (!(value >= 0) || !std::isfinite(value)) throw_invalid(name, value, "[0, inf)");
}

/// value must be finite.
inline void require_finite(std::string_view name, double value) {
  if (!std::isfinite(value)) throw_invalid(name, value, "a finite number");
}

/// value must lie in [lower, upper] (or (lower, upper] when lower_open).
inline void require_in_range(std::string_view name, double value, double lower, double upper,
                             bool lower_open = false) {
  const bool low_ok = lower_open ? value > lower : value >= lower;
  if (!low_ok || !(value <= upper)) {
    throw_invalid(name, value,
                  (lower_open ? "(" : "[") + number_text(lower) + ", " + number_text(upper) + "]");
  }
}

}  // namespace silt

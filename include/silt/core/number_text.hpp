// SPDX-License-Identifier: MIT
/// @file
/// Numbers as text for messages and files: the shortest text that reads back to the same value
/// ("0.03", never "0.029999999999999999"), or a given number of significant digits.
#pragma once

#include <charconv>
#include <cmath>
#include <string>

namespace silt {

/// The shortest text that reads back to value (std::to_chars): "0.01", "1e-05", "inf", "nan".
[[nodiscard]] inline std::string number_text(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  return {buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr};
}

/// value with at most `digits` significant digits (printf's %g): "2e+18", "15.6", "0.05".
[[nodiscard]] inline std::string number_text(double value, int digits) {
  if (!std::isfinite(value)) return number_text(value);
  char buffer[48];
  return {
      buffer,
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, digits).ptr};
}

/// A count: every digit below 1e15 ("19652"), else 3 significant digits ("2e+18").
[[nodiscard]] inline std::string count_text(double count) {
  if (std::isfinite(count) && std::abs(count) < 1e15)
    return std::to_string(static_cast<long long>(std::llround(count)));
  return number_text(count, 3);
}

}  // namespace silt

// SPDX-License-Identifier: MIT
/// @file
/// silt's version, the same as CMake's project(silt VERSION ...) (tests/package/version.test.cpp
/// checks that they agree).
#pragma once

#include <string_view>

#define SILT_VERSION_MAJOR 0
#define SILT_VERSION_MINOR 1
#define SILT_VERSION_PATCH 0
/// "MAJOR.MINOR.PATCH".
#define SILT_VERSION_STRING "0.1.0"

namespace silt {

/// The version as text, "MAJOR.MINOR.PATCH".
inline constexpr std::string_view version = SILT_VERSION_STRING;

}  // namespace silt

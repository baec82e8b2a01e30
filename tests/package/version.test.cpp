// SPDX-License-Identifier: MIT
// The version macros of silt/version.hpp agree with CMake's project(silt VERSION ...), which
// tests/package/CMakeLists.txt passes to this test as SILT_PROJECT_VERSION.
#include <catch2/catch.hpp>
#include <silt/silt.hpp>
#include <string>

#ifndef SILT_PROJECT_VERSION
#error "tests/package/CMakeLists.txt passes CMake's PROJECT_VERSION as SILT_PROJECT_VERSION"
#endif

TEST_CASE("SILT_VERSION_* match CMake's project version", "[package]") {
  CHECK(std::string(SILT_VERSION_STRING) == SILT_PROJECT_VERSION);
  CHECK(std::to_string(SILT_VERSION_MAJOR) + "." + std::to_string(SILT_VERSION_MINOR) + "." +
            std::to_string(SILT_VERSION_PATCH) ==
        SILT_VERSION_STRING);
  CHECK(silt::version == SILT_VERSION_STRING);
}

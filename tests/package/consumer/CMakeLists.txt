# SPDX-License-Identifier: MIT
# A downstream project that uses an installed silt; built by tests/package/run_consumer.cmake.
cmake_minimum_required(VERSION 3.21)
project(silt_consumer LANGUAGES CXX)

find_package(silt CONFIG REQUIRED)
if(NOT silt_VERSION)
  message(FATAL_ERROR "siltConfigVersion.cmake did not set silt_VERSION")
endif()

add_executable(app main.cpp)
target_link_libraries(app PRIVATE silt::silt)
# main.cpp checks that the installed headers are the version the package config announces.
target_compile_definitions(app PRIVATE SILT_EXPECTED_VERSION="${silt_VERSION}")

# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.21)
project(silt VERSION 0.1.0 DESCRIPTION "Header-only SPH for water-sediment flows" LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(SILT_BUILD_TESTS "Build the test suite (top-level builds only)" ${PROJECT_IS_TOP_LEVEL})
option(SILT_BUILD_EXAMPLES "Build the example programs (top-level builds only)" ${PROJECT_IS_TOP_LEVEL})
option(SILT_BUILD_BENCHMARKS "Build the Google Benchmark programs (top-level builds only)" ${PROJECT_IS_TOP_LEVEL})
option(SILT_USE_ZLIB "Let silt's own programs write zlib-compressed frames when zlib is found" ON)
option(SILT_WARNINGS_AS_ERRORS "Treat warnings in silt's own tests, examples and benchmarks as errors" OFF)
# As Eigen's EIGEN_BUILD_CMAKE_PACKAGE: a project that vendors silt (add_subdirectory) installs
# nothing of it unless it asks.
option(SILT_INSTALL "Generate silt's install rules (headers, package config)" ${PROJECT_IS_TOP_LEVEL})
option(SILT_WITH_MPI "Build silt::distributed (MPI domain decomposition; Debian libopenmpi-dev) and its mpirun tests" OFF)
set(SILT_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder holding the measured data sets (koshizuka_oka1996/, rondon2011/)")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(silt INTERFACE)
add_library(silt::silt ALIAS silt)
target_include_directories(silt INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(silt INTERFACE cxx_std_20)
target_link_libraries(silt INTERFACE Eigen3::Eigen)

# silt/core/parallel.hpp runs loops on std::threads.
find_package(Threads REQUIRED)
target_link_libraries(silt INTERFACE Threads::Threads)

# silt/distributed/: the MPI decomposition (distributed::Mpi). Optional: silt::silt needs no MPI.
if(SILT_WITH_MPI)
  find_package(MPI 3.1 REQUIRED COMPONENTS CXX)
  add_library(silt_distributed INTERFACE)
  add_library(silt::distributed ALIAS silt_distributed)
  target_link_libraries(silt_distributed INTERFACE silt MPI::MPI_CXX)
  set_target_properties(silt_distributed PROPERTIES EXPORT_NAME distributed)
endif()

# Install: headers, exported target, package config (find_package(silt CONFIG)).
if(SILT_INSTALL)
  install(DIRECTORY include/silt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS silt EXPORT siltTargets)
  install(EXPORT siltTargets NAMESPACE silt:: DESTINATION ${CMAKE_INSTALL_DATADIR}/silt/cmake)
  configure_package_config_file(cmake/siltConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/siltConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/silt/cmake)
  # Header-only: the package fits any architecture.
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/siltConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/siltConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/siltConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_DATADIR}/silt/cmake)
  install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/silt)
  # silt::distributed, for find_package(silt CONFIG COMPONENTS distributed).
  if(SILT_WITH_MPI)
    install(TARGETS silt_distributed EXPORT siltDistributedTargets)
    install(EXPORT siltDistributedTargets NAMESPACE silt::
      DESTINATION ${CMAKE_INSTALL_DATADIR}/silt/cmake)
  endif()
endif()

# silt's own programs (never the library's users) get warnings on.
function(silt_project_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # GCC 12 reports false -Wrestrict positives inside std::string's operator+ at -O3 (GCC PR 105651).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(SILT_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# zlib-compressed frames (io/vtk.hpp, VtkEncoding::zlib) for silt's own programs: silt_frames
# carries SILT_WITH_ZLIB and zlib (Debian's zlib1g-dev) when found. It is never part of silt::silt,
# whose headers need only Eigen.
set(SILT_WITH_ZLIB OFF)
if(SILT_BUILD_TESTS OR SILT_BUILD_EXAMPLES)
  add_library(silt_frames INTERFACE)
  if(SILT_USE_ZLIB)
    find_package(ZLIB)
    if(ZLIB_FOUND)
      target_compile_definitions(silt_frames INTERFACE SILT_WITH_ZLIB=1)
      target_link_libraries(silt_frames INTERFACE ZLIB::ZLIB)
      set(SILT_WITH_ZLIB ON)
    endif()
  endif()
endif()

if(SILT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  # The tests that write or read every frame encoding.
  foreach(target IN ITEMS silt_test_io_vtk silt_test_app_run)
    target_link_libraries(${target} PRIVATE silt_frames)
  endforeach()
endif()
if(SILT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SILT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# SPDX-License-Identifier: MIT
# A downstream project that vendors silt with add_subdirectory; built by
# tests/package/run_consumer.cmake with -DSILT_SOURCE=<silt source folder>.
cmake_minimum_required(VERSION 3.21)
project(silt_subdirectory_consumer LANGUAGES CXX)

if(NOT SILT_SOURCE)
  message(FATAL_ERROR "pass -DSILT_SOURCE=<silt source folder>")
endif()
add_subdirectory(${SILT_SOURCE} silt)
# project(silt VERSION ...) sets silt_VERSION in silt's own folder scope only.
get_directory_property(silt_VERSION DIRECTORY ${SILT_SOURCE} DEFINITION silt_VERSION)
if(NOT silt_VERSION)
  message(FATAL_ERROR "silt's folder did not define silt_VERSION")
endif()

# silt is not the top-level project here, so it must add nothing but the library itself.
if(TARGET silt_catch_main)
  message(FATAL_ERROR "silt built its tests although it is not the top-level project")
endif()
if(SILT_BUILD_TESTS OR SILT_BUILD_EXAMPLES OR SILT_BUILD_BENCHMARKS)
  message(FATAL_ERROR "silt's SILT_BUILD_TESTS/EXAMPLES/BENCHMARKS default to ON in a subproject")
endif()
if(SILT_INSTALL)
  message(FATAL_ERROR "silt's SILT_INSTALL defaults to ON in a subproject")
endif()
get_property(silt_subdirs DIRECTORY ${SILT_SOURCE} PROPERTY SUBDIRECTORIES)
if(silt_subdirs)
  message(FATAL_ERROR "silt added subfolders as a subproject: ${silt_subdirs}")
endif()
get_property(silt_targets DIRECTORY ${SILT_SOURCE} PROPERTY BUILDSYSTEM_TARGETS)
if(NOT silt_targets STREQUAL "silt")
  message(FATAL_ERROR "silt defined targets besides the library as a subproject: ${silt_targets}")
endif()

# The same program as the installed-package consumer: the README's example.
add_executable(app ${CMAKE_CURRENT_SOURCE_DIR}/../consumer/main.cpp)
target_link_libraries(app PRIVATE silt::silt)
target_compile_definitions(app PRIVATE SILT_EXPECTED_VERSION="${silt_VERSION}")

# SPDX-License-Identifier: MIT
# Packaging checks: a downstream project that uses silt installed (find_package) and vendored
# (add_subdirectory) configures, builds and runs the README's example; the vendored one installs
# nothing of silt. See run_consumer.cmake for the steps.
foreach(mode IN ITEMS find_package add_subdirectory)
  if(mode STREQUAL "find_package")
    set(consumer consumer)
  else()
    set(consumer subdirectory)
  endif()
  add_test(NAME package.${mode}
    COMMAND ${CMAKE_COMMAND}
      -DMODE=${mode}
      -DSILT_SOURCE=${PROJECT_SOURCE_DIR}
      -DSILT_BUILD=${PROJECT_BINARY_DIR}
      -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/${consumer}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${mode}
      -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
      -DGENERATOR=${CMAKE_GENERATOR}
      -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
      -DCONFIG=$<CONFIG>
      -DAPP_ARGS=0.01
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
  # Each runs a full CMake configure and builds the README's example (a solver: about a minute),
  # which steps the README's dam break to t = 0.01 s.
  set_tests_properties(package.${mode} PROPERTIES LABELS package TIMEOUT 300)
endforeach()

# The version macros must match the project version (tests/package/version.test.cpp).
target_compile_definitions(silt_test_package_version PRIVATE
  SILT_PROJECT_VERSION="${PROJECT_VERSION}")

# SPDX-License-Identifier: MIT
# Builds and runs one downstream project of silt, as a user would. Run by ctest (see
# tests/package/CMakeLists.txt):
#   cmake -DMODE=find_package|add_subdirectory -DSILT_SOURCE=<src> -DSILT_BUILD=<build>
#         -DCONSUMER=<consumer project> -DWORK_DIR=<scratch folder> -DCXX_COMPILER=<c++>
#         -DGENERATOR=<generator> [-DMAKE_PROGRAM=<make>] [-DCONFIG=<config>]
#         [-DAPP_ARGS=<;-list>] -P run_consumer.cmake
# find_package:     installs silt from <build> into <WORK_DIR>/prefix, then builds the consumer
#                   against that prefix only (CMAKE_PREFIX_PATH).
# add_subdirectory: builds the consumer with -DSILT_SOURCE=<src>, then installs the consumer
#                   into <WORK_DIR>/prefix and requires that nothing was installed (a vendored
#                   silt has no install rules: SILT_INSTALL is off).
# Either way the consumer's program then runs with APP_ARGS.
# Any failing step stops the test and prints the step's command and its whole output.
cmake_minimum_required(VERSION 3.21)

foreach(var IN ITEMS MODE SILT_SOURCE SILT_BUILD CONSUMER WORK_DIR CXX_COMPILER GENERATOR)
  if("${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_consumer.cmake: -D${var}=... is required")
  endif()
endforeach()

# Runs the command in ARGN; stops with its command line and output when it does not exit 0.
function(run_step name)
  list(JOIN ARGN " " command_line)
  message(STATUS "[${MODE}] ${name}: ${command_line}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE output
                  ERROR_VARIABLE output)
  if(NOT status STREQUAL "0")
    # NOTICE prints the output as it is; FATAL_ERROR would re-wrap it.
    message(NOTICE "----- output of '${name}' -----\n${output}----- end of output -----")
    message(FATAL_ERROR "[${MODE}] step '${name}' failed (exit status: ${status})\n"
                        "command: ${command_line}")
  endif()
endfunction()

# A DESTDIR from the caller's environment would move the install away from the prefix.
unset(ENV{DESTDIR})
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/build")

set(config_args "")
if(NOT "${CONFIG}" STREQUAL "")
  set(config_args --config "${CONFIG}")
endif()
set(configure_args -S "${CONSUMER}" -B "${consumer_build}" -G "${GENERATOR}"
    "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" "-DCMAKE_BUILD_TYPE=${CONFIG}")
if(NOT "${MAKE_PROGRAM}" STREQUAL "")
  list(APPEND configure_args "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()

if(MODE STREQUAL "find_package")
  run_step("install silt" "${CMAKE_COMMAND}" --install "${SILT_BUILD}" --prefix "${prefix}"
           ${config_args})
  # Only the fresh prefix may provide silt: no package registry, no silt_DIR from elsewhere.
  list(APPEND configure_args "-DCMAKE_PREFIX_PATH=${prefix}"
       -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
elseif(MODE STREQUAL "add_subdirectory")
  list(APPEND configure_args "-DSILT_SOURCE=${SILT_SOURCE}")
else()
  message(FATAL_ERROR "run_consumer.cmake: unknown MODE '${MODE}'")
endif()

run_step("configure consumer" "${CMAKE_COMMAND}" ${configure_args})
if(MODE STREQUAL "find_package")
  file(STRINGS "${consumer_build}/CMakeCache.txt" silt_dir_line REGEX "^silt_DIR:")
  string(REGEX REPLACE "^silt_DIR:[A-Z]+=" "" silt_dir "${silt_dir_line}")
  file(REAL_PATH "${prefix}" real_prefix)
  file(REAL_PATH "${silt_dir}" real_silt_dir)
  string(FIND "${real_silt_dir}/" "${real_prefix}/" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "[${MODE}] the consumer found silt in '${silt_dir}', not in '${prefix}'")
  endif()
endif()

run_step("build consumer" "${CMAKE_COMMAND}" --build "${consumer_build}" ${config_args})

set(app "${consumer_build}/app")
if(NOT EXISTS "${app}" AND NOT "${CONFIG}" STREQUAL "")
  set(app "${consumer_build}/${CONFIG}/app")  # multi-config generators
endif()
run_step("run app" "${app}" ${APP_ARGS})

if(MODE STREQUAL "add_subdirectory")
  run_step("install consumer" "${CMAKE_COMMAND}" --install "${consumer_build}" --prefix "${prefix}"
           ${config_args})
  file(GLOB_RECURSE installed LIST_DIRECTORIES false "${prefix}/*")
  if(installed)
    list(JOIN installed "\n  " installed)
    message(FATAL_ERROR "[${MODE}] installing a project that vendors silt installed:\n  ${installed}")
  endif()
endif()
message(STATUS "[${MODE}] ok")

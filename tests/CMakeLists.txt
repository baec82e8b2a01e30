# SPDX-License-Identifier: MIT
find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(silt_catch_main OBJECT catch_main.cpp)
target_link_libraries(silt_catch_main PUBLIC Catch2::Catch2)

# One executable per test file: tests/<dir>/<name>.test.cpp -> silt_test_<dir>_<name>.
# Each Catch2 test case becomes a ctest test, labelled with its folder.
file(GLOB_RECURSE silt_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.test.cpp)
foreach(source IN LISTS silt_test_sources)
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${source})
  string(REGEX REPLACE "\\.test\\.cpp$" "" stem ${rel})
  string(REPLACE "/" "_" stem ${stem})
  set(target silt_test_${stem})
  add_executable(${target} ${source} $<TARGET_OBJECTS:silt_catch_main>)
  target_link_libraries(${target} PRIVATE silt::silt Catch2::Catch2)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/examples)
  target_compile_definitions(${target} PRIVATE SILT_DATA_DIR="${SILT_DATA_DIR}"
    SILT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  silt_project_options(${target})
  # ctest runs tests side by side: one thread each (tests that need more set it).
  # Label: the test's folder (solver, sediment, stability, ...): `ctest -L stability`.
  string(REGEX REPLACE "/.*$" "" label ${rel})
  catch_discover_tests(${target} TEST_PREFIX "${stem}: " PROPERTIES SKIP_RETURN_CODE 4
    LABELS ${label} ENVIRONMENT SILT_NUM_THREADS=1)
endforeach()
add_subdirectory(package)
if(SILT_WITH_MPI)
  add_subdirectory(distributed)
endif()

# The header layering of docs/architecture.md: no include runs upward, no include cycle.
add_test(NAME "layering: headers include only lower layers, with no cycle"
  COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
    -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.cmake)
set_tests_properties("layering: headers include only lower layers, with no cycle" PROPERTIES
  LABELS layering)

# Negative compile tests: each tests/compile_fail/<name>.cpp must be rejected by the compiler
# with the static_assert message (silt/solver/detail/composition.hpp, a policy's) given here:
# one for each family whose contract (<family>/concept.hpp) a policy breaks, and the rules of
# composing;
# the positive control (correct_composition) must compile with the same command line.
set(silt_compile_fail_dir ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail)
set(silt_compile_fail_includes
  "$<JOIN:$<TARGET_PROPERTY:silt,INTERFACE_INCLUDE_DIRECTORIES>;$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,|>")
set(silt_compile_fail_cases
  "wrong_policy_family|every policy must name its family"
  "unknown_family|a policy names a family that silt does not know"
  "duplicate_family|two policies of the same family were given"
  "bad_eos|the equation-of-state policy does not satisfy silt::EquationOfState"
  "wrong_constructor_argument|a constructor argument is not one of this solver's policies"
  "multiphase_with_eos|name no equation_of_state or viscosity policy beside it"
  "effective_pressure_without_water|an effective-pressure model needs a water phase"
  "implicit_artificial_viscosity|an implicit viscous stage needs a viscosity linear"
  "bad_kernel|the kernel policy does not satisfy silt::KernelPolicy"
  "bad_viscosity|the viscosity policy does not satisfy silt::ViscosityPolicy"
  "bad_rheology|the rheology does not satisfy silt::RheologyPolicy"
  "bad_turbulence|the turbulence policy does not satisfy silt::TurbulencePolicy"
  "bad_boundary|the boundary policy does not satisfy silt::BoundaryPolicy"
  "bad_diffusion|the density-diffusion policy does not satisfy silt::DiffusionPolicy"
  "bad_integrator|the integrator policy does not satisfy silt::IntegratorPolicy"
  "bad_viscous_stage|the viscous-stage policy does not satisfy silt::ViscousStagePolicy"
  "bad_phases|the phase policy does not satisfy silt::PhasePolicy"
  "bad_effective_pressure|the effective-pressure policy does not satisfy silt::EffectivePressurePolicy"
  "bad_transport|the transport policy does not satisfy silt::TransportPolicy"
  "bad_decomposition|the decomposition policy does not satisfy silt::DecompositionPolicy")
foreach(case IN LISTS silt_compile_fail_cases)
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 name)
  list(GET case 1 expected)
  add_test(NAME "compile_fail: ${name}"
    COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER}
      "-DINCLUDES=${silt_compile_fail_includes}" -DSOURCE=${silt_compile_fail_dir}/${name}.cpp
      -DEXPECT=fail -P ${silt_compile_fail_dir}/check_compile.cmake)
  set_tests_properties("compile_fail: ${name}" PROPERTIES LABELS compile_fail
    PASS_REGULAR_EXPRESSION "${expected}")
endforeach()
add_test(NAME "compile_fail: correct_composition (positive control)"
  COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER}
    "-DINCLUDES=${silt_compile_fail_includes}"
    -DSOURCE=${silt_compile_fail_dir}/correct_composition.cpp
    -DEXPECT=pass -P ${silt_compile_fail_dir}/check_compile.cmake)
set_tests_properties("compile_fail: correct_composition (positive control)" PROPERTIES
  LABELS compile_fail)

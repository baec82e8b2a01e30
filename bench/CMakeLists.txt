# SPDX-License-Identifier: MIT
find_package(benchmark REQUIRED)
file(GLOB silt_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.bench.cpp)
foreach(source IN LISTS silt_bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(bench_${name} ${source})
  target_link_libraries(bench_${name} PRIVATE silt::silt benchmark::benchmark)
  silt_project_options(bench_${name})
endforeach()
# The minimal kernel is the yardstick written without silt: plain OpenMP loops.
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  target_link_libraries(bench_minimal_kernel PRIVATE OpenMP::OpenMP_CXX)
endif()

# What accuracy costs in time: a plain program (no Google Benchmark), run by
# scripts/accuracy-vs-time.sh.
add_executable(accuracy_cost accuracy_cost.cpp)
target_link_libraries(accuracy_cost PRIVATE silt::silt)
silt_project_options(accuracy_cost)

# Distributed scaling (SILT_WITH_MPI): a plain program run under mpirun, docs/scaling.md.
if(SILT_WITH_MPI)
  add_executable(distributed_steps distributed_steps.cpp)
  target_link_libraries(distributed_steps PRIVATE silt::distributed)
  target_include_directories(distributed_steps PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  silt_project_options(distributed_steps)
endif()

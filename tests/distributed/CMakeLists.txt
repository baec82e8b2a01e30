# SPDX-License-Identifier: MIT
# The MPI tests (SILT_WITH_MPI=ON): decomposition.mpi.cpp under mpirun on 1, 2 and 3 processes,
# oversubscribed where the machine has fewer cores; OpenMPI is told that root may run it (CI
# runs as root).
add_executable(silt_test_distributed_decomposition decomposition.mpi.cpp)
target_link_libraries(silt_test_distributed_decomposition PRIVATE silt::distributed)
target_include_directories(silt_test_distributed_decomposition PRIVATE ${PROJECT_SOURCE_DIR}/examples)
silt_project_options(silt_test_distributed_decomposition)
foreach(np IN ITEMS 1 2 3)
  set(name "distributed: mpirun -np ${np} matches one process to the bit")
  add_test(NAME "${name}"
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe ${MPIEXEC_PREFLAGS}
      $<TARGET_FILE:silt_test_distributed_decomposition> ${MPIEXEC_POSTFLAGS})
  set_tests_properties("${name}" PROPERTIES LABELS distributed PROCESSORS ${np}
    ENVIRONMENT "SILT_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    FAIL_REGULAR_EXPRESSION "FAIL")
endforeach()

# Rank-count invariance under mpirun at 1-4 ranks (label mpi): np 1 writes the reference, np 2-4 compare.
find_program(MPIRUN_EXE mpirun)
if(MPIRUN_EXE)
  set(_inv ${CMAKE_CURRENT_SOURCE_DIR}/mpi/rank_invariance.py)
  foreach(np 1 2 3 4)
    add_test(NAME mpi.invariance.np${np}
             COMMAND /usr/bin/python3 ${_inv} $<TARGET_FILE:sid> ${CMAKE_CURRENT_SOURCE_DIR}/data/bed_2k.data
                     ${CMAKE_CURRENT_BINARY_DIR}/mpi_invariance ${np})
    set_tests_properties(mpi.invariance.np${np} PROPERTIES LABELS mpi PROCESSORS ${np} TIMEOUT 300
                         ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
    if(np EQUAL 1)
      set_tests_properties(mpi.invariance.np1 PROPERTIES FIXTURES_SETUP mpi_reference)
    else()
      set_tests_properties(mpi.invariance.np${np} PROPERTIES FIXTURES_REQUIRED mpi_reference)
    endif()
  endforeach()
endif()

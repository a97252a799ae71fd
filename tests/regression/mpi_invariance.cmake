# Rank-count invariance under mpirun at 1-4 ranks (label mpi): np 1 writes the reference, np 2-4 compare.
find_program(MPIRUN_EXE mpirun)
if(MPIRUN_EXE)
  set(_inv ${CMAKE_CURRENT_SOURCE_DIR}/mpi/rank_invariance.py)
  foreach(case channel rebalance empty)
    foreach(np 1 2 3 4)
      set(_name mpi.${case}.np${np})
      add_test(NAME ${_name}
               COMMAND /usr/bin/python3 ${_inv} $<TARGET_FILE:sid> ${CMAKE_CURRENT_SOURCE_DIR}/data/bed_2k.data
                       ${CMAKE_CURRENT_BINARY_DIR}/mpi_${case} ${np} ${case})
      set_tests_properties(${_name} PROPERTIES LABELS mpi PROCESSORS ${np} TIMEOUT 300
                           ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
      if(np EQUAL 1)
        set_tests_properties(${_name} PROPERTIES FIXTURES_SETUP mpi_ref_${case})
      else()
        set_tests_properties(${_name} PROPERTIES FIXTURES_REQUIRED mpi_ref_${case})
      endif()
    endforeach()
  endforeach()
endif()

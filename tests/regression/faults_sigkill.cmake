# Fault injection (issue 14): five SIGKILLs of a 2-rank run (before the first checkpoint, during a checkpoint
# write, between checkpoints, during a frame, at random), each resumed: outputs equal an uninterrupted run's.
add_test(NAME faults.sigkill
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/faults_sigkill.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/faults_sigkill)
set_tests_properties(faults.sigkill PROPERTIES LABELS "faults;mpi" PROCESSORS 2 TIMEOUT 900
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

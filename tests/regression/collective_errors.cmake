# Errors raised alike on every rank: one message, the documented exit code, no MPI_ABORT (issue 15).
add_test(NAME faults.collective_errors
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/collective_errors.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/collective_errors)
set_tests_properties(faults.collective_errors PROPERTIES LABELS "faults;mpi" PROCESSORS 2 TIMEOUT 300)

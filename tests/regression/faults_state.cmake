# Faults of the state (issue 14): nan/inf inputs refused, coincident grains stop the run (exit 3), wrapping of
# grains placed several periods outside the periodic width.
add_test(NAME faults.state
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/faults_state.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/faults_state)
set_tests_properties(faults.state PROPERTIES LABELS "faults;mpi" PROCESSORS 2 TIMEOUT 300
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# Restart checkpoints: bitwise restart equivalence at 1-3 ranks, corruption refused, SIGTERM/SIGUSR1 -> exit 75.
add_test(NAME checkpoint.restart
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/checkpoint_restart.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/bed_526.data ${CMAKE_CURRENT_BINARY_DIR}/checkpoint)
set_tests_properties(checkpoint.restart PROPERTIES LABELS "unit;mpi" PROCESSORS 2 TIMEOUT 400
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# Command-line faults (issue 14): exit 2 for a bad command line, --resume --steps below the checkpoint refused,
# a [[set]] selecting nothing warned, SIGINT checkpointing like SIGTERM.
add_test(NAME faults.cli
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/faults_cli.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/faults_cli)
set_tests_properties(faults.cli PROPERTIES LABELS "faults" TIMEOUT 300
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

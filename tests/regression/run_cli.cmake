# End-to-end checks of `sid run` / `sid schema` (outputs, formats, errors and exit codes).
add_test(NAME run.cli COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/run_cli.py $<TARGET_FILE:sid>
                              ${CMAKE_CURRENT_BINARY_DIR}/run_cli)
set_tests_properties(run.cli PROPERTIES LABELS unit TIMEOUT 120
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

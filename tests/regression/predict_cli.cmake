# End-to-end check of `sid predict` (base case, JSON keys, errors, sweeps, paper tables).
# The checking script lives in scripts/ so the *.cmake glob of this directory does not include it.
add_test(NAME predict.cli
         COMMAND ${CMAKE_COMMAND} -DSID=$<TARGET_FILE:sid> -P ${CMAKE_CURRENT_LIST_DIR}/scripts/predict_cli_check.cmake)
set_tests_properties(predict.cli PROPERTIES LABELS unit
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

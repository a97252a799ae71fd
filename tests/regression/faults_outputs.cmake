# Run directories and resumes that lose nothing (issue 14 items 1, 2, 5): refused/--overwrite, appended files cut
# back to the checkpoint, edited config.toml refused or accepted, checkpoint metadata checksummed.
add_test(NAME faults.outputs
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/faults_outputs.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/faults_outputs)
set_tests_properties(faults.outputs PROPERTIES LABELS "faults" TIMEOUT 300
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# `sid packing` refuses what it cannot measure (issue 14 item 7): multi-frame dumps, empty regions, --bin 0;
# reads sid checkpoints.
add_test(NAME faults.analysis
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/faults_analysis.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/bed_526.data ${CMAKE_CURRENT_BINARY_DIR}/faults_analysis)
set_tests_properties(faults.analysis PROPERTIES LABELS "faults" TIMEOUT 300
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

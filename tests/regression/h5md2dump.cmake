# tools/h5md2dump: H5MD snapshots to LIGGGHTS text dumps, equal to sid's own final.dump, at 1 and 2 ranks.
add_test(NAME h5md.h5md2dump COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/h5md2dump.py $<TARGET_FILE:sid>
                                     ${CMAKE_CURRENT_LIST_DIR}/../../tools/h5md2dump
                                     ${CMAKE_CURRENT_SOURCE_DIR}/data/bed_526.data ${CMAKE_CURRENT_BINARY_DIR}/h5md2dump)
set_tests_properties(h5md.h5md2dump PROPERTIES LABELS "unit;mpi" PROCESSORS 2 TIMEOUT 120
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

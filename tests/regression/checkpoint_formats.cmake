# Checkpoint format 3 (dense wall histories) still reads, and resumes as format 4 does, at 1 and 2 ranks.
add_test(NAME checkpoint.formats
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/checkpoint_formats.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/bed_526.data ${CMAKE_CURRENT_SOURCE_DIR}/data/checkpoint_v3_bed526.h5
                 ${CMAKE_CURRENT_BINARY_DIR}/checkpoint_formats)
set_tests_properties(checkpoint.formats PROPERTIES LABELS "unit;mpi" PROCESSORS 2 TIMEOUT 300
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# H5MD snapshot layout and values read back with h5py, at 1 and 2 ranks.
add_test(NAME h5md.readback COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/h5md_readback.py $<TARGET_FILE:sid>
                                    ${CMAKE_CURRENT_SOURCE_DIR}/data/bed_526.data ${CMAKE_CURRENT_BINARY_DIR}/h5md)
set_tests_properties(h5md.readback PROPERTIES LABELS "unit;mpi" PROCESSORS 2 TIMEOUT 120
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# F_m against v0 at the paper's sweep speeds (1-10 m/s) on a medium channel prepared in the test: exponent 6/5
# within 0.1 and F_m within eq. 12's C_1 band (issue 11). About 1.5 h on 2 cores (320 R x 8 R x 80 R bed, 5 speeds): labels `science;long` (ctest --test-dir build -R fm_v0_sweep).
add_test(NAME impact.fm_v0_sweep
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/fm_v0_sweep.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/fm_v0_sweep)
set_tests_properties(impact.fm_v0_sweep PROPERTIES LABELS "science;long;mpi" PROCESSORS 2 TIMEOUT 9000
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# F_m against v0 at 10-80 m/s (all above c0, the DSW regime) on a medium channel prepared in the test: exponent 6/5
# within 0.1 and F_m within eq. 12's C_1 band (issue 11). About 4 minutes on 2 cores: labels `science;long` (ctest --test-dir build -R fm_v0_sweep).
add_test(NAME impact.fm_v0_sweep
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/fm_v0_sweep.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/fm_v0_sweep)
set_tests_properties(impact.fm_v0_sweep PROPERTIES LABELS "science;long;mpi" PROCESSORS 2 TIMEOUT 2400
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# F_m against v0 at the paper's sweep speeds (1-10 m/s) on a medium channel prepared in the test: the paper's F_m
# rule, exponent 6/5 within 0.1 and C_1 in the paper's fitted range; c_p ~ v0 above c0, and the subsonic run
# against LIGGGHTS on the same bed where it is installed (issue 11). About 1.5-2.5 h on 2 cores (240 R x 8 R x
# 160 R bed, 5 speeds, ~9 GB of LIGGGHTS dumps for a while): labels `science;long` (ctest -R fm_v0_sweep).
add_test(NAME impact.fm_v0_sweep
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/fm_v0_sweep.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/fm_v0_sweep)
set_tests_properties(impact.fm_v0_sweep PROPERTIES LABELS "science;long;mpi" PROCESSORS 2 TIMEOUT 12000
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# Tangential and rolling springs carried across the periodic y seam (and slab faces) vs the analytic spring
# law, at 1, 2 and 3 ranks.
add_test(NAME history.seam
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/seam_history.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/seam_history)
set_tests_properties(history.seam PROPERTIES LABELS "physics;mpi" PROCESSORS 2 TIMEOUT 300
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

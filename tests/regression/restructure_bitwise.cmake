# Temporary (issue 10): final states of the test beds bit for bit those before the engine restructure.
# The hashes are of Release builds (SID_NATIVE) on this machine kind, so the ASan preset leaves it out.
add_test(NAME regression.restructure_bitwise
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/restructure_bitwise.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/restructure_bitwise)
set_tests_properties(regression.restructure_bitwise PROPERTIES LABELS "regression;mpi" PROCESSORS 2 TIMEOUT 600
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

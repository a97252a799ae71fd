# Resettled beds (E 5 -> 50 MPa, rho 2.5 -> 25 g/cc) against fresh pours of the target material on the same
# 72 R x 12 R x 48 R box (issue 15): sigma_zz / overburden within 10 % and delta_0(z) within 15 % at every depth (8 R bins).
# About 4 minutes on one core: labels `science;long` (ctest --test-dir build -R resettle_swaps --output-on-failure).
add_test(NAME prepare.resettle_swaps
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/resettle_swaps.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/resettle_swaps)
set_tests_properties(prepare.resettle_swaps PROPERTIES LABELS "science;long" TIMEOUT 1800)

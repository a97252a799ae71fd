# sid prepare: each preset lands within +-1 % of its Voronoi phi0 target on a 64R x 16R x 48R channel; the
# medium bed is then swapped to E x 10 and resettled (overlaps ~ E^-2/3, delta0(z) vs the paper's eq. 4).
# The issue's 200R x 16R x 80R channels run under the `long` label (ctest -L long).
foreach(preset loose medium compact)
  add_test(NAME prepare.${preset}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/prepare_channel.py $<TARGET_FILE:sid>
                   ${CMAKE_CURRENT_BINARY_DIR}/prepare preset ${preset})
  set_tests_properties(prepare.${preset} PROPERTIES LABELS "physics" TIMEOUT 900
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  add_test(NAME prepare.long.${preset}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/prepare_channel.py $<TARGET_FILE:sid>
                   ${CMAKE_CURRENT_BINARY_DIR}/prepare preset ${preset} 200 16 80 2)
  set_tests_properties(prepare.long.${preset} PROPERTIES LABELS "long;mpi" PROCESSORS 2 TIMEOUT 5400
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endforeach()
set_tests_properties(prepare.medium PROPERTIES FIXTURES_SETUP medium_bed)
add_test(NAME prepare.swap
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/prepare_channel.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/prepare swap ${CMAKE_CURRENT_BINARY_DIR}/prepare/medium_64x48_np1)
set_tests_properties(prepare.swap PROPERTIES LABELS "physics" TIMEOUT 900 FIXTURES_REQUIRED medium_bed
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
add_test(NAME prepare.signal
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/prepare_channel.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/prepare_signal signal)
set_tests_properties(prepare.signal PROPERTIES LABELS "physics" TIMEOUT 600
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# Commands that read a bed take its channel (box, walls, periodicity, floor raft) unless the config sizes it;
# sid prepare refuses a size that is not the bed's (issue 15).
add_test(NAME prepare.bed_geometry
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/bed_geometry.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/bed_geometry)
set_tests_properties(prepare.bed_geometry PROPERTIES LABELS "physics" TIMEOUT 300)

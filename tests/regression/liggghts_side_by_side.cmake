# sid vs LIGGGHTS 3.8.0 on the same 526-particle bed (settled and piston impact), PHYSICS.md-exact semantics.
find_program(LIGGGHTS_EXE liggghts)
if(LIGGGHTS_EXE)
  add_test(NAME liggghts.side_by_side
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/liggghts_side_by_side.py
                   $<TARGET_FILE:sid> ${CMAKE_CURRENT_SOURCE_DIR}/data/bed_526.data
                   ${CMAKE_CURRENT_BINARY_DIR}/side_by_side)
  set_tests_properties(liggghts.side_by_side PROPERTIES LABELS "liggghts;physics" TIMEOUT 300
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
else()
  message(WARNING "liggghts not found: the LIGGGHTS side-by-side test is not registered (tools/install-deps installs it)")
endif()

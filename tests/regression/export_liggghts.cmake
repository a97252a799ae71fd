# `sid export-liggghts`: the exported bed gives LIGGGHTS the same step-0 forces.
find_program(LIGGGHTS_EXE liggghts)
if(LIGGGHTS_EXE)
  add_test(NAME liggghts.export COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/export_liggghts.py
                                        $<TARGET_FILE:sid> ${CMAKE_CURRENT_SOURCE_DIR}/data/bed_526.data
                                        ${CMAKE_CURRENT_BINARY_DIR}/export_liggghts)
  set_tests_properties(liggghts.export PROPERTIES LABELS "liggghts;physics" TIMEOUT 120
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# The same prepared bed through the impact in sid (in-situ sensors) and in LIGGGHTS 3.8.0 (the exported
# in.impact, measured by `sid measure` on its dump pair): c_p per row and over rows, F_m within 10 %.
find_program(LIGGGHTS_EXE liggghts)
if(LIGGGHTS_EXE)
  add_test(NAME liggghts.impact
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/liggghts_impact.py $<TARGET_FILE:sid>
                   ${CMAKE_CURRENT_BINARY_DIR}/liggghts_impact)
  set_tests_properties(liggghts.impact PROPERTIES LABELS "science;liggghts" PROCESSORS 2 TIMEOUT 900
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# The impact run: the decks' start sequence, the DSW speed against v0, stop/resume and 2 ranks bit for bit.
add_test(NAME impact.run
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/impact_run.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/impact)
set_tests_properties(impact.run PROPERTIES LABELS "science;mpi" PROCESSORS 2 TIMEOUT 900
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

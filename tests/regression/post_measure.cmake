# The decks' dump pair ([post]) and `sid measure`: headers, stress/atom, in situ = offline, 2 ranks, resume.
add_test(NAME post.measure
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/post_measure.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/post_measure)
set_tests_properties(post.measure PROPERTIES LABELS "science;mpi" PROCESSORS 2 TIMEOUT 900
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

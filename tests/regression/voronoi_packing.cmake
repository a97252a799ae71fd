# `sid packing` (Voro++ radical cells) on the 2k bed at 1-4 ranks: bitwise rank invariance, phi0 plausible and
# within 2 % of an exact solid-volume estimate over the same box.
add_test(NAME voronoi.packing COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/voronoi_packing.py $<TARGET_FILE:sid>
                                      ${CMAKE_CURRENT_SOURCE_DIR}/data/bed_2k.data ${CMAKE_CURRENT_BINARY_DIR}/voronoi)
set_tests_properties(voronoi.packing PROPERTIES LABELS mpi PROCESSORS 2 TIMEOUT 120
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# ParaView (pvpython, tools/install-viz) opens a snapshot's XDMF sidecar (point count and fields against h5py)
# and an impact run's sensors.xdmf2 (one cell per sensor, every /sensors array).
# Labels `viz;long`: ParaView is a heavy optional package, so the default suite (-LE long) leaves this out.
add_test(NAME viz.paraview_snapshot
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/paraview_snapshot.py $<TARGET_FILE:sid> ${CMAKE_CURRENT_BINARY_DIR}/viz)
set_tests_properties(viz.paraview_snapshot PROPERTIES LABELS "viz;long" PROCESSORS 2 TIMEOUT 600
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

find_package(GTest REQUIRED)
include(GoogleTest)

# Shared helpers for tests (base material, small scenes).
add_library(sid_test_support INTERFACE)
target_include_directories(sid_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sid_test_support INTERFACE sid_io sid_channel sid_sensors sid_engine sid_theory sid_decomposition sid_analysis
                      GTest::gtest GTest::gtest_main)

# tests/unit/*.cpp: fast pure-function tests, one executable.
file(GLOB SID_UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
if(SID_UNIT_SOURCES)
  add_executable(sid_unit_tests ${SID_UNIT_SOURCES})
  target_link_libraries(sid_unit_tests PRIVATE sid_test_support)
  gtest_discover_tests(sid_unit_tests PROPERTIES LABELS unit DISCOVERY_MODE PRE_TEST)
endif()

# tests/physics/test_*.cpp: validation against analytic laws and LIGGGHTS numbers (PHYSICS.md section 4),
# one executable per file, label `physics`.
file(GLOB SID_PHYSICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/physics/test_*.cpp)
foreach(src ${SID_PHYSICS_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sid_test_support)
  target_compile_definitions(${name} PRIVATE SID_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} PROPERTIES LABELS physics DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
endforeach()

# Layering: each part includes only the parts below it; MPI only in decomposition/, io/, src/app/; HDF5 only in io/.
add_test(NAME layering.parts COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(layering.parts PROPERTIES LABELS unit)

# Scripted end-to-end and LIGGGHTS side-by-side tests (label `liggghts` needs the liggghts package).
file(GLOB SID_SCRIPT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regression/*.cmake)
foreach(f ${SID_SCRIPT_TESTS})
  include(${f})
endforeach()

# Visualisation tools open sid's files (label `viz`, with `long`: ParaView comes from tools/install-viz).
file(GLOB SID_VIZ_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viz/*.cmake)
foreach(f ${SID_VIZ_TESTS})
  include(${f})
endforeach()

# A real Slurm on localhost (label `slurm`): job templates and campaigns under munged + slurmctld + slurmd.
include(${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm.cmake)

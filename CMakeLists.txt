cmake_minimum_required(VERSION 3.25)
project(sid VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SID_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SID_NATIVE "Tune for the build machine (-march=native; the release preset turns it on)" OFF)

add_compile_options(-Wall -Wextra)
# sqrt never sets errno then, so the batched contact kernel vectorises (results are the same: IEEE sqrt).
add_compile_options(-fno-math-errno)
# The batched kernel's selects need masked arithmetic (AVX-512) or speculated arithmetic (AVX2: allowed once
# floating-point operations are not treated as trapping; sid never reads the FP exception flags). Builds
# without AVX (the portable preset) use the scalar law instead.
set_source_files_properties(src/physics/force_compute.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
if(SID_NATIVE)
  add_compile_options(-march=native)
endif()
if(SID_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 QUIET)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)

# The parts of sid, lowest first (docs/design.md "The house"; tests/check_layering.sh enforces who may include
# whom). The engine: core types, contact physics, neighbor search and the stepper. No MPI, no files.
add_library(sid_engine STATIC
  src/core/material_table.cpp
  src/core/particle_store.cpp
  src/core/wall_history_table.cpp
  src/neighbor/neighbor_list.cpp
  src/neighbor/periodic_images.cpp
  src/physics/force_compute.cpp
  src/engine/simulation.cpp
  src/engine/simulation_restart.cpp
  src/engine/generators.cpp
  src/engine/time_step.cpp
  src/engine/runner.cpp
)
target_include_directories(sid_engine PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR})
target_link_libraries(sid_engine PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json sid_theory)

# Measurements of a bed on one rank (energies, overlaps, packing slices, contact stress).
add_library(sid_sensors STATIC
  src/sensors/diagnostics.cpp
  src/sensors/bed_measurements.cpp
  src/sensors/sensor_grid.cpp
  src/sensors/wave_detectors.cpp
  src/sensors/wave_fits.cpp
  src/sensors/sensor_record.cpp
  src/sensors/wave_profiles.cpp
  src/sensors/paper_wavefront.cpp
  src/sensors/dilation.cpp
  src/sensors/sensor_reducer.cpp
  src/sensors/grain_frame.cpp
  src/sensors/frame_sensors.cpp
  src/analysis/slice_packing.cpp
)
target_link_libraries(sid_sensors PUBLIC sid_engine)

# The channel: preparation recipes and the fill (later the piston and floor drive).
add_library(sid_channel STATIC
  src/channel/channel_fill.cpp
  src/channel/prepare_spec.cpp
  src/channel/prepare_plan.cpp
  src/channel/settle_stages.cpp
  src/channel/impact_stage.cpp
)
target_link_libraries(sid_channel PUBLIC sid_engine sid_sensors)

# Slab geometry, load balancing along x, and the halo and migration plans: pure functions, METIS, no MPI.
find_library(METIS_LIB metis REQUIRED)
find_path(METIS_INCLUDE metis.h REQUIRED)
add_library(sid_decomposition STATIC
  decomposition/slab_decomposition.cpp
  decomposition/load_balance.cpp
  decomposition/halo_plan.cpp
  decomposition/migration_plan.cpp
)
target_include_directories(sid_decomposition PUBLIC ${CMAKE_SOURCE_DIR} PRIVATE ${METIS_INCLUDE})
target_link_libraries(sid_decomposition PUBLIC sid_engine PRIVATE ${METIS_LIB})

# Campaigns (src/campaign): sweep expansion, bed sharing, costs, the task state machine, and the fit of eq. 11
# to a campaign's sweeps. Standard library and Eigen only.
add_library(sid_campaign STATIC
  src/campaign/sweep.cpp
  src/campaign/campaign_plan.cpp
  src/campaign/campaign_cost.cpp
  src/campaign/task_state.cpp
  src/campaign/student_t.cpp
  src/campaign/fit_scaling.cpp
  src/campaign/fit_sweeps.cpp
)
target_include_directories(sid_campaign PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(sid_campaign PUBLIC Eigen3::Eigen)

# File formats and configuration.
add_library(sid_io STATIC
  io/config.cpp
  io/config_schema.cpp
  io/liggghts_data.cpp
  io/liggghts_dump.cpp
  io/append_files.cpp
  io/config_diff.cpp
  io/summary.cpp
  io/liggghts_export.cpp
  io/liggghts_impact_deck.cpp
  io/post_dump.cpp
  io/campaign_file.cpp
)
target_link_libraries(sid_io PUBLIC sid_engine sid_channel sid_sensors sid_campaign tomlplusplus::tomlplusplus
                              nlohmann_json::nlohmann_json)

# The paper's closed-form relations (src/theory): standard library only, no MPI.
add_library(sid_theory STATIC
  src/theory/material_relations.cpp
  src/theory/contact_time.cpp
  src/theory/root_find.cpp
  src/theory/overlap_depth.cpp
  src/theory/sound_speed.cpp
  src/theory/wavefront_force.cpp
  src/theory/loft_depth.cpp
  src/theory/parameters.cpp
  src/theory/predictions.cpp
  src/theory/paper_tables.cpp
)
target_include_directories(sid_theory PUBLIC ${CMAKE_SOURCE_DIR}/src)

# Parallel HDF5 (Debian libhdf5-openmpi-dev) for H5MD snapshots.
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "sid needs parallel HDF5 (Debian: libhdf5-openmpi-dev)")
endif()

# The MPI seam: slab exchange and parallel output.
add_library(sid_parallel STATIC
  decomposition/mpi_slab_exchange.cpp
  decomposition/mpi_communicator.cpp
  io/parallel_output.cpp
  io/h5md_snapshot.cpp
  io/checkpoint.cpp
  io/checkpoint_rows.cpp
  io/sensors_file.cpp
  io/sensors_xdmf.cpp
)
target_include_directories(sid_parallel PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(sid_parallel PUBLIC sid_decomposition sid_io sid_engine MPI::MPI_CXX ${HDF5_C_LIBRARIES})

# What commands compose: start states, initial conditions, output files and schedules, exit codes.
add_library(sid_driver STATIC
  src/app/start_state.cpp
  src/app/initial_conditions.cpp
  src/app/run_outputs.cpp
  src/app/run_directory.cpp
  src/app/post_dumps.cpp
  src/app/impact_dilation.cpp
  src/app/impact_assessment.cpp
  src/app/prepare_start.cpp
  src/app/prepare_outputs.cpp
)
target_include_directories(sid_driver PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(sid_driver PUBLIC sid_parallel sid_io sid_channel sid_sensors sid_engine sid_theory
                                        MPI::MPI_CXX)

add_executable(sid src/app/main.cpp src/app/run_command.cpp src/app/predict_command.cpp
               src/app/prepare_command.cpp src/app/measure_command.cpp src/app/campaign_command.cpp
               src/app/campaign_layout.cpp src/app/campaign_setup.cpp src/app/campaign_task.cpp
               src/app/campaign_estimate.cpp src/app/campaign_local.cpp src/app/campaign_slurm.cpp
               src/app/campaign_collect.cpp
               src/app/fit_inputs.cpp src/app/fit_command.cpp src/app/fit_table.cpp src/app/report_command.cpp)
target_include_directories(sid PRIVATE ${CLI11_INCLUDE_DIR})
# `sid report` finds tools/plot/campaign_report.py in the source tree it was built from.
target_compile_definitions(sid PRIVATE SID_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(sid PRIVATE sid_driver sid_parallel sid_io sid_channel sid_sensors sid_engine sid_theory
                              sid_campaign MPI::MPI_CXX)

# Voronoi packing (docs/voronoi.md): Voro++ radical cells in their own library, so the engine never needs
# voro++; the slab-parallel driver (MPI) beside it; `sid packing` in the executable.
find_path(VORO_INCLUDE_DIR voro++/voro++.hh REQUIRED)
find_library(VORO_LIB voro++ REQUIRED)
add_library(sid_analysis STATIC src/analysis/voronoi_packing.cpp)
target_include_directories(sid_analysis PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR} PRIVATE ${VORO_INCLUDE_DIR})
target_link_libraries(sid_analysis PUBLIC Eigen3::Eigen PRIVATE ${VORO_LIB})
add_library(sid_voronoi_parallel STATIC decomposition/voronoi_parallel.cpp)
target_link_libraries(sid_voronoi_parallel PUBLIC sid_analysis sid_engine MPI::MPI_CXX)
target_sources(sid PRIVATE src/app/packing_command.cpp)
target_link_libraries(sid PRIVATE sid_voronoi_parallel)
target_link_libraries(sid_driver PUBLIC sid_voronoi_parallel)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

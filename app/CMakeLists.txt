# The vsim program links only what every command may need (docs/performance.md,
# docs/decisions.md):
#   vsim                     the simulation commands; no Fortran, no OSMesa/LLVM/assimp;
#   lib/vsim/vsim-analysis   the analysis and design commands (vsim::analysis, SLICOT/LAPACK/
#                            gfortran), which vsim runs in its place for `passivity`, `design`
#                            and `geometry`;
#   lib/vsim-render.so       the renderer's commands (render, plot, and the plots:/render:
#                            outputs of run), a module vsim loads on demand (module.hpp).
add_library(vsim_app_common STATIC linear_common.cpp)
target_link_libraries(vsim_app_common PUBLIC vsim::analysis_linear vsim::plot vsim::scenarios
                      vsim::controllers vsim::vehicles vsim::core CLI11::CLI11
                      PRIVATE vsim_warnings)

add_executable(vsim main.cpp module.cpp cmd_info.cpp cmd_run.cpp cmd_linearise.cpp
                    cmd_modes.cpp cmd_freqresp.cpp cmd_ride.cpp cmd_equilibrium.cpp cmd_tyre.cpp
                    cmd_controllers.cpp cmd_sweep.cpp cmd_report.cpp)
target_compile_definitions(vsim PRIVATE VSIM_VERSION="${PROJECT_VERSION}")
# One translation unit: CLI11's validators are namespace-scope constants that every file
# including it constructs at start-up (heap and page faults before main); one copy instead of 13.
set_target_properties(vsim PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_link_libraries(vsim PRIVATE vsim_app_common vsim::sweep vsim::report vsim::plot vsim::tyres vsim::scenarios
                      vsim::controllers vsim::vehicles vsim::core CLI11::CLI11 vsim_yaml
                      nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} vsim_warnings)

add_executable(vsim_analysis_program main.cpp module.cpp cmd_passivity.cpp cmd_design.cpp
                                     cmd_geometry.cpp)
set_target_properties(vsim_analysis_program PROPERTIES OUTPUT_NAME vsim-analysis
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/vsim)
target_compile_definitions(vsim_analysis_program PRIVATE VSIM_VERSION="${PROJECT_VERSION}"
                           VSIM_ANALYSIS_PROGRAM)
target_link_libraries(vsim_analysis_program PRIVATE vsim_app_common vsim::analysis vsim::plot
                      CLI11::CLI11 ${CMAKE_DL_LIBS} vsim_warnings)

# Modules are linked with --no-undefined, except in the sanitizer builds: clang links the
# sanitizer runtime into the executable only, so a module leaves the __asan_*/__tsan_* symbols to
# the program that loads it.
set(VSIM_MODULE_NO_UNDEFINED -Wl,--no-undefined)
if(VSIM_SANITIZE OR VSIM_FUZZ OR VSIM_TSAN)
  set(VSIM_MODULE_NO_UNDEFINED)
endif()

# lib/vsim-render.so: its own copy of the vsim libraries it uses, only vsim_module_get exported.
add_library(vsim_render_module MODULE render_module.cpp cmd_render.cpp
                                      cmd_plot.cpp render_common.cpp)
set_target_properties(vsim_render_module PROPERTIES PREFIX "" OUTPUT_NAME vsim-render
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(vsim_render_module PRIVATE VSIM_VERSION="${PROJECT_VERSION}")
target_link_options(vsim_render_module PRIVATE -Wl,--exclude-libs,ALL ${VSIM_MODULE_NO_UNDEFINED})
target_link_libraries(vsim_render_module PRIVATE vsim::render vsim::scenarios vsim::vehicles
                      vsim::core CLI11::CLI11 vsim_yaml nlohmann_json::nlohmann_json vsim_warnings)

# `vsim design ...`, `vsim render ...` need the helper and the module: build them with vsim.
add_dependencies(vsim vsim_analysis_program vsim_render_module)

# lib/vsim-mpi.so: the MPI calls of a distributed `vsim sweep` (mpi_module_abi.h), built when
# Open MPI (or another MPI) is installed. vsim loads it only when an MPI launcher started it,
# so the program itself neither links nor loads libmpi (docs/sweeps.md, "MPI").
option(VSIM_MPI "Build the MPI module of vsim sweep when an MPI library is found" ON)
if(VSIM_MPI)
  find_package(MPI COMPONENTS C)
endif()
if(VSIM_MPI AND MPI_C_FOUND)
  add_library(vsim_mpi_module MODULE mpi_module.cpp)
  set_target_properties(vsim_mpi_module PROPERTIES PREFIX "" OUTPUT_NAME vsim-mpi
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_options(vsim_mpi_module PRIVATE ${VSIM_MODULE_NO_UNDEFINED})
  target_link_libraries(vsim_mpi_module PRIVATE MPI::MPI_C vsim_warnings)
  add_dependencies(vsim vsim_mpi_module)
  message(STATUS "vsim: MPI module for vsim sweep: ${MPI_C_LIBRARIES}")
else()
  message(STATUS "vsim: no MPI found; vsim sweep runs on threads only")
endif()

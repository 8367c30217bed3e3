# The vsim program, built as two executables from one main.cpp (docs/decisions.md):
#   vsim                     the simulation commands; links no Fortran;
#   lib/vsim/vsim-analysis   the analysis and design commands (vsim::analysis, SLICOT/LAPACK/
#                            gfortran), which vsim runs in its place for `passivity`, `design`
#                            and `geometry`.
add_library(vsim_app_common STATIC linear_common.cpp)
target_link_libraries(vsim_app_common PUBLIC vsim::analysis_linear vsim::render vsim::scenarios
                      vsim::controllers vsim::vehicles vsim::core CLI11::CLI11
                      PRIVATE vsim_warnings)

add_executable(vsim main.cpp cmd_info.cpp cmd_run.cpp cmd_linearise.cpp cmd_modes.cpp
                    cmd_freqresp.cpp cmd_equilibrium.cpp cmd_render.cpp cmd_plot.cpp render_common.cpp cmd_tyre.cpp
                    cmd_controllers.cpp)
target_compile_definitions(vsim PRIVATE VSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(vsim PRIVATE vsim_app_common vsim::tyres vsim::render vsim::scenarios
                      vsim::controllers vsim::vehicles vsim::core CLI11::CLI11 yaml-cpp
                      nlohmann_json::nlohmann_json vsim_warnings)

add_executable(vsim_analysis_program main.cpp cmd_passivity.cpp cmd_design.cpp cmd_geometry.cpp)
set_target_properties(vsim_analysis_program PROPERTIES OUTPUT_NAME vsim-analysis
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/vsim)
target_compile_definitions(vsim_analysis_program PRIVATE VSIM_VERSION="${PROJECT_VERSION}"
                           VSIM_ANALYSIS_PROGRAM)
target_link_libraries(vsim_analysis_program PRIVATE vsim_app_common vsim::analysis vsim::render
                      CLI11::CLI11 vsim_warnings)
# `vsim design ...` needs the helper: build it whenever vsim is built.
add_dependencies(vsim vsim_analysis_program)

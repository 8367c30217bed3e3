add_executable(vsim main.cpp cmd_info.cpp cmd_run.cpp cmd_linearise.cpp cmd_modes.cpp
                    cmd_freqresp.cpp cmd_passivity.cpp cmd_design.cpp cmd_geometry.cpp cmd_equilibrium.cpp linear_common.cpp cmd_render.cpp cmd_plot.cpp
                    render_common.cpp cmd_tyre.cpp cmd_controllers.cpp)
target_compile_definitions(vsim PRIVATE VSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(vsim PRIVATE vsim::tyres vsim::render vsim::scenarios vsim::controllers vsim::vehicles vsim::core CLI11::CLI11 yaml-cpp
                      nlohmann_json::nlohmann_json vsim_warnings)

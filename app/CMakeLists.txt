# The vsim program links only what every command may need. The renderer's commands (render,
# plot, and the plots:/render: outputs of run) are a module loaded on demand (module.hpp), so
# the other commands never load OSMesa, LLVM, assimp or libpng.
add_executable(vsim main.cpp module.cpp run_common.cpp cmd_info.cpp cmd_run.cpp cmd_linearise.cpp
                    cmd_modes.cpp cmd_freqresp.cpp cmd_passivity.cpp cmd_design.cpp
                    cmd_geometry.cpp cmd_equilibrium.cpp linear_common.cpp cmd_tyre.cpp
                    cmd_controllers.cpp)
target_compile_definitions(vsim PRIVATE VSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(vsim PRIVATE vsim::plot vsim::tyres vsim::scenarios vsim::controllers vsim::vehicles
                      vsim::core CLI11::CLI11 yaml-cpp nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS}
                      vsim_warnings)

# lib/vsim-render.so: its own copy of the vsim libraries it uses, only vsim_module_get exported.
add_library(vsim_render_module MODULE render_module.cpp run_common.cpp cmd_render.cpp
                                      cmd_plot.cpp render_common.cpp)
set_target_properties(vsim_render_module PROPERTIES PREFIX "" OUTPUT_NAME vsim-render
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(vsim_render_module PRIVATE VSIM_VERSION="${PROJECT_VERSION}")
target_link_options(vsim_render_module PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
target_link_libraries(vsim_render_module PRIVATE vsim::render vsim::scenarios vsim::vehicles
                      vsim::core CLI11::CLI11 yaml-cpp nlohmann_json::nlohmann_json vsim_warnings)
add_dependencies(vsim vsim_render_module)

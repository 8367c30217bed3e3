add_executable(vsim main.cpp cmd_info.cpp cmd_run.cpp)
target_compile_definitions(vsim PRIVATE VSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(vsim PRIVATE vsim::scenarios vsim::vehicles vsim::core CLI11::CLI11
                      vsim_warnings)

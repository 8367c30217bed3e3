add_library(vsim_scenarios src/scenario.cpp src/runner.cpp)
add_library(vsim::scenarios ALIAS vsim_scenarios)
target_include_directories(vsim_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(vsim_scenarios PRIVATE VSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(vsim_scenarios
  PUBLIC vsim::core vsim::files
  PRIVATE vsim::controllers vsim::vehicles vsim_yaml nlohmann_json::nlohmann_json vsim_warnings)

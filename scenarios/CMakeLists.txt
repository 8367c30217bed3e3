add_library(vsim_scenarios src/scenario.cpp src/runner.cpp src/road.cpp src/ride_metrics.cpp
            src/road_section.cpp src/road_input.cpp src/ride_block.cpp src/ride_frequency.cpp
            src/run_outputs.cpp)
add_library(vsim::scenarios ALIAS vsim_scenarios)
target_include_directories(vsim_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(vsim_scenarios PRIVATE VSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(vsim_scenarios
  PUBLIC vsim::core vsim::files vsim::vehicles  # RunOptions::overrides are vehicles::Override
  PRIVATE vsim::controllers vsim::tyres vsim_yaml nlohmann_json::nlohmann_json vsim_warnings)

# Parameter studies (vsim sweep): scenario and linearise cases, so above vsim::analysis_linear.
find_package(Threads REQUIRED)
add_library(vsim_sweep src/sweep_file.cpp src/sweep_run.cpp src/sweep_plot.cpp)
add_library(vsim::sweep ALIAS vsim_sweep)
target_include_directories(vsim_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsim_sweep
  PUBLIC vsim::scenarios vsim::files
  PRIVATE vsim::analysis_linear vsim::plot vsim::lti Threads::Threads vsim_yaml
          nlohmann_json::nlohmann_json vsim_warnings)

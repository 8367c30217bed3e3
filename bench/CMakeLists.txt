include(${CMAKE_CURRENT_SOURCE_DIR}/handcoded.cmake)

add_executable(bench_full_car bench_full_car.cpp)
target_compile_definitions(bench_full_car PRIVATE VSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_full_car PRIVATE vsim_handcoded vsim::vehicles vsim::core
                      benchmark::benchmark vsim_warnings)

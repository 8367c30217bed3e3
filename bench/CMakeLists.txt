include(${CMAKE_CURRENT_SOURCE_DIR}/handcoded.cmake)

add_executable(bench_full_car bench_full_car.cpp)
target_compile_definitions(bench_full_car PRIVATE VSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_full_car PRIVATE vsim_handcoded vsim::vehicles vsim::core
                      benchmark::benchmark vsim_warnings)

# Double-wishbone quarter car (issue 3, item 6): hand-coded GGL baseline, benchmark and test.
add_library(vsim_handcoded_dw STATIC handcoded_dw_quarter.cpp)
target_include_directories(vsim_handcoded_dw PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vsim_handcoded_dw PUBLIC vsim_handcoded PRIVATE vsim_warnings)

add_executable(bench_double_wishbone bench_double_wishbone.cpp)
target_compile_definitions(bench_double_wishbone PRIVATE VSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_double_wishbone PRIVATE vsim_handcoded_dw vsim::vehicles vsim::core
                      benchmark::benchmark vsim_warnings)

if(TARGET GTest::gtest_main)
  add_executable(test_handcoded_dw_quarter test_handcoded_dw_quarter.cpp)
  target_compile_definitions(test_handcoded_dw_quarter PRIVATE VSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(test_handcoded_dw_quarter PRIVATE vsim_handcoded_dw vsim::vehicles
                        vsim::core GTest::gtest_main vsim_warnings)
  include(GoogleTest)
  gtest_discover_tests(test_handcoded_dw_quarter)
endif()

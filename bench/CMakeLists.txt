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

# The benchmark table of issue 12 (item 7): bench_vsim, run by `make bench` (bench/README.md).
# Hand-coded double-wishbone full car (GGL, IDA), the third hand-coded baseline.
add_library(vsim_handcoded_dw_full STATIC handcoded_dw_full.cpp)
target_include_directories(vsim_handcoded_dw_full PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vsim_handcoded_dw_full PUBLIC vsim_handcoded PRIVATE vsim_warnings)

# The hand-coded side of the whole-process pair: a program writing the same rows as `vsim run`.
add_executable(handcoded_full_car_run handcoded_full_car_run.cpp)
target_link_libraries(handcoded_full_car_run PRIVATE vsim_handcoded vsim_warnings)
add_executable(handcoded_full_car_run_plus handcoded_full_car_run.cpp)
target_compile_definitions(handcoded_full_car_run_plus PRIVATE HANDCODED_COMPILED_PARTS)
target_include_directories(handcoded_full_car_run_plus PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(handcoded_full_car_run_plus PRIVATE vsim_handcoded vsim::core vsim_warnings)

# MuJoCo (Debian libmujoco-dev) is optional: without it the MuJoCo row says "not built". Found by
# header and library (Debian's mujocoConfig.cmake names /usr/include/libqhull_r/, which only
# libqhull-dev provides, and CMake rejects the imported target without it).
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
add_library(vsim_bench_mujoco STATIC mujoco_full_car.cpp)
target_include_directories(vsim_bench_mujoco PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vsim_bench_mujoco PUBLIC vsim_handcoded PRIVATE vsim_warnings)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  target_compile_definitions(vsim_bench_mujoco PRIVATE VSIM_HAVE_MUJOCO)
  target_include_directories(vsim_bench_mujoco PRIVATE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(vsim_bench_mujoco PRIVATE ${MUJOCO_LIBRARY})
  message(STATUS "bench: MuJoCo found (${MUJOCO_LIBRARY}), bench_vsim times it")
else()
  message(STATUS "bench: MuJoCo not found (libmujoco-dev), bench_vsim's MuJoCo row says not built")
endif()

# The start-up floor: a C++ hello world, timed beside `vsim --version`.
add_executable(startup_floor startup_floor.cpp)

add_executable(bench_vsim bench_vsim.cpp)
target_compile_definitions(bench_vsim PRIVATE VSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           VSIM_BINARY_DIR="${PROJECT_BINARY_DIR}"
                           VSIM_EXE="$<TARGET_FILE:vsim>"
                           HANDCODED_RUN_EXE="$<TARGET_FILE:handcoded_full_car_run>"
                           HANDCODED_RUN_PLUS_EXE="$<TARGET_FILE:handcoded_full_car_run_plus>"
                           STARTUP_FLOOR_EXE="$<TARGET_FILE:startup_floor>")
# core/src: the compiled SUNDIALS parts vsim uses (the [HFC+] row).
target_include_directories(bench_vsim PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(bench_vsim PRIVATE vsim_handcoded_dw_full vsim_handcoded_dw vsim_bench_mujoco
                      vsim::scenarios vsim::vehicles vsim::core vsim_warnings)
add_dependencies(bench_vsim vsim handcoded_full_car_run handcoded_full_car_run_plus startup_floor)

if(TARGET GTest::gtest_main)
  add_executable(test_handcoded_dw_full test_handcoded_dw_full.cpp)
  target_compile_definitions(test_handcoded_dw_full PRIVATE VSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(test_handcoded_dw_full PRIVATE vsim_handcoded_dw_full vsim::vehicles
                        vsim::core GTest::gtest_main vsim_warnings)
  gtest_discover_tests(test_handcoded_dw_full)
endif()

# The parameter-study benchmark (issue 15): vsim sweep against a loop of vsim run, 2 threads,
# 2 MPI ranks and the 64-rank estimate; run by `make bench` after bench_vsim.
add_executable(bench_sweep bench_sweep.cpp)
target_compile_definitions(bench_sweep PRIVATE VSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           VSIM_EXE="$<TARGET_FILE:vsim>")
target_link_libraries(bench_sweep PRIVATE vsim::sweep nlohmann_json::nlohmann_json vsim_warnings)
add_dependencies(bench_sweep vsim)

# Hand-coded IDA full-car baseline (spec M5) and its test. Meant to be include()d from
# bench/CMakeLists.txt; needs SUNDIALS (ida nvecserial sunmatrixdense sunlinsoldense) found.
add_library(vsim_handcoded STATIC ${CMAKE_CURRENT_LIST_DIR}/handcoded_full_car.cpp)
target_include_directories(vsim_handcoded PUBLIC ${CMAKE_CURRENT_LIST_DIR})
# The same SUNDIALS linkage as vsim (static where available), so that the whole-process
# comparison of bench_vsim counts the same start-up costs on both sides.
if(TARGET vsim_sundials)
  target_link_libraries(vsim_handcoded PUBLIC vsim_sundials)
else()
  target_link_libraries(vsim_handcoded PUBLIC SUNDIALS::ida SUNDIALS::nvecserial
                                              SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
endif()
target_compile_features(vsim_handcoded PUBLIC cxx_std_20)
if(TARGET vsim_warnings)
  target_link_libraries(vsim_handcoded PRIVATE vsim_warnings)
endif()

if(TARGET GTest::gtest_main)
  add_executable(test_handcoded_full_car ${CMAKE_CURRENT_LIST_DIR}/test_handcoded_full_car.cpp)
  target_link_libraries(test_handcoded_full_car PRIVATE vsim_handcoded GTest::gtest_main)
  if(TARGET vsim_warnings)
    target_link_libraries(test_handcoded_full_car PRIVATE vsim_warnings)
  endif()
  # Extra trajectory check against tests/reference when that library is part of the build.
  if(TARGET vsim_reference)
    target_link_libraries(test_handcoded_full_car PRIVATE vsim_reference)
    target_compile_definitions(test_handcoded_full_car PRIVATE VSIM_HANDCODED_HAVE_REFERENCE)
  endif()
  include(GoogleTest)
  gtest_discover_tests(test_handcoded_full_car)
endif()

cmake_minimum_required(VERSION 3.22)
project(vsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The vsim libraries are static; the command modules (app/module.hpp) link them into shared
# objects too.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(VSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(VSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
# docs/reliability.md: `make test-sanitize` (ASan + UBSan, build-sanitize/) and `make fuzz`
# (libFuzzer targets, clang, build-fuzz/).
option(VSIM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VSIM_FUZZ "Build the libFuzzer targets of fuzz/ (clang; implies the sanitizers)" OFF)
if(VSIM_SANITIZE OR VSIM_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(VSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VSIM_FUZZ needs clang (cmake -DCMAKE_CXX_COMPILER=clang++ "
                        "-DCMAKE_C_COMPILER=clang)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED COMPONENTS ida nvecserial sunmatrixdense sunlinsoldense)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Warnings on for our own targets only.
add_library(vsim_warnings INTERFACE)
target_compile_options(vsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12)
  # False positives of GCC 12 inside libstdc++'s std::string (GCC bugs 105329, 105562).
  target_compile_options(vsim_warnings INTERFACE -Wno-restrict -Wno-maybe-uninitialized)
endif()

add_subdirectory(files)
add_subdirectory(lti)
add_subdirectory(core)
add_subdirectory(tyres)
add_subdirectory(controllers)
add_subdirectory(vehicles)
add_subdirectory(scenarios)
add_subdirectory(analysis)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(examples)
if(VSIM_FUZZ)
  add_subdirectory(fuzz)
endif()

# Invariant: vsim_analysis is the only target that links the Fortran design stack (SLICOT,
# LAPACK, gfortran); everything else reaches it only through vsim::analysis.
function(vsim_check_fortran_links dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t ${targets})
    get_target_property(libs ${t} LINK_LIBRARIES)
    if(libs AND NOT t STREQUAL "vsim_analysis")
      foreach(l ${libs})
        if(l MATCHES "slicot|LAPACK|lapack|gfortran")
          message(FATAL_ERROR "${t} links ${l}: only vsim_analysis may link SLICOT, LAPACK or "
                              "gfortran (use vsim::analysis)")
        endif()
      endforeach()
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(d ${subdirs})
    vsim_check_fortran_links(${d})
  endforeach()
endfunction()

if(VSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(VSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
vsim_check_fortran_links(${PROJECT_SOURCE_DIR})

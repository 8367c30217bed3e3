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
# `make test-tsan` (build-tsan/): ThreadSanitizer, for the sweep's concurrent cases
# (docs/sweeps.md, "Re-entrancy").
option(VSIM_TSAN "Build everything with ThreadSanitizer" OFF)
if(VSIM_TSAN)
  if(VSIM_SANITIZE OR VSIM_FUZZ)
    message(FATAL_ERROR "VSIM_TSAN cannot be combined with VSIM_SANITIZE or VSIM_FUZZ")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(VSIM_SANITIZE OR VSIM_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(VSIM_SANITIZE OR VSIM_FUZZ OR VSIM_TSAN)
  # -O1, the usual level for sanitizer builds: -O2 with ASan made some translation units
  # (lti/src/response.cpp) very slow to compile. Line tables only: enough for the reports'
  # stack traces, and much smaller objects than -g. (These come after CMAKE_CXX_FLAGS_<CONFIG>
  # on the command line, so they win.)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-O1 -gline-tables-only)
  else()
    add_compile_options(-O1 -g1)
  endif()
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

# SUNDIALS and yaml-cpp from Debian's static archives where they are installed: each shared
# library a process loads costs start-up time (mapping, relocations), and these two are linked
# into every command (docs/performance.md, "Start-up"). Both archives are position-independent.
option(VSIM_STATIC_DEPS "Link SUNDIALS and yaml-cpp statically when their archives exist" ON)
add_library(vsim_sundials INTERFACE)
set(_vsim_sundials_static SUNDIALS::ida_static SUNDIALS::nvecserial_static
    SUNDIALS::sunmatrixdense_static SUNDIALS::sunlinsoldense_static
    SUNDIALS::sunnonlinsolnewton_static)
set(_vsim_have_static ${VSIM_STATIC_DEPS})
foreach(t IN LISTS _vsim_sundials_static)
  if(NOT TARGET ${t})
    set(_vsim_have_static OFF)
  endif()
endforeach()
if(_vsim_have_static)
  target_link_libraries(vsim_sundials INTERFACE ${_vsim_sundials_static})
else()
  target_link_libraries(vsim_sundials INTERFACE SUNDIALS::ida SUNDIALS::nvecserial
                        SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
endif()
add_library(vsim_yaml INTERFACE)
find_library(VSIM_YAML_CPP_ARCHIVE NAMES libyaml-cpp.a)
# Debian's libyaml-cpp.a cannot go into a shared object (not built with -fPIC): shared
# libraries and modules (the render module) take the shared library, executables the archive.
set(_vsim_in_shared "$<IN_LIST:$<TARGET_PROPERTY:TYPE>,SHARED_LIBRARY;MODULE_LIBRARY>")
if(VSIM_STATIC_DEPS AND VSIM_YAML_CPP_ARCHIVE)
  target_link_libraries(vsim_yaml INTERFACE "$<${_vsim_in_shared}:yaml-cpp>"
                        "$<$<NOT:${_vsim_in_shared}>:${VSIM_YAML_CPP_ARCHIVE}>")
  target_include_directories(vsim_yaml SYSTEM INTERFACE
                             $<TARGET_PROPERTY:yaml-cpp,INTERFACE_INCLUDE_DIRECTORIES>)
else()
  target_link_libraries(vsim_yaml INTERFACE yaml-cpp)
endif()
message(STATUS "vsim: SUNDIALS static: ${_vsim_have_static}, yaml-cpp: ${VSIM_YAML_CPP_ARCHIVE}")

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
add_subdirectory(python)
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

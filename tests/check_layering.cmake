# The layering invariants (docs/decisions.md, REDESIGN.md step 1), run by ctest:
#   cmake -DVSIM_SOURCE_DIR=<src> -DVSIM_BINARY=<bin/vsim> -P check_layering.cmake
# - lti/ includes only lti/; core/ only core/ and lti/; files/ only files/;
# - controllers/ includes only core/, lti/, files/ (and itself);
# - nothing in core/, lti/, controllers/ includes analysis/;
# - the vsim program neither links nor loads SLICOT, LAPACK or gfortran (ldd: the whole closure);
# - the tests mirror the source tree: every tests/<folder>/ (but reference/ and support/, the
#   tests' own libraries) is a source folder, and every test source is test_<what>.cpp.
# That only vsim_analysis links them is checked when CMake configures (CMakeLists.txt).
set(failures "")

function(check_folder folder allowed)
  file(GLOB_RECURSE sources ${VSIM_SOURCE_DIR}/${folder}/*.cpp ${VSIM_SOURCE_DIR}/${folder}/*.hpp
       ${VSIM_SOURCE_DIR}/${folder}/*.h)
  foreach(f ${sources})
    file(STRINGS ${f} includes REGEX "^#include \"vsim/")
    foreach(line ${includes})
      string(REGEX REPLACE "^#include \"vsim/([a-z_]+)/.*" "\\1" module "${line}")
      list(FIND allowed ${module} ok)
      if(ok EQUAL -1)
        file(RELATIVE_PATH rel ${VSIM_SOURCE_DIR} ${f})
        list(APPEND failures "${rel}: ${line} (${folder}/ may include only: ${allowed})")
      endif()
    endforeach()
  endforeach()
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

check_folder(files "files")
check_folder(lti "lti")
check_folder(core "core;lti")
check_folder(controllers "controllers;core;lti;files")

file(GLOB test_dirs LIST_DIRECTORIES true ${VSIM_SOURCE_DIR}/tests/*)
foreach(d ${test_dirs})
  if(NOT IS_DIRECTORY ${d})
    continue()
  endif()
  get_filename_component(name ${d} NAME)
  if(name STREQUAL "reference" OR name STREQUAL "support")
    continue()
  endif()
  if(NOT IS_DIRECTORY ${VSIM_SOURCE_DIR}/${name})
    list(APPEND failures "tests/${name}/: no source folder ${name}/ (tests mirror the source tree)")
  endif()
  file(GLOB_RECURSE test_sources ${d}/*.cpp)
  foreach(f ${test_sources})
    get_filename_component(fname ${f} NAME)
    if(NOT fname MATCHES "^test_[a-z0-9_]+\\.cpp$")
      file(RELATIVE_PATH rel ${VSIM_SOURCE_DIR} ${f})
      list(APPEND failures "${rel}: a test source is named test_<what>.cpp")
    endif()
  endforeach()
endforeach()

if(VSIM_BINARY)
  execute_process(COMMAND ldd ${VSIM_BINARY} OUTPUT_VARIABLE libs RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    list(APPEND failures "ldd ${VSIM_BINARY} failed")
  endif()
  foreach(lib slicot lapack gfortran)
    if(libs MATCHES "lib${lib}")
      list(APPEND failures "${VSIM_BINARY} loads lib${lib} (the design stack belongs to vsim-analysis)")
    endif()
  endforeach()
endif()

if(failures)
  list(JOIN failures "\n  " text)
  message(FATAL_ERROR "layering invariants violated:\n  ${text}")
endif()
message(STATUS "layering invariants hold")

# The Python module `vsim` (docs/python.md): built into build/python/ whenever Debian's Python,
# numpy and pybind11 are found (scripts/install-deps.sh installs them); skipped otherwise.
# Debian's interpreter first: a pyenv or virtualenv python3 earlier on PATH has no numpy.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module QUIET)
set(VSIM_PYTHON OFF)
if(Python_FOUND AND NOT VSIM_SANITIZE AND NOT VSIM_FUZZ)  # ASan would need LD_PRELOAD
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy"
                  RESULT_VARIABLE _vsim_numpy OUTPUT_QUIET ERROR_QUIET)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(pybind11_FOUND AND _vsim_numpy EQUAL 0)
    set(VSIM_PYTHON ON)
  endif()
endif()
set(VSIM_PYTHON ${VSIM_PYTHON} PARENT_SCOPE)
set(VSIM_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
if(NOT VSIM_PYTHON)
  message(STATUS "vsim: Python module not built (needs python3-dev, python3-numpy, pybind11-dev)")
  return()
endif()
message(STATUS "vsim: Python module for ${Python_EXECUTABLE} (pybind11 ${pybind11_VERSION})")

# NO_EXTRAS: no LTO (a long serial link on the 2-core CI machine); visibility set here.
pybind11_add_module(vsim_python MODULE NO_EXTRAS vsim_module.cpp)
set_target_properties(vsim_python PROPERTIES OUTPUT_NAME vsim CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_compile_definitions(vsim_python PRIVATE VSIM_VERSION="${PROJECT_VERSION}")
target_link_options(vsim_python PRIVATE -Wl,--exclude-libs,ALL)
target_link_libraries(vsim_python PRIVATE vsim::sweep vsim::analysis_linear vsim::scenarios
                      vsim::tyres vsim::controllers vsim::vehicles vsim::core vsim::lti
                      vsim::files nlohmann_json::nlohmann_json vsim_warnings)
# The example plug-ins (sampled_pi.so) are found beside it, in build/lib/vsim/plugins.
add_dependencies(vsim_python sampled_pi)

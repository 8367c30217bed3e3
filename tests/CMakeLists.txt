include(GoogleTest)

set(VSIM_TEST_TMPDIR ${CMAKE_BINARY_DIR}/test-tmp)
file(MAKE_DIRECTORY ${VSIM_TEST_TMPDIR})

add_subdirectory(reference)

# The tests mirror the source tree: tests/<folder>/ tests <folder>/ (tests/controllers/plugins/
# the plug-in loader, controllers/src/plugin.cpp, with its own fixtures; tests/examples/ the
# examples), one file test_<what>.cpp per source file or feature. One executable per folder,
# test_<folder> ('/' as '_'); every .cpp in the folder is part of it.
function(vsim_test_folder folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  string(REPLACE "/" "_" target "test_${folder}")
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE GTest::gtest_main GTest::gmock ${ARGN} vsim_warnings)
  target_compile_definitions(${target} PRIVATE
    VSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VSIM_BINARY="$<TARGET_FILE:vsim>")
  # Each build tree has its own scratch directory, so that two trees' suites running at once
  # never share a file under /tmp.
  gtest_discover_tests(${target} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       DISCOVERY_TIMEOUT 120
                       PROPERTIES ENVIRONMENT "TMPDIR=${VSIM_TEST_TMPDIR}")
endfunction()

vsim_test_folder(lti vsim::lti)
vsim_test_folder(core vsim::core)
# test_serial_vector_ops.cpp compares core's compiled vector operations with SUNDIALS' own.
target_link_libraries(test_core PRIVATE vsim_sundials)
vsim_test_folder(tyres vsim::tyres vsim::scenarios vsim::vehicles vsim::core)
vsim_test_folder(vehicles vsim::vehicles vsim::core vsim_reference)
vsim_test_folder(scenarios vsim::scenarios vsim::controllers vsim::vehicles vsim::core vsim_reference
                 nlohmann_json::nlohmann_json)
# test_linear_solver.cpp drives core's internal SUNDIALS linear solver directly.
target_link_libraries(test_scenarios PRIVATE vsim::sweep vsim_sundials)
vsim_test_folder(app vsim::scenarios vsim::analysis_linear vsim::vehicles vsim::core vsim_reference
                 nlohmann_json::nlohmann_json)
if(TARGET test_app)
  add_dependencies(test_app vsim)
  # The MPI sweep test (mpirun -np 3) where vsim has its MPI module (app/CMakeLists.txt).
  # (On that file only, so the other test_app objects keep their compile line.)
  if(TARGET vsim_mpi_module AND MPIEXEC_EXECUTABLE)
    set_source_files_properties(app/test_sweep_cli.cpp PROPERTIES
                                COMPILE_DEFINITIONS VSIM_TEST_MPIRUN="${MPIEXEC_EXECUTABLE}")
  endif()
endif()
vsim_test_folder(controllers vsim::controllers vsim::vehicles vsim::core)
vsim_test_folder(render vsim::render vsim::vehicles vsim::core)
if(TARGET test_render)
  add_dependencies(test_render vsim)
endif()
vsim_test_folder(analysis vsim::analysis vsim::controllers vsim::vehicles vsim::core)
if(TARGET test_analysis)
  add_dependencies(test_analysis vsim skyhook)  # skyhook.so: a block without a linear model
endif()

# The worked example of docs/extending.md (examples/extending/): its element, its reader and
# its program.
vsim_test_folder(examples vsim::vehicles vsim::core)
if(TARGET test_examples)
  target_include_directories(test_examples PRIVATE ${PROJECT_SOURCE_DIR}/examples/extending)
  target_compile_definitions(test_examples PRIVATE
    VSIM_EXTENDING_BINARY="$<TARGET_FILE:extending_drop>")
  add_dependencies(test_examples extending_drop)
endif()

# Controller plug-ins: the loader against the example plug-ins and small broken ones.
vsim_test_folder(controllers/plugins vsim::controllers vsim::scenarios vsim::vehicles vsim::core
                 vsim_reference nlohmann_json::nlohmann_json)
if(TARGET test_controllers_plugins)
  set(broken_dir ${CMAKE_CURRENT_BINARY_DIR}/controllers/plugins/lib)
  foreach(name no_create wrong_abi nan_output failing_step)
    add_library(test_plugin_${name} MODULE controllers/plugins/broken/${name}.c)
    target_include_directories(test_plugin_${name} PRIVATE ${PROJECT_SOURCE_DIR}/controllers/include)
    set_target_properties(test_plugin_${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
                          C_STANDARD 99 LIBRARY_OUTPUT_DIRECTORY ${broken_dir})
    target_link_libraries(test_plugin_${name} PRIVATE m)
    add_dependencies(test_controllers_plugins test_plugin_${name})
  endforeach()
  add_dependencies(test_controllers_plugins vsim skyhook sampled_pi)
  target_compile_definitions(test_controllers_plugins PRIVATE
    VSIM_TEST_PLUGIN_DIR="${broken_dir}"
    VSIM_EXAMPLE_PLUGIN_DIR="${CMAKE_BINARY_DIR}/lib/vsim/plugins")
endif()

# Reliability (issue 18): hostile inputs, bounded parsing and runs, no silent NaN, outputs.
vsim_test_folder(app/reliability vsim::files vsim::scenarios vsim::controllers vsim::vehicles
                 vsim::tyres vsim::core nlohmann_json::nlohmann_json)
if(TARGET test_app_reliability)
  add_dependencies(test_app_reliability vsim)
endif()

# The layering invariants: includes between the floors, and no Fortran in the vsim program.
add_test(NAME layering.invariants
         COMMAND ${CMAKE_COMMAND} -DVSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DVSIM_BINARY=$<TARGET_FILE:vsim> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)

# The README's tour runs as written (issue 19): tests/readme_tour.sh runs the commands of its
# ```sh block in order, in a scratch copy of the source tree under the build tree
# (readme-tour/), with this build's bin/ and lib/.
add_test(NAME readme.tour
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_tour.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR})
set_tests_properties(readme.tour PROPERTIES TIMEOUT 600 LABELS tour)

# The Python module (docs/python.md): pytest on tests/python, one ctest entry per file, with
# the module of this build tree and its vsim program.
if(VSIM_PYTHON)
  # test_examples.py: one entry per example script of docs/python.md.
  file(GLOB _vsim_pytests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  set(_vsim_pyentries "")
  foreach(f ${_vsim_pytests})
    get_filename_component(_name ${f} NAME_WE)
    if(_name STREQUAL "test_examples")
      foreach(ex bode_half_car passive_vs_active python_controller)
        list(APPEND _vsim_pyentries "${_name}.${ex}|${f}|-k|${ex}")
      endforeach()
    else()
      list(APPEND _vsim_pyentries "${_name}|${f}")
    endif()
  endforeach()
  # Under ThreadSanitizer (make test-tsan) the module is instrumented but Debian's python3 is not,
  # so the interpreters of the tests (and the example scripts they start) run with a TSan runtime
  # preloaded: GCC's libtsan.so.2 (clang 14's libclang_rt.tsan-x86_64.so crashes when preloaded,
  # even into /bin/true). The vsim program carries clang's runtime and refuses a second one, so
  # the tests call it through a wrapper that drops the preload.
  set(_vsim_pybin $<TARGET_FILE:vsim>)
  set(_vsim_pyenv "")
  if(VSIM_TSAN)
    find_library(VSIM_LIBTSAN NAMES libtsan.so.2 tsan)
    if(NOT VSIM_LIBTSAN)
      message(FATAL_ERROR "VSIM_TSAN: the Python tests need GCC's libtsan.so.2 (Debian libtsan2)")
    endif()
    set(_vsim_pybin ${CMAKE_BINARY_DIR}/vsim-without-preload)  # in Python: dash crashes preloaded
    file(GENERATE OUTPUT ${_vsim_pybin}
         CONTENT "#!${VSIM_PYTHON_EXECUTABLE}\nimport os, sys\nos.environ.pop('LD_PRELOAD', None)\nos.execv('$<TARGET_FILE:vsim>', ['$<TARGET_FILE:vsim>'] + sys.argv[1:])\n"
         FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ WORLD_READ)
    set(_vsim_pyenv "LD_PRELOAD=${VSIM_LIBTSAN};")
  endif()
  foreach(e ${_vsim_pyentries})
    string(REPLACE "|" ";" e "${e}")
    list(POP_FRONT e _name)
    add_test(NAME python.${_name}
             COMMAND ${VSIM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${e}
             WORKING_DIRECTORY ${VSIM_TEST_TMPDIR})
    set_tests_properties(python.${_name} PROPERTIES ENVIRONMENT
      "${_vsim_pyenv}PYTHONPATH=${CMAKE_BINARY_DIR}/python;VSIM_BIN=${_vsim_pybin};VSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};TMPDIR=${VSIM_TEST_TMPDIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
  endforeach()
endif()

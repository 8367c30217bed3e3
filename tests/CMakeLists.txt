include(GoogleTest)

add_subdirectory(reference)

# One executable per library folder; every .cpp in the folder is part of it.
function(vsim_test_folder folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target test_${folder})
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE GTest::gtest_main GTest::gmock ${ARGN} vsim_warnings)
  target_compile_definitions(${target} PRIVATE
    VSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VSIM_BINARY="$<TARGET_FILE:vsim>")
  gtest_discover_tests(${target} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       DISCOVERY_TIMEOUT 120)
endfunction()

vsim_test_folder(lti vsim::lti)
vsim_test_folder(core vsim::core)
vsim_test_folder(tyres vsim::tyres vsim::scenarios vsim::vehicles vsim::core)
vsim_test_folder(vehicles vsim::vehicles vsim::core vsim_reference)
vsim_test_folder(scenarios vsim::scenarios vsim::controllers vsim::vehicles vsim::core vsim_reference
                 nlohmann_json::nlohmann_json)
# test_linear_solver.cpp drives core's internal SUNDIALS linear solver directly.
target_link_libraries(test_scenarios PRIVATE vsim::sweep SUNDIALS::ida SUNDIALS::nvecserial
                      SUNDIALS::sunmatrixdense)
vsim_test_folder(app vsim::scenarios vsim::vehicles vsim::core vsim_reference
                 nlohmann_json::nlohmann_json)
if(TARGET test_app)
  add_dependencies(test_app vsim)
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

# Controller plug-ins: the loader against the example plug-ins and small broken ones.
vsim_test_folder(plugins vsim::controllers vsim::scenarios vsim::vehicles vsim::core
                 vsim_reference nlohmann_json::nlohmann_json)
if(TARGET test_plugins)
  set(broken_dir ${CMAKE_CURRENT_BINARY_DIR}/plugins/lib)
  foreach(name no_create wrong_abi nan_output failing_step)
    add_library(test_plugin_${name} MODULE plugins/broken/${name}.c)
    target_include_directories(test_plugin_${name} PRIVATE ${PROJECT_SOURCE_DIR}/controllers/include)
    set_target_properties(test_plugin_${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
                          C_STANDARD 99 LIBRARY_OUTPUT_DIRECTORY ${broken_dir})
    target_link_libraries(test_plugin_${name} PRIVATE m)
    add_dependencies(test_plugins test_plugin_${name})
  endforeach()
  add_dependencies(test_plugins vsim skyhook sampled_pi)
  target_compile_definitions(test_plugins PRIVATE
    VSIM_TEST_PLUGIN_DIR="${broken_dir}"
    VSIM_EXAMPLE_PLUGIN_DIR="${CMAKE_BINARY_DIR}/lib/vsim/plugins")
endif()

# The layering invariants: includes between the floors, and no Fortran in the vsim program.
add_test(NAME layering.invariants
         COMMAND ${CMAKE_COMMAND} -DVSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DVSIM_BINARY=$<TARGET_FILE:vsim> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)

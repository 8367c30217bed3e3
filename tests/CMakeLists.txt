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

vsim_test_folder(core vsim::core)
vsim_test_folder(tyres vsim::tyres vsim::scenarios vsim::vehicles vsim::core)
vsim_test_folder(vehicles vsim::vehicles vsim::core vsim_reference)
vsim_test_folder(scenarios vsim::scenarios vsim::vehicles vsim::core vsim_reference)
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
vsim_test_folder(design vsim::controllers vsim::vehicles vsim::core)
if(TARGET test_design)
  add_dependencies(test_design vsim)
endif()

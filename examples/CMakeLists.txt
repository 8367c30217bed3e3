# Example controller plug-ins (docs/plugins.md). Each is a MODULE library that includes only
# vsim_controller.h; the build puts them in vsim's plug-in directory
# (<build>/lib/vsim/plugins), where a bare `library: skyhook.so` in a controller file finds them.
set(VSIM_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/vsim/plugins)

function(vsim_example_plugin name source)
  add_library(${name} MODULE ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/controllers/include)
  set_target_properties(${name} PROPERTIES PREFIX "" C_STANDARD 99 C_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${VSIM_PLUGIN_OUTPUT_DIR})
  target_link_libraries(${name} PRIVATE vsim_warnings m)
endfunction()

vsim_example_plugin(skyhook plugins/skyhook/skyhook.c)
vsim_example_plugin(sampled_pi plugins/sampled_pi/sampled_pi.c)

# The worked example of docs/extending.md: a force element of one's own (a bump stop), its
# reader registered through LoadOptions::elements, and a program that drops a puck onto it.
# tests/examples runs it and keeps the doc's quotes equal to these files.
add_executable(extending_drop extending/drop.cpp)
target_link_libraries(extending_drop PRIVATE vsim::vehicles vsim::core vsim_warnings)
target_compile_definitions(extending_drop PRIVATE
  VSIM_EXTENDING_DIR="${CMAKE_CURRENT_SOURCE_DIR}/extending")

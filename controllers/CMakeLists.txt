# What runs in the loop: controller blocks (gain, tf, zpk, ss realised by vsim/lti, and
# compositions), controller files, the loop binding (LoopController), registered controllers
# and shared-library plug-ins. The analysis and design tools are in analysis/. The Sharp
# actuator of the linear models lives in core (vsim::core::Strut) because the models need it.
add_library(vsim_controllers src/controller.cpp src/blocks.cpp src/controller_file.cpp src/plugin.cpp
            src/builtin_controllers.cpp)
add_library(vsim::controllers ALIAS vsim_controllers)
target_include_directories(vsim_controllers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsim_controllers PUBLIC vsim::core vsim::lti vsim::files
                      PRIVATE vsim_yaml vsim_warnings ${CMAKE_DL_LIBS})

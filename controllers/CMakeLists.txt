# Controller blocks and design tools. For now: the passivity test (thesis Ch. 2). Controller
# blocks and plug-ins arrive with the controller issue; the Sharp actuator of the linear models
# lives in core (vsim::core::Strut) because the models need it.
add_library(vsim_controllers src/passivity.cpp src/controller.cpp src/blocks.cpp src/controller_file.cpp src/plugin.cpp
            src/builtin_controllers.cpp)
add_library(vsim::controllers ALIAS vsim_controllers)
target_include_directories(vsim_controllers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsim_controllers PUBLIC vsim::core PRIVATE vsim::vehicles yaml-cpp vsim_warnings
                      ${CMAKE_DL_LIBS})

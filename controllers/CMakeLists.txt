# Controller blocks and plug-ins arrive with the controller issue; the Sharp actuator of the
# linear models lives in core (vsim::core::Strut) because the models need it now.
add_library(vsim_controllers INTERFACE)
add_library(vsim::controllers ALIAS vsim_controllers)
target_include_directories(vsim_controllers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsim_controllers INTERFACE vsim::core)

# The OSMesa renderer arrives with the rendering issue.
add_library(vsim_render INTERFACE)
add_library(vsim::render ALIAS vsim_render)
target_include_directories(vsim_render INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsim_render INTERFACE vsim::core)

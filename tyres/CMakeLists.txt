# Tyre force elements (vertical contact, rolling disc, Magic Formula) arrive with the tyre issue.
add_library(vsim_tyres INTERFACE)
add_library(vsim::tyres ALIAS vsim_tyres)
target_include_directories(vsim_tyres INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsim_tyres INTERFACE vsim::core)

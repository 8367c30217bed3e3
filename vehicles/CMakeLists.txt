add_library(vsim_vehicles src/loader.cpp)
add_library(vsim::vehicles ALIAS vsim_vehicles)
target_include_directories(vsim_vehicles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(vsim_vehicles SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(vsim_vehicles PUBLIC vsim::core vsim::tyres vsim::files PRIVATE ${urdfdom_LIBRARIES} tinyxml2::tinyxml2
                      vsim_warnings)

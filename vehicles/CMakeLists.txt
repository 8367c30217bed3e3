# The model loader: loader.cpp orders the passes; each element family has its room (readers.hpp).
add_library(vsim_vehicles
  src/loader.cpp
  src/element_table.cpp
  src/build_context.cpp
  src/parameters.cpp
  src/urdf_tree.cpp
  src/element_readers.cpp
  src/tyre_readers.cpp
  src/constraint_readers.cpp
  src/output_readers.cpp)
add_library(vsim::vehicles ALIAS vsim_vehicles)
target_include_directories(vsim_vehicles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(vsim_vehicles SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(vsim_vehicles PUBLIC vsim::core vsim::tyres vsim::files tinyxml2::tinyxml2
                      PRIVATE ${urdfdom_LIBRARIES} vsim_warnings)

# Tyre characteristics (TyreModel, make_tyre) and the tyre force elements of core
# (vertical contact, Magic Formula tyre with slip relaxation, wheel torque).
file(GLOB vsim_tyres_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(vsim_tyres ${vsim_tyres_sources})
add_library(vsim::tyres ALIAS vsim_tyres)
target_include_directories(vsim_tyres PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsim_tyres PUBLIC vsim::core PRIVATE vsim_warnings)

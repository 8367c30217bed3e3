# Tyre characteristics (mf1987, Magic Formula 5.2/6.1 from .tir files) behind vsim::tyres::TyreModel.
add_library(vsim_tyres src/mf1987.cpp src/make_tyre.cpp src/tir.cpp src/magic_formula.cpp)
# The tyre force elements of core (vertical contact, Magic Formula tyre with slip relaxation,
# wheel torque).
target_sources(vsim_tyres PRIVATE src/elements.cpp)
add_library(vsim::tyres ALIAS vsim_tyres)
target_include_directories(vsim_tyres PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsim_tyres PUBLIC vsim::core PRIVATE vsim::files vsim_warnings)

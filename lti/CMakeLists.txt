# Linear time-invariant systems: one state-space type, one block algebra, the scaled realisation
# of transfer functions, responses (poles, modes, frequency response, d.c. gain) and polynomials.
# Eigen only: the ground floor beside core (core::linearise returns an lti::StateSpace).
add_library(vsim_lti src/state_space.cpp src/algebra.cpp src/realise.cpp src/response.cpp
                     src/polynomial.cpp src/difference.cpp)
add_library(vsim::lti ALIAS vsim_lti)
target_include_directories(vsim_lti PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsim_lti PUBLIC Eigen3::Eigen PRIVATE vsim_warnings)

# Controller blocks (gain, tf, zpk, ss, compositions), controller files, the loop binding, and
# the analysis and design tools: the passivity test (thesis Ch. 2), LTI systems and the
# numerical design tools (Riccati, balanced truncation, H-infinity loop shaping, U2; SLICOT and
# LAPACK), the anti-squat / anti-dive geometry (Ch. 3). The Sharp actuator of the linear models
# lives in core (vsim::core::Strut) because the models need it.
find_library(SLICOT_LIBRARY NAMES slicot REQUIRED)
find_package(LAPACK REQUIRED)
add_library(vsim_controllers src/passivity.cpp src/controller.cpp src/blocks.cpp src/controller_file.cpp src/plugin.cpp
            src/lti.cpp src/design.cpp src/design_file.cpp src/geometry.cpp src/builtin_controllers.cpp)
add_library(vsim::controllers ALIAS vsim_controllers)
target_include_directories(vsim_controllers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsim_controllers PUBLIC vsim::core PRIVATE vsim::vehicles yaml-cpp ${SLICOT_LIBRARY} LAPACK::LAPACK gfortran vsim_warnings
                      ${CMAKE_DL_LIBS})

# Analysis and design: what studies a model or designs a controller, never what runs in the loop.
#
# vsim_analysis_linear: the linear-problem set-up (vehicle, operating point, channels, the
#   controller in the loop) and the exporters (.m, JSON, CSV). No Fortran: vsim linearise,
#   modes and freqresp use it.
# vsim_analysis: the design tools (SLICOT Riccati, minimal realisation, balanced truncation,
#   NCF loop shaping, the structure U2), design files, the passivity test, the anti-squat
#   geometry. The only target that links SLICOT, LAPACK and gfortran (tests/CMakeLists.txt
#   checks it); the vsim program runs it in a separate process (docs/decisions.md).
find_library(SLICOT_LIBRARY NAMES slicot REQUIRED)
find_package(LAPACK REQUIRED)

add_library(vsim_analysis_linear src/linear_problem.cpp src/linear_export.cpp src/ride_linear.cpp)
add_library(vsim::analysis_linear ALIAS vsim_analysis_linear)
target_include_directories(vsim_analysis_linear PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(vsim_analysis_linear PRIVATE VSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(vsim_analysis_linear
  PUBLIC vsim::scenarios vsim::controllers vsim::vehicles vsim::core vsim::lti
  PRIVATE vsim_yaml nlohmann_json::nlohmann_json vsim_warnings)

add_library(vsim_analysis src/design.cpp src/design_file.cpp src/passivity.cpp src/anti_squat.cpp
                          src/structure_check.cpp)
add_library(vsim::analysis ALIAS vsim_analysis)
target_include_directories(vsim_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsim_analysis
  PUBLIC vsim::analysis_linear vsim::controllers vsim::scenarios vsim::vehicles vsim::core vsim::lti
  PRIVATE vsim_yaml ${SLICOT_LIBRARY} LAPACK::LAPACK gfortran vsim_warnings)

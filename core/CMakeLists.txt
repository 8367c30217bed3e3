add_library(vsim_core
  src/algorithms.cpp
  src/constraints.cpp
  src/contact_law.cpp
  src/dae.cpp
  src/dae_feedback.cpp
  src/diagnostics.cpp
  src/eigen_linear_solver.cpp
  src/elements.cpp
  src/equilibrium.cpp
  src/linearise.cpp
  src/minimal_state.cpp
  src/model.cpp
  src/outputs.cpp
  src/serial_vector_ops.cpp
  src/signal.cpp
  src/simulator.cpp)
add_library(vsim::core ALIAS vsim_core)
target_include_directories(vsim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsim_core
  PUBLIC Eigen3::Eigen vsim::lti
  PRIVATE vsim_sundials
          vsim_warnings)

# libFuzzer targets (docs/reliability.md): one per reader a user's file goes through. Built only
# with -DVSIM_FUZZ=ON and clang; `make fuzz` builds and runs them.
set(VSIM_FUZZ_TARGETS fuzz_expression fuzz_scenario fuzz_controller fuzz_tir fuzz_urdf)
foreach(t ${VSIM_FUZZ_TARGETS})
  add_executable(${t} ${t}.cpp)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
target_link_libraries(fuzz_expression PRIVATE vsim::files)
target_link_libraries(fuzz_scenario PRIVATE vsim::scenarios vsim::files)
target_link_libraries(fuzz_controller PRIVATE vsim::controllers vsim::files)
target_link_libraries(fuzz_tir PRIVATE vsim::tyres vsim::files)
target_link_libraries(fuzz_urdf PRIVATE vsim::vehicles vsim::files)
add_custom_target(fuzz_targets DEPENDS ${VSIM_FUZZ_TARGETS})

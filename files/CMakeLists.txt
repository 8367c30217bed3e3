# File plumbing shared by every reader and writer: the FileError base of every file error, the
# YAML and XML reader helpers (one message format, header-only templates over the error type),
# the ${...} expression evaluator of model and controller files (and --set values), and
# AtomicFile (write TARGET.partial, rename on commit).
add_library(vsim_files src/expression.cpp src/atomic_file.cpp src/text.cpp src/cleanup.cpp)
add_library(vsim::files ALIAS vsim_files)
target_include_directories(vsim_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsim_files PUBLIC vsim_yaml PRIVATE vsim_warnings)

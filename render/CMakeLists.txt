# The offscreen renderer: OSMesa (software OpenGL, no display or GPU), assimp meshes, PNG
# frames (libpng), MP4 through the ffmpeg program, plots through the gnuplot program.
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
find_library(OSMESA_LIBRARY OSMesa)
if(NOT OSMESA_INCLUDE_DIR OR NOT OSMESA_LIBRARY)
  message(FATAL_ERROR "vsim render: OSMesa not found (GL/osmesa.h, libOSMesa). On Debian: "
                      "apt-get install libosmesa6-dev (scripts/install-deps.sh does it)")
endif()
find_package(PNG REQUIRED)
find_package(assimp REQUIRED)
find_package(Freetype REQUIRED)

# vsim_plot: plots through the gnuplot program and CSV tables, without OSMesa, assimp or libpng,
# so the analysis commands that draw Bode and tyre plots stay light (docs/performance.md).
add_library(vsim_plot src/plot.cpp src/table.cpp src/process.cpp)
add_library(vsim::plot ALIAS vsim_plot)
target_include_directories(vsim_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsim_plot PRIVATE vsim::files vsim_warnings)

# vsim_report: run directories (summary.json) and the report page (`vsim report`), without
# OSMesa, assimp or libpng, so the vsim program itself carries the command.
add_library(vsim_report src/run_dir.cpp src/report.cpp)
add_library(vsim::report ALIAS vsim_report)
target_include_directories(vsim_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsim_report PUBLIC vsim::plot nlohmann_json::nlohmann_json
                      PRIVATE vsim::vehicles vsim::files vsim_warnings)

add_library(vsim_render src/image.cpp src/video.cpp src/overlay.cpp src/renderer.cpp
                        src/movie.cpp)
add_library(vsim::render ALIAS vsim_render)
target_include_directories(vsim_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(vsim_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIR})
# Only libOSMesa: it carries the GL entry points itself, so nothing needs GLX or a display.
target_link_libraries(vsim_render PUBLIC vsim::report vsim::plot vsim::files vsim::core vsim::vehicles vsim::tyres
                      PRIVATE ${OSMESA_LIBRARY} PNG::PNG assimp::assimp Freetype::Freetype vsim_warnings)

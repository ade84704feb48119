# Render: the paper's figures (3, 5, 6, 7, 9) as images in memory, drawn
# with OpenCV and a software z-buffer (headless: no OpenGL, no display).
# No file I/O here: the CLI writes the PNG bytes through climbcover_io.
add_library(climbcover_render STATIC
  colormap.cpp
  png.cpp
  map_figure.cpp
  grid_maps.cpp
  label_layout.cpp
  area_figure.cpp
  plan_figure.cpp
  normal_figure.cpp
  camera.cpp
  zbuffer.cpp
  view3d_figure.cpp
  figure_set.cpp
  coverage_figure.cpp
)
target_link_libraries(climbcover_render
  PUBLIC climbcover_render_plain climbcover_plan climbcover_coverage climbcover_core opencv_core
  PRIVATE opencv_imgproc climbcover_image_codec)
set_target_properties(climbcover_render PROPERTIES POSITION_INDEPENDENT_CODE ON)

# What the binary needs of render without drawing: track.csv and the figure
# names. Everything that draws is the imaging plugin, climbcover-imaging.so
# (io/imaging_plugin.hpp): OpenCV's core and imgproc map 20 libraries that
# no command but those drawing should pay for at start-up.
add_library(climbcover_render_plain STATIC track_csv.cpp figure_names.cpp)
target_link_libraries(climbcover_render_plain PUBLIC climbcover_plan climbcover_coverage climbcover_core)
set_target_properties(climbcover_render_plain PROPERTIES POSITION_INDEPENDENT_CODE ON)
climbcover_plugin(climbcover-imaging SOURCES imaging_plugin.cpp
  LIBS climbcover_render climbcover_plan_png climbcover_label_legend opencv_core)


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
  track_csv.cpp
  normal_figure.cpp
  camera.cpp
  zbuffer.cpp
  view3d_figure.cpp
  figure_set.cpp
)
target_link_libraries(climbcover_render
  PUBLIC climbcover_plan climbcover_core opencv_core
  PRIVATE opencv_imgproc climbcover_image_codec)

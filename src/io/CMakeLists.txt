# Adapters for files that are not meshes: grid assets, atomic folders.
add_library(climbcover_io STATIC
  atomic_dir.cpp
  assets_io.cpp
  grid_json.cpp
  layers_io.cpp
  image_probe.cpp
  label_image.cpp
  sha256.cpp
  summary.cpp
)
target_link_libraries(climbcover_io PUBLIC climbcover_core nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs)

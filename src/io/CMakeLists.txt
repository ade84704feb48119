# Adapters for files that are not meshes: grid assets, atomic folders.
add_library(climbcover_io STATIC
  atomic_dir.cpp
)
target_link_libraries(climbcover_io PUBLIC climbcover_core nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs)

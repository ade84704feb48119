find_package(Threads REQUIRED)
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
  imaging.cpp
)
target_link_libraries(climbcover_io PUBLIC climbcover_core climbcover_plugin_loader climbcover_image_codec nlohmann_json::nlohmann_json Threads::Threads)
# The label legend, drawn with OpenCV: in the imaging plugin and the tests
# (imaging_plugin.hpp), not in the binary.
add_library(climbcover_label_legend STATIC label_legend.cpp)
target_link_libraries(climbcover_label_legend PUBLIC climbcover_core PRIVATE climbcover_image_codec opencv_core opencv_imgproc)

# The plugin loader (io/plugin.hpp), for io and the image codec.
add_library(climbcover_plugin_loader STATIC plugin.cpp)
target_link_libraries(climbcover_plugin_loader PUBLIC climbcover_core ${CMAKE_DL_LIBS})

# PNG and float TIFF through libpng and libtiff, not OpenCV's imgcodecs,
# which maps 139 libraries (GDAL...) at start-up (image_codec.hpp). libtiff
# and its eight compression libraries are the plugin climbcover-tiff.so,
# loaded to write a TIFF or to read one that tiff_baseline.cpp declines
# (tiff_codec.hpp); climbcover_tiff is the same code for the tests.
add_library(climbcover_image_codec STATIC image_codec.cpp png_indexed.cpp deflate_rle.cpp tiff_baseline.cpp)
target_link_libraries(climbcover_image_codec PUBLIC climbcover_core climbcover_plugin_loader PRIVATE PNG::PNG ZLIB::ZLIB)
add_library(climbcover_tiff STATIC tiff_libtiff.cpp)
target_link_libraries(climbcover_tiff PUBLIC climbcover_core PRIVATE TIFF::TIFF)
climbcover_plugin(climbcover-tiff SOURCES tiff_plugin.cpp LIBS climbcover_tiff)
add_dependencies(climbcover_image_codec climbcover-tiff)
# Both are linked into the plugins (climbcover-cloud.so): position-independent
# code, as core is. Without it, instrumented objects (ASan's globals) cannot be
# linked into a shared object; uninstrumented ones happened to link.
set_target_properties(climbcover_io climbcover_image_codec climbcover_plugin_loader climbcover_tiff climbcover_label_legend
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Test executables live in build/tests/...: they find the plugins of their
# own build here (io/plugin.hpp, pluginSearchPath).
set_source_files_properties(plugin.cpp PROPERTIES COMPILE_DEFINITIONS CLIMBCOVER_PLUGIN_BUILD_DIR="${PROJECT_BINARY_DIR}")

# Export: the plan's files for robots and viewers (path.csv, plan.json,
# plan.png, path.ply), written atomically through climbcover_io.
add_library(climbcover_export STATIC
  number_format.cpp
  path_csv.cpp
  plan_json.cpp
  path_ply.cpp
  plan_png.cpp
  write_plan.cpp
  plan_folder.cpp
  poses_csv.cpp
  expected_coverage.cpp
)
target_link_libraries(climbcover_export
  PUBLIC climbcover_plan climbcover_io nlohmann_json::nlohmann_json
  PRIVATE climbcover_track climbcover_coverage opencv_core opencv_imgproc climbcover_image_codec)

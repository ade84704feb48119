climbcover_test(test_track
  SOURCES
    pose_test.cpp
    planar_state_test.cpp
    surface_test.cpp
    unicycle_test.cpp
    sensor_sweep_test.cpp
    simulation_test.cpp
    track_files_test.cpp
    poses_csv_test.cpp
  LIBS climbcover_track climbcover_export nlohmann_json::nlohmann_json)
target_include_directories(test_track PRIVATE ${PROJECT_SOURCE_DIR}/tests/plan ${PROJECT_SOURCE_DIR}/tests/export)

# The command line, run as a user would (builds the executable first).
climbcover_test(test_track_cli SOURCES track_cli_test.cpp LIBS nlohmann_json::nlohmann_json FIXTURES demo)
target_compile_definitions(test_track_cli PRIVATE CLIMBCOVER_EXE="$<TARGET_FILE:climbcover>")
add_dependencies(test_track_cli climbcover)

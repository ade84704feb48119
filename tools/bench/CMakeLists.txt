# Benchmarks (issue 6): built by the normal build, run by tools/bench/run,
# never by the tests. They go through the project's libraries only (no CGAL
# or PCL header here), so they compile in seconds.
if(NOT CLIMBCOVER_BENCH)
  return()
endif()
find_package(benchmark REQUIRED)

add_executable(bench_plan bench_plan.cpp synthetic_grid.cpp)
target_link_libraries(bench_plan PRIVATE climbcover_plan climbcover_io opencv_core opencv_imgproc benchmark::benchmark)

add_executable(bench_prepare bench_prepare.cpp)
target_link_libraries(bench_prepare PRIVATE climbcover_prepare climbcover_cloud climbcover_mesh benchmark::benchmark)  # the PCL and mesh stages, timed directly

# Draws docs/img/performance.png (log-log time against cells) from a CSV.
add_executable(bench_plot bench_plot.cpp)
target_link_libraries(bench_plot PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)

# Writing the plan folder (issue 15): each file's encoder and writePlan().
add_executable(bench_write bench_write.cpp)
target_link_libraries(bench_write PRIVATE climbcover_export climbcover_plan_png climbcover_coverage benchmark::benchmark)

# check_surface: distance and normal agreement of grid assets with their mesh,
# the accuracy figures of docs/prepare.md (issue 3's "Done when").
add_executable(check_surface check_surface.cpp)
target_link_libraries(check_surface PRIVATE climbcover_io climbcover_mesh CGAL::CGAL CLI11::CLI11)

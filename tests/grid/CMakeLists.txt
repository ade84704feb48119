climbcover_test(test_grid
  SOURCES
    axis_frame_test.cpp
    axis_fit_test.cpp
    cell_reduce_test.cpp
    samples_test.cpp
    binning_test.cpp
    surface_reduce_test.cpp
    enclosure_test.cpp
    holes_test.cpp
    unfold_test.cpp
    surface_exact_test.cpp
  LIBS climbcover_grid climbcover_grid_exact)

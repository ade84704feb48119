climbcover_test(test_cloud SOURCES cloud_io_test.cpp LIBS climbcover_cloud)

# The fuzz harnesses over the committed corpora and regression inputs.
climbcover_test(test_fuzz_replay SOURCES replay_test.cpp ${PROJECT_SOURCE_DIR}/src/cli/known_leaks.cpp LIBS climbcover_fuzz_harness)

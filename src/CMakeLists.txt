# Core: data types only (labels, grid geometry, frames). Depends on Eigen alone.
add_library(climbcover_core STATIC core/labels.cpp core/frame.cpp core/grid.cpp)
target_include_directories(climbcover_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(climbcover_core PUBLIC Eigen3::Eigen)
target_compile_definitions(climbcover_core PUBLIC CLIMBCOVER_VERSION="${PROJECT_VERSION}")

foreach(stage mesh cloud segment grid prepare plan track export io render cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()

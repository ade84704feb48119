# Core: data types only (labels, grid geometry, frames). Depends on Eigen alone.
add_library(climbcover_core STATIC core/labels.cpp core/frame.cpp core/grid.cpp core/huge_pages.cpp)
target_include_directories(climbcover_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(climbcover_core PUBLIC Eigen3::Eigen)
target_compile_definitions(climbcover_core PUBLIC CLIMBCOVER_VERSION="${PROJECT_VERSION}")
set_target_properties(climbcover_core PROPERTIES POSITION_INDEPENDENT_CODE ON)  # linked into plugins too

# climbcover_plugin(NAME SOURCES... LIBS...): a plugin (io/plugin.hpp), the
# MODULE library NAME.so next to the climbcover binary. Only its entry point
# is exported (CLIMBCOVER_PLUGIN_ENTRY): the copies of our static libraries
# inside it stay private, and --as-needed keeps it from mapping shared
# libraries its code does not call (OpenCV, which io names).
function(climbcover_plugin name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} MODULE ${P_SOURCES})
  target_link_libraries(${name} PRIVATE ${P_LIBS})
  target_link_options(${name} PRIVATE -Wl,--exclude-libs,ALL -Wl,--as-needed)
  # --no-undefined: a missing library fails the build, not the first dlopen.
  # Not under clang's sanitizers (the fuzz build, which builds the TIFF
  # plugin for the image codec): clang leaves the ASan runtime out of shared
  # objects, its symbols resolve at dlopen from the instrumented executable.
  if(NOT CLIMBCOVER_FUZZ)
    target_link_options(${name} PRIVATE -Wl,--no-undefined)
  endif()
  set_target_properties(${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
                                           CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endfunction()

foreach(stage mesh cloud segment grid prepare coverage plan track export io render cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()

if(NOT TARGET rslam_scancontext)
  return()
endif()
rslam_add_benchmark(scancontext SOURCES bench_scancontext.cpp LINK rslam_scancontext)
# The procedural world is shared with the tests.
target_include_directories(bench_scancontext PRIVATE ${PROJECT_SOURCE_DIR}/tests/scancontext)

if(TARGET rslam_polar_png AND TARGET rslam_oxford_polar_source)
  rslam_add_benchmark(oxford_polar SOURCES bench_oxford_polar.cpp LINK rslam_polar_png rslam_oxford_polar_source)
endif()

# The ScanContext family and odometry-coupled loop retrieval: a static library reusable without
# the runtime (loop-closure nodes, tests, benchmarks, evaluation tools) plus the descriptor plugin.
add_library(rslam_scancontext STATIC src/descriptor.cpp src/retrieval.cpp src/evaluation.cpp src/params.cpp)
target_include_directories(rslam_scancontext PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rslam_scancontext PUBLIC rslam_sdk)
rslam_warnings(rslam_scancontext)

rslam_add_plugin(descriptor_scancontext SOURCES src/plugin.cpp LINK rslam_scancontext)

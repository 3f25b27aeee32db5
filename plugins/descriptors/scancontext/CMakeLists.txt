# The ScanContext family: a static library reusable without the runtime (tests, benchmarks, the
# descriptor plugin) plus the descriptor plugin. Retrieval lives with the loop node (any descriptor).
add_library(rslam_scancontext STATIC src/descriptor.cpp src/params.cpp src/place_descriptor.cpp)
target_include_directories(rslam_scancontext PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rslam_scancontext PUBLIC rslam_sdk)
set_target_properties(rslam_scancontext PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
rslam_warnings(rslam_scancontext)

rslam_add_plugin(descriptor_scancontext SOURCES src/plugin.cpp LINK rslam_scancontext)

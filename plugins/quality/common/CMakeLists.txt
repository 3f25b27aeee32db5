# rslam_quality: the alignment-quality measures (CorAl, CFEAR), their plugin classes (so tests and
# tools drive the exact code the plugins run) and the self-supervised training-sample generator.
# The quality.coral and quality.cfear modules in the sibling folders only register the classes.
find_package(nanoflann QUIET)
add_library(rslam_quality STATIC src/entropy.cpp src/coral.cpp src/cfear_quality.cpp src/training_samples.cpp)
target_include_directories(rslam_quality PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rslam_quality PUBLIC rslam_sdk)
if(TARGET nanoflann::nanoflann)
  target_link_libraries(rslam_quality PUBLIC nanoflann::nanoflann)
endif()
set_target_properties(rslam_quality PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
rslam_warnings(rslam_quality)

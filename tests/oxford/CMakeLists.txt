# Oxford Radar RobotCar polar PNG I/O: the library (round trips, conventions, ground truth), the
# source class through the shared harness (bad input included), the built plugins through the
# real registry and runtime, and `rslam sim --spinning` + configs/spinning/oxford.yaml end to end.
if(NOT TARGET rslam_polar_png OR NOT TARGET rslam_oxford_polar_source)
  return()
endif()
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)  # the tests write RGB / 16-bit PNGs

rslam_add_test(test_oxford_polar SOURCES test_polar_png.cpp test_source.cpp
  LINK rslam_polar_png rslam_oxford_polar_source opencv_core opencv_imgcodecs)
target_include_directories(test_oxford_polar SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

rslam_add_test(test_oxford_plugins SOURCES test_plugins.cpp LINK rslam_polar_png rslam_framework)
add_dependencies(test_oxford_plugins source_oxford_polar sink_oxford_polar_writer)

# `rslam sim` always writes the bag too, so the end-to-end test needs the rosbag writer.
if(TARGET sink_rosbag_writer AND TARGET source_sim)
  rslam_add_test(test_oxford_sim SOURCES test_sim_oxford.cpp LINK rslam_io yaml-cpp)
  add_dependencies(test_oxford_sim rslam source_sim sink_rosbag_writer sink_oxford_polar_writer source_oxford_polar
    odometry_cfear loop_tbv optimizer_ceres_pose_graph registration_cfear quality_cfear classifier_logistic_regression)
endif()

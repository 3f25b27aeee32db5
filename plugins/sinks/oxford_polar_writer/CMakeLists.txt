# sink.oxford_polar_writer: polar scans + ground truth into an Oxford Radar RobotCar folder
# (radar/<stamp_us>.png, radar.timestamps, gt/radar_odometry.csv); `rslam sim --spinning` ends here.
# rslam_polar_png is defined in plugins/sources/oxford_polar (configured after this folder: CMake
# resolves the name when it generates); both need OpenCV.
find_package(OpenCV QUIET COMPONENTS core imgcodecs)
if(NOT OpenCV_FOUND)
  message(STATUS "sink.oxford_polar_writer skipped: OpenCV core/imgcodecs not found (install libopencv-dev)")
  return()
endif()
rslam_add_plugin(sink_oxford_polar_writer SOURCES src/plugin.cpp LINK rslam_polar_png)
target_link_options(sink_oxford_polar_writer PRIVATE -Wl,--exclude-libs,ALL)

# Doppler ego-velocity (rslam_doppler), the Doppler+IMU odometry node as a static library (so tests
# drive the real class), and the thin plugin module that registers it.
add_library(rslam_doppler STATIC src/ego_velocity.cpp)
target_include_directories(rslam_doppler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rslam_doppler PUBLIC rslam_sdk)
set_target_properties(rslam_doppler PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
rslam_warnings(rslam_doppler)

add_library(rslam_doppler_imu_odometry STATIC src/orientation_tracker.cpp src/online_calibration.cpp
  src/doppler_imu_odometry.cpp)
# Keyframes carry 3D surface points (plugins/features/surface_points).
target_link_libraries(rslam_doppler_imu_odometry PUBLIC rslam_doppler rslam_surface_points)
set_target_properties(rslam_doppler_imu_odometry PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
rslam_warnings(rslam_doppler_imu_odometry)

rslam_add_plugin(odometry_doppler_imu SOURCES src/plugin.cpp LINK rslam_doppler_imu_odometry)

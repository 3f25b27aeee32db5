# The radar + IMU simulator: a static library (usable by tests, benchmarks and tools) and the
# thin `source.sim` plugin on top of it.
find_package(embree 3 REQUIRED)

add_library(rslam_sim STATIC
  src/world.cpp
  src/world_forest.cpp
  src/world_mine.cpp
  src/trajectory.cpp
  src/raycaster.cpp
  src/radar.cpp
  src/imu.cpp
  src/spinning.cpp
  src/simulator.cpp
  src/params.cpp)
target_include_directories(rslam_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rslam_sim PUBLIC rslam_sdk PRIVATE embree)
set_target_properties(rslam_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)
rslam_warnings(rslam_sim)

rslam_add_plugin(source_sim SOURCES src/plugin.cpp LINK rslam_sim)

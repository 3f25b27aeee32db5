# rslam_eval: trajectory files, evaluation metrics (ATE, KITTI drift, ROC/PR, loop outcomes), a
# small JSON writer and the logic of `rslam eval`. Eigen only, so tools and tests can use it
# without pulling in the runtime or any heavy dependency.
add_library(rslam_eval STATIC
  src/trajectory_io.cpp
  src/association.cpp
  src/alignment.cpp
  src/drift.cpp
  src/classifier.cpp
  src/loop_truth.cpp
  src/json.cpp
  src/eval_command.cpp)
add_library(rslam::eval ALIAS rslam_eval)
target_include_directories(rslam_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rslam_eval PUBLIC rslam_sdk)
rslam_warnings(rslam_eval)

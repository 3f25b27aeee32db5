rslam_add_benchmark(ego_velocity SOURCES bench_ego_velocity.cpp LINK rslam_doppler)
# Not a Google Benchmark: ego-velocity accuracy over seeds (docs/results.md).
add_executable(eval_ego_velocity eval_ego_velocity.cpp)
target_link_libraries(eval_ego_velocity PRIVATE rslam_doppler rslam_sim)
target_include_directories(eval_ego_velocity PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
rslam_warnings(eval_ego_velocity)

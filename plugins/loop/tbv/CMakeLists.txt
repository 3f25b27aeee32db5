# loop.tbv: TBV loop closure (retrieval with any descriptor plugin coupled with odometry,
# registration, alignment introspection, verification) over components chosen in the config.
# rslam_loop_retrieval: the descriptor-agnostic retrieval and its evaluation, reusable without the
# runtime (tests, benchmarks).
add_library(rslam_loop_retrieval STATIC src/place_retrieval.cpp src/retrieval_evaluation.cpp)
target_include_directories(rslam_loop_retrieval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rslam_loop_retrieval PUBLIC rslam_sdk)
set_target_properties(rslam_loop_retrieval PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
rslam_warnings(rslam_loop_retrieval)

# rslam_loop_tbv: the judging step without the runtime (submaps, registration measures, odometry
# gates, loop pose, moving an edge and its information; rslam/loop/tbv_judging.hpp), unit-tested
# in tests/plugins/loop/tbv. src/plugin.cpp is the node: parameters, components, counters, records.
add_library(rslam_loop_tbv STATIC src/tbv_judging.cpp)
target_include_directories(rslam_loop_tbv PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rslam_loop_tbv PUBLIC rslam_loop_retrieval rslam_sdk)
set_target_properties(rslam_loop_tbv PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
rslam_warnings(rslam_loop_tbv)

rslam_add_plugin(loop_tbv SOURCES src/plugin.cpp LINK rslam_loop_tbv)

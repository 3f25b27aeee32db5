# ATE (Umeyama SE(3)) and KITTI drift on a long trajectory: what `rslam eval` costs per sequence.
rslam_add_benchmark(eval SOURCES bench_eval.cpp LINK rslam_eval)

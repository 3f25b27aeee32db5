# CorAl + CFEAR features for one candidate pair of 4D-radar-sized keyframes.
rslam_add_benchmark(quality SOURCES bench_quality.cpp LINK rslam_quality)

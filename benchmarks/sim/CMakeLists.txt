rslam_add_benchmark(sim SOURCES bench_sim.cpp LINK rslam_sim)

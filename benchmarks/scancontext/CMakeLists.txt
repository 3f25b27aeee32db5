if(NOT TARGET rslam_scancontext OR NOT TARGET rslam_loop_retrieval)
  return()
endif()
rslam_add_benchmark(scancontext SOURCES bench_scancontext.cpp LINK rslam_scancontext rslam_loop_retrieval)
# The descriptor comparison loads descriptor.polar_fourier from the plugin folder.
target_compile_definitions(bench_scancontext PRIVATE RSLAM_PLUGIN_DIR="${RSLAM_PLUGIN_OUTPUT_DIR}")
target_link_libraries(bench_scancontext PRIVATE Boost::filesystem ${CMAKE_DL_LIBS})
add_dependencies(bench_scancontext descriptor_polar_fourier)

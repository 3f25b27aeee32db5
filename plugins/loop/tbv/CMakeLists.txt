# loop.tbv: TBV loop closure (ScanContext retrieval coupled with odometry, registration, alignment
# introspection, verification) over components chosen in the config.
rslam_add_plugin(loop_tbv SOURCES src/tbv_loop_node.cpp LINK rslam_scancontext)

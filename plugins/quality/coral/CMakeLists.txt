# quality.coral: registers rslam::quality::CoralQuality (implemented in ../common, rslam_quality).
rslam_add_plugin(quality_coral SOURCES src/plugin.cpp LINK rslam_quality)

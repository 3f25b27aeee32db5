# quality.cfear: registers rslam::quality::CfearQuality (implemented in ../common, rslam_quality).
rslam_add_plugin(quality_cfear SOURCES src/plugin.cpp LINK rslam_quality)

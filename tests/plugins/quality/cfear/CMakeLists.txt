# CFEAR alignment quality, driven through the plugin class of rslam_quality.
rslam_add_test(test_cfear_quality SOURCES test_cfear_quality.cpp LINK rslam_quality)

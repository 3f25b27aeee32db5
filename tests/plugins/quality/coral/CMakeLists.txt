# CorAl (and the differential entropy it is built on), driven through the plugin class of rslam_quality.
rslam_add_test(test_coral SOURCES test_entropy.cpp test_coral.cpp LINK rslam_quality)

# rslam_logreg: the logistic-regression model (training, scoring, YAML files) and the classifier
# class, as a static library so tests and tools run the same code as the plugin module.
add_library(rslam_logreg STATIC src/logistic_regression.cpp src/logistic_regression_classifier.cpp)
target_include_directories(rslam_logreg PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rslam_logreg PUBLIC rslam_sdk PRIVATE yaml-cpp)
set_target_properties(rslam_logreg PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
rslam_warnings(rslam_logreg)

rslam_add_plugin(classifier_logistic_regression SOURCES src/plugin.cpp LINK rslam_logreg)

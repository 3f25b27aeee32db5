# The plugin as the runtime sees it: loaded from the plugin folder, used through the SDK only.
if(TARGET descriptor_polar_fourier)
  rslam_add_test(test_polar_fourier_plugin SOURCES test_polar_fourier_plugin.cpp LINK Boost::filesystem ${CMAKE_DL_LIBS})
  add_dependencies(test_polar_fourier_plugin descriptor_polar_fourier)
endif()

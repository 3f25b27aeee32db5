if(NOT TARGET rslam_scancontext OR NOT TARGET rslam_loop_retrieval)
  return()
endif()
rslam_add_test(test_scancontext SOURCES test_scancontext.cpp LINK rslam_scancontext rslam_loop_retrieval)
target_include_directories(test_scancontext PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The plugin as the runtime sees it: loaded from the plugin folder, used through the SDK only.
rslam_add_test(test_scancontext_plugin SOURCES test_scancontext_plugin.cpp LINK Boost::filesystem ${CMAKE_DL_LIBS})
target_include_directories(test_scancontext_plugin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(test_scancontext_plugin descriptor_scancontext)

rslam_add_test(test_polar_fourier_plugin SOURCES test_polar_fourier_plugin.cpp LINK Boost::filesystem ${CMAKE_DL_LIBS})
target_include_directories(test_polar_fourier_plugin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(test_polar_fourier_plugin descriptor_polar_fourier)

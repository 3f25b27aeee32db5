if(NOT TARGET rslam_scancontext OR NOT TARGET rslam_loop_retrieval)
  return()
endif()
rslam_add_test(test_scancontext SOURCES test_scancontext.cpp LINK rslam_scancontext rslam_loop_retrieval)

# The plugin as the runtime sees it: loaded from the plugin folder, used through the SDK only.
rslam_add_test(test_scancontext_plugin SOURCES test_scancontext_plugin.cpp LINK Boost::filesystem ${CMAKE_DL_LIBS})
add_dependencies(test_scancontext_plugin descriptor_scancontext)

# rslam_add_plugin(<target> SOURCES <src>... [LINK <lib>...] [OUTPUT_DIR <dir>] [NO_INSTALL])
#
# Builds one plugin as a MODULE library with hidden visibility (only the Boost.DLL alias of its
# PluginInfo is exported). In the rslam tree the library lands in build/lib/rslam/plugins, where
# the CLI looks; out of tree it lands in the project's build folder (or OUTPUT_DIR): point
# RSLAM_PLUGIN_PATH there. `cmake --install` puts it in <your prefix>/lib/rslam/plugins — the
# prefix you install to, not rslam's — which is where an rslam installed to the same prefix looks
# by itself; for any other prefix add that folder to RSLAM_PLUGIN_PATH. NO_INSTALL: no install rule.
include(GNUInstallDirs)
function(rslam_add_plugin target)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIR" "SOURCES;LINK" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "rslam_add_plugin(${target}): SOURCES is required")
  endif()
  add_library(${target} MODULE ${ARG_SOURCES})
  if(TARGET rslam_sdk)
    target_link_libraries(${target} PRIVATE rslam_sdk)
  else()
    target_link_libraries(${target} PRIVATE rslam::sdk)
  endif()
  if(ARG_LINK)
    target_link_libraries(${target} PRIVATE ${ARG_LINK})
  endif()
  set_target_properties(${target} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(TARGET rslam_sdk)  # inside the rslam tree warnings are errors; authors choose for themselves
    target_compile_options(${target} PRIVATE -Werror -Wno-unused-parameter)
  endif()
  if(ARG_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIR})
  elseif(DEFINED RSLAM_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${RSLAM_PLUGIN_OUTPUT_DIR})
  endif()
  if(NOT ARG_NO_INSTALL)
    # Relative: under CMAKE_INSTALL_PREFIX, i.e. wherever the author installs.
    install(TARGETS ${target} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/rslam/plugins)
  endif()
endfunction()

# PCL Generalized-ICP baseline. PCL only in src/gicp.cpp (one expensive translation unit).
# pcl_registration → features → 2d has VTK as an optional dependency, and Debian's VTK 9.1 config
# then fails on VTK::mpi (MPI::MPI_C undefined). Nothing here needs VTK: disable that lookup in
# this directory only.
set(CMAKE_DISABLE_FIND_PACKAGE_VTK TRUE)
find_package(PCL 1.12 QUIET COMPONENTS common kdtree search registration)
if(NOT PCL_FOUND)
  message(WARNING "PCL not found: registration.pcl_gicp is not built")
  return()
endif()
add_library(rslam_pcl_gicp STATIC src/gicp.cpp)
target_include_directories(rslam_pcl_gicp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(rslam_pcl_gicp SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(rslam_pcl_gicp PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(rslam_pcl_gicp PUBLIC rslam_sdk PRIVATE pcl_common pcl_kdtree pcl_search pcl_registration)
set_target_properties(rslam_pcl_gicp PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
rslam_warnings(rslam_pcl_gicp)
# GCC 12 reports false -Warray-bounds/-Wstringop-overflow inside Eigen code that PCL's SVD and
# Umeyama templates inline into this file (the code is PCL's, the warning lands on us).
target_compile_options(rslam_pcl_gicp PRIVATE -Wno-array-bounds -Wno-stringop-overflow -Wno-maybe-uninitialized)

rslam_add_plugin(registration_pcl_gicp SOURCES src/plugin.cpp LINK rslam_pcl_gicp)

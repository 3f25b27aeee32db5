if(TARGET rslam_kstrongest)
  rslam_add_test(test_kstrongest SOURCES test_kstrongest.cpp LINK rslam_kstrongest)
endif()

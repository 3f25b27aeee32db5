# The scripts that make docs/results.md's loop, alignment-ROC and calibration tables over seeds, on hand-made folders.
add_test(NAME Scripts.LoopTablesFromHandMadeRunFolders
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_loop_tables.py ${PROJECT_SOURCE_DIR}/scripts)
add_test(NAME Scripts.CalibrationErrorsFromHandMadeRunFolders
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_calibration_errors.py ${PROJECT_SOURCE_DIR}/scripts)
add_test(NAME Scripts.ThinnedOverlapRuleOnAHandMadeRunFolder
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_thinned_overlap.py ${PROJECT_SOURCE_DIR}/scripts)

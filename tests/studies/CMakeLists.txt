# SPDX-License-Identifier: MIT
# The study report builder (studies/report/, Python + matplotlib) on synthetic run folders
# with the writers' column layouts: every figure written, table values equal to the CSVs'.
add_test(NAME study_report_builder
  COMMAND /usr/bin/python3 -m unittest discover -s "${CMAKE_CURRENT_SOURCE_DIR}" -t "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(study_report_builder PROPERTIES LABELS unit)

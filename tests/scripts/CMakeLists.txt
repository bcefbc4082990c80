# SPDX-License-Identifier: MIT
# The project's own Python tools (scripts/) on synthetic run folders.
add_test(NAME scripts_compare_runs
  COMMAND /usr/bin/python3 -m unittest discover -s "${CMAKE_CURRENT_SOURCE_DIR}" -t "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(scripts_compare_runs PROPERTIES LABELS unit)

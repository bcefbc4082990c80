# SPDX-License-Identifier: MIT
flightsim_add_gtest(test_util SOURCES test_half_float.cpp test_checkpoint_file.cpp LIBS flightsim::util)

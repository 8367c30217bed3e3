# CMake generated Testfile for 
# Source directory: /work/main/tests
# Build directory: /work/main/build-parsertests/tests
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/main/build-parsertests/tests/test_core[1]_include.cmake")
include("/work/main/build-parsertests/tests/test_vehicles[1]_include.cmake")
include("/work/main/build-parsertests/tests/test_scenarios[1]_include.cmake")
subdirs("reference")

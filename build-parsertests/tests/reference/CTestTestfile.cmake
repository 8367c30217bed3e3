# CMake generated Testfile for 
# Source directory: /work/main/tests/reference
# Build directory: /work/main/build-parsertests/tests/reference
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/main/build-parsertests/tests/reference/test_reference[1]_include.cmake")

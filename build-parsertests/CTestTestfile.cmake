# CMake generated Testfile for 
# Source directory: /work/main
# Build directory: /work/main/build-parsertests
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
subdirs("core")
subdirs("tyres")
subdirs("controllers")
subdirs("vehicles")
subdirs("scenarios")
subdirs("render")
subdirs("app")
subdirs("tests")

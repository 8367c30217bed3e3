add_library(vsim_scenarios INTERFACE)

// The start-up floor of a C++ program on this machine: what `vsim --version` does (print one line
// through iostreams) with nothing else, built and linked like vsim (PIE, shared libstdc++).
// bench_vsim times it beside `vsim --version` in the same run, so that the start-up row shows how
// much of vsim's start-up is vsim's and how much is exec, the loader and libstdc++.
#include <iostream>

int main() {
  std::cout << "startup_floor 1\n";
  return 0;
}

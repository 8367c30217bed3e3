// The hand-coded side of bench_vsim's whole-process pair: a tiny program that runs the
// hand-coded IDA full car (handcoded_full_car.cpp) on the 15 s inputs of
// bench/scenarios/full_car_15s.yaml and writes the same rows as `vsim run` of that file writes
// to timeseries.csv (time, zs, ztheta, zphi, "%.12g"). The parameters are compiled in (those of
// vehicles/models/full_car.urdf), as a hand-written program would have them, so start-up,
// integration and output writing count on both sides of the comparison.
//
//   handcoded_full_car_run OUT.csv
//
// Built twice: handcoded_full_car_run with Debian's SUNDIALS as it is, and
// handcoded_full_car_run_plus with vsim's compiled vector operations and dense LU.
#include <cstdio>
#include <exception>
#include <map>
#include <string>

#include "handcoded_full_car.hpp"
#ifdef HANDCODED_COMPILED_PARTS
#include "compiled_parts.hpp"
#endif

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.csv\n", argv[0]);
    return 2;
  }
  const std::map<std::string, double> params = {
      {"ms", 1600}, {"Itheta", 1000}, {"Iphi", 450}, {"mf", 50},     {"mr", 50},      {"kf", 20e3},
      {"kr", 20e3}, {"cf", 5e3},      {"cr", 5e3},   {"ktf", 250e3}, {"ktr", 250e3},  {"lf", 1.15},
      {"lr", 1.35}, {"tf", 0.75},     {"tr", 0.75},  {"wn", 100},    {"delta", 0.707}};
  vsim::bench::HandcodedInputs in;
  in.tables["Ttheta"].rows = {{0.5, 0}, {0.8, 3924}, {3.3, 3924}, {3.6, 0}};
  in.tables["zr1"].rows = {{5.0, 0}, {5.0, 0.02}};
  in.tables["zr3"].rows = {{5.16667, 0}, {5.16667, 0.02}};
  in.tables["Tphi"].rows = {{8.0, 0}, {9.0, 2000}, {11.0, 2000}, {12.0, 0}};
  in.tables["u2"].rows = {{13.0, 0}, {13.0, 0.01}, {13.5, 0.01}, {13.5, 0}};
  try {
#ifdef HANDCODED_COMPILED_PARTS
    // handcoded_full_car_run_plus: SUNDIALS' vector operations and dense LU compiled, as vsim
    // has them.
    const vsim::bench::SolverParts parts = vsim::bench::compiled_solver_parts();
#else
    const vsim::bench::SolverParts parts;
#endif
    const auto r =
        vsim::bench::run_handcoded_full_car(params, in, 15.0, 1e-6, 1e-9, 0.005, 5, parts);
    std::FILE* f = std::fopen(argv[1], "w");
    if (!f) {
      std::fprintf(stderr, "%s: cannot open for writing\n", argv[1]);
      return 1;
    }
    std::fputs("time,zs,ztheta,zphi\n", f);
    for (std::size_t k = 0; k < r.times.size(); ++k) {
      const auto& z = r.zs_ztheta_zphi[k];
      std::fprintf(f, "%.12g,%.12g,%.12g,%.12g\n", r.times[k], z[0] + 0.0, z[1] + 0.0, z[2] + 0.0);
    }
    if (std::fclose(f) != 0) {
      std::fprintf(stderr, "%s: write failed\n", argv[1]);
      return 1;
    }
    std::printf("hand-coded full car: 15 s simulated, %ld steps, %zu rows\n", r.steps,
                r.times.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "handcoded_full_car_run: %s\n", e.what());
    return 1;
  }
  return 0;
}

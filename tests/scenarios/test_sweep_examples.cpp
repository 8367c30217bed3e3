// The shipped sweep examples (examples/sweeps/*.yaml): each loads, expands to cases, and its
// first case runs and gives every metric the file asks for. (docs/sweeps.md shows them run in
// full; this keeps a change of a model, scenario or key from breaking them unnoticed.)
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "vsim/scenarios/sweep.hpp"

namespace vsim::scenarios {
namespace {

namespace fs = std::filesystem;

// The sweep files of the folder; the scenarios beside them (a top-level `model:` key) are their
// cases.
bool is_scenario(const fs::path& f) {
  std::ifstream in(f);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model:", 0) == 0) return true;
  return false;
}

std::vector<fs::path> example_files() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(VSIM_SOURCE_DIR) / "examples" / "sweeps"))
    if (e.path().extension() == ".yaml" && !is_scenario(e.path())) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(SweepExamples, EachExpandsAndItsFirstCaseGivesEveryMetric) {
  const auto files = example_files();
  ASSERT_GE(files.size(), 3u);  // the three of issue 15, at least
  const fs::path scratch = fs::temp_directory_path() / "vsim_sweep_examples_first_case";
  fs::remove_all(scratch);
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.filename().string());
    const Sweep s = load_sweep(f);
    const auto cases = expand_cases(s);
    ASSERT_FALSE(cases.empty());
    const CaseResult r = run_case(s, cases.front(), scratch / f.stem());
    ASSERT_TRUE(r.ok) << r.error;
    for (const std::string& m : s.metrics)
      EXPECT_TRUE(std::any_of(r.metrics.begin(), r.metrics.end(),
                              [&](const auto& kv) { return kv.first == m; }))
          << "metric " << m;
  }
  fs::remove_all(scratch);
}

}  // namespace
}  // namespace vsim::scenarios

// docs/plugins.md's "write your own plug-in" walkthrough, followed literally: the C source, the
// build command, the controller file and the scenario are extracted from the page, compiled and
// run outside the repository (a temporary folder).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../app/csv.hpp"

namespace vsim {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The fenced block after "<!-- walkthrough: NAME -->".
std::string block(const std::string& doc, const std::string& name) {
  const std::string marker = "<!-- walkthrough: " + name + " -->";
  const auto m = doc.find(marker);
  if (m == std::string::npos) throw std::runtime_error("docs/plugins.md: no " + marker);
  const auto open = doc.find("```", m);
  const auto body = doc.find('\n', open) + 1;
  const auto close = doc.find("\n```", body);
  return doc.substr(body, close - body + 1);
}

TEST(PluginWalkthrough, DocumentedStepsWork) {
  const fs::path src = VSIM_SOURCE_DIR;
  const std::string doc = read(src / "docs/plugins.md");
  const fs::path dir = fs::temp_directory_path() / "vsim_plugin_walkthrough";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "my_filter.c") << block(doc, "my_filter.c");
  std::ofstream(dir / "my_controller.yaml") << block(doc, "my_controller.yaml");
  std::string scenario = block(doc, "my_scenario.yaml");
  scenario.replace(scenario.find("VSIM/"), 5, (src / "").string());
  std::ofstream(dir / "my_scenario.yaml") << scenario;

  const std::string build =
      "cd " + dir.string() + " && export VSIM=" + src.string() + " && " + block(doc, "build");
  ASSERT_EQ(std::system(build.c_str()), 0) << build;
  ASSERT_TRUE(fs::exists(dir / "my_filter.so"));

  const std::string run = "cd " + dir.string() + " && " + VSIM_BINARY +
                          " run my_scenario.yaml --out my_run > /dev/null";
  ASSERT_EQ(std::system(run.c_str()), 0) << run;
  const auto csv = testing::read_csv((dir / "my_run/timeseries.csv").string());
  ASSERT_TRUE(fs::exists(dir / "my_run/passive/timeseries.csv"));
  // The plug-in acted: u = g x with x following D, g = -0.5 (checked loosely; the law itself is
  // checked exactly by the skyhook tests).
  const int u = csv.column("u"), D = csv.column("D");
  double umax = 0;
  for (const auto& row : csv.rows) umax = std::max(umax, std::fabs(row[u]));
  EXPECT_GT(umax, 1e-4);
  EXPECT_NEAR(csv.rows.back()[u], -0.5 * csv.rows.back()[D], 1e-3 * umax);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vsim

// The program's on-demand parts (docs/performance.md): the render module lib/vsim-render.so and
// the analysis helper lib/vsim/vsim-analysis. The simulation commands must not load the
// renderer's or the design tools' libraries; a missing module is one clear error line.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Output {
  int status = -1;
  std::string out, err;
};

Output vsim(const std::string& env, const std::string& args) {
  const fs::path dir =
      fs::temp_directory_path() /
      ("vsim_modules_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(dir);
  const std::string cmd = env + " " + std::string(VSIM_BINARY) + " " + args + " > " +
                          (dir / "out").string() + " 2> " + (dir / "err").string();
  const int rc = std::system(cmd.c_str());
  Output o;
  o.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  auto slurp = [](const fs::path& p) {
    std::ifstream f(p);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  };
  o.out = slurp(dir / "out");
  o.err = slurp(dir / "err");
  fs::remove_all(dir);
  return o;
}

TEST(Modules, SimulationCommandsLoadNoRendererOrFortran) {
  // The libraries the program is linked against (what every command loads at start-up).
  const Output o = vsim("LD_TRACE_LOADED_OBJECTS=1", "--version");
  ASSERT_EQ(o.status, 0);
  for (const char* lib : {"OSMesa", "assimp", "libpng", "LLVM", "slicot", "lapack", "gfortran"})
    EXPECT_EQ(o.out.find(lib), std::string::npos) << lib << " is loaded:\n" << o.out;
  // The trace works (SUNDIALS and yaml-cpp may be linked statically; urdfdom never is).
  EXPECT_NE(o.out.find("liburdfdom_model"), std::string::npos) << o.out;
}

TEST(Modules, MissingRenderModuleIsOneErrorLine) {
  const Output o = vsim("VSIM_MODULE_DIR=/nonexistent", "plot /tmp --signals zs");
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.err.find("vsim: error: cannot load the render module /nonexistent/vsim-render.so"),
            std::string::npos)
      << o.err;
  EXPECT_EQ(o.err.find('\n'), o.err.size() - 1) << o.err;  // one line
}

TEST(Modules, RenderAndAnalysisHelpComesFromTheirParts) {
  const Output plot = vsim("", "plot --help");
  EXPECT_EQ(plot.status, 0);
  EXPECT_NE(plot.out.find("--signals"), std::string::npos) << plot.out;
  const Output design = vsim("", "design --help");
  EXPECT_EQ(design.status, 0);
  EXPECT_NE(design.out.find("structure"), std::string::npos) << design.out;
  const Output top = vsim("", "--help");
  for (const char* c : {"render", "plot", "design", "passivity", "geometry", "run", "tyre"})
    EXPECT_NE(top.out.find(c), std::string::npos) << c;
}

}  // namespace

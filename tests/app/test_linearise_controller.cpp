// vsim linearise --controller: the closed loop, end to end.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

TEST(LineariseControllerCli, ClosedLoopStatesAndInputs) {
  const fs::path out =
      fs::temp_directory_path() / ("vsim_lin_ctrl_" + std::to_string(::getpid()) + ".json");
  const std::string src = VSIM_SOURCE_DIR;
  const std::string cmd = std::string(VSIM_BINARY) + " linearise " + src +
                          "/vehicles/models/quarter_car.urdf --at nominal --controller " + src +
                          "/controllers/thesis/quarter_car_q1.yaml -o " + out.string() +
                          " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  fs::remove(out);
  std::vector<std::string> states = j["states"], inputs = j["inputs"];
  EXPECT_EQ(inputs, (std::vector<std::string>{"Fs", "zr"}));  // u is commanded
  ASSERT_EQ(states.size(), 6u + 4u);                          // plant 6, U2 1, K1 3
  EXPECT_EQ(states[6].rfind("ctrl:", 0), 0u);
  EXPECT_EQ(j["A"].size(), states.size());
  EXPECT_EQ(j["B"][0].size(), inputs.size());
}

TEST(LineariseControllerCli, CommandedInputAsInputIsAnError) {
  const std::string src = VSIM_SOURCE_DIR;
  const std::string cmd = std::string(VSIM_BINARY) + " linearise " + src +
                          "/vehicles/models/quarter_car.urdf --inputs u --controller " + src +
                          "/controllers/thesis/quarter_car_q1.yaml > /dev/null 2>&1";
  EXPECT_NE(std::system(cmd.c_str()), 0);
}

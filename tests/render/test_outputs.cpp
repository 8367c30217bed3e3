// vsim render / plot / run end to end: the video has the expected frames and size (ffprobe),
// frames are PNGs of the size asked, plots contain both curves, bad input is one clear error.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "vsim/render/image.hpp"
#include "vsim/render/plot.hpp"

namespace vsim::render {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct Result {
  int status;
  std::string out;
};

Result sh(const std::string& cmd) {
  Result r{-1, ""};
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 512> buf;
  while (fgets(buf.data(), buf.size(), p)) r.out += buf.data();
  const int s = pclose(p);
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return r;
}

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vsim_render_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scenario_ = dir_ / "q.yaml";
    std::ofstream(scenario_) << "name: q\nmodel: " << VSIM_SOURCE_DIR
                             << "/vehicles/models/quarter_car.urdf\nduration: 0.5\n"
                                "inputs: {Fs: {step: {time: 0.1, value: 1000}}}\n"
                                "output: {dt: 0.01}\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string vsim() const { return std::string(VSIM_BINARY); }
  std::string run(const std::string& out, const std::string& extra = "") {
    const auto r = sh(vsim() + " run " + scenario_.string() + " --out " + (dir_ / out).string() + " " + extra);
    EXPECT_EQ(r.status, 0) << r.out;
    return (dir_ / out).string();
  }
  fs::path dir_, scenario_;
};

TEST_F(RenderCli, VideoHasTheFrameCountAndSizeAsked) {
  const std::string a = run("a");
  const auto r = sh(vsim() + " render " + a + " --fps 10 --size 96x64 --exaggerate 3 -o " +
                    (dir_ / "v.mp4").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("rendered 6 frames"));  // t = 0, 0.1, ..., 0.5
  const auto probe = sh("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                        "stream=codec_name,width,height,nb_read_frames -of csv=p=0 " +
                        (dir_ / "v.mp4").string());
  ASSERT_EQ(probe.status, 0) << probe.out;
  EXPECT_EQ(probe.out, "h264,96,64,6\n");
  EXPECT_FALSE(fs::exists(dir_ / "v.mp4.partial"));
}

TEST_F(RenderCli, SideBySideFramesArePngsOfTheFullSize) {
  const std::string a = run("a"), b = run("b", "--set ks=40000");
  const auto r = sh(vsim() + " render " + a + " " + b + " --fps 4 --size 160x90 --frames " +
                    (dir_ / "frames").string());
  ASSERT_EQ(r.status, 0) << r.out;
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "frames")) {
    EXPECT_EQ(e.path().extension(), ".png") << e.path();
    ++n;
  }
  EXPECT_EQ(n, 3);  // t = 0, 0.25, 0.5
  const Image f = read_png(dir_ / "frames" / "frame_00002.png");
  EXPECT_EQ(f.width, 160);
  EXPECT_EQ(f.height, 90);
  EXPECT_FALSE(fs::exists(dir_ / "a" / "video.mp4"));  // only frames were asked for
}

TEST_F(RenderCli, PlotContainsBothCurves) {
  const std::string a = run("a"), b = run("b", "--set ks=40000");
  const auto r = sh(vsim() + " plot " + a + " " + b + " --signals zs,D --labels soft,stiff -o " +
                    (dir_ / "p.png").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const Image img = read_png(dir_ / "p.png");
  EXPECT_EQ(img.width, 1000);
  EXPECT_EQ(img.height, 600);
  // Pixels of each run's line colour (solid first run, dashed second) inside the plot area.
  long first = 0, second = 0;
  auto close_to = [](const std::uint8_t* p, const std::array<unsigned char, 3>& c) {
    return std::abs(p[0] - c[0]) < 40 && std::abs(p[1] - c[1]) < 40 && std::abs(p[2] - c[2]) < 40;
  };
  for (int y = 0; y < img.height; ++y)
    for (int x = 80; x < img.width - 20; ++x) {
      first += close_to(img.at(x, y), plot_colors()[0]);
      second += close_to(img.at(x, y), plot_colors()[1]);
    }
  EXPECT_GT(first, 1000);
  EXPECT_GT(second, 500);
  EXPECT_GT(first, second);  // solid against dashed
}

TEST_F(RenderCli, BodePlotContainsTheMagnitudeAndPhaseCurves) {
  const std::string model = std::string(VSIM_SOURCE_DIR) + "/vehicles/models/quarter_car.urdf";
  const auto r = sh(vsim() + " freqresp " + model + " --inputs zr --outputs zs -o " +
                    (dir_ / "fr.csv").string() + " --plot " + (dir_ / "bode.png").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const Image img = read_png(dir_ / "bode.png");
  ASSERT_EQ(img.width, 1000);
  // Two panels (dB, phase): curve pixels in both the upper and the lower half.
  long upper = 0, lower = 0;
  const auto& c = plot_colors()[0];
  for (int y = 0; y < img.height; ++y)
    for (int x = 80; x < img.width - 20; ++x) {
      const std::uint8_t* p = img.at(x, y);
      const bool on = std::abs(p[0] - c[0]) < 40 && std::abs(p[1] - c[1]) < 40 &&
                      std::abs(p[2] - c[2]) < 40;
      (y < img.height / 2 ? upper : lower) += on;
    }
  EXPECT_GT(upper, 500);
  EXPECT_GT(lower, 500);
}

TEST_F(RenderCli, ScenarioSectionsMakeVideoAndPlotsOnRun) {
  std::ofstream(scenario_, std::ios::app)
      << "compare: {label: stiff, parameters: {ks: 40000}}\n"
         "plots: [{file: zs.png, signals: [zs]}]\n"
         "render: {camera: three-quarter, fps: 8, size: 128x72, exaggerate: 10, signals: [zs]}\n";
  const std::string a = run("a");
  EXPECT_TRUE(fs::exists(fs::path(a) / "stiff" / "states.csv"));
  EXPECT_EQ(read_png(fs::path(a) / "zs.png").height, 300);
  const auto probe = sh("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                        "stream=width,height,nb_read_frames -of csv=p=0 " + a + "/video.mp4");
  EXPECT_EQ(probe.out, "128,72,5\n");
}

TEST_F(RenderCli, PsdPlotOfAScenarioWritesEachRunsSpectrumBesideIt) {
  std::ofstream(scenario_, std::ios::app)
      << "compare: {label: stiff, parameters: {ks: 40000}}\n"
         "plots: [{file: zs_psd.png, kind: psd, signals: [zs, D], from: 0.1, segment: 0.2}]\n";
  const std::string a = run("a");
  EXPECT_EQ(read_png(fs::path(a) / "zs_psd.png").height, 600);
  // Rows 0.1 .. 0.5 s at 10 ms: 41; segments of 20 samples every 10: 3; bins 1 .. 10 of
  // 1 / 0.2 s = 5 Hz, up to the Nyquist frequency 50 Hz.
  for (const fs::path& csv :
       {fs::path(a) / "zs_psd.png.csv", fs::path(a) / "stiff" / "zs_psd.png.csv"}) {
    std::ifstream in(csv);
    ASSERT_TRUE(in) << csv;
    std::string header, line, last;
    std::getline(in, header);
    EXPECT_EQ(header, "frequency_hz,zs,D");
    int rows = 0;
    while (std::getline(in, line)) {
      if (rows == 0) {
        EXPECT_EQ(line.substr(0, 2), "5,") << line;
      }
      last = line;
      ++rows;
    }
    EXPECT_EQ(rows, 10) << csv;
    EXPECT_EQ(last.substr(0, 3), "50,") << last;
  }
  // A constant signal (the actuator state e of a passive run) has no PSD on log axes.
  std::ofstream(scenario_) << "name: q\nmodel: " << VSIM_SOURCE_DIR
                           << "/vehicles/models/quarter_car.urdf\nduration: 0.5\n"
                              "output: {dt: 0.01}\n"
                              "plots: [{file: e.png, kind: psd, signals: [e]}]\n";
  const auto r = sh(vsim() + " run " + scenario_.string() + " --out " + (dir_ / "b").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("q.yaml:5: key 'plots[0]': signal 'e' is constant from t = 0 s in "
                               "every run: its PSD is zero"));
  EXPECT_FALSE(fs::exists(dir_ / "b" / "e.png.csv"));  // nothing half-written
}

TEST_F(RenderCli, BadInputIsOneClearError) {
  auto r = sh(vsim() + " render " + (dir_ / "nothing").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("expected a run directory written by vsim run"));
  const std::string a = run("a");
  r = sh(vsim() + " render " + a + " --size 101x64");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("--size \"101x64\": expected WIDTHxHEIGHT with even numbers"));
  r = sh(vsim() + " render " + a + " --camera top");
  EXPECT_EQ(r.status, 2);
  r = sh(vsim() + " plot " + a + " --signals nope");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("timeseries.csv: no signal 'nope'; recorded signals: zs"));
  EXPECT_FALSE(fs::exists(fs::path(a) / "plot.png"));
  EXPECT_FALSE(fs::exists(fs::path(a) / "plot.png.partial"));
  std::ofstream(scenario_, std::ios::app) << "render: {camera: top}\n";
  r = sh(vsim() + " run " + scenario_.string() + " --out " + (dir_ / "c").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("key 'render.camera': expected one of side, rear, three-quarter, follow"));
}

}  // namespace
}  // namespace vsim::render

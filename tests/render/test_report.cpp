// vsim report: the page is self-contained (every src is a data URI), carries the runs' tables,
// plots, video, parameters and scenario text, and renders in headless Chromium: its images
// decode, the video element is there and the screenshot is not blank (pixel variance).
// Chromium is a dependency (scripts/install-deps.sh): a missing browser fails, it does not skip.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "vsim/render/image.hpp"
#include "vsim/render/report.hpp"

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

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string chromium() {
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    const auto r = sh(std::string("command -v ") + name);
    if (r.status == 0) return r.out.substr(0, r.out.find('\n'));
  }
  return "";
}

TEST(Report, Base64AndEscaping) {
  // RFC 4648 section 10 test vectors.
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(html_escape("a<b>&\"'"), "a&lt;b&gt;&amp;&quot;&#39;");
}

class ReportCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vsim_report_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scenario_ = dir_ / "q.yaml";
    std::ofstream(scenario_) << "name: q_report\nmodel: " << VSIM_SOURCE_DIR
                             << "/vehicles/models/quarter_car.urdf\nduration: 0.6\n"
                                "inputs: {Fs: {step: {time: 0.1, value: 1000}}}\n"
                                "output: {dt: 0.01, signals: [zs, zu, D]}\n"
                                "label: soft <tyre>\n"
                                "compare: {label: stiff, parameters: {ks: 40000}}\n"
                                "render: {fps: 10, size: 320x180, exaggerate: 5}\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_, scenario_;
};

TEST_F(ReportCli, PageIsSelfContainedAndRendersInChromium) {
  const fs::path run = dir_ / "run";
  auto r = sh(std::string(VSIM_BINARY) + " run " + scenario_.string() + " --out " + run.string());
  ASSERT_EQ(r.status, 0) << r.out;
  r = sh(std::string(VSIM_BINARY) + " report " + run.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("2 runs, 1 plot, video video.mp4"));
  const fs::path page = run / "report.html";
  const std::string html = slurp(page);
  // Self-contained: every src is a data URI, nothing else is fetched.
  const std::regex src_re("src=\"([^\"]{0,16})");
  int srcs = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), src_re);
       it != std::sregex_iterator(); ++it, ++srcs)
    EXPECT_EQ((*it)[1].str().substr(0, 5), "data:") << (*it)[1].str();
  EXPECT_EQ(srcs, 2);  // the plot the report drew (the scenario has none) and the video
  EXPECT_THAT(html, HasSubstr("<video"));
  EXPECT_THAT(html, HasSubstr("soft &lt;tyre&gt;"));        // labels escaped
  EXPECT_THAT(html, HasSubstr("<td class=\"l\">ks</td>"));  // the parameter table
  EXPECT_THAT(html, HasSubstr("compare: {label: stiff"));   // the scenario text
  EXPECT_THAT(html, HasSubstr(">40000<"));                  // the compare run's value of ks

  const std::string browser = chromium();
  ASSERT_FALSE(browser.empty()) << "no chromium on PATH: scripts/install-deps.sh installs the "
                                   "Debian package chromium (this test does not skip)";
  const std::string flags =
      " --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run "
      "--hide-scrollbars --user-data-dir=" +
      (dir_ / "profile").string() + " ";
  const std::string url = "file://" + fs::absolute(page).string();
  // The DOM after the load event: the page's script records how many images decoded.
  r = sh(browser + flags + "--dump-dom " + url);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("data-report-check=\"images 1/1 video 1\"")) << r.out.substr(0, 400);
  const fs::path shot = dir_ / "shot.png";
  r = sh(browser + flags + "--window-size=1000,1400 --screenshot=" + shot.string() + " " + url);
  ASSERT_EQ(r.status, 0) << r.out;
  const Image img = read_png(shot);
  ASSERT_EQ(img.width, 1000);
  ASSERT_EQ(img.height, 1400);
  double sum = 0, sum2 = 0;
  const double n = static_cast<double>(img.rgb.size());
  for (const auto c : img.rgb) sum += c, sum2 += double(c) * c;
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // A blank page is one colour (variance 0); text, tables and the plot give far more.
  EXPECT_GT(var, 200.0) << "mean " << mean;
}

TEST_F(ReportCli, MissingRunIsOneClearError) {
  const auto r = sh(std::string(VSIM_BINARY) + " report " + (dir_ / "nope").string());
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.out, HasSubstr("expected a run directory written by vsim run"));
}

}  // namespace
}  // namespace vsim::render

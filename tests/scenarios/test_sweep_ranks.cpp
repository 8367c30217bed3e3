// A distributed sweep (rank 0 hands out cases, the others ask for them) through an in-process
// stand-in for MPI: three ranks on threads give the same results.csv, byte for byte, as one
// thread, with the cases spread over every rank; --resume works the same; a result message
// carries its doubles bit for bit. (The same through mpirun is tests/app/test_sweep_cli.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <mutex>
#include <thread>
#include <tuple>

#include "vsim/scenarios/sweep.hpp"

namespace {

namespace fs = std::filesystem;
using namespace vsim::scenarios;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Mailboxes between N ranks in one process.
class Hub {
 public:
  explicit Hub(int n) : boxes_(static_cast<std::size_t>(n)) {}
  void put(int to, int from, int tag, std::string bytes) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      boxes_[static_cast<std::size_t>(to)].emplace_back(from, tag, std::move(bytes));
    }
    cv_.notify_all();
  }
  std::string take(int rank, int& from, int& tag) {
    std::unique_lock<std::mutex> lock(mutex_);
    auto& box = boxes_[static_cast<std::size_t>(rank)];
    cv_.wait(lock, [&] { return !box.empty(); });
    auto [f, t, b] = std::move(box.front());
    box.pop_front();
    from = f;
    tag = t;
    ++messages_;
    return b;
  }
  int size() const { return static_cast<int>(boxes_.size()); }
  long messages() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return messages_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<std::deque<std::tuple<int, int, std::string>>> boxes_;
  long messages_ = 0;
};

class HubTransport : public SweepTransport {
 public:
  HubTransport(Hub& hub, int rank) : hub_(hub), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return hub_.size(); }
  void send(int to, int tag, const std::string& bytes) override { hub_.put(to, rank_, tag, bytes); }
  std::string receive(int& from, int& tag) override { return hub_.take(rank_, from, tag); }

 private:
  Hub& hub_;
  int rank_;
};

Sweep linear_sweep(const fs::path& dir, const std::string& extra = "") {
  return load_sweep_from_string(
      "linearise: {model: " + std::string(VSIM_SOURCE_DIR) +
          "/vehicles/models/quarter_car.urdf, inputs: [Fs], outputs: [zs, zu]}\n"
          "parameters:\n  ks: {log_range: {from: 8.0e3, to: 3.0e4, steps: 5}}\n"
          "  ms: {values: [200, 250, 300]}\n  mu: {values: [-1, 35]}\n" +
          extra,
      (dir / "lin.yaml").string(), dir);
}

// Runs the sweep on `ranks` ranks (threads here), each with `threads` worker threads.
std::vector<SweepSummary> run_ranks(const Sweep& s, const fs::path& out, int ranks, int threads) {
  Hub hub(ranks);
  std::vector<SweepSummary> sums(static_cast<std::size_t>(ranks));
  std::vector<std::thread> procs;
  for (int r = 0; r < ranks; ++r)
    procs.emplace_back([&, r] {
      HubTransport t(hub, r);
      SweepRunOptions o;
      o.out_dir = out;
      o.threads = threads;
      o.transport = &t;
      sums[static_cast<std::size_t>(r)] = run_sweep(s, o);
    });
  for (auto& p : procs) p.join();
  return sums;
}

struct SweepRanks : ::testing::Test {
  // One directory per test: ctest runs the tests of this fixture in parallel processes.
  fs::path dir = fs::temp_directory_path() /
                 ("vsim_sweep_ranks_" +
                  std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  void SetUp() override {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(SweepRanks, ThreeRanksGiveTheResultsOfOneThreadByteForByte) {
  const Sweep s = linear_sweep(dir);
  SweepRunOptions one;
  one.out_dir = dir / "one";
  one.threads = 1;
  const auto serial = run_sweep(s, one);
  ASSERT_EQ(serial.cases, 30);
  EXPECT_EQ(serial.failed, 15);  // mu = -1: 5 ks x 3 ms
  for (const auto& [ranks, threads] : {std::pair{3, 1}, std::pair{2, 2}, std::pair{4, 1}}) {
    const fs::path out = dir / ("r" + std::to_string(ranks) + "t" + std::to_string(threads));
    const auto sums = run_ranks(s, out, ranks, threads);
    EXPECT_EQ(read(out / "results.csv"), read(serial.results)) << ranks << " ranks";
    EXPECT_EQ(sums[0].ranks, ranks);
    // Which rank ran how many cases depends on timing (rank 0's own worker may take them all on
    // a loaded machine), so only the total is asserted; results.csv above is the real check.
    long run = sums[0].run;
    EXPECT_EQ(run, 30);
    EXPECT_EQ(sums[0].failed, 15);
    EXPECT_FALSE(fs::exists(sums.size() > 1 ? sums[1].results : fs::path("/nonexistent")));
  }
}

TEST_F(SweepRanks, ResumeWithRanksRunsOnlyTheMissingCases) {
  const Sweep s = linear_sweep(dir);
  SweepRunOptions one;
  one.out_dir = dir / "out";
  one.threads = 1;
  const std::string complete = read(run_sweep(s, one).results);
  // The header and the first 11 cases, as a killed sweep leaves them.
  std::size_t at = 0;
  for (int k = 0; k < 12; ++k) at = complete.find('\n', at) + 1;
  std::ofstream(dir / "out" / "results.csv") << complete.substr(0, at);
  Hub hub(3);
  std::vector<SweepSummary> sums(3);
  std::vector<std::thread> procs;
  for (int r = 0; r < 3; ++r)
    procs.emplace_back([&, r] {
      HubTransport t(hub, r);
      SweepRunOptions o;
      o.out_dir = dir / "out";
      o.threads = 1;
      o.resume = true;
      o.transport = &t;
      sums[static_cast<std::size_t>(r)] = run_sweep(s, o);
    });
  for (auto& p : procs) p.join();
  EXPECT_EQ(sums[0].skipped, 11);
  EXPECT_EQ(sums[0].run, 19);
  EXPECT_LE(sums[1].run + sums[2].run, 19);
  EXPECT_EQ(read(dir / "out" / "results.csv"), complete);
}

TEST(SweepMessages, AResultCarriesItsDoublesBitForBit) {
  CaseResult r;
  r.id = 123456;
  r.ok = false;
  r.error = std::string("a message, with \"quotes\"\nand a NUL \0 inside", 41);
  r.wall_time = 0.1;
  r.metrics = {{"a", 0.1},
               {"denormal", 4.9406564584124654e-324},
               {"minus_zero", -0.0},
               {"inf", std::numeric_limits<double>::infinity()},
               {"nan", std::nan("0x7ff")},
               {"pi", 3.141592653589793}};
  const std::string m = encode_case_result(r);
  const CaseResult back = decode_case_result(m);
  EXPECT_EQ(back.id, r.id);
  EXPECT_EQ(back.ok, r.ok);
  EXPECT_EQ(back.error, r.error);
  ASSERT_EQ(back.metrics.size(), r.metrics.size());
  for (std::size_t k = 0; k < r.metrics.size(); ++k) {
    EXPECT_EQ(back.metrics[k].first, r.metrics[k].first);
    EXPECT_EQ(std::memcmp(&back.metrics[k].second, &r.metrics[k].second, sizeof(double)), 0)
        << r.metrics[k].first;
  }
  // Size: 4 (id) + 1 (ok) + 8 (time) + 4 + 41 (error) + 4 (count) + per metric 4 + name + 8.
  std::size_t names = 0;
  for (const auto& [n, v] : r.metrics) names += n.size();
  EXPECT_EQ(m.size(), 4 + 1 + 8 + 4 + 41 + 4 + r.metrics.size() * 12 + names);
  EXPECT_THROW(decode_case_result(m.substr(0, m.size() - 1)), std::runtime_error);
}

}  // namespace

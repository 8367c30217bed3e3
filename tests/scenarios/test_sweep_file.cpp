// The sweep file reader (file:line errors), the case expansion and the sampling: the
// generator against an independent implementation, the normal quantile against AS 241, the
// Latin hypercube's stratification.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <string>

#include "vsim/scenarios/sweep.hpp"

namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using namespace vsim::scenarios;

Sweep parse(const std::string& yaml) {
  return load_sweep_from_string(yaml, "s.yaml", "/base");
}

std::string error_of(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const SweepError& e) {
    return e.what();
  }
  return "no error";
}

const std::string kHead = "scenario: qc.yaml\n";

TEST(SweepRng, SplitMixAndXoshiroMatchAnIndependentImplementation) {
  // Python transcription of Vigna's splitmix64.c / xoshiro256starstar.c; splitmix64(0) =
  // 0xe220a8397b1dcdaf is the published first output.
  SweepRng a(1);
  EXPECT_EQ(a.next(), 0xb3f2af6d0fc710c5ULL);
  EXPECT_EQ(a.next(), 0x853b559647364ceaULL);
  EXPECT_EQ(a.next(), 0x92f89756082a4514ULL);
  SweepRng b(0);
  EXPECT_EQ(b.next(), 0x99ec5f36cb75f2b4ULL);
}

TEST(SweepRng, UniformIsInsideTheOpenIntervalAndBelowIsInRange) {
  SweepRng r(7);
  for (int i = 0; i < 10000; ++i) {
    const double u = r.uniform();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    ASSERT_LT(r.below(7), 7u);
  }
}

TEST(NormalQuantile, MatchesAS241) {
  // Python statistics.NormalDist.inv_cdf (Wichura's AS 241, PPND16).
  EXPECT_NEAR(normal_quantile(0.975), 1.9599639845400536, 1e-14);
  EXPECT_NEAR(normal_quantile(0.995), 2.5758293035489, 1e-14);
  EXPECT_NEAR(normal_quantile(0.9), 1.2815515655446008, 1e-14);
  EXPECT_NEAR(normal_quantile(0.3), -0.5244005127080407, 1e-14);
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404056, 1e-12);
  EXPECT_EQ(normal_quantile(0.5), 0.0);
}

TEST(SweepFile, GridExpandsLastParameterFastestWithControllersOutermost) {
  const auto s = parse(kHead +
                       "parameters:\n"
                       "  ks: {values: [1, 2]}\n"
                       "  cs: {range: {from: 10, to: 30, steps: 3}}\n"
                       "controllers: [none, k.yaml]\n");
  EXPECT_EQ(s.controller_files[0], "");
  EXPECT_EQ(s.controller_files[1], "/base/k.yaml");
  const auto c = expand_cases(s);
  ASSERT_EQ(c.size(), 12u);
  EXPECT_EQ(c[0].values, (std::vector<double>{1, 10}));
  EXPECT_EQ(c[1].values, (std::vector<double>{1, 20}));
  EXPECT_EQ(c[3].values, (std::vector<double>{2, 10}));
  EXPECT_EQ(c[5].values, (std::vector<double>{2, 30}));
  EXPECT_EQ(c[5].controller, 0);
  EXPECT_EQ(c[6].controller, 1);
  EXPECT_EQ(c[11].id, 12);
}

TEST(SweepFile, ZipAndLogRange) {
  const auto s = parse(kHead +
                       "combine: zip\n"
                       "parameters:\n"
                       "  a: {log_range: {from: 10, to: 1000, steps: 3}}\n"
                       "  b: {values: [1, 2, 3]}\n");
  const auto c = expand_cases(s);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_NEAR(c[1].values[0], 100.0, 1e-12);
  EXPECT_EQ(c[2].values[0], 1000.0);
  EXPECT_EQ(c[2].values[1], 3.0);
}

TEST(SweepFile, RandomSamplesAreSeededAndInsideTheirRanges) {
  const std::string y = kHead +
                        "combine: random\nsamples: 50\nseed: 42\n"
                        "parameters:\n"
                        "  a: {random: {distribution: uniform, from: 2, to: 3}}\n"
                        "  b: {random: {distribution: lognormal, mu: 0, sigma: 0.1}}\n"
                        "  c: {values: [5, 6]}\n";
  const auto c1 = expand_cases(parse(y)), c2 = expand_cases(parse(y));
  ASSERT_EQ(c1.size(), 50u);
  std::set<double> cvals;
  for (std::size_t i = 0; i < c1.size(); ++i) {
    EXPECT_EQ(c1[i].values, c2[i].values);
    EXPECT_GE(c1[i].values[0], 2.0);
    EXPECT_LE(c1[i].values[0], 3.0);
    EXPECT_GT(c1[i].values[1], 0.0);
    cvals.insert(c1[i].values[2]);
  }
  EXPECT_EQ(cvals, (std::set<double>{5, 6}));
  // The first sample is the generator's first uniform through the parameter's quantile.
  SweepRng r(42);
  EXPECT_EQ(c1[0].values[0], 2.0 + r.uniform());
  const auto other = expand_cases(
      parse(y.substr(0, y.find("seed")) + "seed: 43\n" + y.substr(y.find("parameters"))));
  EXPECT_NE(other[0].values, c1[0].values);
}

TEST(SweepFile, LatinHypercubePutsOneSampleInEveryStratumOfEveryParameter) {
  const int n = 40;
  const auto s = parse(kHead +
                       "combine: latin_hypercube\nsamples: 40\nseed: 3\n"
                       "parameters:\n"
                       "  a: {range: {from: -1, to: 3}}\n"
                       "  b: {random: {distribution: normal, mean: 5, std: 2}}\n");
  const auto c = expand_cases(s);
  ASSERT_EQ(c.size(), static_cast<std::size_t>(n));
  std::vector<int> sa, sb;
  for (const auto& k : c) {
    sa.push_back(static_cast<int>(std::floor((k.values[0] + 1.0) / 4.0 * n)));
    // The normal CDF, through erfc, independently of the quantile that drew the value.
    const double p = 0.5 * std::erfc(-(k.values[1] - 5.0) / 2.0 / std::sqrt(2.0));
    sb.push_back(static_cast<int>(std::floor(p * n)));
  }
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  auto sorted = [](std::vector<int> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(sorted(sa), all);
  EXPECT_EQ(sorted(sb), all);
  EXPECT_NE(sa, sb);  // independent permutations
}

TEST(SweepFile, ALinearisationCase) {
  const auto s = parse(
      "linearise: {model: m.urdf, inputs: [Fs], outputs: [zs, zu], input_values: {Fs: 10}}\n"
      "parameters: {ks: {values: [1]}}\nmetrics: [dc_gain.zs.Fs]\n");
  EXPECT_EQ(s.kind, Sweep::CaseKind::Linearise);
  EXPECT_EQ(s.linearise.model, "/base/m.urdf");
  EXPECT_EQ(s.linearise.outputs, (std::vector<std::string>{"zs", "zu"}));
  EXPECT_EQ(s.linearise.operating_inputs, (std::vector<std::string>{"Fs=10"}));
  EXPECT_EQ(s.metrics, (std::vector<std::string>{"dc_gain.zs.Fs"}));
}

TEST(SweepFileErrors, NameTheLineTheKeyAndWhatWasExpected) {
  EXPECT_THAT(error_of(kHead + "parameters: {ks: {values: [1]}}\nsamplez: 3\n"),
              AllOf(StartsWith("s.yaml:3: key 'samplez': unknown key"), HasSubstr("combine")));
  EXPECT_THAT(
      error_of(kHead + "parameters:\n  ks: {values: [1, x]}\n"),
      StartsWith("s.yaml:3: key 'parameters.ks.values[1]': expected a number, found \"x\""));
  EXPECT_THAT(error_of(kHead + "parameters:\n  ks: {ranges: {from: 1, to: 2}}\n"),
              AllOf(StartsWith("s.yaml:3: key 'parameters.ks'"), HasSubstr("found keys ranges")));
  EXPECT_THAT(error_of(kHead + "parameters:\n  ks: {range: {from: 1, to: 2}}\n"),
              AllOf(StartsWith("s.yaml:3: key 'parameters.ks'"), HasSubstr("needs steps")));
  EXPECT_THAT(error_of(kHead + "combine: zip\nparameters:\n  a: {values: [1, 2]}\n"
                               "  b: {values: [1]}\n"),
              AllOf(StartsWith("s.yaml:5: key 'parameters.b'"), HasSubstr("same number")));
  EXPECT_THAT(
      error_of(kHead + "parameters:\n  a: {random: {distribution: normal, mean: 1, "
                       "std: 2}}\n"),
      AllOf(StartsWith("s.yaml:3:"), HasSubstr("needs combine: random or latin_hypercube")));
  EXPECT_THAT(error_of(kHead + "combine: random\nsamples: 2\nparameters:\n"
                               "  a: {random: {distribution: gamma}}\n"),
              StartsWith("s.yaml:5: key 'parameters.a.random.distribution': expected uniform, "
                         "normal or lognormal, found \"gamma\""));
  EXPECT_THAT(error_of(kHead + "combine: random\nparameters: {a: {values: [1]}}\n"),
              AllOf(StartsWith("s.yaml:2: key 'combine'"), HasSubstr("needs samples")));
  EXPECT_THAT(error_of(kHead + "combine: latin_hypercube\nsamples: 0\nparameters: {a: {values: "
                               "[1]}}\n"),
              StartsWith("s.yaml:3: key 'samples': expected a whole number"));
  EXPECT_THAT(error_of(kHead + "combine: grid\nseed: 1\nparameters: {a: {values: [1]}}\n"),
              StartsWith("s.yaml:3: key 'seed': seed is for combine: random"));
  EXPECT_THAT(error_of(kHead + "combine: spiral\nparameters: {a: {values: [1]}}\n"),
              StartsWith("s.yaml:2: key 'combine': expected grid, zip, random or latin_hypercube"));
  EXPECT_THAT(error_of("parameters: {a: {values: [1]}}\n"),
              HasSubstr("missing what one case is: scenario: FILE, linearise: {model, ...} or "
                        "ride: {model, road, speed, ...}"));
  EXPECT_THAT(error_of(kHead + "parameters: {a: {values: [1]}}\nride: {model: m}\n"),
              AllOf(StartsWith("s.yaml:3: key 'ride'"), HasSubstr("not more")));
  EXPECT_THAT(error_of("ride: {model: m.urdf, road: 'iso8608:Z', speed: 20}\n"
                       "parameters: {a: {values: [1]}}\n"),
              StartsWith("s.yaml:1: key 'ride.road': expected iso8608:CLASS with CLASS A to H"));
  EXPECT_THAT(error_of("parameters: {a: {values: [1]}}\nride:\n  model: m.urdf\n"
                       "  road: iso8608:C\n"),
              StartsWith("s.yaml:3: key 'ride': missing required key 'speed'"));
  EXPECT_THAT(error_of("ride: {model: m.urdf, road: 'iso8608:C', speed: -3}\n"
                       "parameters: {a: {values: [1]}}\n"),
              StartsWith("s.yaml:1: key 'ride.speed': expected a positive number"));
  EXPECT_THAT(
      error_of(kHead + "parameters: {a: {values: [1]}}\nplots: [{file: a.svg, x: a, y: m}]\n"),
      StartsWith("s.yaml:3: key 'plots[0].file': expected a .png file name"));
  EXPECT_THAT(error_of(kHead + "combine: zip\nparameters: {a: {values: [1]}, b: {values: [2]}}\n"
                               "plots: [{kind: carpet, file: c.png, x: a, lines: b, y: m}]\n"),
              StartsWith("s.yaml:4: key 'plots[0]': a carpet plot needs combine: grid"));
  EXPECT_THAT(error_of(kHead + "parameters: {a: {values: [1]}}\nmetrics: [x, y, x]\n"),
              StartsWith("s.yaml:3: key 'metrics': 'x' is listed twice"));
  EXPECT_THAT(error_of(kHead + "parameters: {a: {values: [1]}}\nkeep_runs: yes please\n"),
              StartsWith("s.yaml:3: key 'keep_runs': expected true or false"));
  EXPECT_THAT(error_of(kHead + "parameters: {a: {values: [1]}}\nparameters: {b: {values: [1]}}\n"),
              StartsWith("s.yaml:3: key 'parameters': given twice (first on line 2)"));
  EXPECT_THAT(error_of(kHead + "parameters: [a, b\n"), StartsWith("s.yaml:3: malformed YAML"));
  // With metrics: listed, a plot's metric is checked before any case runs.
  EXPECT_EQ(error_of(kHead + "parameters: {a: {values: [1]}}\nmetrics: [zs.max, zu.rms]\n"
                             "plots: [{file: p.png, x: a, y: zs.mxa}]\n"),
            "s.yaml:4: key 'plots[0].y': expected a metric of this sweep's metrics: (zs.max, "
            "zu.rms), found \"zs.mxa\"");
  EXPECT_EQ(error_of(kHead + "parameters: {a: {values: [1]}}\nmetrics: [zs.max, zu.rms]\n"
                             "plots: [{kind: tradeoff, file: p.png, x: zu.rm, y: zs.max}]\n"),
            "s.yaml:4: key 'plots[0].x': expected a metric of this sweep's metrics: (zs.max, "
            "zu.rms), found \"zu.rm\"");
  EXPECT_THAT(error_of("linearise: {modle: m.urdf}\nparameters: {a: {values: [1]}}\n"),
              StartsWith("s.yaml:1: key 'linearise.modle': unknown key"));
}

TEST(SweepFileErrors, TooManyCasesAreRefusedBeforeTheyAreExpanded) {
  // 10^12 cases: expanding them took minutes and all the memory before the limit.
  const std::string grid = kHead +
                           "parameters:\n  a: {range: {from: 1, to: 2, steps: 1000000}}\n"
                           "  b: {range: {from: 1, to: 2, steps: 1000000}}\n";
  EXPECT_EQ(error_of(grid),
            "s.yaml:3: key 'parameters': the grid of a (1000000) x b (1000000) makes 1e+12 "
            "cases; at most 10000000 are allowed (split the study into several sweeps)");
  EXPECT_EQ(error_of(kHead + "combine: random\nsamples: 6000000\ncontrollers: [none, none]\n"
                             "parameters: {a: {values: [1, 2]}}\n"),
            "s.yaml:3: key 'samples': the 6000000 samples x 2 controllers makes 1.2e+07 cases; "
            "at most 10000000 are allowed (split the study into several sweeps)");
  // At the limit it is accepted.
  EXPECT_EQ(error_of(kHead + "parameters:\n  a: {range: {from: 1, to: 2, steps: 1000}}\n"
                             "  b: {range: {from: 1, to: 2, steps: 10000}}\n"),
            "no error");
}

TEST(SweepFile, DryRunListingHasOneLinePerCase) {
  const auto s = parse(kHead + "parameters:\n  ks: {values: [1, 2.5]}\n");
  EXPECT_EQ(describe_cases(s, expand_cases(s)),
            "case              ks\n"
            "   1               1\n"
            "   2             2.5\n");
}

}  // namespace

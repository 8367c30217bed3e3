// The registry of controllers compiled into vsim: the built-in "skyhook" (C++ twin of the
// skyhook plug-in), errors, and a controller file using it in the loop.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "vsim/controllers/builtin_controllers.hpp"
#include "vsim/controllers/controller_file.hpp"
#include "vsim/controllers/plugin.hpp"

namespace vsim::controllers {
namespace {

using ::testing::AllOf;
using ::testing::Contains;
using ::testing::HasSubstr;

TEST(Registry, BuiltInSkyhookIsRegistered) {
  auto& r = ControllerRegistry::instance();
  EXPECT_THAT(r.names(), Contains("skyhook"));
  auto c = r.create("skyhook", {{"c_sky", 3000}, {"k", 12000}, {"tau", 0.01}});
  EXPECT_EQ(c->num_states(), 1);
  EXPECT_FALSE(c->direct_feedthrough());
  // The same numbers as the C plug-in at a few points.
  auto p = load_plugin(std::filesystem::path(VSIM_EXAMPLE_PLUGIN_DIR) / "skyhook.so",
                       {{"c_sky", 3000}, {"k", 12000}, {"tau", 0.01}}, 0.0, "test");
  for (double x : {-0.2, 0.0, 0.7})
    for (double y : {-1.0, 0.3}) {
      double a = 0, b = 0, ua = 0, ub = 0;
      c->derivatives(0.0, &x, &y, &a);
      p->derivatives(0.0, &x, &y, &b);
      c->outputs(0.0, &x, &y, &ua);
      p->outputs(0.0, &x, &y, &ub);
      EXPECT_DOUBLE_EQ(a, b);
      EXPECT_DOUBLE_EQ(ua, ub);
    }
  auto d = r.create("skyhook", {{"c_sky", 3000}, {"k", 12000}});
  EXPECT_EQ(d->num_states(), 0);
  EXPECT_TRUE(d->direct_feedthrough());
}

TEST(Registry, Errors) {
  auto& r = ControllerRegistry::instance();
  try {
    r.create("skyhok", {});
    FAIL();
  } catch (const ControllerError& e) {
    EXPECT_THAT(std::string(e.what()),
                AllOf(HasSubstr("no registered controller 'skyhok'"), HasSubstr("skyhook")));
  }
  EXPECT_THROW(
      r.add("skyhook",
            [](const ControllerParameters& p) { return std::make_unique<SkyhookController>(p); }),
      ControllerError);
  try {
    r.create("skyhook", {{"k", 1}});
    FAIL();
  } catch (const ControllerError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("parameter 'c_sky' is required"));
  }
  try {
    r.create("skyhook", {{"k", 1}, {"c_sky", 1}, {"gain", 2}});
    FAIL();
  } catch (const ControllerError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("unknown parameter 'gain'"));
  }
}

TEST(Registry, ControllerFileBlock) {
  const ControllerSpec s = load_controller_from_string(
      "vsim_controller: 1\nname: r\ninputs: [zs_dot]\noutputs: [u]\n"
      "controller: {registered: {name: skyhook, parameters: {c_sky: 3000, k: 12000, tau: 0.01}}}\n",
      "r.yaml", ".");
  EXPECT_EQ(s.controller->num_states(), 1);
  ASSERT_NE(s.controller->linear(), nullptr);
  EXPECT_DOUBLE_EQ(s.controller->linear()->C(0, 0), -0.25);
}

}  // namespace
}  // namespace vsim::controllers

// The hot path allocates nothing: the residual, the Newton matrix and the output rows of a run
// in its steady state, on every kind of shipped model (tree, loops, rolling constraints, Magic
// Formula tyres, controllers in the loop). Counted by replacing the global allocation functions
// of this test program: operator new (std::vector, std::string, ...) and malloc, calloc,
// realloc (Eigen's dynamic matrices), forwarding to glibc's own.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>

#include "vsim/controllers/controller.hpp"
#include "vsim/controllers/controller_file.hpp"
#include "vsim/core/outputs.hpp"
#include "vsim/core/simulator.hpp"
#include "vsim/vehicles/vehicle.hpp"

// Under AddressSanitizer or ThreadSanitizer (make test-sanitize, make test-tsan) the
// sanitizer's allocator must own malloc and operator new: replacing them here would mix the two
// allocators in one program (glibc's free on the sanitizer's blocks aborts). There the count is
// not taken and the tests are skipped.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define VSIM_UNDER_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define VSIM_UNDER_SANITIZER 1
#endif
#endif

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);
}

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
[[maybe_unused]] void count() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
}
}  // namespace

#ifndef VSIM_UNDER_SANITIZER
extern "C" {
void* malloc(std::size_t n) {
  count();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
  count();
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
  count();
  return __libc_realloc(p, n);
}
void free(void* p) {
  __libc_free(p);
}
}

void* operator new(std::size_t n) {
  count();
  void* p = __libc_malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void operator delete(void* p) noexcept {
  __libc_free(p);
}
void operator delete[](void* p) noexcept {
  __libc_free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  __libc_free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  __libc_free(p);
}
#endif  // VSIM_UNDER_SANITIZER

namespace vsim {
namespace {

namespace fs = std::filesystem;

struct Counted {
  long residual = 0, jacobian = 0, outputs = 0, steps = 0;
};

class Window {
 public:
  Window() {
    g_allocations = 0;
    g_counting = true;
  }
  long stop() {
    g_counting = false;
    return g_allocations.load();
  }
  ~Window() { g_counting = false; }
};

// Runs `model` (with `controller`, may be empty) to t = 0.5 s under constant inputs, then counts
// the allocations of 20 residuals, 5 Newton matrices, 20 output rows and 0.2 s of integration
// without breakpoints.
Counted count_hot_path(const std::string& model_file, const std::string& controller_file,
                       const std::map<std::string, double>& inputs = {}) {
  const auto v = vehicles::load_vehicle(std::string(VSIM_SOURCE_DIR) + "/" + model_file);
  const core::Model& m = *v.model;
  std::unique_ptr<controllers::LoopController> loop;
  if (!controller_file.empty()) {
    auto spec = controllers::load_controller(
        std::string(VSIM_SOURCE_DIR) + "/" + controller_file,
        [&](const std::string& name) {
          const auto* p = v.find_parameter(name);
          return p ? std::optional<double>(p->value) : std::nullopt;
        },
        controllers::nominal_linearisation(m));
    loop = std::make_unique<controllers::LoopController>(m, spec);
  }
  core::InputSchedule schedule(m.inputs.size());
  for (const auto& [name, value] : inputs)
    schedule.set(static_cast<std::size_t>(m.find_input(name)),
                 core::PiecewiseLinear({{0.0, value}}));
  core::Simulator sim(m, schedule, core::SolverOptions{}, loop.get());
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(m.ny());
  sim.initialize(0.0, y0);
  sim.advance_to(0.5);
  std::vector<int> all(m.outputs.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = static_cast<int>(k);
  core::OutputEvaluator ev(m, all);
  std::vector<double> values(all.size());
  const int n = sim.dae().size();
  Eigen::VectorXd res(n), J(static_cast<Eigen::Index>(n) * n);
  const Eigen::VectorXd y = sim.y(), yp = sim.yp(), u = sim.inputs();
  Counted c;
  sim.dae().residual(y.data(), yp.data(), u, res.data());  // warm: first use sizes buffers
  sim.dae().jacobian(y.data(), yp.data(), u, 10.0, J.data());
  sim.sample_plant_inputs();
  {
    Window w;
    for (int i = 0; i < 20; ++i) sim.dae().residual(y.data(), yp.data(), u, res.data());
    c.residual = w.stop();
  }
  {
    Window w;
    for (int i = 0; i < 5; ++i) sim.dae().jacobian(y.data(), yp.data(), u, 10.0, J.data());
    c.jacobian = w.stop();
  }
  {
    Window w;
    for (int i = 0; i < 20; ++i) {
      sim.sample_plant_inputs();
      ev.evaluate(sim.dae().data(), sim.y().data(), sim.yp().data(), values.data());
    }
    c.outputs = w.stop();
  }
  {
    Window w;
    for (int k = 1; k <= 20; ++k) sim.advance_to(0.5 + 0.01 * k);
    c.steps = w.stop();
  }
  return c;
}

void expect_none(const Counted& c) {
  EXPECT_EQ(c.residual, 0) << "allocations in 20 residuals";
  EXPECT_EQ(c.jacobian, 0) << "allocations in 5 Newton matrices";
  EXPECT_EQ(c.outputs, 0) << "allocations in 20 output rows";
  EXPECT_EQ(c.steps, 0) << "allocations in 0.2 s of integration";
}

class HotPathAllocations : public ::testing::Test {
 protected:
  void SetUp() override {
#ifdef VSIM_UNDER_SANITIZER
    GTEST_SKIP() << "the sanitizer's allocator owns malloc: allocations are not counted";
#endif
  }
};

TEST_F(HotPathAllocations, FullCar) {
  expect_none(count_hot_path("vehicles/models/full_car.urdf", "", {{"Fs", -1000.0}}));
}

TEST_F(HotPathAllocations, FullCarWithController) {
  expect_none(count_hot_path("vehicles/models/full_car.urdf", "controllers/thesis/full_car.yaml",
                             {{"Fs", -1000.0}}));
}

TEST_F(HotPathAllocations, DoubleWishboneFullCar) {
  expect_none(count_hot_path("vehicles/models/double_wishbone_full.urdf", "", {{"zr1", 0.01}}));
}

TEST_F(HotPathAllocations, DoubleWishboneFullCarWithController) {
  expect_none(count_hot_path("vehicles/models/double_wishbone_full.urdf",
                             "controllers/thesis/double_wishbone_full.yaml", {{"zr1", 0.01}}));
}

TEST_F(HotPathAllocations, NonlinearFullCarMagicFormula) {
  expect_none(count_hot_path("vehicles/models/full_car_nonlinear.urdf",
                             "controllers/thesis/full_car.yaml",
                             {{"drive1", 500.0}, {"drive2", 500.0}}));
}

TEST_F(HotPathAllocations, TrailingArmRollingConstraints) {
  expect_none(count_hot_path("vehicles/models/trailing_arm.urdf", "", {{"T1", 50.0}}));
}

TEST_F(HotPathAllocations, TrailingArmMagicFormula) {
  expect_none(count_hot_path("vehicles/models/trailing_arm_mf.urdf", "", {{"drive1", 100.0}}));
}

}  // namespace
}  // namespace vsim

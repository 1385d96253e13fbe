// docs/design.md, OSQP-shaped solvers: Setup allocates, Solve (here: Step) allocates nothing. Oracle: a
// counting replacement of the global operator new, armed only around the steps.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "control/position_controller.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace heavesim {
namespace {

TEST(Allocation, StepAllocatesNothing) {
  for (ControllerKind k : {ControllerKind::kPi, ControllerKind::kAdrc, ControllerKind::kMptp,
                           ControllerKind::kPsoMptp}) {
    for (int nc : {1, 4}) {
      ControllerParams p;
      p.kind = k;
      p.mptp.control_horizon = nc;
      auto c = MakeController(p);
      std::vector<double> preview(21);
      double theta = 0.0;
      long allocations = 0;
      for (int step = 0; step < 300; ++step) {
        for (int i = 0; i < 21; ++i) preview[i] = 2.0 * std::sin(3.0 * (step + i) * 0.01);
        PositionControlInput in;
        in.motor_angle_rad = theta;
        in.reference_rad = preview.data();
        in.reference_count = 21;
        g_allocations = 0;
        g_counting = true;
        const PositionControlOutput out = c->Step(in);
        g_counting = false;
        allocations += g_allocations;
        theta += 0.01 * out.speed_command_rad_s;
      }
      EXPECT_EQ(allocations, 0) << ControllerKindName(k) << " nc " << nc;
    }
  }
}

}  // namespace
}  // namespace heavesim

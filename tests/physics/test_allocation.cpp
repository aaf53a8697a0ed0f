// physics::step() allocates nothing (docs/architecture.md, conventions; docs/engine.md, "Shape"):
// make_state sizes every array once. This file replaces the global operator new and delete for
// the whole test_physics program; they count allocations only while an AllocationCount is alive
// (one at a time, single-threaded), and otherwise just call malloc and free. Under AddressSanitizer
// the replacement still wins (the program's definitions come before the runtime's), and its
// malloc and free are ASan's, so leaks and overflows are still found.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "helpers.h"
#include "physics/environment.h"

namespace {

bool g_counting = false;
long g_allocations = 0;

void* counted_malloc(std::size_t size, std::size_t alignment) {
  if (g_counting) ++g_allocations;
  if (size == 0) size = 1;
  // aligned_alloc wants a size that is a multiple of the alignment.
  void* p = alignment <= alignof(std::max_align_t)
                ? std::malloc(size)
                : std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

}  // namespace

// Where GCC inlines these into a caller (at -O1, the sanitizer build) it sees operator new's
// pointer reach free() and calls it mismatched; here new is malloc and delete is free.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) { return counted_malloc(size, 0); }
void* operator new[](std::size_t size) { return counted_malloc(size, 0); }
void* operator new(std::size_t size, std::align_val_t a) { return counted_malloc(size, static_cast<std::size_t>(a)); }
void* operator new[](std::size_t size, std::align_val_t a) { return counted_malloc(size, static_cast<std::size_t>(a)); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace evovox::test {
namespace {

// Counts the allocations made while it is alive.
class AllocationCount {
 public:
  AllocationCount() { g_allocations = 0, g_counting = true; }
  ~AllocationCount() { g_counting = false; }
  long allocations() const { return g_allocations; }
};

// The task's kind of scene, in water: an actuated robot (a 4x3x2 block with a phase wave) and a
// 2x2x2 box (another group, so another body) one cell in front of it, on the seabed, with contacts.
physics::SceneDef robot_and_box_in_water() {
  physics::SceneDef scene;
  physics::apply_environment(physics::environment_preset("water"), scene.settings);
  scene.settings.collisions = true;
  physics::Material muscle = material(1e6, 1000);
  muscle.cte = 0.01;
  muscle.mu_static = 1.0;
  muscle.mu_kinetic = 0.5;
  scene.materials = {muscle};
  scene.lattice = {7, 3, 2};
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 7; ++x) {
        if (x == 4 || (x > 4 && y == 2)) continue;  // a gap, then the box
        physics::VoxelDef v;
        v.cell = {x, y, z};
        v.group = x < 4 ? 0 : 1;
        v.amplitude = x < 4 ? 10.0 : 0.0;
        v.phase = 1.5 * x;
        v.velocity = {x < 4 ? 0.5 : 0.0, 0, 0};  // the robot moves beyond the margin: grid rebuilds
        scene.voxels.push_back(v);
      }
  return scene;
}

TEST(Allocation, TheReplacementCounts) {
  AllocationCount count;
  void* p = ::operator new(64);  // a call, not a new-expression: never elided
  ::operator delete(p);
  EXPECT_EQ(count.allocations(), 1);
}

TEST(Allocation, StepAllocatesNothing) {
  const physics::Model m = physics::compile_model(robot_and_box_in_water());
  ASSERT_EQ(m.n_bodies, 2);
  ASSERT_TRUE(m.settings.fluid.enabled);
  physics::State st = physics::make_state(m);
  long allocations = 0, steps = 0, pairs = 0;
  {
    AllocationCount count;
    for (; steps < 600 && physics::step(m, st); ++steps) pairs += st.n_pairs;
    allocations = count.allocations();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(steps, 600) << physics::to_string(st.divergence);
  EXPECT_GT(st.contact_rebuilds, 1);  // the first search, then at least one after moving
  EXPECT_GT(pairs, 0);
}

}  // namespace
}  // namespace evovox::test

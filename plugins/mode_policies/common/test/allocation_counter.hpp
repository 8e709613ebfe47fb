// Test helper: counts the calls of the global operator new in a test executable, to check that a
// mode policy's `assess` does not allocate in steady state (mode_policy.hpp). Link
// allocation_counter.cpp into the test (it replaces the global operator new and delete):
//
//   const long before = mode_policies::testing::allocations();
//   policy.assess(input, decision);
//   EXPECT_EQ(mode_policies::testing::allocations(), before);
//
// Pointer comparisons of buffers are no substitute: a freed block is often handed out again.
#pragma once

namespace hanav::mode_policies::testing {

long allocations();

}  // namespace hanav::mode_policies::testing

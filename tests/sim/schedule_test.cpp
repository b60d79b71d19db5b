// sim::steps_for: whole steps of a phase; a count beyond 2^53 (or a NaN) is refused, never rounded to 0 or negative.
#include "lib/sim/schedule.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace sim = grainproof::sim;

TEST(Schedule, StepsForRoundsToWholeSteps) {
  EXPECT_EQ(sim::steps_for(1.0, 0.25), 4);
  EXPECT_EQ(sim::steps_for(1.0, 0.3), 3);  // 3.33 -> 3
  EXPECT_EQ(sim::steps_for(0.0, 1e-6), 0);
  EXPECT_EQ(sim::interval_steps(1e-9, 1e-6), 1);                           // a positive interval is at least one step
  EXPECT_EQ(sim::steps_for(9007199254740992.0, 1.0), 9007199254740992LL);  // 2^53 itself is allowed
}

TEST(Schedule, StepsForRefusesOverflow) {
  // run.duration = 1e30 with dt = 1e-6: llround would give LLONG_MIN (main ran 0 steps and exited 0)
  EXPECT_THROW(sim::steps_for(1e30, 1e-6), std::invalid_argument);
  EXPECT_THROW(sim::steps_for(9007199254740994.0, 1.0), std::invalid_argument);  // 2^53 + 2
  EXPECT_THROW(sim::interval_steps(1e30, 1e-6), std::invalid_argument);
  EXPECT_THROW(sim::steps_for(1.0, 0.0), std::invalid_argument);  // inf steps
}

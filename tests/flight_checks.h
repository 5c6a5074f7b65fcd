#pragma once

// Two runs of one flight that must agree to the last bit: how every path of the simulation is
// held to the one arithmetic (a stream against a table, a refilled lane against the flight
// alone).

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "quadtune/plant/simulator.h"

namespace quadtune::testing {

// `a` and `b` have the same outcome, failing step and metrics, bit for bit.
inline void expect_same_run_bits(const SimulationResult<double>& a,
                                 const SimulationResult<double>& b, const std::string& what) {
  ASSERT_EQ(a.rmse.size(), b.rmse.size()) << what;
  for (std::size_t i = 0; i < a.rmse.size(); ++i)
    EXPECT_EQ(std::memcmp(&a.rmse[i], &b.rmse[i], sizeof(double)), 0) << what << " " << i;
  EXPECT_EQ(a.diverged, b.diverged) << what;
  EXPECT_EQ(a.failure_time, b.failure_time) << what;
  EXPECT_EQ(a.steps, b.steps) << what;
  EXPECT_EQ(a.planned_steps, b.planned_steps) << what;
  EXPECT_EQ(std::memcmp(&a.effort, &b.effort, sizeof(double)), 0) << what;
  EXPECT_EQ(a.saturation, b.saturation) << what;
}

}  // namespace quadtune::testing

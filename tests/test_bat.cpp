// bat: the velocity update attracts toward the best (the sign that many implementations invert).

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "quadtune/optimizers/bat.h"

namespace quadtune {
namespace {

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (std::size_t j = 0; j < a.size(); ++j) sum += (a[j] - b[j]) * (a[j] - b[j]);
  return std::sqrt(sum);
}

TEST(Bat, OneUpdateFromRestMovesTowardTheBest) {
  const std::vector<double> best = {1.0, -2.0, 0.5, 3.0};
  std::vector<double> x = {-1.0, 2.0, 0.5, 2.0};
  for (const double frequency : {0.1, 0.5, 1.0, 1.5}) {
    std::vector<double> velocity(4, 0.0);
    bat_update_velocity(velocity, x, best, frequency);
    for (std::size_t j = 0; j < 4; ++j) {
      const double toward = best[j] - x[j];
      if (toward == 0.0) {
        EXPECT_EQ(velocity[j], 0.0);
      } else {
        EXPECT_EQ(std::signbit(velocity[j]), std::signbit(toward)) << j;
        EXPECT_DOUBLE_EQ(velocity[j], toward * frequency) << j;
      }
    }
    std::vector<double> moved = x;
    for (std::size_t j = 0; j < 4; ++j) moved[j] += velocity[j];
    EXPECT_LT(distance(moved, best), distance(x, best)) << frequency;
  }
}

TEST(Bat, UpdateAddsToTheCurrentVelocity) {
  const std::vector<double> best = {0.0};
  const std::vector<double> x = {2.0};
  std::vector<double> velocity = {1.0};
  bat_update_velocity(velocity, x, best, 0.5);
  EXPECT_DOUBLE_EQ(velocity[0], 0.0);  // 1 + (0 - 2) 0.5
}

}  // namespace
}  // namespace quadtune

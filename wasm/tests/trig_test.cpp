// The portable trigonometry (wasm/trig/deterministic_trig.h) that the core and LiquidFun call
// instead of the C library's: close to the exact values over the angles bodies reach.
#include <cmath>

#include <gtest/gtest.h>

#include "deterministic_trig.h"

TEST(Trig, SineAndCosineWithinTwoMillionthsOverAHundredTurns) {
  double worstSin = 0, worstCos = 0;
  for (int i = -200000; i <= 200000; ++i) {
    const float x = float(i) * 0.00314159f;  // -628 .. 628 rad
    worstSin = std::fmax(worstSin, std::fabs(double(phago_sinf(x)) - std::sin(double(x))));
    worstCos = std::fmax(worstCos, std::fabs(double(phago_cosf(x)) - std::cos(double(x))));
  }
  EXPECT_LT(worstSin, 2e-6);
  EXPECT_LT(worstCos, 2e-6);
}

TEST(Trig, SineAndCosineExactWhereTheyMustBe) {
  EXPECT_EQ(phago_sinf(0.0f), 0.0f);
  EXPECT_EQ(phago_cosf(0.0f), 1.0f);
  EXPECT_TRUE(std::signbit(phago_sinf(-0.0f)));
  EXPECT_TRUE(std::isnan(phago_sinf(INFINITY)));
  EXPECT_TRUE(std::isnan(phago_cosf(NAN)));
}

TEST(Trig, Atan2WithinATenThousandthOfARadianAllRound) {
  double worst = 0;
  for (int i = 0; i < 3600; ++i) {
    const double a = (i - 1800) * M_PI / 1800;
    for (float r : {0.001f, 1.0f, 1000.0f}) {
      const float y = float(r * std::sin(a)), x = float(r * std::cos(a));
      double d = std::fabs(double(phago_atan2f(y, x)) - std::atan2(double(y), double(x)));
      worst = std::fmax(worst, std::fmin(d, 2 * M_PI - d));
    }
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_EQ(phago_atan2f(0.0f, 0.0f), 0.0f);
}

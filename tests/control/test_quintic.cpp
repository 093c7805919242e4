#include "footfall/control/quintic.hpp"

#include <gtest/gtest.h>

namespace footfall::control {
namespace {

TEST(Quintic, MeetsAllSixBoundaryConditions) {
  const Kinematic1d a{0.3, -1.2, 4.0}, b{1.1, 0.5, -2.0};
  const Quintic q(2.0, 0.7, a, b);
  const Kinematic1d s = q.Eval(2.0 + 1e-12), e = q.Eval(2.7 - 1e-12);
  EXPECT_NEAR(s.p, a.p, 1e-9);
  EXPECT_NEAR(s.v, a.v, 1e-9);
  EXPECT_NEAR(s.a, a.a, 1e-9);
  EXPECT_NEAR(e.p, b.p, 1e-9);
  EXPECT_NEAR(e.v, b.v, 1e-8);
  EXPECT_NEAR(e.a, b.a, 1e-7);
}

TEST(Quintic, DerivativesAreConsistent) {
  const Quintic q(0.0, 1.0, {0.0, 0.2, 0.0}, {1.0, 0.0, 0.0});
  const double h = 1e-6;
  for (double t = 0.1; t < 0.95; t += 0.1) {
    EXPECT_NEAR((q.Eval(t + h).p - q.Eval(t - h).p) / (2 * h), q.Eval(t).v, 1e-6);
    EXPECT_NEAR((q.Eval(t + h).v - q.Eval(t - h).v) / (2 * h), q.Eval(t).a, 1e-5);
  }
}

TEST(Quintic, HoldsEndStatesOutsideItsInterval) {
  const Quintic q(1.0, 0.5, {0.0}, {2.0});
  EXPECT_DOUBLE_EQ(q.Eval(0.0).p, 0.0);
  EXPECT_DOUBLE_EQ(q.Eval(5.0).p, 2.0);
  EXPECT_DOUBLE_EQ(q.Eval(5.0).v, 0.0);
}

}  // namespace
}  // namespace footfall::control

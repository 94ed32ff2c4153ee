// Eqs. (15)-(16): the least-squares fifth-degree polynomial.
#include <gtest/gtest.h>

#include <random>

#include "algorithms/pipeline/polynomial_fit.hpp"

namespace bathbench {
namespace {

const std::vector<double> kM = {0.15, -0.2, 1.5, 0.8, -3.0, 2.5};  // m0 .. m5

double truth(double x) {
  double v = 0, xk = 1;
  for (double m : kM) v += m * xk, xk *= x;
  return v;
}

TEST(Polynomial, RecoversTheCoefficientsOfAFifthDegreeSlice) {
  std::vector<double> x, z;
  for (int i = 0; i <= 80; ++i) x.push_back(-0.18 + 0.36 * i / 80.0), z.push_back(truth(x.back()));
  const Polynomial p = fit_polynomial(x, z, 5);
  ASSERT_EQ(p.m.size(), 6u);
  for (int k = 0; k <= 5; ++k) EXPECT_NEAR(p.m[k], kM[k], 1e-6) << "m" << k;
  EXPECT_LT(p.rms_residual, 1e-12);
  EXPECT_NEAR(p(0.1), truth(0.1), 1e-12);
  const double h = 1e-6;
  EXPECT_NEAR(p.derivative(0.05), (truth(0.05 + h) - truth(0.05 - h)) / (2 * h), 1e-6);
}

TEST(Polynomial, NoisySamplesFitWithinTheNoise) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.001);  // 1 mm
  std::vector<double> x, z;
  for (int i = 0; i < 400; ++i)
    x.push_back(-0.18 + 0.36 * i / 399.0), z.push_back(truth(x.back()) + noise(rng));
  const Polynomial p = fit_polynomial(x, z, 5);
  for (double s = -0.17; s <= 0.17; s += 0.01) EXPECT_NEAR(p(s), truth(s), 0.0006);
  EXPECT_NEAR(p.rms_residual, 0.001, 0.0002);
}

TEST(Polynomial, TooFewSamplesThrow) {
  EXPECT_THROW(fit_polynomial({0, 1, 2}, {0, 1, 2}, 5), std::invalid_argument);
  EXPECT_THROW(fit_polynomial({0, 1}, {0}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace bathbench

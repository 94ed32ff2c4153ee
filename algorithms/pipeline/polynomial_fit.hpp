#pragma once
// Eqs. (15)-(16): the least-squares polynomial z = f(s) = m5 s^5 + ... + m0 through the points
// a cutting plane collected. The fit runs on s scaled to [-1, 1] (conditioning); m holds the
// coefficients of the raw variable, as Eq. (15) writes them.
#include <vector>

namespace bathbench {

struct Polynomial {
  std::vector<double> m;             ///< m[k] multiplies s^k (raw variable) — Eq. (15)
  double centre = 0.0, scale = 1.0;  ///< the fit's normalisation: t = (s - centre) / scale
  std::vector<double> a;             ///< coefficients in t, used for evaluation
  double rms_residual = 0.0;         ///< sqrt(R^2 / n), Eq. (16) [unit of the values]

  double operator()(double s) const;
  double derivative(double s) const;  ///< df/ds
};

/// Throws std::invalid_argument with fewer than degree + 1 samples or sizes that differ.
Polynomial fit_polynomial(const std::vector<double>& s, const std::vector<double>& values,
                          int degree = 5);

}  // namespace bathbench

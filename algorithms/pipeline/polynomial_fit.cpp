#include "algorithms/pipeline/polynomial_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bathbench {

double Polynomial::operator()(double s) const {
  const double t = (s - centre) / scale;
  double v = 0.0;
  for (std::size_t k = a.size(); k-- > 0;) v = v * t + a[k];
  return v;
}

double Polynomial::derivative(double s) const {
  const double t = (s - centre) / scale;
  double v = 0.0;
  for (std::size_t k = a.size(); k-- > 1;) v = v * t + k * a[k];
  return v / scale;
}

Polynomial fit_polynomial(const std::vector<double>& s, const std::vector<double>& values,
                          int degree) {
  if (degree < 0) throw std::invalid_argument("fit_polynomial: degree must be >= 0");
  if (s.size() != values.size())
    throw std::invalid_argument("fit_polynomial: samples and values differ in size");
  const int n = static_cast<int>(s.size());
  if (n < degree + 1)
    throw std::invalid_argument("fit_polynomial: " + std::to_string(n) + " samples for degree " +
                                std::to_string(degree));
  Polynomial p;
  const auto [lo, hi] = std::minmax_element(s.begin(), s.end());
  p.centre = 0.5 * (*lo + *hi);
  p.scale = std::max(1e-12, 0.5 * (*hi - *lo));
  Eigen::MatrixXd A(n, degree + 1);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    const double t = (s[i] - p.centre) / p.scale;
    double tk = 1.0;
    for (int k = 0; k <= degree; ++k, tk *= t) A(i, k) = tk;
    b(i) = values[i];
  }
  // Eq. (16): minimise sum (y_i - f(x_i))^2.
  const Eigen::VectorXd coef = A.colPivHouseholderQr().solve(b);
  p.a.assign(coef.data(), coef.data() + coef.size());
  p.rms_residual = std::sqrt((A * coef - b).squaredNorm() / n);

  // Raw-variable coefficients: sum_k a_k ((s - c)/h)^k expanded binomially.
  p.m.assign(degree + 1, 0.0);
  for (int k = 0; k <= degree; ++k) {
    const double ak = p.a[k] / std::pow(p.scale, k);
    double binom = 1.0;  // C(k, j)
    for (int j = 0; j <= k; ++j) {
      p.m[j] += ak * binom * std::pow(-p.centre, k - j);
      binom = binom * (k - j) / (j + 1);
    }
  }
  return p;
}

}  // namespace bathbench

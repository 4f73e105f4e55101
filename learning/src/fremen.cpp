#include "tmprl/learning/fremen.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace tmprl::learning {
namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr double kDay = 86400.0, kWeek = 7 * kDay;
// The ridge on the components' coefficients, per sample: it keeps a period that the samples do
// not resolve (all taken at the same phase of it) from taking a huge, cancelling amplitude.
constexpr double kRidge = 1e-3;

// The phase of t in a period, computed on t modulo the period so that unix times lose nothing.
double angle(double t, double period) {
  return kTwoPi * std::fmod(t, period) / period;
}
}  // namespace

std::vector<StateSample> answerSamples(double t, double wait, bool opened, double answered_within) {
  if (opened && wait <= answered_within) return {{t, 1.0}};
  return {{t, 0.0}, {t + wait, opened ? 1.0 : 0.0}};
}

std::vector<double> FremenModel::defaultPeriods() {
  std::vector<double> p{kWeek};
  for (int k = 2; k <= 6; ++k) p.push_back(kWeek / k);
  for (int k = 1; k <= 12; ++k) p.push_back(kDay / k);
  return p;
}

FremenModel::FremenModel(int order, std::vector<double> periods)
    : order_(order), periods_(std::move(periods)) {
  if (order_ < 0 || order_ > static_cast<int>(periods_.size()))
    throw std::invalid_argument("a FreMEn model's order is between 0 and its number of periods");
  const std::size_t k = periods_.size(), dim = 1 + 2 * k;
  sc_.assign(k, 0.0);
  ss_.assign(k, 0.0);
  c_.assign(k, 0.0);
  s_.assign(k, 0.0);
  gram_.assign(dim * dim, 0.0);
  rhs_.assign(dim, 0.0);
}

void FremenModel::add(double t, double state) {
  const std::size_t k = periods_.size(), dim = 1 + 2 * k;
  std::vector<double> phi(dim);
  phi[0] = 1.0;
  for (std::size_t i = 0; i < k; ++i) {
    const double w = angle(t, periods_[i]);
    const double c = std::cos(w), s = std::sin(w);
    sc_[i] += state * c;
    ss_[i] += state * s;
    c_[i] += c;
    s_[i] += s;
    phi[1 + 2 * i] = c;
    phi[2 + 2 * i] = s;
  }
  for (std::size_t r = 0; r < dim; ++r) {
    rhs_[r] += state * phi[r];
    for (std::size_t col = r; col < dim; ++col) gram_[r * dim + col] += phi[r] * phi[col];
  }
  sum_ += state;
  ++n_;
  fitted_ = false;
}

double FremenModel::mean() const {
  return n_ > 0 ? sum_ / n_ : 0.5;
}

void FremenModel::fit() const {
  if (fitted_) return;
  fitted_ = true;
  components_.clear();
  a_.clear();
  b_.clear();
  mu_ = mean();
  if (n_ == 0) return;
  // The spectrum: |γ(ω)| with the mean's leakage taken out.
  const std::size_t k = periods_.size(), dim = 1 + 2 * k;
  std::vector<double> strength(k);
  for (std::size_t i = 0; i < k; ++i) {
    const double re = (sc_[i] - mu_ * c_[i]) / n_, im = (ss_[i] - mu_ * s_[i]) / n_;
    strength[i] = std::hypot(re, im);
  }
  std::vector<std::size_t> order(k);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return strength[x] > strength[y]; });
  order.resize(static_cast<std::size_t>(order_));
  // Least squares over the samples for μ and the chosen components.
  std::vector<std::size_t> cols{0};
  for (std::size_t i : order) {
    cols.push_back(1 + 2 * i);
    cols.push_back(2 + 2 * i);
  }
  const auto m = static_cast<Eigen::Index>(cols.size());
  Eigen::MatrixXd g(m, m);
  Eigen::VectorXd r(m);
  for (Eigen::Index x = 0; x < m; ++x) {
    r(x) = rhs_[cols[x]];
    for (Eigen::Index y = 0; y < m; ++y) {
      const std::size_t lo = std::min(cols[x], cols[y]), hi = std::max(cols[x], cols[y]);
      g(x, y) = gram_[lo * dim + hi];
    }
    if (x > 0) g(x, x) += kRidge * n_;
  }
  const Eigen::VectorXd sol = g.ldlt().solve(r);
  mu_ = sol(0);
  for (std::size_t j = 0; j < order.size(); ++j) {
    const double a = sol(static_cast<Eigen::Index>(1 + 2 * j)), b = sol(static_cast<Eigen::Index>(2 + 2 * j));
    a_.push_back(a);
    b_.push_back(b);
    components_.push_back({periods_[order[j]], std::hypot(a, b), std::atan2(b, a), strength[order[j]]});
  }
}

const std::vector<FremenComponent>& FremenModel::components() const {
  fit();
  return components_;
}

double FremenModel::predict(double t) const {
  fit();
  double p = mu_;
  for (std::size_t j = 0; j < components_.size(); ++j) {
    const double w = angle(t, components_[j].period);
    p += a_[j] * std::cos(w) + b_[j] * std::sin(w);
  }
  return std::clamp(p, 0.0, 1.0);
}

}  // namespace tmprl::learning

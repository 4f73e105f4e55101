#pragma once
// FreMEn, frequency map enhancement (Krajník et al., "Spectral analysis for long-term robotic
// mapping", ICRA 2014; Krajník et al., "FreMEn: Frequency map enhancement for long-term mobile
// robot autonomy in changing environments", IEEE T-RO 2017): the probability of a binary state,
// here "someone answers this door", as its mean plus its strongest periodic components,
//
//   p(t) = μ + Σ_{k ∈ strongest n} (a_k cos ω_k t + b_k sin ω_k t),   clamped to [0, 1],
//
// among candidate periods 2π/ω (a week, its halves and thirds, ..., a day, 12 h, 8 h, ...).
// Fitted online from samples (t_i, s_i) as they come, with running sums only:
//
//   - μ is the mean of s;
//   - the strength of a period is |γ(ω)|, γ(ω) = (1/N) Σ (s_i − μ) e^{−jω t_i}, FreMEn's spectrum
//     (with μ's own leakage taken out, Σ s e^{−jωt} − μ Σ e^{−jωt}, for samples at uneven times);
//   - the n strongest periods' a_k, b_k and μ are then fitted by least squares over the samples
//     (our reading for a robot's samples, which fall in working hours only and so are far from
//     the even sampling under which the spectrum's coefficients would be the fit).
//
// docs/deployment.md ("A learner that knows time repeats") has the equations and the limits.
//
//   FremenModel m(/*order=*/2);
//   m.add(unix_time, answered ? 1.0 : 0.0);
//   double p = m.predict(later);

#include <vector>

namespace tmprl::learning {

/// A sample of a binary state: (unix time, state).
struct StateSample {
  double t = 0.0;
  double state = 0.0;
};

/// What one open_door shows of whether someone answers the door: asked at t and opened within
/// `answered_within` seconds, someone answered at t. Otherwise nobody did at t, and at t + wait
/// either someone did (the door opened then) or still nobody (the robot gave up).
std::vector<StateSample> answerSamples(double t, double wait, bool opened, double answered_within);

struct FremenComponent {
  double period = 0.0;     ///< seconds
  double amplitude = 0.0;  ///< of the fitted cosine, sqrt(a² + b²)
  double phase = 0.0;      ///< rad: the component is amplitude · cos(ωt − phase)
  double strength = 0.0;   ///< |γ(ω)| in the spectrum, which chose it
};

class FremenModel {
 public:
  /// One week, a week / k for k = 2..6, a day, and a day / k for k = 2..12 (down to 2 h).
  static std::vector<double> defaultPeriods();

  explicit FremenModel(int order = 2, std::vector<double> periods = defaultPeriods());

  /// A sample: the state (0 or 1, or any value in between) at unix time t.
  void add(double t, double state);
  /// p(t) in [0, 1]; 0.5 before any sample.
  double predict(double t) const;
  /// μ, the mean of the samples (0.5 before any).
  double mean() const;
  int samples() const { return n_; }
  int order() const { return order_; }
  /// The n strongest periods with their fitted amplitudes, strongest first.
  const std::vector<FremenComponent>& components() const;

 private:
  void fit() const;
  int order_;
  std::vector<double> periods_;
  int n_ = 0;
  double sum_ = 0.0;
  // Per period: Σ s cos, Σ s sin, Σ cos, Σ sin (the spectrum).
  std::vector<double> sc_, ss_, c_, s_;
  // The least-squares normal equations over the whole basis [1, cos ω_1 t, sin ω_1 t, ...].
  std::vector<double> gram_, rhs_;
  mutable bool fitted_ = false;
  mutable double mu_ = 0.5;
  mutable std::vector<FremenComponent> components_;
  mutable std::vector<double> a_, b_;  // of the chosen components
};

}  // namespace tmprl::learning

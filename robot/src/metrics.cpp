#include "robot/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace robot {

std::array<std::pair<std::string_view, double>, metric_count> named_metrics(const Metrics& m) {
  return {{{"IAE_p", m.IAE_p},
           {"ISE_p", m.ISE_p},
           {"RMS_p", m.RMS_p},
           {"MAX_p", m.MAX_p},
           {"RMS_p_lap2", m.RMS_p_lap2},
           {"MAX_p_lap2", m.MAX_p_lap2},
           {"IAE_phi", m.IAE_phi},
           {"ISE_phi", m.ISE_phi},
           {"RMS_phi", m.RMS_phi},
           {"MAX_phi", m.MAX_phi},
           {"RMS_phi_lap2", m.RMS_phi_lap2},
           {"MAX_phi_lap2", m.MAX_phi_lap2},
           {"IAE_ex", m.IAE_ex},
           {"IAE_ey", m.IAE_ey},
           {"Ts_p", m.Ts_p},
           {"Ts_phi", m.Ts_phi},
           {"TV_v", m.TV_v},
           {"TV_w", m.TV_w},
           {"E_u", m.E_u},
           {"E_fb", m.E_fb}}};
}

namespace {

// trap(f) = Ts(Σ_{k=a}^{b} f_k − (f_a + f_b)/2)
template <class F>
double trap(const std::vector<StepRecord>& r, std::size_t a, std::size_t b, double ts, F f) {
  if (b <= a) return 0.0;
  double s = 0.0;
  for (std::size_t k = a; k <= b; ++k) s += f(r[k]);
  return ts * (s - 0.5 * (f(r[a]) + f(r[b])));
}

template <class F>
double maximum(const std::vector<StepRecord>& r, std::size_t a, std::size_t b, F f) {
  double m = 0.0;
  for (std::size_t k = a; k <= b; ++k) m = std::max(m, f(r[k]));
  return m;
}

// t_{j+1} for the last j with f_j > threshold; 0 if none; +∞ if j = N
template <class F>
double settling_time(const std::vector<StepRecord>& r, double threshold, F f) {
  const std::size_t n = r.size() - 1;
  for (std::size_t k = n + 1; k-- > 0;) {
    if (f(r[k]) > threshold) return k == n ? std::numeric_limits<double>::infinity() : r[k + 1].t;
  }
  return 0.0;
}

}  // namespace

Metrics compute_metrics(const SimulationLog& log, const MetricsConfig& c) {
  const auto& r = log.records;
  const double ts = log.step;
  const std::size_t n = log.steps();
  const std::size_t k0 = std::min(n, static_cast<std::size_t>(std::llround(c.steady_from / ts)));
  const double horizon = static_cast<double>(n) * ts;
  const double window = static_cast<double>(n - k0) * ts;

  auto ep = [](const StepRecord& s) { return std::hypot(s.e.x, s.e.y); };
  auto ep2 = [](const StepRecord& s) { return s.e.x * s.e.x + s.e.y * s.e.y; };
  auto eh = [](const StepRecord& s) { return std::abs(s.e.phi); };
  auto eh2 = [](const StepRecord& s) { return s.e.phi * s.e.phi; };

  // IAE, ISE, RMS and MAX over the run, RMS and MAX over the window, of an error f (f2 = f²)
  auto error_metrics = [&](auto f, auto f2, double& iae, double& ise, double& rms, double& max, double& rms2,
                           double& max2) {
    iae = trap(r, 0, n, ts, f);
    ise = trap(r, 0, n, ts, f2);
    rms = std::sqrt(ise / horizon);
    max = maximum(r, 0, n, f);
    rms2 = window > 0.0 ? std::sqrt(trap(r, k0, n, ts, f2) / window) : 0.0;
    max2 = maximum(r, k0, n, f);
  };
  Metrics m{};
  error_metrics(ep, ep2, m.IAE_p, m.ISE_p, m.RMS_p, m.MAX_p, m.RMS_p_lap2, m.MAX_p_lap2);
  error_metrics(eh, eh2, m.IAE_phi, m.ISE_phi, m.RMS_phi, m.MAX_phi, m.RMS_phi_lap2, m.MAX_phi_lap2);
  m.IAE_ex = trap(r, 0, n, ts, [](const StepRecord& s) { return std::abs(s.e.x); });
  m.IAE_ey = trap(r, 0, n, ts, [](const StepRecord& s) { return std::abs(s.e.y); });
  m.Ts_p = settling_time(r, c.settle_position, ep);
  m.Ts_phi = settling_time(r, c.settle_heading, eh);

  m.TV_v = m.TV_w = m.E_u = m.E_fb = 0.0;
  for (std::size_t k = 0; k < n; ++k) {  // the N applied commands k = 0..N−1
    if (k >= 1) {
      m.TV_v += std::abs(r[k].v - r[k - 1].v);
      m.TV_w += std::abs(r[k].w - r[k - 1].w);
    }
    m.E_u += r[k].v * r[k].v + r[k].w * r[k].w;
    const double fv = r[k].v - r[k].v_ff, fw = r[k].w - r[k].w_ff;
    m.E_fb += fv * fv + fw * fw;
  }
  m.E_u *= ts;
  m.E_fb *= ts;
  return m;
}

Metrics diverged_metrics() noexcept {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  return {nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan};
}

bool is_diverged(const Metrics& m) noexcept {
  return std::isnan(m.IAE_p);
}

Metrics run_metrics(const SimulationLog& log, const MetricsConfig& c) {
  return log.status() == SimulationStatus::diverged ? diverged_metrics() : compute_metrics(log, c);
}

}  // namespace robot

#include "robot/simulation_log.hpp"

#include <cmath>
#include <cstdio>

namespace robot {

const char* describe(Divergence::Reason r) noexcept {
  switch (r) {
    case Divergence::Reason::non_finite_state: return "non-finite state";
    case Divergence::Reason::non_finite_command: return "non-finite command";
    case Divergence::Reason::position_error: return "position error beyond the bound";
  }
  return "diverged";
}

namespace {

constexpr std::string_view base_columns[] = {"t",     "x",   "y",    "phi",  "x_r", "y_r",
                                             "phi_r", "v_r", "w_r",  "e_x",  "e_y", "e_phi",
                                             "v",     "w",   "v_ff", "w_ff", "d_v", "d_w"};
constexpr std::string_view factor_columns[] = {"F_kp_x", "F_ki_x",   "F_kd_x",   "F_kp_y",  "F_ki_y",
                                               "F_kd_y", "F_kp_phi", "F_ki_phi", "F_kd_phi"};

void put(std::ostream& os, double v) {
  char buf[32];
  if (std::isnan(v)) {
    os << "nan";
    return;
  }
  const int n = std::snprintf(buf, sizeof buf, "%.17g", v);  // round-trip exact, locale-free digits
  os.write(buf, n);
}

}  // namespace

std::vector<std::string_view> csv_columns(bool with_factors) {
  std::vector<std::string_view> cols(std::begin(base_columns), std::end(base_columns));
  if (with_factors) cols.insert(cols.end(), std::begin(factor_columns), std::end(factor_columns));
  return cols;
}

void write_csv(std::ostream& os, const SimulationLog& log, bool with_factors) {
  const auto cols = csv_columns(with_factors);
  for (std::size_t i = 0; i < cols.size(); ++i) os << (i ? "," : "") << cols[i];
  os << '\n';
  for (const StepRecord& r : log.records) {
    const double values[] = {r.t,   r.q[0], r.q[1],  r.q[2], r.ref.x, r.ref.y, r.ref.phi, r.ref.v, r.ref.w,
                             r.e.x, r.e.y,  r.e.phi, r.v,    r.w,     r.v_ff,  r.w_ff,    r.d[0],  r.d[1]};
    bool first = true;
    for (double v : values) {
      if (!first) os << ',';
      first = false;
      put(os, v);
    }
    if (with_factors)
      for (const GainFactors& f : r.factors)
        for (double v : {f.kp, f.ki, f.kd}) {
          os << ',';
          put(os, v);
        }
    os << '\n';
  }
}

}  // namespace robot

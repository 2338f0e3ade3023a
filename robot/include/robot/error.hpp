#pragma once
/// \file error.hpp
/// The one error type of robot::robot and robot::tuning: a configuration or setup error (a bad
/// scenario, ensemble or tuning file, a rule file that does not load or has the wrong shape, an
/// ensemble or a tuning request that does not fit its scenario, a file that cannot be read or
/// written). It derives from fuzzy::Error, so it carries a position when there is one and prints
/// like the engine's errors, and a caller that catches fuzzy::Error catches both:
///
///     paper.ini:41:6: error: [pid x] gp: expected a number, found 'six'
///
/// A run that diverges is not an error: it is the status of its result (robot::SimulationStatus).
#include <fuzzy/error.hpp>

namespace robot {

class ConfigError : public fuzzy::Error {
 public:
  using fuzzy::Error::Error;
  /// An error of the engine library (a rule file that does not load), with its message and position.
  explicit ConfigError(const fuzzy::Error& e) : fuzzy::Error(e) {}
};

/// f(), with a fuzzy::Error it throws (an engine file that does not load) rethrown as ConfigError.
template <class F>
decltype(auto) as_config_error(F&& f) {
  try {
    return f();
  } catch (const ConfigError&) {
    throw;
  } catch (const fuzzy::Error& e) {
    throw ConfigError(e);
  }
}

}  // namespace robot

#pragma once
// Private to the readers: a triangle or trapezoid whose vertices are one value.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <span>

#include "fuzzy/membership.hpp"

namespace fuzzy::detail {

/// A triangle (`count` 3) or trapezoid (`count` 4) with all its `count` vertices at one finite
/// value v is a point: MATLAB's trimf [v v v] and trapmf [v v v v], jFuzzyLogic's TRIAN v v v and
/// TRAPE v v v v give 1 at v and 0 elsewhere, the engine's Rectangle{v, v}. Otherwise nullopt.
inline std::optional<Membership> point_term(std::span<const double> vertices, std::size_t count) {
  if (vertices.size() != count || vertices.empty() || !std::isfinite(vertices.front())) return std::nullopt;
  const double v = vertices.front();
  if (!std::all_of(vertices.begin(), vertices.end(), [v](double x) { return x == v; })) return std::nullopt;
  return Rectangle{v, v};
}

}  // namespace fuzzy::detail

#pragma once
/// \file number.hpp
/// Numbers as the library writes them in files and messages for machines.
#include <string>

namespace fuzzy {

/// Shortest text that reads back to the same double (std::to_chars): "0.6666666666666666", "1e-07",
/// "inf", "-inf"; every NaN as "nan".
std::string format_number(double v);

}  // namespace fuzzy

#pragma once
/// \file number.hpp
/// Numbers as the library writes them in files and messages for machines.
#include <string>
#include <string_view>

namespace fuzzy {

/// Shortest text that reads back to the same double (std::to_chars): "0.6666666666666666", "1e-07",
/// "inf", "-inf"; every NaN as "nan".
std::string format_number(double v);

/// What read_number gave.
enum class NumberText { ok, invalid, out_of_range };

/// A number as the library's readers take it: a decimal ("-0.5", ".5", "1e-3", "+2") or nan, inf,
/// infinity (any case, optional sign). out_of_range for a decimal beyond a double (1e400) or below
/// its smallest magnitude (1e-400); `out` is set only when ok.
NumberText read_number(std::string_view s, double& out) noexcept;

/// Why `text`, a decimal read_number found out_of_range, is: "its magnitude is above 1.8e308" or
/// "its magnitude is below 4.9e-324 and it is not 0".
std::string out_of_range_reason(std::string_view text);

/// The one message of every reader for such a number: "'1e400' is out of range for a double (its
/// magnitude is above 1.8e308)".
std::string out_of_range_message(std::string_view text);

}  // namespace fuzzy

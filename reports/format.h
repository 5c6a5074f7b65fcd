#pragma once

// How numbers read in the report's tables and sentences.

#include <string>
#include <vector>

namespace quadtune::reports {

// A J value to four significant digits; at or above the divergence penalty it says "diverged",
// and a J that no record held finite says so.
std::string format_j(double j);
// A plain number to `digits` significant digits.
std::string format_number(double value, int digits = 4);
// A duration with a unit that suits it (ns, us, ms, s).
std::string format_seconds(double seconds);
// "4.1x" (two significant digits).
std::string format_ratio(double ratio);
// A p-value: "0.0123", or "< 1e-4".
std::string format_p(double p);
// A point as "[a, b, c]", each coordinate to ten significant digits.
std::string format_point(const std::vector<double>& x);
// A tolerance 10^-k as "1e-k" (other values as format_number's).
std::string format_tolerance(double tau);
// "60%".
std::string format_percent(double fraction);
// A name usable in a file name: letters, digits and '-' only.
std::string slug(const std::string& text);

}  // namespace quadtune::reports

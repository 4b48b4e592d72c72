#pragma once
// Number lists in BeATS-family texts: "1,2,3" (time steps), "1:2, 3:4" (vehicle types within a
// step), numbers in any strtod form (e-notation, "NaN"), blanks around items ignored.
#include <string>
#include <vector>

namespace lwrl {

// Trims blanks; true when all of `s` is one number.
bool parse_number(const std::string& s, double& v);
// Splits on `sep`, dropping a last empty item (a trailing separator); "" gives no items.
std::vector<std::string> split_text(const std::string& s, char sep);
// "a:b, c:d" -> {{a, b}, {c, d}}; false (with the offending item in `bad`) on a non-number.
bool parse_series(const std::string& s, std::vector<std::vector<double>>& out, std::string& bad);

}  // namespace lwrl

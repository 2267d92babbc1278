#pragma once
// String helpers shared by the parsers.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace osteon {

std::string trim(std::string_view s);

// The parts with `separator` between them.
std::string join(const std::vector<std::string>& parts, std::string_view separator);
std::string toLower(std::string_view s);
std::string toUpper(std::string_view s);
std::vector<std::string> split(std::string_view s, char separator);
bool endsWith(std::string_view s, std::string_view suffix);
// The numbers in s separated by `separator` (blanks around each are allowed); nullopt
// if any is not a number.
std::optional<std::vector<double>> parseNumbers(std::string_view s, char separator);
// A number as a person would write it: shortest form, no trailing zeros ("0.2", "1e-06").
std::string formatNumber(double value);
// "1,240": thousands separated, for counts people read.
std::string withThousands(long long n);
// A count held in a double (a file's claimed size): withThousands while it fits
// an integer, else in exponent form ("8.04e+19"), never an overflowing cast.
std::string countText(double n);
// Everything from the first dot of the file name, lower case: "a/knee.seg.nrrd" → ".seg.nrrd".
std::string compoundExtension(const std::filesystem::path& path);

}  // namespace osteon

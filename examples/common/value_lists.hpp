#pragma once
// Lists and ranges of numbers given on an example's command line (`--pressures 1,10,100`,
// `--pressure-range 1:1e4:9`, `--gaps 7:16:10`), read strictly: every part a finite number > 0,
// and a refusal that names the option, the value and what is valid.
#include <cmath>
#include <cstddef>
#include <exception>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace asperity::examples {

/// Bad input: throws std::invalid_argument naming the option, the value and the valid range.
[[noreturn]] inline void refuse(const std::string& option, const std::string& value,
                                const std::string& valid) {
    throw std::invalid_argument(option + " '" + value + "' refused; valid: " + valid);
}

/// `text` cut at every `separator` (a trailing separator gives a last empty part).
[[nodiscard]] inline std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::stringstream in(text);
    for (std::string part; std::getline(in, part, separator);)
        parts.push_back(part);
    if (!text.empty() && text.back() == separator)
        parts.emplace_back();
    return parts;
}

/// The whole of `text` as a finite number > 0, else refused as `valid` (e.g. "a finite gap > 0
/// [Å]").
[[nodiscard]] inline double positive_number(const std::string& option, const std::string& text,
                                            const std::string& valid) {
    double v = 0.0;
    std::size_t used = 0;
    try {
        v = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(v) || v <= 0.0)
        refuse(option, text, valid);
    return v;
}

/// How the N values of a LO:HI:N range are spaced.
enum class Spacing { linear, logarithmic };

/// "LO:HI:N" with LO < HI and 2 <= N <= 10000 as N values from LO to HI (both included);
/// `lo_name`/`hi_name` name the parts in messages (PMIN, PMAX), `valid` the unit of a value.
[[nodiscard]] inline std::vector<double>
number_range(const std::string& option, const std::string& text, const std::string& lo_name,
             const std::string& hi_name, Spacing spacing, const std::string& valid) {
    const auto parts = split(text, ':');
    if (parts.size() != 3)
        refuse(option, text, lo_name + ":" + hi_name + ":N");
    const double lo = positive_number(option + " " + lo_name, parts[0], valid);
    const double hi = positive_number(option + " " + hi_name, parts[1], valid);
    if (!(hi > lo))
        refuse(option + " " + hi_name, parts[1], "above " + lo_name + " = " + parts[0]);
    std::size_t used = 0;
    long n = 0;
    try {
        n = std::stol(parts[2], &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != parts[2].size() || n < 2 || n > 10000)
        refuse(option + " N", parts[2], "a whole number in [2, 10000]");
    std::vector<double> values;
    for (long i = 0; i < n; ++i) {
        const double f = static_cast<double>(i) / static_cast<double>(n - 1);
        values.push_back(i == n - 1                        ? hi
                         : spacing == Spacing::logarithmic ? lo * std::pow(hi / lo, f)
                                                           : lo + (hi - lo) * f);
    }
    return values;
}

/// "V1,V2,..." as numbers, each a finite number > 0 (refused as `valid`).
[[nodiscard]] inline std::vector<double>
number_list(const std::string& option, const std::string& text, const std::string& valid) {
    std::vector<double> values;
    for (const std::string& part : split(text, ','))
        values.push_back(positive_number(option, part, valid));
    return values;
}

} // namespace asperity::examples

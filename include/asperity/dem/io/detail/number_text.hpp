#pragma once
// Numbers as text for the DEM writers: the shortest decimal that reads back exactly.
#include <charconv>
#include <string>

namespace asperity::dem::io::detail {

/// Shortest decimal text that reads back to exactly `value` (std::to_chars round-trip).
inline void append_number(std::string& text, double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    text.append(buffer, result.ptr);
}
inline void append_number(std::string& text, long long value) {
    char buffer[24];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    text.append(buffer, result.ptr);
}

} // namespace asperity::dem::io::detail

#pragma once
// Shared by the DEM file readers (lammps_data_reader.hpp, stl_reader.hpp): the checks on an
// input path before it is opened, so that a missing file, a directory or an unreadable file
// gives a message that says so instead of a stream error or an empty parse; numbers and sizes
// as messages print them.
#include "asperity/core/error.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

namespace asperity::dem::io::detail {

/// Throws FileError "asperity: cannot open <kind> '<path>': <reason>" when `path` does not
/// exist or is a directory. Returns the size in bytes of a regular file, and no size for
/// anything else that can be read (a pipe, a device), which the caller then cannot bound.
[[nodiscard]] inline std::optional<std::uintmax_t>
input_file_size(const std::filesystem::path& path, std::string_view kind) {
    namespace fs = std::filesystem;
    const auto fail = [&](const std::string& why) {
        throw FileError("asperity: cannot open " + std::string(kind) + " '" + path.string() +
                        "': " + why);
    };
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (status.type() == fs::file_type::not_found)
        fail("no such file");
    if (error)
        fail(error.message());
    if (status.type() == fs::file_type::directory)
        fail("it is a directory, not a file");
    if (status.type() != fs::file_type::regular)
        return std::nullopt;
    const std::uintmax_t size = fs::file_size(path, error);
    if (error)
        fail(error.message());
    return size;
}

/// `value` with up to 9 significant digits (%.9g), for messages.
[[nodiscard]] inline std::string number_text(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", value);
    return text;
}

/// `bytes` in GB with three significant digits, for "too large" messages.
[[nodiscard]] inline std::string gigabytes(double bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g GB", bytes / 1e9);
    return text;
}

} // namespace asperity::dem::io::detail

#pragma once
// A whole file as bytes, and back: for tests that damage or inspect what a writer produced.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace asperity::testing {

inline std::vector<char> read_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_bytes(const std::filesystem::path& path, const std::vector<char>& bytes) {
    std::ofstream(path, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

} // namespace asperity::testing

#pragma once
// The container of a checkpoint: a versioned binary file of named sections with a checksum.
//   "ASPRTYCK" | u32 format version | u32 byte-order mark 0x01020304 | u64 payload bytes |
//   payload = sections { u32 tag | u64 length | bytes } | u64 FNV-1a-64 of everything before
// Numbers are stored in the machine's own byte order (the mark refuses a foreign one): a
// checkpoint restarts a run on the same kind of machine. The writer goes through a temporary
// and a rename; the reader refuses a missing, truncated, corrupted, foreign or newer file with
// a FileError naming the problem, before anything is restored.
#include "asperity/core/atomic_file.hpp"
#include "asperity/core/error.hpp"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace asperity::dem::io {

inline constexpr std::uint32_t checkpoint_format_version = 2;

/// FNV-1a, 64-bit (Fowler-Noll-Vo; offset basis 14695981039346656037, prime 1099511628211).
[[nodiscard]] inline std::uint64_t fnv1a64(std::span<const char> bytes,
                                           std::uint64_t hash = 14695981039346656037ULL) noexcept {
    for (const char c : bytes) {
        hash ^= static_cast<unsigned char>(c);
        hash *= 1099511628211ULL;
    }
    return hash;
}

/// A section tag from four characters, e.g. section_tag("POSN").
[[nodiscard]] constexpr std::uint32_t section_tag(std::string_view four) noexcept {
    return static_cast<std::uint32_t>(four[0]) | static_cast<std::uint32_t>(four[1]) << 8 |
           static_cast<std::uint32_t>(four[2]) << 16 | static_cast<std::uint32_t>(four[3]) << 24;
}

class CheckpointWriter {
public:
    /// A section holding the bytes of trivially copyable values.
    template <class T>
    requires std::is_trivially_copyable_v<T>
    void put(std::uint32_t tag, std::span<const T> values) {
        append_raw(tag);
        append_raw(static_cast<std::uint64_t>(values.size_bytes()));
        const auto* p = reinterpret_cast<const char*>(values.data());
        payload_.insert(payload_.end(), p, p + values.size_bytes());
    }
    template <class T>
    requires std::is_trivially_copyable_v<T>
    void put_value(std::uint32_t tag, const T& value) { put(tag, std::span<const T>(&value, 1)); }

    /// Writes the file (temporary + rename).
    void write(const std::filesystem::path& path) const {
        std::vector<char> bytes(magic, magic + 8);
        append_to(bytes, checkpoint_format_version);
        append_to(bytes, byte_order_mark);
        append_to(bytes, static_cast<std::uint64_t>(payload_.size()));
        bytes.insert(bytes.end(), payload_.begin(), payload_.end());
        append_to(bytes, fnv1a64(bytes));
        AtomicFile file(path, true);
        file.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        file.commit();
    }

    static constexpr char magic[8] = {'A', 'S', 'P', 'R', 'T', 'Y', 'C', 'K'};
    static constexpr std::uint32_t byte_order_mark = 0x01020304;

private:
    template <class T>
    static void append_to(std::vector<char>& out, const T& v) {
        const auto* p = reinterpret_cast<const char*>(&v);
        out.insert(out.end(), p, p + sizeof(T));
    }
    template <class T>
    void append_raw(const T& v) {
        append_to(payload_, v);
    }
    std::vector<char> payload_;
};

class CheckpointReader {
public:
    /// Reads and verifies the whole file; throws FileError when it cannot be trusted.
    explicit CheckpointReader(const std::filesystem::path& path) : path_(path) {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            fail("cannot open the file");
        bytes_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        constexpr std::size_t header = 8 + 4 + 4 + 8;
        if (bytes_.size() < header + 8)
            fail("truncated (" + std::to_string(bytes_.size()) + " bytes, shorter than a header)");
        if (std::memcmp(bytes_.data(), CheckpointWriter::magic, 8) != 0)
            fail("not an asperity checkpoint (bad magic)");
        const auto version = raw<std::uint32_t>(8);
        if (version != checkpoint_format_version)
            fail("format version " + std::to_string(version) + ", this build reads version " +
                 std::to_string(checkpoint_format_version));
        if (raw<std::uint32_t>(12) != CheckpointWriter::byte_order_mark)
            fail("written on a machine of another byte order");
        const auto payload = raw<std::uint64_t>(16);
        if (bytes_.size() != header + payload + 8)
            fail("truncated or padded: header promises " + std::to_string(header + payload + 8) +
                 " bytes, file has " + std::to_string(bytes_.size()));
        const std::uint64_t stored = raw<std::uint64_t>(header + payload);
        const std::uint64_t actual =
            fnv1a64(std::span<const char>(bytes_.data(), header + payload));
        if (stored != actual)
            fail("checksum mismatch (the file is corrupted)");
        for (std::size_t at = header; at < header + payload;) {
            if (at + 12 > header + payload)
                fail("malformed section table");
            const auto tag = raw<std::uint32_t>(at);
            const auto length = raw<std::uint64_t>(at + 4);
            if (at + 12 + length > header + payload)
                fail("malformed section table");
            sections_[tag] = {at + 12, length};
            at += 12 + length;
        }
    }

    [[nodiscard]] bool has(std::uint32_t tag) const { return sections_.count(tag) != 0; }

    /// The values of a section; its length must be a whole number of T (count, if given).
    template <class T>
    requires std::is_trivially_copyable_v<T>
    [[nodiscard]] std::vector<T> get(std::uint32_t tag, std::size_t count = npos) const {
        const auto it = sections_.find(tag);
        if (it == sections_.end())
            fail("missing section '" + tag_name(tag) + "'");
        const auto [offset, length] = it->second;
        if (length % sizeof(T) != 0 || (count != npos && length != count * sizeof(T)))
            fail("section '" + tag_name(tag) + "' has " + std::to_string(length) +
                 " bytes, not the expected size");
        std::vector<T> values(length / sizeof(T));
        std::memcpy(values.data(), bytes_.data() + offset, length);
        return values;
    }
    template <class T>
    [[nodiscard]] T get_value(std::uint32_t tag) const {
        return get<T>(tag, 1).front();
    }

    [[noreturn]] void fail(const std::string& problem) const {
        throw FileError("asperity: checkpoint '" + path_.string() + "': " + problem);
    }

    static constexpr std::size_t npos = static_cast<std::size_t>(-1);

private:
    template <class T>
    T raw(std::size_t at) const {
        T v;
        std::memcpy(&v, bytes_.data() + at, sizeof(T));
        return v;
    }
    static std::string tag_name(std::uint32_t tag) {
        std::string s(4, ' ');
        for (int k = 0; k < 4; ++k)
            s[k] = static_cast<char>((tag >> (8 * k)) & 0xFF);
        return s;
    }
    std::filesystem::path path_;
    std::vector<char> bytes_;
    std::map<std::uint32_t, std::pair<std::size_t, std::size_t>> sections_;
};

} // namespace asperity::dem::io

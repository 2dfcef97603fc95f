#pragma once
// A versioned binary file of named sections with checksums, the container of every asperity
// checkpoint (DEM: dem/io/checkpoint_file.hpp, MC: mc/io/checkpoint.hpp):
//   magic (8 chars) | u32 format version | u32 byte-order mark 0x01020304 | u64 payload bytes |
//   payload = sections { u32 tag | u64 length | bytes [| u64 FNV-1a-64 of the bytes] } |
//   u64 FNV-1a-64 of everything before
// The per-section checksum is a property of the format (SectionFormat::section_checksums); with
// it, a damaged file is refused naming the damaged section. Checksums are over the raw bytes.
// Numbers are stored in the machine's own byte order (the mark refuses a foreign one): a
// checkpoint restarts a run on the same kind of machine. The writer goes through AtomicFile
// (a temporary and a rename); the reader refuses a missing, truncated, corrupted, foreign or newer
// file with a FileError naming the problem, before anything is restored, and bounds every length
// by the file size.
#include "asperity/core/atomic_file.hpp"
#include "asperity/core/error.hpp"

#include <array>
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
#include <utility>
#include <vector>

namespace asperity {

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

/// What identifies one kind of section file: its magic, its version, and whether every section
/// carries its own checksum.
struct SectionFormat {
    std::array<char, 8> magic;
    std::uint32_t version;
    bool section_checksums = false;
};

class SectionWriter {
public:
    explicit SectionWriter(const SectionFormat& format) : format_(format) {}

    /// A section holding the bytes of trivially copyable values.
    template <class T>
    requires std::is_trivially_copyable_v<T>
    void put(std::uint32_t tag, std::span<const T> values) {
        append_to(payload_, tag);
        append_to(payload_, static_cast<std::uint64_t>(values.size_bytes()));
        const auto* p = reinterpret_cast<const char*>(values.data());
        payload_.insert(payload_.end(), p, p + values.size_bytes());
        if (format_.section_checksums)
            append_to(payload_, fnv1a64(std::span<const char>(p, values.size_bytes())));
    }
    template <class T>
    requires std::is_trivially_copyable_v<T>
    void put_value(std::uint32_t tag, const T& value) { put(tag, std::span<const T>(&value, 1)); }
    /// A section holding text (no terminator).
    void put_text(std::uint32_t tag, std::string_view text) {
        put(tag, std::span<const char>(text.data(), text.size()));
    }

    /// The whole file as bytes.
    [[nodiscard]] std::vector<char> bytes() const {
        std::vector<char> out(format_.magic.begin(), format_.magic.end());
        append_to(out, format_.version);
        append_to(out, byte_order_mark);
        append_to(out, static_cast<std::uint64_t>(payload_.size()));
        out.insert(out.end(), payload_.begin(), payload_.end());
        append_to(out, fnv1a64(out));
        return out;
    }

    /// Writes the file (temporary + rename).
    void write(const std::filesystem::path& path) const {
        const std::vector<char> content = bytes();
        AtomicFile file(path, true);
        file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
        file.commit();
    }

    static constexpr std::uint32_t byte_order_mark = 0x01020304;

private:
    template <class T>
    static void append_to(std::vector<char>& out, const T& v) {
        const auto* p = reinterpret_cast<const char*>(&v);
        out.insert(out.end(), p, p + sizeof(T));
    }
    SectionFormat format_;
    std::vector<char> payload_;
};

class SectionReader {
public:
    /// Reads and verifies the whole file; throws FileError when it cannot be trusted.
    SectionReader(const std::filesystem::path& path, const SectionFormat& format) : path_(path) {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            fail("cannot open the file");
        bytes_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        constexpr std::size_t header = 8 + 4 + 4 + 8;
        if (bytes_.size() < header + 8)
            fail("truncated (" + std::to_string(bytes_.size()) + " bytes, shorter than a header)");
        if (std::memcmp(bytes_.data(), format.magic.data(), 8) != 0)
            fail(std::memcmp(bytes_.data(), format.magic.data(), 6) == 0
                     ? "a checkpoint of another kind ('" + std::string(bytes_.data(), 8) +
                           "', this reader reads '" + std::string(format.magic.data(), 8) + "')"
                     : std::string("not an asperity checkpoint (bad magic)"));
        const auto version = raw<std::uint32_t>(8);
        if (version != format.version)
            fail("format version " + std::to_string(version) + ", this build reads version " +
                 std::to_string(format.version));
        if (raw<std::uint32_t>(12) != SectionWriter::byte_order_mark)
            fail("written on a machine of another byte order");
        const auto payload = raw<std::uint64_t>(16);
        if (payload > bytes_.size() || bytes_.size() - payload != header + 8)
            fail("truncated or padded: header promises " +
                 (payload > bytes_.size() ? "more" : std::to_string(header + payload + 8)) +
                 " bytes, file has " + std::to_string(bytes_.size()));
        const std::size_t end = header + payload;
        const std::size_t trailer = format.section_checksums ? 8 : 0;
        bool table_ok = true;
        for (std::size_t at = header; at < end;) {
            // Every length is bounded by what is left of the payload (no overflow).
            if (end - at < 12) {
                table_ok = false;
                break;
            }
            const auto tag = raw<std::uint32_t>(at);
            const auto length = raw<std::uint64_t>(at + 4);
            if (length > end - at - 12 || end - at - 12 - length < trailer) {
                table_ok = false;
                break;
            }
            sections_[tag] = {at + 12, length};
            if (format.section_checksums &&
                raw<std::uint64_t>(at + 12 + length) !=
                    fnv1a64(std::span<const char>(bytes_.data() + at + 12, length)))
                fail("checksum mismatch in section '" + tag_name(tag) +
                     "' (the file is corrupted)");
            at += 12 + length + trailer;
        }
        if (raw<std::uint64_t>(end) != fnv1a64(std::span<const char>(bytes_.data(), end)))
            fail("checksum mismatch (the file is corrupted)");
        if (!table_ok)
            fail("malformed section table");
    }

    [[nodiscard]] bool has(std::uint32_t tag) const { return sections_.count(tag) != 0; }

    /// The values of a section; its length must be a whole number of T (count, if given;
    /// compared as a count, so that no count * sizeof(T) can wrap around to the length).
    template <class T>
    requires std::is_trivially_copyable_v<T>
    [[nodiscard]] std::vector<T> get(std::uint32_t tag, std::size_t count = npos) const {
        const auto [offset, length] = find(tag);
        if (length % sizeof(T) != 0 || (count != npos && length / sizeof(T) != count))
            fail("section '" + tag_name(tag) + "' has " + std::to_string(length) +
                 " bytes, not the expected size");
        std::vector<T> values(length / sizeof(T));
        if (length > 0) // an empty vector's data() may be null, which memcpy must not get
            std::memcpy(values.data(), bytes_.data() + offset, length);
        return values;
    }
    template <class T>
    [[nodiscard]] T get_value(std::uint32_t tag) const {
        return get<T>(tag, 1).front();
    }
    [[nodiscard]] std::string get_text(std::uint32_t tag) const {
        const auto [offset, length] = find(tag);
        return {bytes_.data() + offset, length};
    }

    [[noreturn]] void fail(const std::string& problem) const {
        throw FileError("asperity: checkpoint '" + path_.string() + "': " + problem);
    }

    static constexpr std::size_t npos = static_cast<std::size_t>(-1);

private:
    [[nodiscard]] std::pair<std::size_t, std::size_t> find(std::uint32_t tag) const {
        const auto it = sections_.find(tag);
        if (it == sections_.end())
            fail("missing section '" + tag_name(tag) + "'");
        return it->second;
    }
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

} // namespace asperity

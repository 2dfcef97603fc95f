#pragma once
// The journal of a resumable sweep (core/sweep.hpp): a text file with one line per finished
// point, appended with a single write(2) as soon as the point is done, so a killed sweep
// (kill -9, a crash) loses at most the line being written. Each line is
//   <key> TAB <column> TAB <value> TAB ... TAB <checksum>
// with TAB, LF, CR and backslash escaped (\t \n \r \\) in every field and the FNV-1a 64-bit
// hash of everything before the last TAB as 16 hex digits. On opening, a last line without its
// line feed (the torn write of a killed run) is dropped and cut off the file, so appending
// resumes on a clean line; a complete line with a bad checksum or escape means the file was
// damaged some other way and throws FileError naming the line.
#include "asperity/core/error.hpp"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

namespace asperity {

/// Named values in column order: a point's parameters or its result.
using SweepRecord = std::vector<std::pair<std::string, std::string>>;

namespace detail {

[[nodiscard]] inline std::string journal_escape(std::string_view text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
        case '\\':
            out += "\\\\";
            break;
        case '\t':
            out += "\\t";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\r':
            out += "\\r";
            break;
        default:
            out += c;
        }
    }
    return out;
}

/// The unescaped field, or false when an escape is not one journal_escape writes.
[[nodiscard]] inline bool journal_unescape(std::string_view text, std::string& out) {
    out.clear();
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '\\') {
            out += text[i];
            continue;
        }
        if (++i == text.size())
            return false;
        switch (text[i]) {
        case '\\':
            out += '\\';
            break;
        case 't':
            out += '\t';
            break;
        case 'n':
            out += '\n';
            break;
        case 'r':
            out += '\r';
            break;
        default:
            return false;
        }
    }
    return true;
}

[[nodiscard]] inline std::string journal_checksum(std::string_view text) {
    std::uint64_t hash = 14695981039346656037ull;
    for (const char c : text) {
        hash ^= static_cast<unsigned char>(c);
        hash *= 1099511628211ull;
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
    return hex;
}

} // namespace detail

class SweepJournal {
public:
    static constexpr std::string_view header = "# asperity sweep journal 1";

    /// Opens the journal at `path`, creating it (with its header line) when missing, and reads
    /// the finished points. sync: fsync after every appended line (survives a power loss, not
    /// only a killed process). Throws FileError naming the path when it cannot be opened, is
    /// not a sweep journal or has a damaged complete line.
    explicit SweepJournal(std::filesystem::path path, bool sync = true)
        : path_(std::move(path)), sync_(sync) {
        std::string text;
        if (std::filesystem::exists(path_)) {
            std::ifstream in(path_, std::ios::binary);
            if (!in)
                fail("cannot read it");
            std::ostringstream content;
            content << in.rdbuf();
            text = content.str();
        }
        fd_.fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
        if (fd_.fd < 0)
            fail(std::string("cannot open it: ") + std::strerror(errno));
        const std::string header_line = std::string(header) + "\n";
        const std::size_t newline = text.rfind('\n');
        if (newline == std::string::npos && header_line.starts_with(text)) {
            // New, or killed while its header was written.
            torn_line_dropped_ = !text.empty();
            truncate(0);
            write_all(header_line);
            return;
        }
        const std::size_t complete = newline == std::string::npos ? 0 : newline + 1;
        if (!text.starts_with(header_line))
            fail("not an asperity sweep journal (the first line is not '" + std::string(header) +
                 "')");
        if (complete < text.size()) {
            torn_line_dropped_ = true;
            truncate(complete);
        }
        std::size_t line_number = 1;
        for (std::size_t start = header.size() + 1; start < complete; ++line_number) {
            const std::size_t end = text.find('\n', start);
            read_line(std::string_view(text).substr(start, end - start), line_number + 1);
            start = end + 1;
        }
    }
    SweepJournal(const SweepJournal&) = delete;
    SweepJournal& operator=(const SweepJournal&) = delete;

    /// The finished points: key -> result (the first line of a key wins).
    [[nodiscard]] const std::unordered_map<std::string, SweepRecord>& entries() const noexcept {
        return entries_;
    }
    /// Whether opening found and dropped a torn last line.
    [[nodiscard]] bool torn_line_dropped() const noexcept { return torn_line_dropped_; }

    /// Appends the finished point `key` with its result as one line (one write call), synced
    /// when the journal syncs. Not thread safe: the sweep serialises its calls.
    void append(const std::string& key, const SweepRecord& result) {
        std::string line = detail::journal_escape(key);
        for (const auto& [column, value] : result)
            line += "\t" + detail::journal_escape(column) + "\t" + detail::journal_escape(value);
        line += "\t" + detail::journal_checksum(line) + "\n";
        write_all(line);
        entries_.emplace(key, result);
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw FileError("asperity: sweep journal '" + path_.string() + "': " + what);
    }

    /// Closes the descriptor also when the constructor throws.
    struct Descriptor {
        int fd = -1;
        Descriptor() = default;
        Descriptor(const Descriptor&) = delete;
        Descriptor& operator=(const Descriptor&) = delete;
        ~Descriptor() {
            if (fd >= 0)
                ::close(fd);
        }
    };

    void truncate(std::size_t length) {
        if (::ftruncate(fd_.fd, static_cast<off_t>(length)) != 0)
            fail(std::string("cannot cut off its torn last line: ") + std::strerror(errno));
    }

    void write_all(const std::string& text) {
        for (std::size_t done = 0; done < text.size();) {
            const ssize_t n = ::write(fd_.fd, text.data() + done, text.size() - done);
            if (n < 0 && errno == EINTR)
                continue;
            if (n <= 0)
                fail(std::string("cannot append: ") + std::strerror(errno));
            done += static_cast<std::size_t>(n);
        }
        if (sync_ && ::fsync(fd_.fd) != 0 && errno != EINVAL)
            fail(std::string("cannot sync: ") + std::strerror(errno));
    }

    void read_line(std::string_view line, std::size_t number) {
        const auto damaged = [&](const std::string& why) {
            fail("line " + std::to_string(number) + " is damaged (" + why + ")");
        };
        const std::size_t last_tab = line.rfind('\t');
        if (last_tab == std::string_view::npos)
            damaged("no checksum");
        if (detail::journal_checksum(line.substr(0, last_tab)) != line.substr(last_tab + 1))
            damaged("checksum mismatch");
        std::vector<std::string> fields;
        std::string field;
        for (std::size_t start = 0; start <= last_tab;) {
            const std::size_t tab = line.find('\t', start);
            if (!detail::journal_unescape(line.substr(start, tab - start), field))
                damaged("bad escape");
            fields.push_back(field);
            start = tab + 1;
        }
        if (fields.size() % 2 != 1)
            damaged("a column without a value");
        SweepRecord result;
        for (std::size_t i = 1; i + 1 < fields.size(); i += 2)
            result.emplace_back(std::move(fields[i]), std::move(fields[i + 1]));
        entries_.emplace(std::move(fields[0]), std::move(result));
    }

    std::filesystem::path path_;
    bool sync_ = true;
    Descriptor fd_;
    bool torn_line_dropped_ = false;
    std::unordered_map<std::string, SweepRecord> entries_;
};

} // namespace asperity

#pragma once
// Every asperity writer (DEM snapshots, checkpoints, data files, series; MC snapshots) goes
// through AtomicFile: the content is written to `<path>.tmp` and renamed over `path` only when
// complete, so a crash never leaves a half-written file where a complete one was (a rename within
// one directory is atomic on POSIX file systems).
#include "asperity/core/error.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace asperity {

class AtomicFile {
public:
    /// Opens `<path>.tmp` for writing (FileError naming it if that fails).
    explicit AtomicFile(std::filesystem::path path, bool binary = false)
        : path_(std::move(path)), temporary_(path_.string() + ".tmp"),
          out_(temporary_, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc) {
        if (!out_)
            throw FileError("asperity: cannot open '" + temporary_.string() + "' for writing");
    }
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    /// An uncommitted file (an exception while writing) leaves the old `path` untouched.
    ~AtomicFile() {
        if (!committed_) {
            out_.close();
            std::error_code ignored;
            std::filesystem::remove(temporary_, ignored);
        }
    }

    [[nodiscard]] std::ofstream& stream() noexcept { return out_; }

    /// Flushes, closes and renames the temporary over the target.
    void commit() {
        out_.flush();
        const bool ok = static_cast<bool>(out_);
        out_.close();
        if (!ok)
            throw FileError("asperity: error while writing '" + temporary_.string() + "'");
        std::error_code error;
        std::filesystem::rename(temporary_, path_, error);
        if (error)
            throw FileError("asperity: cannot rename '" + temporary_.string() + "' to '" +
                            path_.string() + "': " + error.message());
        committed_ = true;
    }

private:
    std::filesystem::path path_;
    std::filesystem::path temporary_;
    std::ofstream out_;
    bool committed_ = false;
};

} // namespace asperity

#pragma once
// Shared by the example programs: output files (checked before a run, written atomically, their
// failures reported after the results), PNG plots through gnuplot, and a progress line on
// stderr. Not part of the library.
#include "asperity/core/atomic_file.hpp"

#include <CLI/CLI.hpp>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ; // POSIX: the environment passed on to gnuplot

namespace asperity::examples {

/// One curve of a plot; x and y have equal length.
struct Series {
    std::string title;
    std::vector<double> x;
    std::vector<double> y;
};

/// Writes `text` to `path` through asperity::AtomicFile (a temporary, synced, then renamed), so
/// a crash never leaves a half-written file where a complete one was. Throws FileError naming
/// `path` on failure, leaving no temporary behind.
inline void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
    AtomicFile file(path, true);
    file.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
    file.commit();
}

/// Why `path` cannot be written as an output file, or an empty string if it can: the path is
/// empty or an existing directory, or its directory is missing, not a directory or refuses a
/// new file. Checked before a run, so that a bad path costs no run.
[[nodiscard]] inline std::string output_path_problem(const std::filesystem::path& path) {
    namespace fs = std::filesystem;
    if (path.empty())
        return "empty file name";
    std::error_code error;
    if (fs::is_directory(path, error))
        return "'" + path.string() + "' is a directory";
    if (!path.has_filename())
        return "'" + path.string() + "' names no file";
    const fs::path directory = path.has_parent_path() ? path.parent_path() : fs::path(".");
    if (!fs::exists(directory, error))
        return "directory '" + directory.string() + "' does not exist";
    if (!fs::is_directory(directory, error))
        return "'" + directory.string() + "' is not a directory";
    // The writer's own temporary, created and removed again: permission bits alone miss a
    // read-only or pseudo file system (and root passes every access() check).
    const fs::path probe = path.string() + ".tmp";
    if (!fs::exists(probe, error)) {
        const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
        if (fd < 0)
            return "cannot create files in directory '" + directory.string() +
                   "': " + std::strerror(errno);
        ::close(fd);
        ::unlink(probe.c_str());
    } else if (::access(probe.c_str(), W_OK) != 0) {
        return "'" + probe.string() + "' exists and is not writable";
    }
    return {};
}

/// The CLI11 check of an output file option: `->check(examples::OutputFile)`.
inline const CLI::Validator OutputFile(
    [](const std::string& path) {
        const std::string problem = output_path_problem(path);
        return problem.empty() ? problem : "cannot write output: " + problem;
    },
    "WRITABLE", "OUTPUT_FILE");

/// OutputFile for an option where '' means "no file".
inline const CLI::Validator OptionalOutputFile(
    [](const std::string& path) {
        const std::string problem = path.empty() ? std::string() : output_path_problem(path);
        return problem.empty() ? problem : "cannot write output: " + problem;
    },
    "WRITABLE or ''", "OPTIONAL_OUTPUT_FILE");

/// The CLI11 check of a count option: a whole number >= `least` in plain digits. An unsigned
/// option alone would read -1 as 2^64 - 1 (and run that many steps).
[[nodiscard]] inline CLI::Validator count_at_least(unsigned least) {
    return CLI::Validator(
        [least](const std::string& text) -> std::string {
            const bool digits = !text.empty() && text.find_first_not_of("0123456789") == text.npos;
            if (digits) {
                errno = 0;
                const unsigned long long value = std::strtoull(text.c_str(), nullptr, 10);
                if (errno != ERANGE && value >= least)
                    return {};
            }
            return "must be a whole number >= " + std::to_string(least) + ", not '" + text + "'";
        },
        least == 0 ? "COUNT" : "COUNT>=" + std::to_string(least), "COUNT");
}
/// `->check(examples::Count)`: 0, 1, 2, ...; `->check(examples::PositiveCount)`: 1, 2, ...
inline const CLI::Validator Count = count_at_least(0);
inline const CLI::Validator PositiveCount = count_at_least(1);

/// Throws std::invalid_argument "<option> <count>: too large: needs at least X GB, more than
/// the Y GB of memory of this machine" when `count` items of at least `bytes_each` bytes do not
/// fit in the physical memory, so that a huge count is refused before anything is allocated
/// (not ended by bad_alloc or the out-of-memory killer after a long set-up).
inline void check_fits_in_memory(std::string_view option, double count, double bytes_each) {
    const double pages = static_cast<double>(::sysconf(_SC_PHYS_PAGES));
    const double page = static_cast<double>(::sysconf(_SC_PAGE_SIZE));
    const double memory = pages > 0 && page > 0 ? pages * page : 0.0;
    const double needed = count * bytes_each;
    if (memory > 0 && needed > memory) {
        char text[256];
        std::snprintf(text, sizeof text,
                      "%.*s %.17g: too large: needs at least %.3g GB, more than the %.3g GB of "
                      "memory of this machine",
                      static_cast<int>(option.size()), option.data(), count, needed / 1e9,
                      memory / 1e9);
        throw std::invalid_argument(text);
    }
}

/// The output files written after a run. attempt(write) runs one write; a failure is reported
/// on stderr ("<program>: <what went wrong> (the results are printed anyway)") instead of
/// ending the run, so the results are still printed; exit_code() is then 1.
class OutputWrites {
public:
    explicit OutputWrites(std::string program) : program_(std::move(program)) {}

    /// Runs write(); returns whether it succeeded.
    bool attempt(const std::function<void()>& write) {
        try {
            write();
            return true;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s: %s (the results are printed anyway)\n", program_.c_str(),
                         e.what());
            failed_ = true;
            return false;
        }
    }
    [[nodiscard]] bool failed() const noexcept { return failed_; }
    /// 0, or 1 when a write failed.
    [[nodiscard]] int exit_code() const noexcept { return failed_ ? 1 : 0; }

private:
    std::string program_;
    bool failed_ = false;
};

/// CSV with a header line `x_name,<title of each series>`; all series share the first's x.
inline std::string csv_text(const std::string& x_name, const std::vector<Series>& series) {
    std::string text = x_name;
    for (const auto& s : series)
        text += "," + s.title;
    text += "\n";
    char buffer[64];
    for (std::size_t row = 0; !series.empty() && row < series.front().x.size(); ++row) {
        std::snprintf(buffer, sizeof buffer, "%.10g", series.front().x[row]);
        text += buffer;
        for (const auto& s : series) {
            std::snprintf(buffer, sizeof buffer, ",%.10g", s.y[row]);
            text += buffer;
        }
        text += "\n";
    }
    return text;
}

namespace detail {

/// `text` as a single-quoted gnuplot string: gnuplot substitutes nothing inside single quotes
/// (no backquoted commands, no escapes); a ' inside is doubled, a line break becomes a space.
[[nodiscard]] inline std::string gnuplot_string(std::string_view text) {
    std::string quoted = "'";
    for (const char c : text) {
        if (c == '\'')
            quoted += "''";
        else if (c == '\n' || c == '\r')
            quoted += ' ';
        else
            quoted += c;
    }
    return quoted + "'";
}

/// The gnuplot script of a PNG line plot written to stdout; the data are inline blocks, so the
/// script names no file at all.
[[nodiscard]] inline std::string gnuplot_script(const std::string& title,
                                                const std::string& x_label,
                                                const std::string& y_label,
                                                const std::vector<Series>& series) {
    std::string script;
    char row[64];
    for (std::size_t k = 0; k < series.size(); ++k) {
        script += "$series" + std::to_string(k) + " << EOD\n";
        for (std::size_t i = 0; i < series[k].x.size(); ++i) {
            std::snprintf(row, sizeof row, "%.10g %.10g\n", series[k].x[i], series[k].y[i]);
            script += row;
        }
        script += "EOD\n";
    }
    script += "set terminal pngcairo size 900,600 enhanced font 'DejaVu Sans,11'\n"
              "set output\n" // stdout
              "set grid\nset key top left\n"
              "set title " +
              gnuplot_string(title) + "\nset xlabel " + gnuplot_string(x_label) + "\nset ylabel " +
              gnuplot_string(y_label) + "\nplot ";
    for (std::size_t k = 0; k < series.size(); ++k)
        script += (k ? ", " : "") + std::string("$series") + std::to_string(k) +
                  " with lines lw 2 title " + gnuplot_string(series[k].title);
    return script + "\nunset output\n";
}

/// A file that is removed when closed (std::tmpfile), closed on scope exit.
struct AnonymousFile {
    std::FILE* file = std::tmpfile();
    AnonymousFile() = default;
    AnonymousFile(const AnonymousFile&) = delete;
    AnonymousFile& operator=(const AnonymousFile&) = delete;
    ~AnonymousFile() {
        if (file)
            std::fclose(file);
    }
};

/// Runs `argv` (looked up on PATH, no shell) with stdin read from `in` and stdout written to
/// `out`; returns whether it started and exited with status 0.
[[nodiscard]] inline bool run_program(const std::vector<std::string>& argv, std::FILE* in,
                                      std::FILE* out) {
    std::vector<char*> args;
    for (const auto& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    if (posix_spawn_file_actions_init(&actions) != 0)
        return false;
    posix_spawn_file_actions_adddup2(&actions, fileno(in), STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, fileno(out), STDOUT_FILENO);
    pid_t pid = 0;
    const int started = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (started != 0)
        return false;
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
            return false;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

} // namespace detail

/// Renders the series as a PNG line plot with gnuplot (installed by scripts/install-deps.sh),
/// written atomically to `png`. gnuplot runs without a shell, reads its script on stdin and
/// writes the image to stdout; the script holds the data inline and no path, and every text
/// is a single-quoted gnuplot string, so no file name or title can run a command. Returns
/// false, leaving no file, when gnuplot is not available or fails; throws FileError when
/// `png` cannot be written.
inline bool plot_png(const std::filesystem::path& png, const std::string& title,
                     const std::string& x_label, const std::string& y_label,
                     const std::vector<Series>& series) {
    AtomicFile file(png, true); // refuses a directory before gnuplot runs
    const detail::AnonymousFile script, image;
    if (!script.file || !image.file)
        return false;
    const std::string text = detail::gnuplot_script(title, x_label, y_label, series);
    if (std::fwrite(text.data(), 1, text.size(), script.file) != text.size() ||
        std::fflush(script.file) != 0 || std::fseek(script.file, 0, SEEK_SET) != 0)
        return false;
    if (!detail::run_program({"gnuplot"}, script.file, image.file))
        return false;
    std::rewind(image.file);
    char buffer[1 << 14];
    std::size_t total = 0;
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, image.file)) > 0; total += n)
        file.stream().write(buffer, static_cast<std::streamsize>(n));
    if (total == 0)
        return false;
    file.commit();
    return true;
}

/// Prints "label: done/total (percent), rate/s, ETA" to stderr at most every `interval`.
class ProgressLine {
public:
    ProgressLine(std::string label, double total, bool enabled,
                 std::chrono::milliseconds interval = std::chrono::milliseconds(1000))
        : label_(std::move(label)), total_(total), enabled_(enabled), interval_(interval),
          start_(std::chrono::steady_clock::now()), last_(start_) {}

    void update(double done) {
        if (!enabled_)
            return;
        const auto now = std::chrono::steady_clock::now();
        if (now - last_ < interval_ && done < total_)
            return;
        last_ = now;
        const double elapsed = std::chrono::duration<double>(now - start_).count();
        const double rate = elapsed > 0 ? done / elapsed : 0.0;
        const double eta = rate > 0 ? (total_ - done) / rate : 0.0;
        std::fprintf(stderr, "%s: %.0f/%.0f (%.0f%%), %.3g/s, ETA %.1f s\n", label_.c_str(), done,
                     total_, total_ > 0 ? 100.0 * done / total_ : 100.0, rate, eta);
    }

private:
    std::string label_;
    double total_;
    bool enabled_;
    std::chrono::milliseconds interval_;
    std::chrono::steady_clock::time_point start_, last_;
};

} // namespace asperity::examples

#pragma once
// A resumable parallel sweep: a function evaluated at a list of independent parameter points
// on N threads (std::thread), each finished point appended to a journal (core/sweep_journal.hpp)
// at once. Run again with the same journal, a sweep skips every point the journal holds: a
// finished point is never recomputed, also after a kill -9 (the torn last line is dropped).
// Points are identified by their key (the text of their parameters), not their position, so
// the list may be reordered or extended between runs. The table of all points is one CSV in
// the order of the list, written atomically (core/atomic_file.hpp).
#include "asperity/core/atomic_file.hpp"
#include "asperity/core/error.hpp"
#include "asperity/core/sweep_journal.hpp"

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <exception>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <unordered_set>
#include <utility>
#include <vector>

namespace asperity {

/// One point of a sweep: its parameters, in column order.
struct SweepPoint {
    SweepRecord parameters;

    /// The stable identity of the point in the journal: "name=value" joined by ";" (each
    /// escaped as in the journal, so distinct parameters give distinct keys).
    [[nodiscard]] std::string key() const {
        std::string key;
        for (const auto& [name, value] : parameters)
            key += (key.empty() ? "" : ";") + escape(name) + "=" + escape(value);
        return key;
    }

private:
    [[nodiscard]] static std::string escape(const std::string& text) {
        std::string out;
        for (const char c : text) {
            if (c == '\\' || c == ';' || c == '=')
                out += '\\';
            out += c;
        }
        return out;
    }
};

/// The work of a sweep: computes one point's result. Called concurrently for different
/// points, so it must not share mutable state between calls.
template <class F>
concept SweepFunction = std::invocable<F&, const SweepPoint&> &&
    std::convertible_to<std::invoke_result_t<F&, const SweepPoint&>, SweepRecord>;

struct SweepOptions {
    unsigned threads = 1;          ///< worker threads, >= 1
    std::filesystem::path journal; ///< required
    std::filesystem::path table;   ///< the CSV of all points; empty: none
    bool sync = true;              ///< fsync the journal after every point
    /// Called (serialised) after each computed point with (finished, total) counts.
    std::function<void(std::size_t, std::size_t)> progress;
};

struct SweepOutcome {
    std::vector<SweepRecord> results; ///< one per point, in list order
    std::size_t resumed = 0;          ///< points found in the journal
    std::size_t computed = 0;         ///< points computed by this run
    bool torn_line_dropped = false;   ///< the journal ended in a torn line (a killed run)
};

/// `text` as one CSV field (RFC 4180: quoted when it holds a comma, quote or line break).
[[nodiscard]] inline std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos)
        return text;
    std::string quoted = "\"";
    for (const char c : text)
        quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

/// The CSV of a sweep: the parameter columns, then every result column, each in order of first
/// appearance in the list; one row per point in list order, an empty cell where a point lacks
/// the column.
[[nodiscard]] inline std::string sweep_csv(const std::vector<SweepPoint>& points,
                                           const std::vector<SweepRecord>& results) {
    std::vector<std::string> columns;
    const auto add_columns = [&](const SweepRecord& record) {
        for (const auto& entry : record)
            if (std::find(columns.begin(), columns.end(), entry.first) == columns.end())
                columns.push_back(entry.first);
    };
    for (const auto& p : points)
        add_columns(p.parameters);
    const std::size_t parameter_columns = columns.size();
    for (const auto& r : results)
        add_columns(r);
    std::string text;
    for (std::size_t c = 0; c < columns.size(); ++c)
        text += (c ? "," : "") + csv_field(columns[c]);
    text += "\n";
    const auto cell = [](const SweepRecord& record, const std::string& column) {
        for (const auto& [name, value] : record)
            if (name == column)
                return csv_field(value);
        return std::string();
    };
    for (std::size_t row = 0; row < points.size(); ++row) {
        for (std::size_t c = 0; c < columns.size(); ++c)
            text +=
                (c ? "," : "") +
                cell(c < parameter_columns ? points[row].parameters : results.at(row), columns[c]);
        text += "\n";
    }
    return text;
}

/// Runs `compute` at every point not yet in the journal, on options.threads threads, appending
/// each result to the journal as it finishes; then writes the table. When a call throws, no
/// new point is started, the points already running finish (and are journaled), and the
/// first exception is rethrown: a rerun resumes after them. Throws InvalidParameter for no
/// threads, a missing journal path or two points with the same key; FileError for journal or
/// table failures.
template <SweepFunction F>
SweepOutcome run_sweep(const std::vector<SweepPoint>& points, F&& compute,
                       const SweepOptions& options) {
    if (options.threads < 1)
        throw InvalidParameter("threads", options.threads, "[1, inf)");
    if (options.journal.empty())
        throw InvalidParameter("journal (path length)", 0.0, "a file name");
    std::vector<std::string> keys;
    std::unordered_set<std::string> distinct;
    for (const auto& p : points) {
        keys.push_back(p.key());
        if (!distinct.insert(keys.back()).second)
            throw InvalidParameter("sweep point '" + keys.back() + "' (repeated, at index)",
                                   static_cast<double>(keys.size() - 1), "each point once");
    }
    SweepJournal journal(options.journal, options.sync);
    SweepOutcome outcome;
    outcome.torn_line_dropped = journal.torn_line_dropped();
    std::vector<std::optional<SweepRecord>> results(points.size());
    std::vector<std::size_t> pending;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (const auto found = journal.entries().find(keys[i]); found != journal.entries().end())
            results[i] = found->second;
        else
            pending.push_back(i);
    }
    outcome.resumed = points.size() - pending.size();

    std::mutex lock; // guards next, results, journal, failure, finished, progress
    std::size_t next = 0, finished = outcome.resumed;
    std::exception_ptr failure;
    const auto work = [&]() {
        for (;;) {
            std::size_t index = 0;
            {
                const std::lock_guard guard(lock);
                if (failure || next == pending.size())
                    return;
                index = pending[next++];
            }
            try {
                SweepRecord result = compute(points[index]);
                const std::lock_guard guard(lock);
                journal.append(keys[index], result);
                results[index] = std::move(result);
                ++outcome.computed;
                if (options.progress)
                    options.progress(++finished, points.size());
            } catch (...) {
                const std::lock_guard guard(lock);
                if (!failure)
                    failure = std::current_exception();
            }
        }
    };
    const unsigned threads =
        static_cast<unsigned>(std::min<std::size_t>(options.threads, pending.size()));
    if (threads <= 1) {
        work();
    } else {
        std::vector<std::jthread> workers;
        for (unsigned t = 0; t < threads; ++t)
            workers.emplace_back(work);
    }
    if (failure)
        std::rethrow_exception(failure);
    for (auto& r : results)
        outcome.results.push_back(std::move(*r));
    if (!options.table.empty()) {
        AtomicFile table(options.table, true);
        table.stream() << sweep_csv(points, outcome.results);
        table.commit();
    }
    return outcome;
}

} // namespace asperity

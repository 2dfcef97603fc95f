// The resumable sweep: a run stopped after k points (a throwing callable) and a torn last line
// appended by hand resume without computing any point twice, the table is in list order, and
// reordering the list still resumes by key.
#include "asperity/core/sweep.hpp"

#include <doctest/doctest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;
using asperity::SweepPoint;
using asperity::SweepRecord;

namespace {

fs::path scratch(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("asperity_sweep_test_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path path = dir / name;
    fs::remove(path);
    return path;
}

std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<SweepPoint> grid(int n) {
    std::vector<SweepPoint> points;
    for (int i = 0; i < n; ++i)
        points.push_back({{{"x", std::to_string(i)}, {"label", i % 2 ? "odd, \"q\"" : "even"}}});
    return points;
}

// Counts calls per point; y = x^2 computed from the parameter text.
struct Counter {
    std::mutex lock;
    std::map<std::string, int> calls;
    int total() {
        const std::lock_guard guard(lock);
        int sum = 0;
        for (const auto& [key, n] : calls)
            sum += n;
        return sum;
    }
    SweepRecord operator()(const SweepPoint& p) {
        {
            const std::lock_guard guard(lock);
            ++calls[p.key()];
        }
        const int x = std::stoi(p.parameters[0].second);
        return {{"y", std::to_string(x * x)}, {"note", "tab\there\nline"}};
    }
};

} // namespace

TEST_CASE("a sweep killed after k points and with a torn last line resumes exactly once each") {
    const auto journal = scratch("journal.txt");
    const auto table = scratch("table.csv");
    const auto points = grid(12);
    Counter counter;
    std::atomic<int> budget{5};
    // The first run stops after 5 points: the 6th call throws, like a killed process.
    const auto stopping = [&](const SweepPoint& p) {
        if (budget.fetch_sub(1) <= 0)
            throw std::runtime_error("stopped");
        return counter(p);
    };
    CHECK_THROWS_WITH(asperity::run_sweep(points, stopping, {1, journal, table, false, {}}),
                      "stopped");
    CHECK(counter.total() == 5);
    CHECK_FALSE(fs::exists(table));
    // A kill -9 in the middle of a write: half a line without its line feed.
    {
        std::ofstream out(journal, std::ios::app | std::ios::binary);
        out << "x=99;label=torn\ty\t98";
    }
    std::size_t progress_calls = 0;
    const auto outcome = asperity::run_sweep(
        points, counter,
        {3, journal, table, false, [&](std::size_t, std::size_t) { ++progress_calls; }});
    CHECK(outcome.torn_line_dropped);
    CHECK(outcome.resumed == 5);
    CHECK(outcome.computed == 7);
    CHECK(progress_calls == 7);
    CHECK(counter.total() == 12);
    for (const auto& p : points)
        CHECK(counter.calls[p.key()] == 1);
    // The table: list order, the parameter columns then the result columns, quoted fields.
    std::string expected = "x,label,y,note\n";
    for (int i = 0; i < 12; ++i)
        expected += std::to_string(i) + "," + (i % 2 ? "\"odd, \"\"q\"\"\"" : "even") + "," +
                    std::to_string(i * i) + ",\"tab\there\nline\"\n";
    CHECK(read(table) == expected);
    // The torn line is gone and every line is complete: header + 12 points.
    const std::string text = read(journal);
    CHECK(text.find("torn") == std::string::npos);
    CHECK(std::count(text.begin(), text.end(), '\n') == 13);

    // Reordered (and run again): nothing is recomputed, the table follows the new order.
    auto reversed = points;
    std::reverse(reversed.begin(), reversed.end());
    const auto again = asperity::run_sweep(reversed, counter, {2, journal, table, false, {}});
    CHECK(again.computed == 0);
    CHECK(again.resumed == 12);
    CHECK(counter.total() == 12);
    CHECK(again.results.front().front().second == "121");
    CHECK(read(table).starts_with("x,label,y,note\n11,\"odd, \"\"q"));
}

TEST_CASE("many threads compute every point once") {
    const auto journal = scratch("threads.txt");
    const auto points = grid(64);
    Counter counter;
    const auto outcome = asperity::run_sweep(points, counter, {4, journal, {}, false, {}});
    CHECK(outcome.computed == 64);
    CHECK(counter.total() == 64);
    for (std::size_t i = 0; i < points.size(); ++i)
        CHECK(outcome.results[i].front().second == std::to_string(i * i));
    asperity::SweepJournal reread(journal);
    CHECK(reread.entries().size() == 64);
    CHECK(reread.entries().at(points[3].key()).at(1).second == "tab\there\nline");
}

TEST_CASE("damaged journals and bad sweeps are refused") {
    Counter counter;
    const auto journal = scratch("damaged.txt");
    (void)asperity::run_sweep(grid(3), counter, {1, journal, {}, false, {}});
    std::string text = read(journal);
    text[text.find("\t4\t") + 1] = '5'; // a complete line whose value changed
    { std::ofstream(journal, std::ios::binary) << text; }
    CHECK_THROWS_WITH_AS(asperity::SweepJournal{journal}, doctest::Contains("line 4 is damaged"),
                         asperity::FileError);
    const auto foreign = scratch("foreign.txt");
    { std::ofstream(foreign) << "a,b\n1,2\n"; }
    CHECK_THROWS_WITH_AS(asperity::SweepJournal{foreign},
                         doctest::Contains("not an asperity sweep journal"), asperity::FileError);
    // Killed while writing the header: a fresh journal.
    const auto torn_header = scratch("torn_header.txt");
    { std::ofstream(torn_header) << "# asperity sw"; }
    const asperity::SweepJournal fresh(torn_header);
    CHECK(fresh.torn_line_dropped());
    CHECK(fresh.entries().empty());

    auto twice = grid(2);
    twice.push_back(twice.front());
    CHECK_THROWS_WITH_AS(
        asperity::run_sweep(twice, counter, {1, scratch("twice.txt"), {}, false, {}}),
        doctest::Contains("(repeated, at index)' = 2"), asperity::InvalidParameter);
    CHECK_THROWS_AS(asperity::run_sweep(grid(2), counter, {0, scratch("zero.txt"), {}, false, {}}),
                    asperity::InvalidParameter);
    // Keys keep separators apart: a=b;c vs a=b, c.
    const SweepPoint one{{{"a", "b;c=d"}}}, two{{{"a", "b"}, {"c", "d"}}};
    CHECK(one.key() != two.key());
}

// examples/common/example_support.hpp: output files are checked before a run and written
// atomically, a failed write is reported without losing the results, and plot_png runs
// gnuplot without a shell on a script that names no file.
#include "../../examples/common/example_support.hpp"

#include "support/file_bytes.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace fs = std::filesystem;
using namespace asperity;
using namespace asperity::examples;

namespace {
// A fresh directory per test case, removed afterwards.
struct Scratch {
    fs::path dir;
    explicit Scratch(const std::string& name)
        : dir(fs::temp_directory_path() / ("asperity_example_support_" + name)) {
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~Scratch() { fs::remove_all(dir); }
};

bool has_gnuplot() {
    for (const char* dir : {"/usr/bin", "/usr/local/bin", "/bin"})
        if (fs::exists(fs::path(dir) / "gnuplot"))
            return true;
    return false;
}
} // namespace

TEST_CASE("gnuplot strings are single-quoted with quotes doubled and no line break") {
    CHECK(examples::detail::gnuplot_string("plain") == "'plain'");
    CHECK(examples::detail::gnuplot_string("x';system('touch PWNED');'") ==
          "'x'';system(''touch PWNED'');'''");
    CHECK(examples::detail::gnuplot_string("a\nset output '|sh'") == "'a set output ''|sh'''");
    const std::string script = examples::detail::gnuplot_script("t`touch PWNED`", "x", "y",
                                                                {{"s'", {1.0, 2.0}, {3.0, 4.0}}});
    CHECK(script.find("set output\n") != std::string::npos); // stdout, no file name
    CHECK(script.find("'t`touch PWNED`'") != std::string::npos);
    CHECK(script.find("title 's'''") != std::string::npos);
}

TEST_CASE("an output path is checked before the run") {
    const Scratch s("check");
    CHECK(output_path_problem(s.dir / "out.csv").empty());
    CHECK_FALSE(fs::exists(s.dir / "out.csv.tmp")); // the probe is removed again
    CHECK(output_path_problem("") == "empty file name");
    CHECK(output_path_problem(s.dir).find("is a directory") != std::string::npos);
    CHECK(output_path_problem(s.dir / "missing" / "out.csv").find("does not exist") !=
          std::string::npos);
    std::ofstream(s.dir / "file") << "x";
    CHECK(output_path_problem(s.dir / "file" / "out.csv").find("not a directory") !=
          std::string::npos);
    if (fs::is_directory("/proc"))
        CHECK(output_path_problem("/proc/x.csv").find("cannot create files") != std::string::npos);
}

TEST_CASE("write_file_atomically writes through AtomicFile and leaves no temporary") {
    const Scratch s("write");
    write_file_atomically(s.dir / "a.csv", "x,y\n1,2\n");
    const auto bytes = testing::read_bytes(s.dir / "a.csv");
    CHECK(std::string(bytes.begin(), bytes.end()) == "x,y\n1,2\n");
    fs::create_directory(s.dir / "d");
    CHECK_THROWS_WITH_AS(write_file_atomically(s.dir / "d", "x"),
                         doctest::Contains("is a directory"), FileError);
    CHECK_FALSE(fs::exists(s.dir / "d.tmp"));
    CHECK(fs::is_empty(s.dir / "d"));
}

TEST_CASE("a failed write after a run is reported and sets the exit code") {
    OutputWrites writes("test");
    CHECK(writes.attempt([] {}));
    CHECK(writes.exit_code() == 0);
    CHECK_FALSE(writes.attempt([] { throw FileError("cannot write 'x'"); }));
    CHECK(writes.failed());
    CHECK(writes.exit_code() == 1);
}

TEST_CASE("plot_png: hostile file names run nothing") {
    const Scratch s("plot");
    const Series series{"y = x^2", {0.0, 1.0, 2.0}, {0.0, 1.0, 4.0}};
    CHECK_THROWS_AS(plot_png(s.dir, "t", "x", "y", {series}), FileError);
    if (!has_gnuplot())
        return;
    const fs::path cwd = fs::current_path();
    fs::current_path(s.dir);
    for (const std::string name :
         {"x';touch PWNED;'.png", "b`touch PWNED`.png", "<touch PWNED.png", "|touch PWNED.png"}) {
        CAPTURE(name);
        CHECK(plot_png(name, "title 'quoted' `touch PWNED`", "x", "y", {series}));
        CHECK(fs::file_size(name) > 0);
    }
    fs::current_path(cwd);
    for (const auto& entry : fs::directory_iterator(s.dir)) {
        const std::string name = entry.path().filename().string();
        CAPTURE(name);
        CHECK_FALSE(name.starts_with("PWNED"));
        CHECK_FALSE(name.ends_with(".tmp"));
    }
}

TEST_CASE("count options take whole numbers at or above their least value, in digits only") {
    const CLI::Validator at_least_two = count_at_least(2);
    CHECK(at_least_two("2").empty());
    CHECK(at_least_two("10").empty());
    CHECK(at_least_two("002").empty());
    CHECK_FALSE(at_least_two("1").empty());
    CHECK_FALSE(at_least_two("0").empty());
    CHECK_FALSE(at_least_two("-3").empty());
    CHECK_FALSE(at_least_two("1e3").empty());
    CHECK_FALSE(at_least_two("99999999999999999999999").empty()); // beyond 64 bits
    CHECK(Count("0").empty());
    CHECK_FALSE(PositiveCount("0").empty());
    CHECK(PositiveCount("1").empty());
}

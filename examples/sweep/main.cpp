// examples/sweep: runs another example once per parameter point, in parallel and resumable
// (asperity/core/sweep.hpp). The points are the rows of a CSV (header = option names) or the
// runs of a two-level factorial design (asperity/core/factorial_design.hpp); each run is
// `PROGRAM --name=value ... --json`, started without a shell, and its JSON line is journaled.
// Killed and started again with the same journal, the sweep skips every finished point.
//
//   sweep --program ./peng_robinson --points states.csv --journal states.journal --csv out.csv
//         --jobs 2 --plot psat.png --x temperature --y saturation_pressure
//   sweep --program ./force_ratios --design "2^(3-1): C=AB" --factor density=2000,2600
//         --factor hamaker-constant=4e-20,1e-19 --factor separation=2e-10,4e-10
//         --response paradox_diameter_derivative_1_30 --journal d.journal --json
#include "asperity/core/factorial_design.hpp"
#include "asperity/core/factorial_effects.hpp"
#include "asperity/core/sweep.hpp"

#include "example_support.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace examples = asperity::examples;
using asperity::SweepPoint;
using asperity::SweepRecord;

[[noreturn]] void refuse(const std::string& what) {
    throw std::invalid_argument(what);
}

/// The option name of a column: "temperature" or "--temperature" -> "temperature".
std::string option_name(std::string name, const std::string& where) {
    if (name.rfind("--", 0) == 0)
        name.erase(0, 2);
    const bool valid = !name.empty() && name != "json" &&
                       std::isalnum(static_cast<unsigned char>(name[0])) &&
                       name.find_first_not_of(
                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") ==
                           std::string::npos;
    if (!valid)
        refuse(where + ": '" + name +
               "' is not an option name (letters, digits, '-', '_'; not 'json')");
    return name;
}

/// The fields of the CSV `text` (RFC 4180 quoting), one vector per line.
std::vector<std::vector<std::string>> parse_csv(const std::string& text, const std::string& file) {
    std::vector<std::vector<std::string>> lines(1);
    std::string field;
    bool quoted = false, any = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"')
                field += text[++i];
            else if (c == '"')
                quoted = false;
            else
                field += c;
        } else if (c == '"') {
            quoted = any = true;
        } else if (c == ',') {
            lines.back().push_back(std::move(field));
            field.clear();
        } else if (c == '\n' || c == '\r') {
            if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n')
                ++i;
            if (any || !field.empty() || !lines.back().empty()) {
                lines.back().push_back(std::move(field));
                lines.emplace_back();
            }
            field.clear();
            any = false;
        } else {
            field += c;
            any = true;
        }
    }
    if (quoted)
        refuse("--points '" + file + "': a quoted field is not closed");
    if (any || !field.empty() || !lines.back().empty())
        lines.back().push_back(std::move(field));
    else
        lines.pop_back();
    return lines;
}

std::vector<SweepPoint> points_from_csv(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw asperity::FileError("sweep: cannot read --points '" + file + "'");
    std::ostringstream text;
    text << in.rdbuf();
    const auto lines = parse_csv(text.str(), file);
    if (lines.size() < 2)
        refuse("--points '" + file + "': needs a header line and at least one row");
    std::vector<std::string> names;
    for (const auto& h : lines[0])
        names.push_back(option_name(h, "--points '" + file + "' header"));
    std::vector<SweepPoint> points;
    for (std::size_t row = 1; row < lines.size(); ++row) {
        if (lines[row].size() != names.size())
            refuse("--points '" + file + "' line " + std::to_string(row + 1) + ": " +
                   std::to_string(lines[row].size()) + " fields, the header has " +
                   std::to_string(names.size()));
        SweepPoint p;
        for (std::size_t c = 0; c < names.size(); ++c)
            p.parameters.emplace_back(names[c], lines[row][c]);
        points.push_back(std::move(p));
    }
    return points;
}

struct Factor {
    std::string name, low, high;
};

Factor parse_factor(const std::string& text) {
    const std::size_t eq = text.find('='), comma = text.find(',', eq == text.npos ? 0 : eq);
    if (eq == text.npos || comma == text.npos || text.find(',', comma + 1) != text.npos ||
        comma == eq + 1 || comma + 1 == text.size())
        refuse("--factor '" + text + "': expected NAME=LOW,HIGH");
    return {option_name(text.substr(0, eq), "--factor '" + text + "'"),
            text.substr(eq + 1, comma - eq - 1), text.substr(comma + 1)};
}

/// The scalar keys of the last JSON line `program` printed, in key order.
SweepRecord scalar_results(const std::string& output, const std::string& command) {
    std::istringstream lines(output);
    std::string line, last;
    while (std::getline(lines, line))
        if (line.find_first_not_of(" \t\r") != line.npos)
            last = line;
    const auto json = nlohmann::json::parse(last, nullptr, false);
    if (json.is_discarded() || !json.is_object())
        throw std::runtime_error("'" + command + "' printed no JSON object line");
    SweepRecord record;
    for (const auto& [key, value] : json.items()) {
        if (value.is_string())
            record.emplace_back(key, value.get<std::string>());
        else if (value.is_number() || value.is_boolean())
            record.emplace_back(key, value.dump());
        else if (value.is_null())
            record.emplace_back(key, "");
    }
    return record;
}

/// Runs `program --name=value ... --json` without a shell; returns its scalar JSON results.
SweepRecord run_point(const std::string& program, const SweepPoint& point) {
    std::vector<std::string> argv{program};
    std::string command = program;
    for (const auto& [name, value] : point.parameters) {
        if (value.empty())
            continue; // an empty cell: the program's default
        argv.push_back("--" + name + "=" + value);
        command += " " + argv.back();
    }
    argv.emplace_back("--json");
    const examples::detail::AnonymousFile in, out;
    if (!in.file || !out.file)
        throw std::runtime_error("cannot create a temporary file for the output of '" + command +
                                 "'");
    if (!examples::detail::run_program(argv, in.file, out.file))
        throw std::runtime_error("'" + command +
                                 " --json' did not start or failed (its messages are above)");
    std::rewind(out.file);
    std::string output;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, out.file)) > 0;)
        output.append(buffer, n);
    return scalar_results(output, command);
}

std::optional<double> number(const SweepRecord& record, const std::string& key) {
    for (const auto& [name, value] : record)
        if (name == key) {
            try {
                std::size_t used = 0;
                const double x = std::stod(value, &used);
                if (used == value.size())
                    return x;
            } catch (const std::exception&) {
            }
            return std::nullopt;
        }
    return std::nullopt;
}

/// "A" -> "density", "AB" -> "density*separation" (the --factor names).
std::string factor_names(asperity::EffectWord word, const std::vector<Factor>& factors) {
    std::string text;
    for (int f = 0; f < static_cast<int>(factors.size()); ++f)
        if (word.contains(f))
            text += (text.empty() ? "" : "*") + factors[f].name;
    return text;
}

} // namespace

int main(int argc, char** argv) {
    std::string program, points_file, design_text, response, journal, csv, plot, x_option, y_key;
    std::vector<std::string> factor_texts, fixed;
    unsigned jobs = 1;
    bool json = false, quiet = false;
    CLI::App app{"Runs an example program once per parameter point (CSV rows or a factorial "
                 "design), in parallel and resumable from a journal; collects its --json lines."};
    app.add_option("--program", program, "the example to run (a path, or a name on PATH)")
        ->required();
    app.add_option("--points", points_file,
                   "CSV of option sets: header = option names, one row per run; an empty cell "
                   "leaves the program's default")
        ->check(CLI::ExistingFile);
    app.add_option("--design", design_text,
                   "a two-level design instead of --points: \"2^k\" or \"2^(k-p): D=ABC, ...\"");
    app.add_option("--factor", factor_texts,
                   "with --design, once per factor A, B, ... in order: NAME=LOW,HIGH");
    app.add_option("--set", fixed, "NAME=VALUE passed to every run (repeatable)");
    app.add_option("--response", response,
                   "with --design: the JSON key whose main and two-factor effects are printed");
    app.add_option("--jobs", jobs, "runs at the same time")->check(examples::PositiveCount);
    app.add_option("--journal", journal,
                   "the journal FILE: finished runs are appended, and skipped when resuming")
        ->required()
        ->check(examples::OutputFile);
    app.add_option("--csv", csv, "write the table (options, then every scalar result) to FILE")
        ->check(examples::OutputFile);
    app.add_option("--plot", plot, "write a PNG of --y against --x to FILE")
        ->check(examples::OutputFile);
    app.add_option("--x", x_option, "with --plot: the option column on the x axis");
    app.add_option("--y", y_key, "with --plot: the result key on the y axis");
    app.add_flag("--json", json, "print one JSON line: counts, files and the effects table");
    app.add_flag("--quiet", quiet, "no progress line on stderr");
    CLI11_PARSE(app, argc, argv);

    examples::OutputWrites writes("sweep");
    try {
        if (points_file.empty() == design_text.empty())
            refuse("give exactly one of --points and --design");
        if (!design_text.empty() == factor_texts.empty())
            refuse("--factor goes with --design (one per factor)");
        if (!response.empty() && design_text.empty())
            refuse("--response needs --design");
        if (plot.empty() != x_option.empty() || plot.empty() != y_key.empty())
            refuse("--plot, --x and --y go together");
        SweepRecord fixed_options;
        for (const auto& f : fixed) {
            const std::size_t eq = f.find('=');
            if (eq == f.npos)
                refuse("--set '" + f + "': expected NAME=VALUE");
            fixed_options.emplace_back(option_name(f.substr(0, eq), "--set '" + f + "'"),
                                       f.substr(eq + 1));
        }
        std::vector<SweepPoint> points;
        std::optional<asperity::FactorialDesign> design;
        std::vector<Factor> factors;
        if (!design_text.empty()) {
            design = asperity::FactorialDesign::parse(design_text);
            for (const auto& t : factor_texts)
                factors.push_back(parse_factor(t));
            if (static_cast<int>(factors.size()) != design->factors())
                refuse("--factor given " + std::to_string(factors.size()) + " times; the design " +
                       design->text() + " has " + std::to_string(design->factors()) + " factors");
            for (std::size_t run = 0; run < design->runs(); ++run) {
                SweepPoint p{fixed_options};
                for (int f = 0; f < design->factors(); ++f)
                    p.parameters.emplace_back(factors[f].name, design->level(run, f) < 0
                                                                   ? factors[f].low
                                                                   : factors[f].high);
                points.push_back(std::move(p));
            }
        } else {
            points = points_from_csv(points_file);
            for (auto& p : points)
                p.parameters.insert(p.parameters.begin(), fixed_options.begin(),
                                    fixed_options.end());
        }

        examples::ProgressLine progress("sweep", static_cast<double>(points.size()), !quiet);
        asperity::SweepOptions options{jobs, journal, {}, true, {}};
        options.progress = [&](std::size_t done, std::size_t) {
            progress.update(static_cast<double>(done));
        };
        const auto outcome = asperity::run_sweep(
            points, [&](const SweepPoint& p) { return run_point(program, p); }, options);

        nlohmann::json out = {{"points", points.size()},
                              {"computed", outcome.computed},
                              {"resumed", outcome.resumed},
                              {"journal", journal},
                              {"torn_line_dropped", outcome.torn_line_dropped}};
        if (!csv.empty())
            writes.attempt([&] {
                examples::write_file_atomically(csv, asperity::sweep_csv(points, outcome.results));
            });
        if (!plot.empty()) {
            examples::Series s{y_key, {}, {}};
            std::vector<std::pair<double, double>> xy;
            for (std::size_t i = 0; i < points.size(); ++i) {
                const auto x = number(points[i].parameters, x_option);
                const auto y = number(outcome.results[i], y_key);
                if (!x || !y)
                    refuse("--plot: point " + points[i].key() + " has no number in --x '" +
                           x_option + "' or --y '" + y_key + "'");
                xy.emplace_back(*x, *y);
            }
            std::sort(xy.begin(), xy.end());
            for (const auto& [x, y] : xy) {
                s.x.push_back(x);
                s.y.push_back(y);
            }
            writes.attempt([&] {
                if (!examples::plot_png(plot, program, x_option, y_key, {s}))
                    std::fprintf(stderr, "sweep: no plot written (gnuplot not available)\n");
            });
        }
        if (design) {
            out["design"] = design->text();
            out["defining_relation"] = design->defining_relation_text();
            out["resolution"] = design->resolution();
        }
        if (design && !response.empty()) {
            std::vector<double> y;
            for (std::size_t i = 0; i < points.size(); ++i) {
                const auto value = number(outcome.results[i], response);
                if (!value)
                    refuse("--response '" + response + "': run " + std::to_string(i + 1) + " (" +
                           points[i].key() + ") has no such number");
                y.push_back(*value);
            }
            out["response"] = response;
            out["effects"] = nlohmann::json::array();
            for (const auto& e : asperity::main_and_two_factor_effects(*design, y)) {
                nlohmann::json aliases = nlohmann::json::array();
                for (const auto& a : e.aliases)
                    aliases.push_back(a.text());
                out["effects"].push_back({{"effect", e.word.text()},
                                          {"factors", factor_names(e.word, factors)},
                                          {"value", e.value},
                                          {"aliases", aliases}});
            }
        }
        if (json) {
            std::cout << out.dump() << '\n';
        } else {
            std::printf("%zu points: %zu run now, %zu from the journal %s%s\n", points.size(),
                        outcome.computed, outcome.resumed, journal.c_str(),
                        outcome.torn_line_dropped ? " (its torn last line dropped)" : "");
            if (out.contains("effects")) {
                std::printf("%s, %s; effects on %s (mean at high - mean at low):\n",
                            design->text().c_str(), design->defining_relation_text().c_str(),
                            response.c_str());
                for (const auto& e : out["effects"]) {
                    std::string aliases;
                    for (const auto& a : e["aliases"])
                        aliases += " = " + a.get<std::string>();
                    std::printf(
                        "  %-6s %-40s %14.6g%s\n", e["effect"].get<std::string>().c_str(),
                        e["factors"].get<std::string>().c_str(), e["value"].get<double>(),
                        aliases.empty()
                            ? ""
                            : ("   (" + e["effect"].get<std::string>() + aliases + ")").c_str());
                }
            }
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "sweep: %s\n", e.what());
        return 1;
    }
    return writes.exit_code();
}

#pragma once
// The journal of an isotherm sweep, a directory: every finished point is recorded there at once,
// so a killed sweep resumes where it stopped and recomputes nothing it finished.
//   isotherm.journal      section file (core/section_file.hpp, magic "ASPRTYIS", version 1):
//                         IDNT the identity of the sweep (plan and model, text), PNTS the
//                         finished points, IsothermPoint::numbers() each, in finishing order
//   <branch>-<index>.chk  the sampler checkpoint (mc/io/checkpoint.hpp) at the end of that
//                         point: the configuration the next point of its branch starts from
// A point's checkpoint is written before its journal entry (both through a temporary and a
// rename), so a kill between the two leaves a journal that does not list the point; it is then
// recomputed and its checkpoint overwritten. Opening refuses, with a FileError naming the
// problem, a damaged journal and one of another sweep (every differing identity key).
#include "asperity/core/checkpoint_identity.hpp"
#include "asperity/core/error.hpp"
#include "asperity/core/section_file.hpp"
#include "asperity/mc/analysis/isotherm_point.hpp"
#include "asperity/mc/io/checkpoint.hpp"

#include <cstdio>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

namespace asperity::mc::analysis {

inline constexpr SectionFormat isotherm_journal_format{
    {'A', 'S', 'P', 'R', 'T', 'Y', 'I', 'S'}, 1, true};

class IsothermJournal {
public:
    /// Opens the journal in `directory` (created if missing) for the sweep `identity`: loads
    /// the points of an existing journal of the same sweep, or writes an empty one (so an
    /// unwritable directory fails before any point is computed).
    IsothermJournal(std::filesystem::path directory, CheckpointIdentity identity)
        : directory_(std::move(directory)), identity_(std::move(identity)) {
        std::error_code error;
        std::filesystem::create_directories(directory_, error);
        if (error || !std::filesystem::is_directory(directory_))
            throw FileError("isotherm journal " + directory_.string() +
                            ": cannot create the directory (" + error.message() + ")");
        if (std::filesystem::exists(file()))
            load();
        else
            write();
    }
    IsothermJournal(const IsothermJournal&) = delete;
    IsothermJournal& operator=(const IsothermJournal&) = delete;

    [[nodiscard]] const std::filesystem::path& directory() const noexcept { return directory_; }
    [[nodiscard]] std::filesystem::path file() const { return directory_ / "isotherm.journal"; }
    /// The recorded point of `branch` at pressure index `index`, if any.
    [[nodiscard]] std::optional<IsothermPoint> find(Branch branch, std::size_t index) const {
        const std::lock_guard lock(mutex_);
        for (const IsothermPoint& p : points_)
            if (p.branch == branch && p.index == index)
                return p;
        return std::nullopt;
    }
    [[nodiscard]] std::vector<IsothermPoint> points() const {
        const std::lock_guard lock(mutex_);
        return points_;
    }
    /// Where the final state of a point is kept.
    [[nodiscard]] std::filesystem::path state_file(Branch branch, std::size_t index) const {
        char name[48];
        std::snprintf(name, sizeof name, "%s-%04zu.chk", branch_name(branch).data(), index);
        return directory_ / name;
    }

    /// Records a finished point: its final state (the sampler, with the caller's `run` entries)
    /// and then its journal entry. Safe to call from several threads.
    template <class Sampler>
    void record(const IsothermPoint& point, const Sampler& sampler, const CheckpointIdentity& run) {
        const std::lock_guard lock(mutex_);
        io::save_checkpoint(sampler, state_file(point.branch, point.index), run);
        points_.push_back(point);
        write();
    }

private:
    static constexpr std::uint32_t identity_tag = section_tag("IDNT");
    static constexpr std::uint32_t points_tag = section_tag("PNTS");

    void write() const {
        SectionWriter w(isotherm_journal_format);
        w.put_text(identity_tag, identity_.text());
        std::vector<double> numbers;
        for (const IsothermPoint& p : points_) {
            const auto n = p.numbers();
            numbers.insert(numbers.end(), n.begin(), n.end());
        }
        w.put(points_tag, std::span<const double>(numbers));
        w.write(file());
    }
    void load() {
        const SectionReader r(file(), isotherm_journal_format);
        const std::string difference =
            identity_.mismatch(CheckpointIdentity::parse(r.get_text(identity_tag)));
        if (!difference.empty())
            r.fail("the journal of another sweep: " + difference);
        const auto numbers = r.get<double>(points_tag);
        if (numbers.size() % IsothermPoint::field_count != 0)
            r.fail("section 'PNTS' holds " + std::to_string(numbers.size()) +
                   " numbers, not whole points");
        std::vector<IsothermPoint> points;
        for (std::size_t at = 0; at < numbers.size(); at += IsothermPoint::field_count) {
            try {
                points.push_back(IsothermPoint::from_numbers(
                    std::span<const double>(numbers).subspan(at, IsothermPoint::field_count)));
            } catch (const InvalidParameter& e) {
                r.fail("point " + std::to_string(points.size()) + ": " + e.what());
            }
        }
        points_ = std::move(points);
    }

    std::filesystem::path directory_;
    CheckpointIdentity identity_;
    std::vector<IsothermPoint> points_;
    mutable std::mutex mutex_;
};

} // namespace asperity::mc::analysis

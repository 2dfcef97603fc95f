#pragma once
// Reads a LAMMPS data file of atom_style sphere (see lammps_data.hpp for the columns). Accepts
// `#` comments anywhere, blank lines, the `Atoms # sphere` style hint, optional image flags and
// an optional Velocities section (matched by atom-ID); skips a Masses section. Refused as
// LAMMPS's read_data refuses them: an atom-ID < 1 ("Invalid atom ID") or given twice, an atom
// outside the box bounds ("Did not assign all atoms correctly"; periodic images belong in the
// image flags, not in the coordinates). Also refused: a non-finite or non-positive diameter or
// density, a non-finite velocity, an atom count the file is too short to hold (checked before
// anything is allocated), another atom style, a tilted box, a count mismatch, an unparsable
// number. Every error is a FileError naming the file, the line and, for an atom, its ID.
#include "asperity/core/error.hpp"
#include "asperity/dem/io/detail/input_file.hpp"
#include "asperity/dem/io/lammps_data.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace asperity::dem::io {

namespace detail {

class LammpsLines {
public:
    explicit LammpsLines(const std::filesystem::path& path)
        : path_(path), size_(input_file_size(path, "LAMMPS data file")), in_(path) {
        if (!in_)
            throw FileError("asperity: cannot open LAMMPS data file '" + path.string() + "'");
        std::getline(in_, title_); // the first line is always the title
        line_number_ = 1;
    }
    [[nodiscard]] const std::string& title() const noexcept { return title_; }
    /// Size in bytes, none for a pipe or device.
    [[nodiscard]] std::optional<std::uintmax_t> size() const noexcept { return size_; }

    /// Next line without its comment, split into tokens; false at end of file. `comment`
    /// receives the comment text (for the `Atoms # sphere` style hint).
    bool next(std::vector<std::string_view>& tokens, std::string& comment) {
        if (!std::getline(in_, line_))
            return false;
        ++line_number_;
        comment.clear();
        if (const auto hash = line_.find('#'); hash != std::string::npos) {
            comment = line_.substr(hash + 1);
            line_.resize(hash);
        }
        tokens.clear();
        std::string_view rest(line_);
        while (!rest.empty()) {
            const auto start = rest.find_first_not_of(" \t\r");
            if (start == std::string_view::npos)
                break;
            rest.remove_prefix(start);
            const auto end = rest.find_first_of(" \t\r");
            tokens.push_back(rest.substr(0, end));
            rest.remove_prefix(end == std::string_view::npos ? rest.size() : end);
        }
        return true;
    }

    [[noreturn]] void fail(const std::string& problem) const {
        throw FileError("asperity: LAMMPS data file '" + path_.string() + "', line " +
                        std::to_string(line_number_) + ": " + problem);
    }

    template <class T>
    T number(std::string_view token, const char* what) const {
        if (!token.empty() && token.front() == '+')
            token.remove_prefix(1);
        T value{};
        const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
        if (error != std::errc() || end != token.data() + token.size())
            fail(std::string("cannot read ") + what + " from '" + std::string(token) + "'");
        return value;
    }

private:
    std::filesystem::path path_;
    std::optional<std::uintmax_t> size_;
    std::ifstream in_;
    std::string title_, line_;
    std::size_t line_number_ = 0;
};

/// The shortest Atoms line of atom_style sphere: 7 one-character columns, 6 separators and
/// the line break. A declared atom count above size / this cannot be in the file.
inline constexpr std::uintmax_t shortest_atom_line = 14;

inline bool starts_section(const std::vector<std::string_view>& tokens) {
    const char c = tokens.front().front();
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

inline std::string joined(const std::vector<std::string_view>& tokens) {
    std::string s;
    for (const auto t : tokens) {
        if (!s.empty())
            s.push_back(' ');
        s.append(t);
    }
    return s;
}

} // namespace detail

[[nodiscard]] inline LammpsData read_lammps_data(const std::filesystem::path& path) {
    detail::LammpsLines lines(path);
    LammpsData data;
    data.title = lines.title();
    std::vector<std::string_view> t;
    std::string comment;
    long long declared_atoms = -1;
    bool box[3] = {false, false, false};
    std::string section;
    bool image_columns_known = false;
    std::unordered_map<std::int64_t, std::size_t> index_of_id;
    std::vector<char> has_velocity;

    while (lines.next(t, comment)) {
        if (t.empty())
            continue;
        if (detail::starts_section(t)) {
            section = detail::joined(t);
            if (section == "Atoms") {
                std::istringstream hint(comment);
                std::string style;
                hint >> style;
                if (!style.empty() && style != "sphere")
                    lines.fail("atom style '" + style + "' is not supported (need sphere)");
                if (declared_atoms < 0)
                    lines.fail("Atoms section before the 'atoms' header line");
                if (!box[0] || !box[1] || !box[2])
                    lines.fail("Atoms section before the box bounds (xlo xhi, ylo yhi, zlo zhi)");
                // Bounded by the file size above; a pipe has no size: grow as read.
                if (lines.size())
                    data.atoms.reserve(static_cast<std::size_t>(declared_atoms));
            } else if (section == "Velocities") {
                has_velocity.assign(data.atoms.size(), 0);
                data.has_velocities = true;
            } else if (section != "Masses") {
                lines.fail("unsupported section '" + section + "'");
            }
            continue;
        }
        if (section.empty()) { // header
            // The keyword follows the numbers: 1 ("atoms"), 2 (box bounds) or 3 (tilt).
            const std::size_t numbers = t.size() == 4 ? 2 : t.size() == 6 ? 3 : 1;
            const std::string keyword = detail::joined({t.begin() + numbers, t.end()});
            if (t.size() == 2 && keyword == "atoms") {
                declared_atoms = lines.number<long long>(t[0], "the atom count");
                if (declared_atoms < 0)
                    lines.fail("negative atom count");
                const auto most = lines.size().value_or(0) / detail::shortest_atom_line;
                if (lines.size() && static_cast<std::uintmax_t>(declared_atoms) > most)
                    lines.fail("too large: the header declares " + std::to_string(declared_atoms) +
                               " atoms (" +
                               detail::gigabytes(static_cast<double>(declared_atoms) *
                                                 static_cast<double>(sizeof(LammpsAtom))) +
                               " in memory), but a file of " + std::to_string(*lines.size()) +
                               " bytes holds at most " + std::to_string(most) + " Atoms lines");
            } else if (t.size() == 3 && keyword == "atom types") {
                data.atom_types = lines.number<int>(t[0], "the number of atom types");
                if (data.atom_types < 1)
                    lines.fail("need at least one atom type");
            } else if (t.size() == 4 &&
                       (keyword == "xlo xhi" || keyword == "ylo yhi" || keyword == "zlo zhi")) {
                const int axis = keyword[0] - 'x';
                data.lo[axis] = lines.number<double>(t[0], "a box bound");
                data.hi[axis] = lines.number<double>(t[1], "a box bound");
                if (!(data.hi[axis] > data.lo[axis]))
                    lines.fail("box bound hi <= lo on axis " + std::string(1, keyword[0]));
                box[axis] = true;
            } else if (t.size() == 6 && keyword == "xy xz yz") {
                for (int k = 0; k < 3; ++k)
                    if (lines.number<double>(t[k], "a tilt factor") != 0.0)
                        lines.fail("triclinic (tilted) boxes are not supported");
            } else {
                lines.fail("unsupported header line '" + detail::joined(t) + "'");
            }
        } else if (section == "Atoms") {
            if (!image_columns_known) {
                if (t.size() != 7 && t.size() != 10)
                    lines.fail("atom_style sphere needs 7 or 10 columns, found " +
                               std::to_string(t.size()));
                data.has_images = t.size() == 10;
                image_columns_known = true;
            } else if (t.size() != (data.has_images ? 10u : 7u)) {
                lines.fail("inconsistent column count " + std::to_string(t.size()));
            }
            LammpsAtom a;
            a.id = lines.number<std::int64_t>(t[0], "the atom-ID");
            const std::string atom = "atom-ID " + std::to_string(a.id);
            if (a.id < 1)
                lines.fail("invalid " + atom + ": atom-IDs are positive (LAMMPS: Invalid atom ID)");
            a.type = lines.number<int>(t[1], "the atom type");
            if (a.type < 1 || a.type > data.atom_types)
                lines.fail(atom + ": atom type " + std::to_string(a.type) + " outside [1, " +
                           std::to_string(data.atom_types) + "]");
            a.diameter = lines.number<double>(t[2], "the diameter");
            a.density = lines.number<double>(t[3], "the density");
            if (!(a.diameter > 0.0) || !(a.density > 0.0) || !std::isfinite(a.diameter) ||
                !std::isfinite(a.density))
                lines.fail(atom + ": diameter and density must be finite and positive, not " +
                           std::string(t[2]) + " and " + std::string(t[3]));
            for (int k = 0; k < 3; ++k) {
                a.position[k] = lines.number<double>(t[4 + k], "a coordinate");
                if (!(data.lo[k] <= a.position[k] && a.position[k] <= data.hi[k]))
                    lines.fail(atom + ": " + std::string(1, char('x' + k)) + " = " +
                               std::string(t[4 + k]) + " lies outside the box [" +
                               detail::number_text(data.lo[k]) + ", " +
                               detail::number_text(data.hi[k]) +
                               "] (LAMMPS: Did not assign all atoms correctly)");
            }
            if (data.has_images)
                for (int k = 0; k < 3; ++k)
                    a.image[k] = lines.number<int>(t[7 + k], "an image flag");
            if (!index_of_id.emplace(a.id, data.atoms.size()).second)
                lines.fail("duplicate " + atom);
            data.atoms.push_back(a);
        } else if (section == "Velocities") {
            if (t.size() != 7)
                lines.fail("Velocities of atom_style sphere need 7 columns (id vx vy vz wx wy "
                           "wz), found " +
                           std::to_string(t.size()));
            const auto id = lines.number<std::int64_t>(t[0], "the atom-ID");
            const auto it = index_of_id.find(id);
            if (it == index_of_id.end())
                lines.fail("velocity for unknown atom-ID " + std::to_string(id));
            LammpsAtom& a = data.atoms[it->second];
            for (int k = 0; k < 3; ++k) {
                a.velocity[k] = lines.number<double>(t[1 + k], "a velocity");
                a.angular_velocity[k] = lines.number<double>(t[4 + k], "an angular velocity");
                if (!std::isfinite(a.velocity[k]) || !std::isfinite(a.angular_velocity[k]))
                    lines.fail("non-finite velocity of atom-ID " + std::to_string(id));
            }
            if (has_velocity[it->second])
                lines.fail("second velocity line for atom-ID " + std::to_string(id));
            has_velocity[it->second] = 1;
        }
    }
    if (declared_atoms < 0)
        lines.fail("no 'atoms' header line");
    if (static_cast<long long>(data.atoms.size()) != declared_atoms)
        lines.fail("header declares " + std::to_string(declared_atoms) + " atoms, Atoms has " +
                   std::to_string(data.atoms.size()));
    if (data.has_velocities)
        for (std::size_t k = 0; k < has_velocity.size(); ++k)
            if (!has_velocity[k])
                lines.fail("no velocity for atom-ID " + std::to_string(data.atoms[k].id));
    return data;
}

} // namespace asperity::dem::io

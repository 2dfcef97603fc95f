// LAMMPS data files: an exact round trip (every double bit for bit), the layouts LAMMPS itself
// writes (comments, `Atoms # sphere`, optional image flags, Velocities with angular velocities
// as 7 columns), and clear errors for files we cannot use.
#include "asperity/dem/io/lammps_data_reader.hpp"
#include "asperity/dem/io/lammps_data_writer.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <random>

using namespace asperity;
using namespace asperity::dem;
using namespace asperity::dem::io;

namespace {
std::filesystem::path scratch(const std::string& name) {
    return std::filesystem::temp_directory_path() / ("asperity_lammps_" + name);
}
void write_text(const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p) << text;
}
std::string error_of(const std::filesystem::path& p) {
    try {
        (void)read_lammps_data(p);
    } catch (const FileError& e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST_CASE("write then read reproduces every field bit for bit") {
    std::mt19937_64 g(42);
    std::uniform_real_distribution<double> u(-1.0, 1.0); // values only need to be arbitrary
    LammpsData data;
    data.lo = Vec3(-1e-3, 0.0, 0.0);
    data.hi = Vec3(0.0132, 0.0132, 0.0594);
    data.atom_types = 2;
    data.has_images = true;
    data.has_velocities = true;
    for (int k = 0; k < 50; ++k) {
        LammpsAtom a;
        a.id = 100 - k; // ids need not be ordered
        a.type = 1 + k % 2;
        a.diameter = 1.2e-3 * (1.0 + 0.1 * u(g));
        a.density = 7900.0 + u(g);
        // Anywhere in the box (the reader refuses atoms outside it).
        a.position =
            data.lo +
            (data.hi - data.lo).cwiseProduct(Vec3(u(g), u(g), u(g)) * 0.5 + Vec3::Constant(0.5));
        a.image = Eigen::Vector3i(k % 3 - 1, 0, 2);
        a.velocity = Vec3(u(g), u(g), u(g)) * 1e-4;
        a.angular_velocity = Vec3(u(g), u(g), u(g)) * 10.0;
        data.atoms.push_back(a);
    }
    const auto path = scratch("roundtrip.data");
    write_lammps_data(path, data);
    const LammpsData back = read_lammps_data(path);
    CHECK(back.lo == data.lo);
    CHECK(back.hi == data.hi);
    CHECK(back.atom_types == 2);
    REQUIRE(back.atoms.size() == data.atoms.size());
    for (std::size_t k = 0; k < data.atoms.size(); ++k) {
        const auto &a = data.atoms[k], &b = back.atoms[k];
        CHECK(a.id == b.id);
        CHECK(a.type == b.type);
        CHECK(a.diameter == b.diameter);
        CHECK(a.density == b.density);
        CHECK(a.position == b.position);
        CHECK(a.image == b.image);
        CHECK(a.velocity == b.velocity);
        CHECK(a.angular_velocity == b.angular_velocity);
    }
    CHECK(!std::filesystem::exists(path.string() + ".tmp"));
}

TEST_CASE("reads the layout LAMMPS write_data produces, with comments and no image flags") {
    const auto path = scratch("lammps_style.data");
    write_text(path, "LAMMPS data file via write_data, version 29 Sep 2021, timestep = 82000\n"
                     "\n"
                     "3 atoms   # a comment\n"
                     "1 atom types\n"
                     "\n"
                     "0 0.0132 xlo xhi\n"
                     "0 0.0132 ylo yhi\n"
                     "0 0.0594 zlo zhi\n"
                     "\n"
                     "Atoms # sphere\n"
                     "\n"
                     "3 1 0.0012 7900 1e-3 2e-3 6e-4\n"
                     "# a comment line\n"
                     "1 1 0.0012 7900 +5e-3 2e-3 6e-4\n"
                     "2 1 0.0012 7900 9e-3 2e-3 6e-4\n"
                     "\n"
                     "Velocities\n"
                     "\n"
                     "1 0.1 0.2 0.3 4 5 6\n"
                     "2 0 0 0 0 0 0\n"
                     "3 -0.1 -0.2 -0.3 -4 -5 -6\n");
    const LammpsData d = read_lammps_data(path);
    REQUIRE(d.atoms.size() == 3);
    CHECK(!d.has_images);
    CHECK(d.has_velocities);
    CHECK(d.atoms[0].id == 3);
    CHECK(d.atoms[1].position.x() == 5e-3);
    // Velocities are matched by atom-ID, not by line order; columns 5-7 are omega.
    CHECK(d.atoms[1].velocity == Vec3(0.1, 0.2, 0.3));
    CHECK(d.atoms[1].angular_velocity == Vec3(4, 5, 6));
    CHECK(d.atoms[0].angular_velocity == Vec3(-4, -5, -6));

    ParticleStore store;
    d.add_to(store);
    REQUIRE(store.owned_count() == 3);
    CHECK(store.radius(0) == 0.6e-3);
    const double volume = 4.0 / 3.0 * std::numbers::pi * 0.6e-3 * 0.6e-3 * 0.6e-3;
    CHECK(store.mass(0) == doctest::Approx(7900 * volume).epsilon(1e-15));
    CHECK(store.angular_velocity(1) == Vec3(4, 5, 6));
    const LammpsData back = LammpsData::from(store, d.lo, d.hi);
    CHECK(back.atoms[2].density == doctest::Approx(7900).epsilon(1e-15));
}

TEST_CASE("replication tiles the box and renumbers the atoms") {
    LammpsData d;
    d.hi = Vec3(1, 2, 3);
    d.atoms.push_back({7, 1, 0.1, 1000, Vec3(0.5, 0.5, 0.5), Eigen::Vector3i(1, 0, 0), Vec3::Zero(),
                       Vec3::Zero()});
    const LammpsData r = d.replicated(3, 3, 1);
    REQUIRE(r.atoms.size() == 9);
    CHECK(r.hi == Vec3(3, 6, 3));
    CHECK(r.atoms[8].position == Vec3(2.5, 4.5, 0.5));
    CHECK(r.atoms[8].id == 9);
    CHECK(r.atoms[8].image == Eigen::Vector3i::Zero());
    CHECK_THROWS_AS((void)d.replicated(0, 1, 1), InvalidParameter);
}

TEST_CASE("files we cannot use are refused with the line and the reason") {
    const std::string head = "title\n\n2 atoms\n1 atom types\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo "
                             "zhi\n\n";
    const auto path = scratch("bad.data");
    write_text(path, head + "Atoms # atomic\n\n1 1 0 0 0\n");
    CHECK(error_of(path).find("atom style 'atomic'") != std::string::npos);
    write_text(path, head + "Atoms # sphere\n\n1 1 0.1 1000 0.5 0.5 0.5\n");
    CHECK(error_of(path).find("declares 2 atoms") != std::string::npos);
    write_text(path, head + "Atoms\n\n1 1 0.1 1000 0.5 0.5 0.5\n2 1 0.1 1000 0.5 zero 0.5\n");
    CHECK(error_of(path).find("line 12: cannot read a coordinate from 'zero'") !=
          std::string::npos);
    write_text(path, head + "Atoms\n\n1 1 0.1 1000 0.5 0.5 0.5\n1 1 0.1 1000 0.5 0.5 0.5\n");
    CHECK(error_of(path).find("duplicate atom-ID 1") != std::string::npos);
    write_text(path, head + "Atoms\n\n1 1 -0.1 1000 0.5 0.5 0.5\n2 1 0.1 1000 0.5 0.5 0.5\n");
    CHECK(error_of(path).find("positive") != std::string::npos);
    write_text(path, head + "Atoms\n\n1 1 0.1 1000 0.5 0.5 0.5\n2 1 0.1 1000 0.5 0.5 0.5\n\n"
                            "Velocities\n\n1 0 0 0 0 0 0\n");
    CHECK(error_of(path).find("no velocity for atom-ID 2") != std::string::npos);
    write_text(path, head + "Atoms\n\n1 2 0.1 1000 0.5 0.5 0.5\n");
    CHECK(error_of(path).find("atom type 2 outside [1, 1]") != std::string::npos);
    CHECK(error_of(scratch("missing.data")).find("cannot open") != std::string::npos);
}

TEST_CASE("as LAMMPS read_data: atom-IDs below 1 and atoms outside the box are refused") {
    const std::string head = "title\n\n2 atoms\n1 atom types\n0 1 xlo xhi\n0 1 ylo yhi\n0 2 zlo "
                             "zhi\n\nAtoms\n\n1 1 0.1 1000 0.5 0.5 0.5\n";
    const auto path = scratch("lammps_checks.data");
    const auto error_for = [&](const std::string& second_atom) {
        write_text(path, head + second_atom + "\n");
        return error_of(path);
    };
    // The second atom is on line 12.
    CHECK(error_for("0 1 0.1 1000 0.5 0.5 0.5").find("line 12: invalid atom-ID 0") !=
          std::string::npos);
    CHECK(error_for("-3 1 0.1 1000 0.5 0.5 0.5").find("line 12: invalid atom-ID -3") !=
          std::string::npos);
    CHECK(error_for("1 1 0.1 1000 0.5 0.5 0.5").find("line 12: duplicate atom-ID 1") !=
          std::string::npos);
    const std::string outside = error_for("2 1 0.1 1000 0.5 0.5 2.0001");
    CHECK(outside.find("line 12: atom-ID 2: z = 2.0001 lies outside the box [0, 2]") !=
          std::string::npos);
    CHECK(error_for("2 1 0.1 1000 -1e-9 0.5 0.5").find("atom-ID 2: x = -1e-9 lies outside") !=
          std::string::npos);
    CHECK(error_for("2 1 0.1 1000 0.5 nan 0.5").find("atom-ID 2: y = nan lies outside") !=
          std::string::npos);
    CHECK(error_for("2 1 inf 1000 0.5 0.5 0.5")
              .find("atom-ID 2: diameter and density must be "
                    "finite") != std::string::npos);
    // On the bounds is inside: both atoms read.
    write_text(path, head + "2 1 0.1 1000 1 0 2\n");
    CHECK(read_lammps_data(path).atoms.at(1).position == Vec3(1, 0, 2));
    write_text(path, head + "2 1 0.1 1000 1 0 2\n\nVelocities\n\n1 0 0 0 0 0 0\n2 inf 0 0 0 0 "
                            "0\n");
    CHECK(error_of(path).find("non-finite velocity of atom-ID 2") != std::string::npos);
    write_text(path, head + "2 1 0.1 1000 1 0 2\n\nVelocities\n\n1 0 0 0 0 0 0\n1 0 0 0 0 0 "
                            "0\n");
    CHECK(error_of(path).find("second velocity line for atom-ID 1") != std::string::npos);
}

TEST_CASE("an atom count the file cannot hold is refused before anything is allocated") {
    const auto path = scratch("lammps_huge.data");
    const std::string tail =
        " atoms\n1 atom types\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\nAtoms\n\n";
    write_text(path, "title\n\n1000000000000" + tail);
    const std::uintmax_t size = std::filesystem::file_size(path);
    const std::string error = error_of(path);
    CHECK(error.find("line 3: too large: the header declares 1000000000000 atoms") !=
          std::string::npos);
    // The bound is the file size over the shortest Atoms line, 14 bytes ("1 1 1 1 0 0 0\n").
    CHECK(error.find("holds at most " + std::to_string(size / 14) + " Atoms lines") !=
          std::string::npos);
    // The shortest valid line exactly: one atom in 14 bytes more is still accepted.
    write_text(path, "title\n\n1" + tail + "1 1 1 1 0 0 0\n");
    CHECK(read_lammps_data(path).atoms.size() == 1);
    // A directory is named as one, not read as an empty file.
    CHECK(error_of(std::filesystem::temp_directory_path()).find("is a directory") !=
          std::string::npos);
}

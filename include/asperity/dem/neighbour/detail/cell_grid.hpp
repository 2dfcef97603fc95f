#pragma once
// Linked-cell binning shared by CellList and VerletList, built for polydisperse packings.
//
// Cells have the edge h = 2 R_median + range + skin (at least; stretched so that an integer
// number fills each periodic axis). The particles are counting-sorted by cell into flat arrays
// (positions, radii, types, ids: the search streams them contiguously), and each unordered pair
// is searched from ONE side:
//  - a "small" particle, whose cut-off 2 R_i + range + skin fits in one cell edge on every axis,
//    pairs with the small particles of its own cell that follow it and of the 13 cells of a
//    half stencil (the forward neighbours), the classic half-shell search;
//  - any other particle looks for partners no larger than itself (the lower slot on ties)
//    within its own stencil reach k = ceil((2 R_i + range + skin) / h) cells each way.
// Since "small" depends only on the radius, a pair with a large member is found from its larger
// member, and a pair of small ones from the half stencil. A monodisperse packing searches 14
// cells per particle; a particle 10x the median reaches ~10 cells each way, but such particles
// are few, and small particles never pay for the large ones. A periodic axis with fewer than
// three cells has no distinct forward and backward neighbours: then every particle searches
// its full reach. Cell counts on open axes follow the particles' bounding box and are capped at
// ~4 cells per particle (the cells grow for a very sparse system), so memory stays O(N).
//
// The list depends only on the set of pairs (HalfListAssembler sorts the rows), so splitting
// the cells over threads changes nothing in it. All buffers are reused between builds.
#include "asperity/core/parallel.hpp"
#include "asperity/dem/boundary/periodic.hpp"
#include "asperity/dem/neighbour/detail/half_list_builder.hpp"
#include "asperity/dem/particles/bounding_box.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

namespace asperity::dem::detail {

/// Boundaries whose minimum image is known to subtract exactly +-(hi - lo) per periodic axis.
template <class Boundary>
inline constexpr bool is_periodic_box = false;
template <Axis... A>
inline constexpr bool is_periodic_box<Periodic<A...>> = true;

class CellGrid {
public:
    /// Bins the particles and finds every listed pair (listed_pair) into `out`, splitting the
    /// cells over `threads` threads (OpenMP; the result does not depend on the thread count).
    template <class Boundary>
    void find_pairs(const ParticleStore& p, const Boundary& boundary, const PairCutoff& cutoff,
                    double skin, HalfListAssembler& out, std::size_t threads = 1) {
        const std::size_t n = p.total_count();
        // Below a few thousand particles a thread team costs more than it saves.
        const std::size_t team = n < 4096 ? 1 : std::max<std::size_t>(threads, 1);
        out.clear(team);
        if (n == 0)
            return;
        bin(p, boundary, cutoff, skin);
        const std::size_t cells = start_.size() - 1;
        if (team == 1) {
            search(boundary, cutoff, skin, 0, cells, out.buffer(0));
            return;
        }
        ASPERITY_OMP_PARALLEL(static_cast<int>(team)) {
            const auto t = static_cast<std::size_t>(parallel::thread_number());
            const auto nt = static_cast<std::size_t>(parallel::thread_count());
            // Cells split where the particle count crosses t n / nt: equal shares of particles.
            const auto first_cell = [&](std::size_t k) {
                if (k == nt)
                    return cells;
                const auto at = std::lower_bound(start_.begin(), start_.end(),
                                                 static_cast<std::uint32_t>(k * n / nt));
                return static_cast<std::size_t>(at - start_.begin());
            };
            search(boundary, cutoff, skin, first_cell(t), first_cell(t + 1), out.buffer(t));
        }
    }

    [[nodiscard]] std::size_t bytes() const noexcept {
        return (start_.capacity() + cursor_.capacity() + cell_of_.capacity() + index_.capacity() +
                type_.capacity()) *
                   sizeof(std::uint32_t) +
               (x_.capacity()) * sizeof(Vec3) +
               (radius_.capacity() + radii_.capacity()) * sizeof(double) + free_.capacity() +
               small_.capacity();
    }

private:
    [[nodiscard]] int wrapped(int c, int a) const noexcept {
        if (!periodic_[a])
            return c;
        c %= dims_[a];
        return c < 0 ? c + dims_[a] : c;
    }
    [[nodiscard]] std::size_t linear(int cx, int cy, int cz) const noexcept {
        return (static_cast<std::size_t>(cz) * dims_[1] + cy) * dims_[0] + cx;
    }
    // Stencil reach of radius r along axis a [cells].
    [[nodiscard]] int reach(double r, double extra, int a) const noexcept {
        return static_cast<int>(std::ceil((2.0 * r + extra) / h_[a]));
    }

    // Records the slots {s, t} when listed_pair would accept the pair: the same expressions, so the
    // same pairs at the boundary of the cut-off.
    template <class Boundary>
    void consider(const Boundary& boundary, const PairCutoff& cutoff, double skin, std::uint32_t s,
                  std::uint32_t t, PairBuffer& out) const {
        if (!free_[s] && !free_[t])
            return;
        const double cut = cutoff.distance(radius_[s], radius_[t], type_[s], type_[t]) + skin;
        if (boundary.minimum_image(x_[s] - x_[t]).squaredNorm() < cut * cut)
            out.push_back({s, t});
    }

    // Turns the found slot pairs into index pairs in the row of the smaller index: once per
    // listed pair rather than once per candidate.
    void orient(PairBuffer& out) const noexcept {
        for (FoundPair& e : out) {
            const std::uint32_t s = e.row, t = e.partner;
            e = index_[s] < index_[t] ? FoundPair{index_[s], index_[t]}
                                      : FoundPair{index_[t], index_[s]};
        }
    }

    // A neighbour cell's slots and, with known images, the image shift of its particles as
    // seen from the current cell.
    struct Range {
        std::uint32_t begin, end;
        Vec3 shift;
        bool shifted;
    };

    // consider() for s and the slots of `r`, the hot loop of the half stencil; writes every
    // candidate at w and advances w past the listed ones (no branch on the distance test).
    // KnownImages: the minimum image of x_s - x_t is x_s - x_t - r.shift (bitwise the value
    // Periodic::minimum_image computes, see bin()); Uniform: every particle is free and small;
    // Mono: one radius and one type, so every cut-off is `mono_cut`.
    template <bool KnownImages, bool Uniform, bool Mono, class Boundary>
    void consider_range(const Boundary& boundary, const PairCutoff& cutoff, double skin,
                        std::uint32_t s, const Range& r, double mono_cut, FoundPair*& w) const {
        const Vec3 x_s = x_[s];
        const double r_s = radius_[s];
        const double* range = cutoff.range_row(type_[s]);
        const bool free_s = free_[s] != 0;
        const auto scan = [&](auto shifted) {
            for (std::uint32_t t = r.begin; t < r.end; ++t) {
                if constexpr (!Uniform)
                    if (!small_[t] || (!free_s && !free_[t]))
                        continue;
                Vec3 d = x_s - x_[t];
                if constexpr (!KnownImages)
                    d = boundary.minimum_image(d);
                else if constexpr (decltype(shifted)::value)
                    d -= r.shift;
                double cut = mono_cut;
                if constexpr (!Mono)
                    cut = r_s + radius_[t] + range[type_[t]] + skin;
                const bool listed = d.squaredNorm() < cut * cut;
                *w = FoundPair{s, t}; // slots; oriented by orient()
                w += listed;
            }
        };
        if (KnownImages && r.shifted)
            scan(std::true_type{});
        else
            scan(std::false_type{});
    }

    template <class Boundary>
    void search(const Boundary& boundary, const PairCutoff& cutoff, double skin,
                std::size_t cell_begin, std::size_t cell_end, PairBuffer& out) const {
        if (known_images_ && uniform_ && mono_)
            search<true, true, true>(boundary, cutoff, skin, cell_begin, cell_end, out);
        else if (known_images_ && uniform_)
            search<true, true, false>(boundary, cutoff, skin, cell_begin, cell_end, out);
        else if (known_images_)
            search<true, false, false>(boundary, cutoff, skin, cell_begin, cell_end, out);
        else
            search<false, false, false>(boundary, cutoff, skin, cell_begin, cell_end, out);
        orient(out);
    }

    template <bool KnownImages, bool Uniform, bool Mono, class Boundary>
    void search(const Boundary& boundary, const PairCutoff& cutoff, double skin,
                std::size_t cell_begin, std::size_t cell_end, PairBuffer& out) const {
        // Forward half of the 26 neighbour offsets (x, y, z).
        static constexpr std::array<std::array<int, 3>, 13> forward = {{{1, 0, 0},
                                                                        {-1, 1, 0},
                                                                        {0, 1, 0},
                                                                        {1, 1, 0},
                                                                        {-1, -1, 1},
                                                                        {0, -1, 1},
                                                                        {1, -1, 1},
                                                                        {-1, 0, 1},
                                                                        {0, 0, 1},
                                                                        {1, 0, 1},
                                                                        {-1, 1, 1},
                                                                        {0, 1, 1},
                                                                        {1, 1, 1}}};
        std::array<std::ptrdiff_t, 13> step{}; // linear offsets of an interior cell's neighbours
        for (std::size_t k = 0; k < forward.size(); ++k)
            step[k] =
                (static_cast<std::ptrdiff_t>(forward[k][2]) * dims_[1] + forward[k][1]) * dims_[0] +
                forward[k][0];
        std::array<Range, 14> ranges{};
        std::array<int, 3> cell{static_cast<int>(cell_begin % dims_[0]),
                                static_cast<int>(cell_begin / dims_[0] % dims_[1]),
                                static_cast<int>(cell_begin / dims_[0] / dims_[1])};
        for (std::size_t c = cell_begin; c < cell_end; ++c, next(cell)) {
            const std::uint32_t begin = start_[c], end = start_[c + 1];
            if (begin == end)
                continue;
            std::size_t used = 1; // ranges[0]: the rest of the own cell
            if (half_stencil_) {
                bool interior = true;
                for (int a = 0; a < 3; ++a)
                    interior = interior && cell[a] > 0 && cell[a] + 1 < dims_[a];
                for (std::size_t k = 0; k < forward.size(); ++k) {
                    Range r{0, 0, Vec3::Zero(), false};
                    std::size_t l = c + static_cast<std::size_t>(step[k]);
                    if (!interior && !neighbour(cell, forward[k], l, r.shift))
                        continue;
                    r.shifted = r.shift != Vec3::Zero();
                    r.begin = start_[l];
                    r.end = start_[l + 1];
                    if (r.begin != r.end)
                        ranges[used++] = r;
                }
            }
            std::size_t candidates = end - begin;
            for (std::size_t k = 1; k < used; ++k)
                candidates += ranges[k].end - ranges[k].begin;
            for (std::uint32_t s = begin; s < end; ++s) {
                if (!Uniform && !small_[s]) {
                    search_reach(boundary, cutoff, skin, s, cell, out);
                    continue;
                }
                ranges[0] = {s + 1, end, Vec3::Zero(), false};
                FoundPair* w = out.reserve_more(candidates);
                for (std::size_t k = 0; k < used; ++k)
                    consider_range<KnownImages, Uniform, Mono>(boundary, cutoff, skin, s, ranges[k],
                                                               mono_cut_, w);
                out.commit(w);
            }
        }
    }

    // Advances cell coordinates in linear order.
    void next(std::array<int, 3>& cell) const noexcept {
        if (++cell[0] < dims_[0])
            return;
        cell[0] = 0;
        if (++cell[1] < dims_[1])
            return;
        cell[1] = 0;
        ++cell[2];
    }

    // The neighbour of `cell` at offset o (each component -1, 0 or 1): its linear index and the
    // image shift (+-L through a periodic face). False when it lies beyond an open face.
    bool neighbour(const std::array<int, 3>& cell, const std::array<int, 3>& o, std::size_t& l,
                   Vec3& shift) const noexcept {
        std::array<int, 3> nc{};
        for (int a = 0; a < 3; ++a) {
            nc[a] = cell[a] + o[a];
            if (nc[a] >= 0 && nc[a] < dims_[a])
                continue;
            if (!periodic_[a])
                return false;
            // x_s - x_t is about +L when t's cell is across the upper face.
            const double sign = nc[a] < 0 ? -1.0 : 1.0;
            nc[a] -= static_cast<int>(sign) * dims_[a];
            shift[a] = sign * length_[a];
        }
        l = linear(nc[0], nc[1], nc[2]);
        return true;
    }

    // Slot s searches every cell within its reach for partners no larger than itself.
    template <class Boundary>
    void search_reach(const Boundary& boundary, const PairCutoff& cutoff, double skin,
                      std::uint32_t s, const std::array<int, 3>& cell, PairBuffer& out) const {
        const double r_s = radius_[s];
        const double extra = cutoff.max_range() + skin;
        std::array<int, 3> lo_cell{}, count{};
        for (int a = 0; a < 3; ++a) {
            const int k = reach(r_s, extra, a);
            const int c = cell[a];
            if (periodic_[a] && 2 * k + 1 >= dims_[a]) {
                lo_cell[a] = 0;
                count[a] = dims_[a];
            } else if (periodic_[a]) {
                lo_cell[a] = c - k;
                count[a] = 2 * k + 1;
            } else {
                lo_cell[a] = std::max(0, c - k);
                count[a] = std::min(dims_[a] - 1, c + k) - lo_cell[a] + 1;
            }
        }
        for (int dz = 0; dz < count[2]; ++dz) {
            const int cz = wrapped(lo_cell[2] + dz, 2);
            for (int dy = 0; dy < count[1]; ++dy) {
                const int cy = wrapped(lo_cell[1] + dy, 1);
                for (int dx = 0; dx < count[0]; ++dx) {
                    const std::size_t l = linear(wrapped(lo_cell[0] + dx, 0), cy, cz);
                    for (std::uint32_t t = start_[l]; t < start_[l + 1]; ++t) {
                        const double r_t = radius_[t];
                        if (t == s || r_t > r_s || (r_t == r_s && t < s))
                            continue;
                        consider(boundary, cutoff, skin, s, t, out);
                    }
                }
            }
        }
    }

    template <class Boundary>
    void bin(const ParticleStore& p, const Boundary& boundary, const PairCutoff& cutoff,
             double skin) {
        const std::size_t n = p.total_count();
        const auto x = p.positions();
        radii_.assign(p.radii().begin(), p.radii().begin() + n);
        std::nth_element(radii_.begin(), radii_.begin() + n / 2, radii_.end());
        const double extra = cutoff.max_range() + skin;
        const double target = 2.0 * radii_[n / 2] + extra;
        const auto [lo, hi] = bounding_box(x.first(n));
        double edge = target;
        for (;;) {
            std::size_t cells = 1;
            for (int a = 0; a < 3; ++a) {
                periodic_[a] = boundary.is_periodic(a);
                if (periodic_[a]) {
                    lo_[a] = boundary.lo()[a];
                    const double length = boundary.hi()[a] - boundary.lo()[a];
                    dims_[a] = std::max(1, static_cast<int>(std::floor(length / edge)));
                    h_[a] = length / dims_[a];
                } else {
                    lo_[a] = lo[a];
                    dims_[a] = static_cast<int>(std::floor((hi[a] - lo[a]) / edge)) + 1;
                    h_[a] = edge;
                }
                cells *= static_cast<std::size_t>(dims_[a]);
            }
            if (cells <= 4 * n + 64)
                break;
            edge *= 1.5;
        }
        // Known images: with every particle inside the box and >= 5 cells on each periodic
        // axis, |x_s - x_t| < 2 h + round-off <= L / 2 - h / 2 between neighbour cells, unless
        // t's cell lies across the face, where x_s - x_t is beyond +-(L - 2 h - round-off), over
        // L / 2: so Periodic::minimum_image subtracts exactly the shift +-L (or 0) of the cell.
        half_stencil_ = true;
        known_images_ = is_periodic_box<Boundary>;
        for (int a = 0; a < 3; ++a) {
            length_[a] = boundary.hi()[a] - boundary.lo()[a];
            half_stencil_ = half_stencil_ && (!periodic_[a] || dims_[a] >= 3);
            known_images_ = known_images_ && (!periodic_[a] || dims_[a] >= 5);
        }

        // Counting sort by cell (stable: a cell's particles keep their index order).
        const std::size_t cells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
        start_.assign(cells + 1, 0);
        cell_of_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            std::array<int, 3> c{};
            for (int a = 0; a < 3; ++a)
                c[a] = std::clamp(static_cast<int>(std::floor((x[i][a] - lo_[a]) / h_[a])), 0,
                                  dims_[a] - 1);
            cell_of_[i] = static_cast<std::uint32_t>(linear(c[0], c[1], c[2]));
            ++start_[cell_of_[i] + 1];
        }
        for (std::size_t c = 0; c < cells; ++c)
            start_[c + 1] += start_[c];
        cursor_.assign(start_.begin(), start_.end() - 1);
        x_.resize(n);
        radius_.resize(n);
        type_.resize(n);
        index_.resize(n);
        free_.resize(n);
        small_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t s = cursor_[cell_of_[i]]++;
            const auto pi = static_cast<ParticleStore::Index>(i);
            x_[s] = x[i];
            radius_[s] = p.radius(pi);
            type_[s] = p.type(pi);
            index_[s] = pi;
            free_[s] = p.is_free(pi);
            for (int a = 0; a < 3; ++a)
                known_images_ =
                    known_images_ &&
                    (!periodic_[a] || (x[i][a] >= boundary.lo()[a] && x[i][a] < boundary.hi()[a]));
        }
        // Small (half stencil) iff the reach is one cell on every axis; radii repeat in runs
        // (monodisperse, few sizes), so the reach is recomputed only when the radius changes.
        double last_radius = -1.0;
        bool last_small = false;
        uniform_ = half_stencil_;
        mono_ = true;
        for (std::size_t s = 0; s < n; ++s) {
            if (radius_[s] != last_radius) {
                last_radius = radius_[s];
                last_small = half_stencil_ && reach(last_radius, extra, 0) == 1 &&
                             reach(last_radius, extra, 1) == 1 && reach(last_radius, extra, 2) == 1;
            }
            small_[s] = last_small;
            uniform_ = uniform_ && last_small && free_[s];
            mono_ = mono_ && radius_[s] == radius_[0] && type_[s] == type_[0];
        }
        mono_cut_ = cutoff.distance(radius_[0], radius_[0], type_[0], type_[0]) + skin;
    }

    std::array<int, 3> dims_{1, 1, 1};
    std::array<bool, 3> periodic_{};
    bool half_stencil_ = false; // small particles search the half stencil
    bool known_images_ = false; // see bin()
    bool uniform_ = false;      // every particle is small and free
    bool mono_ = false;         // one radius and one type: every cut-off is mono_cut_
    double mono_cut_ = 0.0;
    Vec3 lo_ = Vec3::Zero();
    Vec3 length_ = Vec3::Zero();
    Vec3 h_ = Vec3::Ones();
    // Cell c holds the slots [start_[c], start_[c + 1]); per slot (cell-sorted) copies of the
    // particle data and its index in the store.
    std::vector<std::uint32_t> start_, cursor_, cell_of_, index_, type_;
    std::vector<Vec3> x_;
    std::vector<double> radius_, radii_;
    std::vector<std::uint8_t> free_, small_;
};

} // namespace asperity::dem::detail

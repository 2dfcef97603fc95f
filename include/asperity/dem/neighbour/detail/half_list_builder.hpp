#pragma once
// Shared by the neighbour structures: the pair-acceptance rule and the assembly of found pairs
// into a sorted CSR HalfPairList (pair stored in the row of the smaller index, rows ascending).
#include "asperity/dem/neighbour/half_pair_list.hpp"
#include "asperity/dem/neighbour/pair_cutoff.hpp"
#include "asperity/dem/particles/particle_store.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace asperity::dem::detail {

/// Whether i and j (distinct) belong in a list with this skin [m]; `branch` is the
/// minimum-image x_i - x_j.
[[nodiscard]] inline bool listed_pair(const ParticleStore& p, const PairCutoff& c, double skin,
                                      ParticleStore::Index i, ParticleStore::Index j,
                                      const Vec3& branch) noexcept {
    if (!p.is_free(i) && !p.is_free(j))
        return false;
    const double cut = c.distance(p.radius(i), p.radius(j), p.type(i), p.type(j)) + skin;
    return branch.squaredNorm() < cut * cut;
}

/// A found pair: `row` is the particle with the smaller index.
struct FoundPair {
    std::uint32_t row;
    std::uint32_t partner;
};

/// A growable array of found pairs whose storage is reused: the search reserves room for all
/// candidates of a particle, then writes the accepted ones without branching.
class PairBuffer {
public:
    [[nodiscard]] std::size_t size() const noexcept { return size_; }
    [[nodiscard]] const FoundPair* begin() const noexcept { return storage_.data(); }
    [[nodiscard]] const FoundPair* end() const noexcept { return storage_.data() + size_; }
    [[nodiscard]] FoundPair* begin() noexcept { return storage_.data(); }
    [[nodiscard]] FoundPair* end() noexcept { return storage_.data() + size_; }
    void clear() noexcept { size_ = 0; }
    /// Room for `extra` more pairs: write them from the returned pointer, then commit(end).
    [[nodiscard]] FoundPair* reserve_more(std::size_t extra) {
        if (size_ + extra > storage_.size())
            storage_.resize(std::max(2 * storage_.size(), size_ + extra));
        return storage_.data() + size_;
    }
    void commit(const FoundPair* end) noexcept {
        size_ = static_cast<std::size_t>(end - storage_.data());
    }
    void push_back(const FoundPair& e) {
        FoundPair* w = reserve_more(1);
        *w = e;
        commit(w + 1);
    }
    [[nodiscard]] std::size_t bytes() const noexcept {
        return storage_.capacity() * sizeof(FoundPair);
    }

private:
    std::vector<FoundPair> storage_; // every element constructed; the first size_ are in use
    std::size_t size_ = 0;
};

/// Collects found pairs (in one buffer per thread, in any order) and assembles the CSR list,
/// which depends only on the set of pairs. Reuses its buffers between builds: no allocation in
/// steady state.
class HalfListAssembler {
public:
    /// Empties the buffers and provides `buffers` of them (one per thread).
    void clear(std::size_t buffers = 1) {
        if (found_.size() < buffers)
            found_.resize(buffers);
        for (auto& f : found_)
            f.clear();
    }
    [[nodiscard]] PairBuffer& buffer(std::size_t t) noexcept { return found_[t]; }
    /// Records the unordered pair {i, j} in buffer 0; each pair must be added once.
    void add(ParticleStore::Index i, ParticleStore::Index j) {
        found_[0].push_back(i < j ? FoundPair{i, j} : FoundPair{j, i});
    }
    void assemble(std::size_t rows, HalfPairList& out) {
        out.offsets.assign(rows + 1, 0);
        std::size_t total = 0;
        for (const auto& f : found_) {
            total += f.size();
            for (const FoundPair& e : f)
                ++out.offsets[e.row + 1];
        }
        for (std::size_t r = 0; r < rows; ++r)
            out.offsets[r + 1] += out.offsets[r];
        out.partners.resize(total);
        cursor_.assign(out.offsets.begin(), out.offsets.end() - 1);
        for (const auto& f : found_)
            for (const FoundPair& e : f)
                out.partners[cursor_[e.row]++] = e.partner;
        std::uint32_t* const partners = out.partners.data();
        for (std::size_t r = 0; r < rows; ++r)
            sort_row(partners + out.offsets[r], partners + out.offsets[r + 1]);
    }
    [[nodiscard]] std::size_t bytes() const noexcept {
        std::size_t b = cursor_.capacity() * sizeof(std::uint32_t);
        for (const auto& f : found_)
            b += f.bytes();
        return b;
    }

private:
    // Rows hold a handful of partners: insertion sort beats std::sort's set-up there.
    static void sort_row(std::uint32_t* begin, std::uint32_t* end) noexcept {
        if (end - begin < 2) // sorted; an empty list's begin may be null (no begin + 1)
            return;
        if (end - begin > 32) {
            std::sort(begin, end);
            return;
        }
        for (std::uint32_t* a = begin + 1; a < end; ++a) {
            const std::uint32_t v = *a;
            std::uint32_t* b = a;
            for (; b > begin && *(b - 1) > v; --b)
                *b = *(b - 1);
            *b = v;
        }
    }

    std::vector<PairBuffer> found_{1};
    std::vector<std::uint32_t> cursor_;
};

} // namespace asperity::dem::detail

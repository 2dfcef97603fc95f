#pragma once
// Two-level factorial designs of experiments (seed ch. 1 §II.C, Table 1.1; notation of
// Montgomery, "Design and Analysis of Experiments"): the full 2^k design and the 2^(k-p)
// fraction built from p generators such as "D = ABC". Factors are the letters A, B, C, ...; the
// first k - p are the base factors, whose levels run through the full 2^(k-p) design in
// standard order (A alternates fastest, Table 1.1), and each of the last p is set by its
// generator to the product of base-factor levels. The defining relation (I = ABCD for D = ABC)
// and the alias structure (A = BCD, AB = CD, ...) follow from the generators. The effects
// estimated from a response vector are in factorial_effects.hpp.
#include "asperity/core/error.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace asperity {

/// A product of factors: an effect (A, AB, ...) or a word of the defining relation, as a set of
/// factors (bit i = letter 'A' + i). Every level is +-1, so X X = I and the product of two words
/// is their symmetric difference.
struct EffectWord {
    std::uint32_t factors = 0;

    /// The number of factors in the product (1: main effect, 2: two-factor interaction).
    [[nodiscard]] int order() const noexcept { return std::popcount(factors); }
    [[nodiscard]] bool contains(int factor) const noexcept { return (factors >> factor) & 1u; }
    /// "I" for the identity, else the letters in alphabetical order ("ABC").
    [[nodiscard]] std::string text() const {
        if (factors == 0)
            return "I";
        std::string letters;
        for (int f = 0; f < 32; ++f)
            if (contains(f))
                letters += static_cast<char>('A' + f);
        return letters;
    }
    [[nodiscard]] static EffectWord of(int factor) noexcept { return {std::uint32_t{1} << factor}; }
    friend EffectWord operator*(EffectWord a, EffectWord b) noexcept {
        return {a.factors ^ b.factors};
    }
    friend bool operator==(EffectWord, EffectWord) = default;
    /// Lower order first, then alphabetical (A < B < AB < AC < BC < ABC).
    friend bool operator<(EffectWord a, EffectWord b) noexcept {
        if (a.order() != b.order())
            return a.order() < b.order();
        return a.text() < b.text();
    }
};

/// A word with a sign: D = -ABC gives I = -ABCD and A = -BCD.
struct SignedWord {
    EffectWord word;
    int sign = 1; ///< +1 or -1
    [[nodiscard]] std::string text() const { return (sign < 0 ? "-" : "") + word.text(); }
    friend bool operator==(const SignedWord&, const SignedWord&) = default;
};

/// Generated factor = sign * (product of base factors).
struct Generator {
    int factor = 0;
    SignedWord product;
    [[nodiscard]] std::string text() const {
        return std::string(1, static_cast<char>('A' + factor)) + "=" + product.text();
    }
};

class FactorialDesign {
public:
    static constexpr int max_factors = 26;      ///< the letters A..Z
    static constexpr int max_base_factors = 20; ///< at most 2^20 runs

    /// The full 2^k design, k in [1, max_base_factors].
    [[nodiscard]] static FactorialDesign full(int k) { return fractional(k, {}); }

    /// The 2^(k-p) fraction, p = generators.size(). Each generator reads "X=WORD" (spaces
    /// allowed, WORD may start with '-'): X is one of the last p letters, each named exactly
    /// once, and WORD two or more distinct base factors (the first k - p letters). Throws
    /// InvalidParameter naming the generator, the offending position and the valid range.
    [[nodiscard]] static FactorialDesign fractional(int k,
                                                    const std::vector<std::string>& generators) {
        if (k < 1 || k > max_factors)
            throw InvalidParameter("factorial design factors k", k,
                                   "[1, " + std::to_string(max_factors) + "]");
        const int p = static_cast<int>(generators.size());
        if (p > k - 1)
            throw InvalidParameter("factorial design generators p", p,
                                   "[0, k - 1] = [0, " + std::to_string(k - 1) + "]");
        if (k - p > max_base_factors)
            throw InvalidParameter("factorial design base factors k - p", k - p,
                                   "[1, " + std::to_string(max_base_factors) + "]");
        FactorialDesign design(k, p);
        for (const auto& text : generators)
            design.generators_.push_back(design.parse_generator(text));
        return design;
    }

    /// "2^k", "2^(k-p): X=WORD, Y=WORD" (e.g. "2^(4-1): D=ABC"); p must match the number of
    /// generators. Throws InvalidParameter naming the text and what is wrong.
    [[nodiscard]] static FactorialDesign parse(std::string_view text) {
        std::string compact;
        for (const char c : text)
            if (!std::isspace(static_cast<unsigned char>(c)))
                compact += c;
        const auto bad = [&](std::size_t position, const std::string& range) {
            return InvalidParameter("factorial design '" + std::string(text) + "' at character",
                                    static_cast<double>(position), range);
        };
        const std::string form = "\"2^k\" or \"2^(k-p): X=WORD, ...\"";
        if (compact.rfind("2^", 0) != 0)
            throw bad(0, form);
        std::size_t at = 2;
        const bool parenthesised = at < compact.size() && compact[at] == '(';
        at += parenthesised ? 1 : 0;
        const auto number = [&]() {
            const std::size_t start = at;
            while (at < compact.size() && std::isdigit(static_cast<unsigned char>(compact[at])))
                ++at;
            if (at == start || at - start > 3)
                throw bad(start, form);
            return std::stoi(compact.substr(start, at - start));
        };
        const int k = number();
        int p = 0;
        if (parenthesised) {
            if (at >= compact.size() || compact[at] != '-')
                throw bad(at, form);
            ++at;
            p = number();
            if (at >= compact.size() || compact[at] != ')')
                throw bad(at, form);
            ++at;
        }
        std::vector<std::string> generators;
        if (at < compact.size()) {
            if (compact[at] != ':')
                throw bad(at, form);
            std::string rest = compact.substr(at + 1);
            for (std::size_t start = 0; start <= rest.size();) {
                const std::size_t comma = std::min(rest.find(',', start), rest.size());
                generators.push_back(rest.substr(start, comma - start));
                start = comma + 1;
            }
        }
        if (static_cast<int>(generators.size()) != p)
            throw InvalidParameter("generators in factorial design '" + std::string(text) + "'",
                                   static_cast<double>(generators.size()),
                                   "exactly p = " + std::to_string(p));
        return fractional(k, generators);
    }

    [[nodiscard]] int factors() const noexcept { return k_; }
    [[nodiscard]] int generated_factors() const noexcept { return p_; }
    [[nodiscard]] int base_factors() const noexcept { return k_ - p_; }
    [[nodiscard]] std::size_t runs() const noexcept { return std::size_t{1} << (k_ - p_); }
    [[nodiscard]] const std::vector<Generator>& generators() const noexcept { return generators_; }

    /// The level (-1 low, +1 high) of `factor` in `run` (0-based, standard order).
    [[nodiscard]] int level(std::size_t run, int factor) const {
        if (factor < base_factors())
            return ((run >> factor) & 1u) ? 1 : -1;
        for (const auto& g : generators_)
            if (g.factor == factor)
                return g.product.sign * sign(run, g.product.word);
        throw InvalidParameter("factor", factor,
                               "[0, k - 1] = [0, " + std::to_string(k_ - 1) + "]");
    }
    /// The sign of the contrast of `word` in `run`: the product of its factors' levels.
    [[nodiscard]] int sign(std::size_t run, EffectWord word) const {
        int s = 1;
        for (int f = 0; f < k_; ++f)
            if (word.contains(f))
                s *= level(run, f);
        return s;
    }

    /// The defining relation: the 2^p - 1 words (products of the generator words X WORD) whose
    /// contrast is constant (+1 or -1) over the fraction, sorted (I = ABCD for D = ABC).
    [[nodiscard]] std::vector<SignedWord> defining_relation() const {
        std::vector<SignedWord> words;
        for (std::uint32_t subset = 1; subset < (std::uint32_t{1} << p_); ++subset) {
            SignedWord w{{}, 1};
            for (int g = 0; g < p_; ++g)
                if ((subset >> g) & 1u) {
                    w.word = w.word * EffectWord::of(generators_[g].factor) *
                             generators_[g].product.word;
                    w.sign *= generators_[g].product.sign;
                }
            words.push_back(w);
        }
        std::sort(words.begin(), words.end(),
                  [](const SignedWord& a, const SignedWord& b) { return a.word < b.word; });
        return words;
    }
    /// "I = ABCD" ("I" alone for a full design).
    [[nodiscard]] std::string defining_relation_text() const {
        std::string text = "I";
        for (const auto& w : defining_relation())
            text += " = " + w.text();
        return text;
    }
    /// The length of the shortest word of the defining relation (IV for D = ABC); 0 for a
    /// full design, where no effect is aliased.
    [[nodiscard]] int resolution() const {
        int shortest = 0;
        for (const auto& w : defining_relation())
            shortest = shortest == 0 ? w.word.order() : std::min(shortest, w.word.order());
        return shortest;
    }
    /// The effects confounded with `word` (word times each word of the defining relation),
    /// sorted: for D = ABC, aliases(A) = {BCD} and aliases(AB) = {CD}.
    [[nodiscard]] std::vector<SignedWord> aliases(EffectWord word) const {
        std::vector<SignedWord> result;
        for (const auto& w : defining_relation())
            result.push_back({word * w.word, w.sign});
        std::sort(result.begin(), result.end(),
                  [](const SignedWord& a, const SignedWord& b) { return a.word < b.word; });
        return result;
    }
    /// "2^3" or "2^(4-1): D=ABC" (what parse() reads).
    [[nodiscard]] std::string text() const {
        if (p_ == 0)
            return "2^" + std::to_string(k_);
        std::string text = "2^(" + std::to_string(k_) + "-" + std::to_string(p_) + "):";
        for (std::size_t g = 0; g < generators_.size(); ++g)
            text += (g ? ", " : " ") + generators_[g].text();
        return text;
    }

private:
    FactorialDesign(int k, int p) : k_(k), p_(p) {}

    [[nodiscard]] Generator parse_generator(const std::string& text) const {
        const auto bad = [&](std::size_t position, const std::string& range) {
            return InvalidParameter("generator '" + text + "' at character",
                                    static_cast<double>(position), range);
        };
        const auto letter = [](int f) { return std::string(1, static_cast<char>('A' + f)); };
        const std::string generated_range =
            p_ == 1 ? letter(k_ - 1) : letter(base_factors()) + ".." + letter(k_ - 1);
        const std::string base_range =
            base_factors() == 1 ? std::string("A") : "A.." + letter(base_factors() - 1);
        std::size_t at = 0;
        const auto skip_spaces = [&]() {
            while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at])))
                ++at;
        };
        skip_spaces();
        Generator g;
        const auto factor_at = [&](std::size_t i) {
            return i < text.size() ? std::toupper(static_cast<unsigned char>(text[i])) - 'A' : -1;
        };
        g.factor = factor_at(at);
        if (g.factor < base_factors() || g.factor >= k_)
            throw bad(at, "a generated factor " + generated_range + " then '='");
        for (const auto& other : generators_)
            if (other.factor == g.factor)
                throw bad(at, "each generated factor " + generated_range + " named once");
        ++at;
        skip_spaces();
        if (at >= text.size() || text[at] != '=')
            throw bad(at, "'=' after the generated factor");
        ++at;
        skip_spaces();
        if (at < text.size() && text[at] == '-') {
            g.product.sign = -1;
            ++at;
        }
        for (skip_spaces(); at < text.size(); ++at, skip_spaces()) {
            const int f = factor_at(at);
            if (f < 0 || f >= base_factors() || !std::isalpha(static_cast<unsigned char>(text[at])))
                throw bad(at, "a base factor " + base_range);
            if (g.product.word.contains(f))
                throw bad(at, "distinct base factors " + base_range + ", each at most once");
            g.product.word = g.product.word * EffectWord::of(f);
        }
        if (g.product.word.order() < 2)
            throw bad(at, "a product of two or more distinct base factors " + base_range);
        return g;
    }

    int k_ = 0;
    int p_ = 0;
    std::vector<Generator> generators_;
};

} // namespace asperity

#pragma once
// The effects estimated from the responses of a two-level factorial design (seed ch. 1 §II.C,
// Table 1.2). As the seed defines it, the effect of a factor is "the average response of the
// runs where it is high minus the average of the runs where it is low"; for an interaction
// word the runs are split by the sign of its contrast (the product of its factors' levels):
//   effect(W) = mean(y | W = +1) - mean(y | W = -1) = (2 / N) sum_runs sign_W(run) y(run).
// It is twice the coefficient of the word in the fitted model y = b0 + sum_W b_W x_W. In a
// fraction, the contrast of a word is also that of each of its aliases, so the number is the
// sum of their effects (with the alias signs); the estimate says which words it stands for.
#include "asperity/core/error.hpp"
#include "asperity/core/factorial_design.hpp"

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace asperity {

/// The effect of `word` from the responses, one per run in the design's run order (units of
/// the response). Throws InvalidParameter when responses.size() != design.runs().
[[nodiscard]] inline double factorial_effect(const FactorialDesign& design, EffectWord word,
                                             std::span<const double> responses) {
    if (responses.size() != design.runs())
        throw InvalidParameter("responses", static_cast<double>(responses.size()),
                               "exactly one per run: " + std::to_string(design.runs()));
    double sum = 0.0;
    for (std::size_t run = 0; run < responses.size(); ++run)
        sum += design.sign(run, word) * responses[run];
    return 2.0 * sum / static_cast<double>(responses.size());
}

/// One estimated effect and the effects it is confounded with.
struct EstimatedEffect {
    EffectWord word;
    double value = 0.0; ///< mean(high) - mean(low), units of the response
    std::vector<SignedWord> aliases;
};

/// Every main effect (A, B, ...) and two-factor interaction (AB, AC, ...) in that order, one
/// entry per alias set: a word already reported as an alias of an earlier one (CD after AB for
/// D = ABC) is not repeated. A word aliased with a main effect or with the mean (resolution
/// II or III) appears once, under the first word of its set.
[[nodiscard]] inline std::vector<EstimatedEffect>
main_and_two_factor_effects(const FactorialDesign& design, std::span<const double> responses) {
    std::vector<EffectWord> words;
    const int k = design.factors();
    for (int a = 0; a < k; ++a)
        words.push_back(EffectWord::of(a));
    for (int a = 0; a < k; ++a)
        for (int b = a + 1; b < k; ++b)
            words.push_back(EffectWord::of(a) * EffectWord::of(b));
    std::vector<EstimatedEffect> effects;
    std::vector<EffectWord> reported;
    for (const EffectWord word : words) {
        bool seen = false;
        for (const EffectWord r : reported)
            seen = seen || r == word;
        if (seen)
            continue;
        EstimatedEffect e{word, factorial_effect(design, word, responses), design.aliases(word)};
        reported.push_back(word);
        for (const auto& alias : e.aliases)
            reported.push_back(alias.word);
        effects.push_back(std::move(e));
    }
    return effects;
}

} // namespace asperity

#pragma once
// OpenMP behind macros, so the library builds and runs single-threaded without -fopenmp (no
// unknown-pragma warnings). With OpenMP, ASPERITY_OMP_PARALLEL(n) runs the next block on n
// threads; the engine splits work by thread number itself, so the results never depend on
// the OpenMP schedule. Parts and NoPartHook are the vocabulary of the per-part passes of the
// integrator and neighbour-structure protocols (dem/integrate/concepts.hpp,
// dem/neighbour/concepts.hpp).
#include <algorithm>
#include <cstddef>
#include <span>

#if defined(_OPENMP)
#include <omp.h>
#define ASPERITY_PRAGMA(x) _Pragma(#x)
#define ASPERITY_OMP_PARALLEL(n) ASPERITY_PRAGMA(omp parallel num_threads(n))
#define ASPERITY_OMP_BARRIER ASPERITY_PRAGMA(omp barrier)
/// An element-wise loop split statically over n threads (serial when n == 1).
#define ASPERITY_OMP_PARALLEL_FOR(n)                                                               \
    ASPERITY_PRAGMA(omp parallel for schedule(static) num_threads(n) if (n > 1))
#else
// Without OpenMP the thread count is still evaluated (and so "used"), then the code runs serially.
#define ASPERITY_OMP_PARALLEL(n) static_cast<void>(n);
#define ASPERITY_OMP_BARRIER
#define ASPERITY_OMP_PARALLEL_FOR(n) static_cast<void>(n);
#endif

namespace asperity::parallel {

/// Whether the library was compiled with OpenMP.
inline constexpr bool has_openmp =
#if defined(_OPENMP)
    true;
#else
    false;
#endif

[[nodiscard]] inline int thread_number() noexcept {
#if defined(_OPENMP)
    return omp_get_thread_num();
#else
    return 0;
#endif
}
[[nodiscard]] inline int thread_count() noexcept {
#if defined(_OPENMP)
    return omp_get_num_threads();
#else
    return 1;
#endif
}

/// Whether this thread runs an engine region (run_on_threads). Not omp_in_parallel(): a user
/// may step a Simulation inside a parallel region of their own (one simulation per thread).
inline thread_local bool in_engine_region = false;

/// Runs f() on n OpenMP threads (once, serially, without OpenMP), each marked as a thread of
/// an engine region for the for_each_part calls inside f.
template <class Function>
void run_on_threads(std::size_t n, Function&& f) {
    ASPERITY_OMP_PARALLEL(static_cast<int>(n)) {
        in_engine_region = true;
        f();
        in_engine_region = false;
    }
}

/// Particle ranges for for_each_part: bounds of the parts, or empty for a single part.
using Parts = std::span<const std::size_t>;

/// What a per-part pass runs after each part, on that part's thread: f(part, begin, end). The
/// default does nothing; the Simulation hangs its NaN guard's sums here, which saves it a
/// parallel region of its own per step.
struct NoPartHook {
    void operator()(std::size_t, std::size_t, std::size_t) const noexcept {}
};

/// Runs f(t, begin, end) for each part t = [bounds[t], bounds[t + 1]) of [0, n) (the last part
/// runs to n), part t on OpenMP thread t (parts in order on one thread without OpenMP or with
/// parallel == false: the same parts, so the same result); bounds of one part or none:
/// f(0, 0, n).
/// The Simulation gives every per-particle pass the same parts as its force blocks, so each
/// particle's data is written by one core only and stays in its cache. Called inside an engine
/// region (run_on_threads), each of its threads runs its own parts, the same ones, without a
/// region of its own.
template <class Function>
void for_each_part(Parts bounds, std::size_t n, Function&& f, bool parallel = true) {
    const std::size_t parts = bounds.size() < 2 ? 1 : bounds.size() - 1;
    const auto run = [&](std::size_t t) {
        if (parts == 1)
            return f(std::size_t{0}, std::size_t{0}, n);
        const std::size_t end = t + 1 == parts ? n : std::min(bounds[t + 1], n);
        const std::size_t begin = std::min(bounds[t], end);
        f(t, begin, end);
    };
    if (parts == 1 || !parallel || !has_openmp) {
        for (std::size_t t = 0; t < parts; ++t)
            run(t);
        return;
    }
    const auto own_parts = [&] {
        const auto tc = static_cast<std::size_t>(thread_count());
        for (auto t = static_cast<std::size_t>(thread_number()); t < parts; t += tc)
            run(t);
    };
    if (in_engine_region)
        own_parts();
    else
        run_on_threads(parts, own_parts);
}

} // namespace asperity::parallel

// parallel.hpp — internal: the two ways the library spreads work over
// threads. Both call f only with disjoint indices; f must write only the
// slots of its own indices, so results never depend on the schedule or on
// the thread count. No pool and no global state: threads live for one call.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace cmbg::detail {

/// Runs f(k) for k in [0, n) on up to `threads` threads, handing out the
/// next k to whichever thread is free (for tasks of uneven cost).
template <class F>
void parallel_for(std::size_t n, unsigned threads, F&& f) {
    if (threads <= 1 || n <= 1) {
        for (std::size_t k = 0; k < n; ++k) f(k);
        return;
    }
    std::atomic<std::size_t> next{0};
    auto worker = [&]() {
        for (std::size_t k; (k = next.fetch_add(1)) < n;) f(k);
    };
    std::vector<std::thread> pool;
    const unsigned extra = static_cast<unsigned>(std::min<std::size_t>(threads, n)) - 1;
    for (unsigned t = 0; t < extra; ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
}

/// Runs f(lo, hi) over up to `threads` contiguous ranges of [0, n) (the
/// first on the calling thread), for loops of even cost per index.
template <class F>
void run_ranges(std::size_t n, unsigned threads, F&& f) {
    const std::size_t parts = std::max<std::size_t>(1, std::min<std::size_t>(threads, n));
    if (parts <= 1) {
        f(std::size_t{0}, n);
        return;
    }
    std::vector<std::thread> pool;
    for (std::size_t p = 1; p < parts; ++p)
        pool.emplace_back([&f, n, parts, p] { f(n * p / parts, n * (p + 1) / parts); });
    f(std::size_t{0}, n / parts);
    for (std::thread& t : pool) t.join();
}

}  // namespace cmbg::detail

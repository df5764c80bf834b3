#pragma once
// Work spread over the machine's cores: a site's routes are independent of
// one another, and so are its pairs of routes when their crossings are found.
// Each item writes only its own slot of the caller's output, and the items
// are handed out by index, so the result is the same whatever the number of
// threads and however they interleave.
#include <cstddef>
#include <functional>

namespace haulpath {

// The threads parallel_for uses: 0 (the default) for one per core.
void set_worker_threads(int threads);
int worker_threads();

// The most threads a caller may ask for: more than any machine it runs on
// has cores, few enough that a typo cannot start thousands.
constexpr int kMaxWorkerThreads = 256;

// work(i) for every i below `count`, on up to worker_threads() threads, with
// the calling thread one of them, and at least `items_per_thread` items a
// thread (for items too small to be worth a thread's start); returns when
// every item is done. An item that throws stops the items not yet started,
// and its exception is thrown here once the rest have finished.
void parallel_for(std::size_t count, const std::function<void(std::size_t)>& work, std::size_t items_per_thread = 1);

}  // namespace haulpath

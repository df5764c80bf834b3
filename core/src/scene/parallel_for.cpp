#include "haulpath/scene/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace haulpath {

namespace {

std::atomic<int> requested_threads{0};

}  // namespace

void set_worker_threads(int threads) { requested_threads = std::clamp(threads, 0, kMaxWorkerThreads); }

int worker_threads() {
    const int requested = requested_threads.load();
    if (requested > 0) return requested;
    const unsigned cores = std::thread::hardware_concurrency();
    return cores == 0 ? 1 : static_cast<int>(std::min<unsigned>(cores, kMaxWorkerThreads));
}

void parallel_for(std::size_t count, const std::function<void(std::size_t)>& work, std::size_t items_per_thread) {
    const std::size_t threads =
        std::min<std::size_t>(static_cast<std::size_t>(worker_threads()), count / std::max<std::size_t>(1, items_per_thread));
    if (threads <= 1) {
        for (std::size_t i = 0; i < count; ++i) work(i);
        return;
    }
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex error_mutex;
    const auto run = [&] {
        for (;;) {
            if (failed.load(std::memory_order_relaxed)) return;
            const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
            if (i >= count) return;
            try {
                work(i);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(error_mutex);
                if (!error) error = std::current_exception();
                failed = true;
            }
        }
    };
    std::vector<std::thread> helpers;
    helpers.reserve(threads - 1);
    try {
        for (std::size_t t = 1; t < threads; ++t) helpers.emplace_back(run);
    } catch (const std::system_error&) {
        // No thread to be had: the threads already started and this one do it all.
    }
    run();
    for (std::thread& helper : helpers) helper.join();
    if (error) std::rethrow_exception(error);
}

}  // namespace haulpath

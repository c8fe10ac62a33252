#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace stickslip {

int parallelThreads(int threads, std::size_t count) {
    if (threads <= 0) threads = static_cast<int>(std::thread::hardware_concurrency());
    const std::size_t most = std::max<std::size_t>(count, 1);
    if (static_cast<std::size_t>(std::max(threads, 1)) > most) return static_cast<int>(most);
    return std::max(threads, 1);
}

namespace detail {

void runParallelFor(std::size_t count, int threads, const CancelToken& cancel, void* context,
                    void (*call)(void*, std::size_t)) {
    threads = parallelThreads(threads, count);
    if (threads == 1) {
        // In order on the calling thread; an exception leaves through the caller as it is.
        for (std::size_t i = 0; i < count && !cancel.cancelled(); ++i) call(context, i);
        return;
    }

    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr first;
    std::mutex firstLock;
    const auto worker = [&]() noexcept {
        for (std::size_t i = next++; i < count && !cancel.cancelled() && !failed.load(); i = next++) {
            try {
                call(context, i);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(firstLock);
                if (!first) first = std::current_exception();
                failed = true;
            }
        }
    };

    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(threads - 1));
    try {
        for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    } catch (const std::system_error&) {
        // No more threads to be had: the indices are shared out among those that started.
    }
    worker();
    for (std::thread& t : pool) t.join();
    if (first) std::rethrow_exception(first);
}

}  // namespace detail
}  // namespace stickslip

// One way to spread independent work over threads: parallelFor(count, threads, body, cancel)
// calls body(i) once for every i in [0, count), the cells of an atlas, the starts of a map or the
// values of a sweep, on up to `threads` threads.
//
//   - threads <= 0 asks for every core (std::thread::hardware_concurrency(), at least 1); never
//     more threads than there are indices (parallelThreads below says how many).
//   - The indices are handed out one at a time from a shared counter, in increasing order, so
//     cells of very uneven cost keep every thread busy. Which thread runs which index is not
//     fixed: a body writes its result to its own place (result[i]), never appends.
//   - The calling thread is one of the workers; with one thread (or at most one index) every
//     body runs on it, in order, and no thread is started.
//   - Before each index is taken, the token is asked: once it is cancelled no new body starts
//     (a body that runs goes on until it returns; the long ones check the token themselves).
//   - An exception that leaves a body stops the handing out of indices; the bodies already
//     running finish, every thread is joined, and then the first exception is rethrown on the
//     calling thread. A body that must not end the whole loop catches its own.
//   - Bodies run at the same time: what they share they change through atomics or a mutex.
#pragma once

#include "core/cancel.h"

#include <cstddef>
#include <memory>
#include <type_traits>
#include <utility>

namespace stickslip {

// The number of threads parallelFor(count, threads, ...) runs on: threads, or every core when
// threads <= 0, at most count and at least 1.
int parallelThreads(int threads, std::size_t count);

namespace detail {
// The loop behind parallelFor: call(context, i) for the indices, on parallelThreads threads.
void runParallelFor(std::size_t count, int threads, const CancelToken& cancel, void* context,
                    void (*call)(void*, std::size_t));
}  // namespace detail

template <class Body>
void parallelFor(std::size_t count, int threads, Body&& body, const CancelToken& cancel = {}) {
    using Stored = std::remove_reference_t<Body>;
    detail::runParallelFor(count, threads, cancel, const_cast<void*>(static_cast<const void*>(std::addressof(body))),
                           [](void* context, std::size_t i) { (*static_cast<Stored*>(context))(i); });
}

}  // namespace stickslip

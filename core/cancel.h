// Cooperative cancellation: long computations take a CancelToken and check it inside their loops.
#pragma once

#include <atomic>

namespace stickslip {

class CancelToken {
public:
    CancelToken() = default;
    explicit CancelToken(const std::atomic<bool>* flag) : flag_(flag) {}
    bool cancelled() const { return flag_ && flag_->load(std::memory_order_relaxed); }

private:
    const std::atomic<bool>* flag_ = nullptr;
};

}  // namespace stickslip

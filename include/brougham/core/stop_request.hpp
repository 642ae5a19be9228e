#pragma once
// A request to stop the command, made asynchronously (the command line's signal handler sets
// it: docs/robustness.md, "Signals") and honoured at boundaries: between frames, between the
// stages of a frame, between the scenes of a check. The work in progress is abandoned by
// throwing StopRequested, so every destructor runs on the way out (an AtomicFile removes its
// temporary file) and nothing half-made is left.

#include <atomic>

namespace brougham {

// 0, or the number of the signal that asked to stop. Lock-free, so a signal handler may set it.
using StopFlag = std::atomic<int>;
static_assert(StopFlag::is_always_lock_free);

// Not a std::exception: the catch-alls that turn a scene's failure into a verdict let it pass.
struct StopRequested {
    int signal = 0;
};

inline void throw_if_stop_requested(const StopFlag* flag) {
    if (flag)
        if (const int signal = flag->load(std::memory_order_relaxed)) throw StopRequested{signal};
}

} // namespace brougham

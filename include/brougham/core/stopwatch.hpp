#pragma once
// Wall-clock time on the steady clock, for the figures --stats, bench and check report: every
// elapsed time brougham prints is measured with this one type.

#include <chrono>

namespace brougham {

class Stopwatch {
public:
    // Milliseconds since construction or the previous lap.
    double elapsed_ms() const {
        return std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
    }
    double elapsed_seconds() const { return elapsed_ms() / 1000.0; }

    // elapsed_ms(), and the next lap starts now.
    double lap_ms() {
        const Clock::time_point now = Clock::now();
        const double ms = std::chrono::duration<double, std::milli>(now - start_).count();
        start_ = now;
        return ms;
    }

private:
    using Clock = std::chrono::steady_clock;
    Clock::time_point start_ = Clock::now();
};

} // namespace brougham

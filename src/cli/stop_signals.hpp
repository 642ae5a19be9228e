#pragma once
// SIGINT, SIGTERM and SIGHUP (Ctrl-C, what Slurm and Kubernetes send, a closed terminal): the
// handler only records the signal in the command line's one global, the StopFlag the render
// and check loops poll (core/stop_request.hpp). When the loop has unwound, the command prints
// its one line and ends by the same signal with the default action, so the calling shell sees
// exit status 128 + n.

#include <csignal>
#include <string>

#include "brougham/core/stop_request.hpp"

namespace brougham::cli {

// The flag the handlers set (0 until a signal comes).
StopFlag& stop_flag();

// Installs the handlers for its lifetime (and clears the flag); restores the previous ones.
class StopSignals {
public:
    StopSignals();
    ~StopSignals();
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

private:
    struct sigaction previous_[3];
};

// "SIGTERM" for 15, ...
std::string signal_name(int signal);

// Prints "brougham: error: <message>" and ends the process by `signal` with its default
// action (exit status 128 + signal).
[[noreturn]] void die_by_signal(int signal, const std::string& message);

} // namespace brougham::cli

#include "cli/stop_signals.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include <unistd.h>

#include "cli/command.hpp"

namespace brougham::cli {

namespace {

constexpr int handled[3] = {SIGINT, SIGTERM, SIGHUP};

// A signal handler can only reach a global; this is the command line's only one.
StopFlag stop_requested{0};

extern "C" void on_stop_signal(int signal) {
    stop_requested.store(signal, std::memory_order_relaxed);
}

} // namespace

StopFlag& stop_flag() {
    return stop_requested;
}

StopSignals::StopSignals() {
    stop_requested.store(0);
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART; // system calls carry on; the loops poll the flag
    for (int i = 0; i < 3; ++i) sigaction(handled[i], &action, &previous_[i]);
}

StopSignals::~StopSignals() {
    for (int i = 0; i < 3; ++i) sigaction(handled[i], &previous_[i], nullptr);
}

std::string signal_name(int signal) {
    switch (signal) {
    case SIGINT:
        return "SIGINT";
    case SIGTERM:
        return "SIGTERM";
    case SIGHUP:
        return "SIGHUP";
    default:
        return "signal " + std::to_string(signal);
    }
}

void die_by_signal(int signal, const std::string& message) {
    print_error(message);
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    struct sigaction action {};
    action.sa_handler = SIG_DFL;
    sigemptyset(&action.sa_mask);
    sigaction(signal, &action, nullptr);
    sigset_t unblock;
    sigemptyset(&unblock);
    sigaddset(&unblock, signal);
    sigprocmask(SIG_UNBLOCK, &unblock, nullptr);
    std::raise(signal);
    std::_Exit(128 + signal); // not reached: the default action ends the process
}

} // namespace brougham::cli

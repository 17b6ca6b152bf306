#include "run/interruption.hpp"

#include <csignal>

namespace swell {

namespace {

// The only thing the handler touches. sig_atomic_t is what the C++ standard
// guarantees a handler may write; volatile keeps the loop's read from being
// hoisted out of the loop.
volatile std::sig_atomic_t received = 0;

extern "C" void record_signal(int signal) {
    received = signal;
}

void install(int signal) {
    struct sigaction action = {};
    action.sa_handler = record_signal;
    sigemptyset(&action.sa_mask);
    // SA_RESETHAND: the next delivery of this signal gets the default action
    // (terminate). SA_RESTART: a read or write in progress is not cut short.
    action.sa_flags = SA_RESETHAND | SA_RESTART;
    sigaction(signal, &action, nullptr);
}

}  // namespace

void install_interrupt_handlers() {
    install(SIGINT);
    install(SIGTERM);
}

int interrupt_signal() {
    return received;
}

void clear_interrupt() {
    received = 0;
}

void request_interrupt(int signal) {
    received = signal;
}

const char* signal_name(int signal) {
    switch (signal) {
        case SIGINT:
            return "SIGINT";
        case SIGTERM:
            return "SIGTERM";
        default:
            return "a signal";
    }
}

}  // namespace swell

// SIGINT and SIGTERM during a run: the handler only records the signal; the
// time loop asks after every step and stops cleanly (checkpoint, series
// flushed, summary "interrupted"). Nothing else may happen inside a handler
// (no allocation, no locks, no I/O), which is why the work is in the loop.
#pragma once

namespace swell {

// Installs the handlers for SIGINT and SIGTERM. Each handler is reset to the
// default on delivery (SA_RESETHAND): a second Ctrl-C kills at once, for when
// the clean stop itself hangs.
void install_interrupt_handlers();

// The signal that asked the run to stop (SIGINT, SIGTERM), or 0.
int interrupt_signal();

// Forgets a recorded signal (tests). The handlers are not re-armed: a
// process stops once per signal (a sweep too: one signal stops all of it).
void clear_interrupt();

// Records `signal` as if it had been delivered (tests of the loop's reaction).
void request_interrupt(int signal);

// "SIGINT", "SIGTERM", or "a signal" for any other.
const char* signal_name(int signal);

}  // namespace swell

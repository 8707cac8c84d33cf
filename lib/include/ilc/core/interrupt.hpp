/// \file
/// \brief Ctrl-C and kill: SIGINT and SIGTERM set a flag that every long loop polls.
///
/// The loops that poll it: the plant after each solver step, the iteration loop, the tuner, the
/// searches, child processes' waits. So a command stops promptly at any stage, unwinding: staging
/// folders are removed, child processes killed and reaped. Programs map Interrupted to exit code
/// 128 + signal (130 for SIGINT, 143 for SIGTERM).
#pragma once

namespace ilc {

/// \brief Thrown by throw_if_interrupted().
///
/// Deliberately not a std::exception (as boost::thread_interrupted): the handlers that turn a
/// failure into a result (a failed candidate, a failed draw) catch std::exception and must not
/// swallow an interruption.
struct Interrupted {
  int signal = 0;  ///< the signal that asked for the stop (SIGINT, SIGTERM)
};

/// \brief Installs the handlers (once; without SA_RESTART).
///
/// A library user who does not call it keeps their own handling; set_interrupted() then lets them
/// request the stop.
void install_interrupt_handlers();
/// \brief Requests the stop, as the handlers do.
/// \param signal the signal to report (interrupt_signal(), Interrupted::signal)
void set_interrupted(int signal);
/// \brief The signal that asked for the stop. Async-signal-safe to set, cheap to poll.
/// \return the signal, 0 if none
int interrupt_signal();
/// \brief Whether a stop was asked for.
/// \return interrupt_signal() != 0
inline bool interrupted() { return interrupt_signal() != 0; }
/// \brief Throws Interrupted when a stop was asked for.
void throw_if_interrupted();

/// \brief The process group of a child being waited for.
///
/// A second signal ends ilc at once; it kills this group first, so that the child is not left
/// running.
/// \param pgid the child's process group, 0: none
void set_child_group(int pgid);

}  // namespace ilc

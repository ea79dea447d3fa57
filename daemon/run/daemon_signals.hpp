#pragma once
// The signals of `uavtrack run`. The main thread takes SIGINT, SIGTERM, SIGHUP, SIGUSR1 and SIGUSR2
// with sigtimedwait; they are blocked in every thread, so the mask is set before the first thread
// starts (from .preinit_array, see main.cpp) and every thread inherits it. SIGPIPE is ignored: a
// closed log stream or socket is an error to report, not a reason to die.

#include <signal.h>

namespace uavtrack::run {

// The signals the daemon waits for.
sigset_t daemon_signals();

// Blocks daemon_signals() in the calling thread and ignores SIGPIPE.
void block_daemon_signals();

}  // namespace uavtrack::run

// SIGINT and SIGTERM as a request to end a run early and cleanly. The handlers only record the signal (an
// atomic store, nothing else is async-signal-safe here); the run driver looks at it between output rows,
// ends the run there with every computed row written and the file's status "interrupted at t = ...", and the
// CLI exits with 128 + the signal number (130 for SIGINT, 143 for SIGTERM), as a shell reports a killed job.
// A second signal of the same kind is not caught (the handler is reset on the first): it ends the process at
// once, and the file still holds every row up to its last flush.
#pragma once

namespace floatdyn {

void install_interrupt_handlers();

// The signal number of the first SIGINT or SIGTERM received since install_interrupt_handlers, 0 if none.
int pending_interrupt();

// "SIGINT", "SIGTERM", or "a signal".
const char* interrupt_name(int signal);

}  // namespace floatdyn

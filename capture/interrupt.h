// Ctrl-C handling for the capture loop. The handler only sets a flag and is
// installed without SA_RESTART, so a blocked select()/read()/nanosleep()
// returns EINTR and the loop sees the flag at once; the session in progress
// is left resumable (every finished image is already on disk).
#pragma once

namespace wtex::capture {

// Installs the SIGINT/SIGTERM handler (idempotent).
void install_interrupt_handler();
bool interrupted();
// For tests: raise or clear the flag without a signal.
void set_interrupted(bool value);

// Sleeps `seconds`, waking early (returning false) when interrupted.
bool interruptible_sleep(double seconds);

}  // namespace wtex::capture

// SIGINT / SIGTERM during a long run (an encode of a large session): the
// temporary files of the atomic writes in progress are removed and the
// program exits 130 / 143 (128 + the signal, the shell's convention) at once,
// instead of leaving "<out>.tmp.<pid>" for the next run to clean up.
#pragma once

namespace wtex::cli {

// Installs the handler for SIGINT and SIGTERM; `tool` prefixes its message.
void install_interrupt_cleanup(const char* tool);

}  // namespace wtex::cli

// A tool's main body, run so that an exception that escapes it ends the
// program with an error line and exit status 1, like every other failure,
// instead of std::terminate (an abort and a core file). The one that
// matters is std::bad_alloc: a valid but large input (a long capture
// session, a big frame) can exhaust host memory anywhere. The stack is
// unwound on the way, so the temporary files of atomic writes are removed
// and no partial output is left behind (common/core/atomic_file.h).
#pragma once

#include <functional>

namespace wtex {

// body's status, or 1 after printing "TOOL: OutOfMemory: out of host memory
// (std::bad_alloc); HINT" / "TOOL: internal error: ..." to stderr. The hint
// says what to make smaller (null: a general one).
int guarded_main(const char* tool, const std::function<int()>& body, const char* memory_hint = nullptr);

}  // namespace wtex

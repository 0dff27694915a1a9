#include "common/core/guarded_main.h"

#include <cstdio>
#include <exception>
#include <new>

namespace wtex {

int guarded_main(const char* tool, const std::function<int()>& body, const char* memory_hint) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: OutOfMemory: out of host memory (std::bad_alloc); %s\n", tool,
                 memory_hint ? memory_hint : "free memory or try a smaller input");
  } catch (const std::exception& e) {
    // The code returns errors as values; an exception here is a bug, but
    // still an error message rather than an abort.
    std::fprintf(stderr, "%s: internal error: %s (an uncaught exception; please report it)\n", tool, e.what());
  } catch (...) {
    std::fprintf(stderr, "%s: internal error: an uncaught exception of unknown type (please report it)\n", tool);
  }
  return 1;
}

}  // namespace wtex

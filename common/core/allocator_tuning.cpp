#include "common/core/allocator_tuning.h"

#include <malloc.h>

namespace wtex {

bool keep_freed_memory_for_reuse() {
  constexpr int kHeapLimit = 256 << 20;
  // Setting either one also turns off glibc's dynamic adjustment of both.
  const bool mmap_set = mallopt(M_MMAP_THRESHOLD, kHeapLimit) == 1;
  const bool trim_set = mallopt(M_TRIM_THRESHOLD, kHeapLimit) == 1;
  return mmap_set && trim_set;
}

}  // namespace wtex

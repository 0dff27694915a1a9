// How the encoder asks glibc's malloc to keep freed memory for reuse.
#pragma once

namespace wtex::encoder {

// An encode frees buffers of tens to hundreds of MB (the images after
// sampling, the depth maps, each size-search build's file and read-back)
// and then allocates others of the same size. By default glibc serves
// blocks above its dynamic threshold (at most 32 MB) with mmap and returns
// them and a large free heap top to the kernel, so every new buffer
// faults its pages in again: about a million page faults per fish encode,
// 10% of its CPU time on this machine. Served from the heap up to 256 MB
// and trimmed only above that, the pages are reused. Fish at 20:1:
// 8.2 -> 7.7 s, peak RSS 0.62 -> 0.71 GiB (docs/performance.md). Returns
// false when the allocator refused the settings (as under a sanitizer's).
bool keep_freed_memory_for_reuse();

}  // namespace wtex::encoder

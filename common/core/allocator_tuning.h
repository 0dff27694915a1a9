// How the tools ask glibc's malloc to keep freed memory for reuse.
#pragma once

namespace wtex {

// An encode frees buffers of tens to hundreds of MB (the images after
// sampling, the depth maps, each size-search build's file and read-back)
// and then allocates others of the same size; the viewer's open stages
// every upload through a host buffer of its size. By default glibc serves
// blocks above its dynamic threshold (at most 32 MB) with mmap and returns
// them and a large free heap top to the kernel, so every new buffer faults
// its pages in again: about a million page faults per fish encode, 10% of
// its CPU time on this machine. Served from the heap up to 256 MB and
// trimmed only above that, the pages are reused. Fish at 20:1: 8.2 -> 7.7 s,
// peak RSS 0.62 -> 0.71 GiB (docs/performance.md, "Encode time"). Call it
// before the first large allocation. Returns false when the allocator
// refused the settings (as a sanitizer's may): that costs only the faults.
bool keep_freed_memory_for_reuse();

}  // namespace wtex

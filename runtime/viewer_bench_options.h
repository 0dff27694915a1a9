// The runtime's paths that exist to be compared, not chosen: benchmarks
// (bench/runtime) and the tests switch them to measure or check one path
// against another; wtex-view and the window never do. Each default is what
// the program runs.
#pragma once

#include <cstdint>
#include <vector>

namespace wtex::runtime {

struct ViewerBenchOptions {
  // Separable containers: regroup entries by sample once per budget so a
  // view visits only the samples it uses (docs/runtime.md). Off: the
  // ungrouped decode that walks every raw entry.
  bool group_entries_by_sample = true;
  // The most bytes of coefficient entries, or of the block table, one
  // storage binding may hold (0: the device's maxStorageBufferRange).
  // Grouped separable entries above it are split into chunks, one dispatch
  // each, with each chunk's block records bound on their own; raw entries
  // or a block table above it are not uploaded, and the decodes that read
  // them (Mallat, ungrouped) refuse the container. Tests set it low to
  // split or refuse a small one; bench_runtime to time the split decode.
  uint64_t coefficient_binding_bytes = 0;
  // The most bytes of one packed residual atlas slot one storage binding
  // may hold (0: maxStorageBufferRange): the decode binds one slot's
  // window at a time, so the atlas may exceed it; a slot above it gets the
  // tiled atlas (GpuContainer::residual). Tests set it low.
  uint64_t atlas_binding_bytes = 0;
  // The most bytes of each mesh array the draw reads one binding may hold
  // (0: maxStorageBufferRange); above it the mesh is drawn in chunks
  // (GpuContainer::mesh_chunks). Tests set it low.
  uint64_t mesh_binding_bytes = 0;
  // Separable containers: decode each grid sample a view blends into its
  // own atlas slot and blend them in the draw (runtime/atlas_slots.h). Off:
  // every view's blend is decoded into slot 0 whenever the weights change
  // (what the Mallat decode always does); bench_runtime compares the two.
  bool sample_slots = true;
  // CPU devices: a LINEAR residual atlas written through an aliasing buffer
  // (GpuContainer::residual_aliased). Off: a tiled atlas and imageStore, the
  // path a GPU takes; the tests run both on lavapipe.
  bool alias_residual_atlas = true;
  // Compute the draw's bilinear patch lookup in the shader (four texelFetch
  // per image) even where the sampler could filter: what a device without
  // linear float filtering runs; the tests compare the two lookups.
  bool shader_bilinear = false;
  // Clear and render only the mesh's screen rectangle (with the previous
  // frame's): the rest of the target keeps its background. Off: the whole
  // target every frame; bench_runtime and the tests compare the two.
  bool clear_object_rect = true;
  // With back-face culling on, the decode also skips the faces wholly
  // outside the view's frustum (PatchCulling::visible_blocks). Off: only
  // back faces; the tests check the frames are the same.
  bool frustum_culling = true;
  // A variant of shaders/shade.frag as SPIR-V (FrameRendererOptions); empty:
  // the built-in shader. bench_draw_variants times the variants.
  std::vector<uint32_t> fragment_spirv;
};

}  // namespace wtex::runtime

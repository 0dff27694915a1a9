// Texel-space rendering (paper §3.7): a flat patch with normal +z seen and lit
// from every direction of a 4-D grid, written as one float32 .npy tensor of
// shape (light_azimuth, light_zenith, view_azimuth, view_zenith, polarizer,
// height, width, 3) — the session format's texel layout. The tensor is
// computed and streamed one light-azimuth slice at a time, so memory stays at
// one slice however large the grid.
#pragma once

#include <string>

#include "common/core/result.h"
#include "common/session/session.h"
#include "common/session/session_io.h"
#include "simulate/progress.h"
#include "simulate/scene.h"
#include "simulate/stats.h"

namespace wtex::sim {

inline constexpr const char* kTexelTensorFile = "texels.npy";

// Unit direction for zenith/azimuth in degrees (zenith from +z, azimuth from
// +x towards +y).
glm::vec3 direction_from_angles(double zenith_deg, double azimuth_deg);

// Writes the tensor into the writer's folder and fills session.axes and
// session.texel. Stages "shading", "effect.noise", "write".
Status render_texel_session(const Scene& scene, SessionWriter& writer, Session& session, SimulateStats& stats,
                            int threads, uint64_t seed, Progress& progress);

// Number of progress steps render_texel_session reports (one per slice).
size_t texel_progress_steps(const Scene& scene);

}  // namespace wtex::sim

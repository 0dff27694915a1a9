// Midpoint subdivision of a triangle mesh, for scenes that need a scanned
// mesh at many more faces than it has (`"subdivide"` in a scene's glTF mesh,
// docs/scene.md): each level splits every triangle into four at its edge
// midpoints, so the surface keeps its flat facets and only the face count
// grows (×4 per level). A midpoint is shared by the triangles that share the
// edge's two vertices, so a closed mesh stays closed; attributes are
// interpolated along the edge (the normal renormalized).
#pragma once

#include "common/mesh/mesh.h"

namespace wtex::sim {

// One level: faces ×4, vertices + one per distinct edge.
Mesh subdivide_midpoint(const Mesh& mesh);

// `levels` levels (0: the mesh unchanged).
Mesh subdivide_midpoint(const Mesh& mesh, int levels);

}  // namespace wtex::sim

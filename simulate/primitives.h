// Built-in analytic meshes for the BRDF-style scenes: a UV sphere and a
// subdivided plane, with exact normals and texture coordinates.
#pragma once

#include "common/core/result.h"
#include "common/mesh/mesh.h"
#include "simulate/scene.h"

namespace wtex::sim {

// UV sphere, poles on ±y. u = longitude / 2π (increasing towards +x from +z
// ... see the .cpp), v = 0 at the north pole (+y), 1 at the south pole. The
// seam column is duplicated so that texture coordinates never wrap inside a
// triangle. Normals are the exact radial directions.
Mesh make_uv_sphere(const glm::dvec3& centre, double radius, int rings, int segments);

// Plane in z = centre.z with normal +z, extent size.x along x and size.y
// along y, segments × segments quads of two triangles. u grows with +x, v
// grows with −y (glTF: v down), so the texture's top row is at +y.
Mesh make_plane(const glm::dvec3& centre, const glm::dvec2& size, int segments);

// Builds the scene's mesh: loads the glTF through the validating adapter or
// makes a primitive; always returns a mesh that passed validate_mesh.
Result<Mesh> build_scene_mesh(const MeshSpec& spec, bool load_texture);

}  // namespace wtex::sim

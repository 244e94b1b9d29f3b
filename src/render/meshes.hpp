#pragma once
// Internal: triangle meshes of the unit shapes of conga/render/scene.hpp, as interleaved
// position + normal floats and 32-bit indices (counter-clockwise seen from outside).
#include <cstdint>
#include <vector>

namespace conga::render::detail {

struct MeshData {
  std::vector<float> vertices;  ///< x y z nx ny nz per vertex
  std::vector<std::uint32_t> indices;
  /// Capsule only, one per vertex: 1 for the upper hemisphere, which the vertex shader moves by
  /// the segment length along z; empty for every other mesh.
  std::vector<float> end_flags;
};

MeshData make_sphere(int slices, int stacks);
MeshData make_cylinder(int slices);
MeshData make_box();
MeshData make_torus(double tube_ratio, int ring_segments, int tube_segments);
MeshData make_square();
/// A unit sphere cut at the equator whose upper half is flagged in end_flags; moving the upper
/// half by L along z turns the equator band into the side of a capsule of length L. One mesh, no
/// hidden overlap, slices² + 2·slices triangles. `slices` must be a multiple of 4.
MeshData make_capsule(int slices);

}  // namespace conga::render::detail

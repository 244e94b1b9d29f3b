#pragma once
// Internal: triangle meshes of the unit shapes of conga/render/scene.hpp, as interleaved
// position + normal floats and 32-bit indices (counter-clockwise seen from outside).
#include <cstdint>
#include <vector>

namespace conga::render::detail {

struct MeshData {
  std::vector<float> vertices;  ///< x y z nx ny nz per vertex
  std::vector<std::uint32_t> indices;
};

MeshData make_sphere(int slices, int stacks);
MeshData make_cylinder(int slices);
MeshData make_box();
MeshData make_torus(double tube_ratio, int ring_segments, int tube_segments);
MeshData make_square();

}  // namespace conga::render::detail

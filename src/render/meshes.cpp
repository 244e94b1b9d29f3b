#include "meshes.hpp"

#include <cmath>
#include <numbers>

namespace conga::render::detail {

namespace {

void vertex(MeshData& mesh, double x, double y, double z, double nx, double ny, double nz) {
  for (double v : {x, y, z, nx, ny, nz}) mesh.vertices.push_back(static_cast<float>(v));
}

// Indices of a (rows+1) × (columns+1) vertex grid laid out row by row, two triangles per cell.
void grid(MeshData& mesh, std::uint32_t first, int rows, int columns) {
  const auto stride = static_cast<std::uint32_t>(columns + 1);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < columns; ++j) {
      const std::uint32_t a =
          first + static_cast<std::uint32_t>(i) * stride + static_cast<std::uint32_t>(j);
      const std::uint32_t b = a + stride;
      mesh.indices.insert(mesh.indices.end(), {a, a + 1, b, b, a + 1, b + 1});
    }
  }
}

constexpr double two_pi = 2.0 * std::numbers::pi;

}  // namespace

MeshData make_sphere(int slices, int stacks) {
  MeshData mesh;
  for (int i = 0; i <= stacks; ++i) {
    // From the south pole up, so the grid winds counter-clockwise seen from outside.
    const double polar = std::numbers::pi * (1.0 - static_cast<double>(i) / stacks);
    for (int j = 0; j <= slices; ++j) {
      const double azimuth = two_pi * j / slices;
      const double x = std::sin(polar) * std::cos(azimuth);
      const double y = std::sin(polar) * std::sin(azimuth);
      const double z = std::cos(polar);
      vertex(mesh, x, y, z, x, y, z);
    }
  }
  grid(mesh, 0, stacks, slices);
  return mesh;
}

MeshData make_capsule(int slices) {
  MeshData mesh;
  const int stacks = slices / 2;
  // Rows from the south pole up, as the sphere, with the equator row present twice: once in the
  // lower half (flag 0) and once in the upper (flag 1).
  for (int row = 0; row <= stacks + 1; ++row) {
    const bool upper = row > stacks / 2;
    const int i = upper ? row - 1 : row;
    const double polar = std::numbers::pi * (1.0 - static_cast<double>(i) / stacks);
    for (int j = 0; j <= slices; ++j) {
      const double azimuth = two_pi * j / slices;
      const double x = std::sin(polar) * std::cos(azimuth);
      const double y = std::sin(polar) * std::sin(azimuth);
      const double z = std::cos(polar);
      vertex(mesh, x, y, z, x, y, z);
      mesh.end_flags.push_back(upper ? 1.0f : 0.0f);
    }
  }
  grid(mesh, 0, stacks + 1, slices);
  return mesh;
}

MeshData make_cylinder(int slices) {
  MeshData mesh;
  for (int i = 0; i <= 1; ++i) {
    for (int j = 0; j <= slices; ++j) {
      const double azimuth = two_pi * j / slices;
      const double x = std::cos(azimuth);
      const double y = std::sin(azimuth);
      vertex(mesh, x, y, static_cast<double>(i), x, y, 0.0);
    }
  }
  grid(mesh, 0, 1, slices);
  return mesh;
}

MeshData make_box() {
  MeshData mesh;
  // Each face: outward normal n and two in-face axes u, v with u × v = n.
  const double faces[6][3][3] = {
      {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},
  };
  for (const auto& face : faces) {
    const auto first = static_cast<std::uint32_t>(mesh.vertices.size() / 6);
    const double* n = face[0];
    const double* u = face[1];
    const double* v = face[2];
    for (const auto& [su, sv] : {std::pair{-1, -1}, {1, -1}, {-1, 1}, {1, 1}}) {
      vertex(mesh, 0.5 * (n[0] + su * u[0] + sv * v[0]), 0.5 * (n[1] + su * u[1] + sv * v[1]),
             0.5 * (n[2] + su * u[2] + sv * v[2]), n[0], n[1], n[2]);
    }
    mesh.indices.insert(mesh.indices.end(),
                        {first, first + 1, first + 2, first + 2, first + 1, first + 3});
  }
  return mesh;
}

MeshData make_torus(double tube_ratio, int ring_segments, int tube_segments) {
  MeshData mesh;
  for (int i = 0; i <= ring_segments; ++i) {
    const double around = two_pi * i / ring_segments;
    const double cu = std::cos(around);
    const double su = std::sin(around);
    for (int j = 0; j <= tube_segments; ++j) {
      // Tube angle runs clockwise about the ring direction so that, with rows along the ring,
      // the triangles wind counter-clockwise seen from outside.
      const double tube = -two_pi * j / tube_segments;
      const double nx = std::cos(tube) * cu;
      const double ny = std::cos(tube) * su;
      const double nz = std::sin(tube);
      vertex(mesh, cu + tube_ratio * nx, su + tube_ratio * ny, tube_ratio * nz, nx, ny, nz);
    }
  }
  grid(mesh, 0, ring_segments, tube_segments);
  return mesh;
}

MeshData make_square() {
  MeshData mesh;
  vertex(mesh, -1, -1, 0, 0, 0, 1);
  vertex(mesh, 1, -1, 0, 0, 0, 1);
  vertex(mesh, -1, 1, 0, 0, 0, 1);
  vertex(mesh, 1, 1, 0, 0, 0, 1);
  mesh.indices = {0, 1, 2, 2, 1, 3};
  return mesh;
}

}  // namespace conga::render::detail

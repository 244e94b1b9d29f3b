// Internal meshes of src/render/meshes.hpp: every triangle winds counter-clockwise seen from
// outside (the shader's two-sided lighting flips normals of back faces, so a mesh wound inside out
// renders dark) and vertex normals are unit and agree with the faces.
#include "../../src/render/meshes.hpp"

#include <gtest/gtest.h>
#include <algorithm>

#include <Eigen/Geometry>

namespace conga::render::detail {
namespace {

// Capsule meshes are checked with their upper half moved up by this (segment length / radius).
constexpr double capsule_length = 2.5;

Eigen::Vector3d position(const MeshData& mesh, std::uint32_t i) {
  const double lift = mesh.end_flags.empty() ? 0.0 : capsule_length * mesh.end_flags[i];
  return {mesh.vertices[6 * i], mesh.vertices[6 * i + 1], mesh.vertices[6 * i + 2] + lift};
}
Eigen::Vector3d normal(const MeshData& mesh, std::uint32_t i) {
  return {mesh.vertices[6 * i + 3], mesh.vertices[6 * i + 4], mesh.vertices[6 * i + 5]};
}

void expect_outward(const MeshData& mesh, const char* what) {
  ASSERT_EQ(mesh.indices.size() % 3, 0u) << what;
  ASSERT_EQ(mesh.vertices.size() % 6, 0u) << what;
  int degenerate = 0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    const Eigen::Vector3d face =
        (position(mesh, b) - position(mesh, a)).cross(position(mesh, c) - position(mesh, a));
    if (face.norm() < 1e-12) {
      ++degenerate;  // pole rows of the sphere
      continue;
    }
    const Eigen::Vector3d mean_normal = normal(mesh, a) + normal(mesh, b) + normal(mesh, c);
    ASSERT_GT(face.dot(mean_normal), 0.0) << what << ": triangle " << t / 3 << " wound inwards";
  }
  for (std::uint32_t i = 0; i < mesh.vertices.size() / 6; ++i) {
    ASSERT_NEAR(normal(mesh, i).norm(), 1.0, 1e-6) << what << ": vertex " << i;
  }
  EXPECT_LE(4 * degenerate, static_cast<int>(mesh.indices.size() / 3)) << what;
}

TEST(Meshes, AllUnitShapesWindOutwards) {
  expect_outward(make_sphere(32, 16), "sphere");
  expect_outward(make_cylinder(32), "cylinder");
  expect_outward(make_box(), "box");
  expect_outward(make_torus(0.05, 96, 16), "thin torus");
  expect_outward(make_torus(0.5, 24, 12), "fat torus");
  expect_outward(make_square(), "square");
  for (int slices : {8, 12, 16, 24, 32, 48, 64}) {
    expect_outward(make_capsule(slices), "capsule");
    expect_outward(make_sphere(slices, slices / 2), "sphere");
  }
}

TEST(Meshes, UnitShapesHaveTheDocumentedExtent) {
  const MeshData sphere = make_sphere(32, 16);
  for (std::uint32_t i = 0; i < sphere.vertices.size() / 6; ++i) {
    ASSERT_NEAR(position(sphere, i).norm(), 1.0, 1e-6);
  }
  const MeshData cylinder = make_cylinder(32);
  for (std::uint32_t i = 0; i < cylinder.vertices.size() / 6; ++i) {
    const Eigen::Vector3d p = position(cylinder, i);
    ASSERT_NEAR(p.head<2>().norm(), 1.0, 1e-6);
    ASSERT_TRUE(p.z() == 0.0 || p.z() == 1.0);
  }
  const MeshData box = make_box();
  for (std::uint32_t i = 0; i < box.vertices.size() / 6; ++i) {
    ASSERT_NEAR(position(box, i).cwiseAbs().maxCoeff(), 0.5, 1e-7);
  }
  const MeshData capsule = make_capsule(16);
  ASSERT_EQ(capsule.end_flags.size(), capsule.vertices.size() / 6);
  for (std::uint32_t i = 0; i < capsule.vertices.size() / 6; ++i) {
    // Every point is at distance 1 from the segment (0, 0, 0)–(0, 0, capsule_length).
    const Eigen::Vector3d p = position(capsule, i);
    const Eigen::Vector3d foot(0.0, 0.0, std::clamp(p.z(), 0.0, capsule_length));
    ASSERT_NEAR((p - foot).norm(), 1.0, 1e-6) << i;
  }
  const MeshData torus = make_torus(0.1, 48, 12);
  for (std::uint32_t i = 0; i < torus.vertices.size() / 6; ++i) {
    const Eigen::Vector3d p = position(torus, i);
    const Eigen::Vector3d on_ring(p.x(), p.y(), 0.0);
    ASSERT_NEAR((p - on_ring.normalized()).norm(), 0.1, 1e-6);
  }
}

}  // namespace
}  // namespace conga::render::detail

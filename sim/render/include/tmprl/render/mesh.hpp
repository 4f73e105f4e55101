#pragma once
// Triangle meshes for drawing (robot and door models), loaded with assimp from OBJ, STL or
// COLLADA files. Only the renderer draws them; physics uses the model's simple shapes.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace tmprl::render {

struct Mesh {
  std::string source_file;
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;  ///< one per vertex
  std::vector<Eigen::Vector3f> colours;  ///< one per vertex (the material's diffuse colour)
  std::vector<unsigned> indices;         ///< three per triangle
  std::size_t triangles() const { return indices.size() / 3; }
  /// Axis-aligned bounds as (min, max).
  std::pair<Eigen::Vector3f, Eigen::Vector3f> bounds() const;
};

/// Loads every mesh of a model file into one, triangulated, with smooth normals. A missing,
/// unreadable or empty file throws LoadError naming it and saying why.
Mesh loadMesh(const std::string& file);

}  // namespace tmprl::render

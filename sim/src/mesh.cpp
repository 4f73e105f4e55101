#include "tmprl/sim/mesh.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>

#include "tmprl/sim/diagnostics.hpp"

namespace tmprl::sim {

std::pair<Eigen::Vector3f, Eigen::Vector3f> Mesh::bounds() const {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity()), hi = -lo;
  for (const auto& v : vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

Mesh loadMesh(const std::string& file) {
  auto fail = [&](const std::string& why) { throw LoadError({Diagnostic{{file, 0, 0}, "cannot load mesh: " + why, ""}}); };
  if (!std::filesystem::exists(file)) fail("no such file");
  if (!std::filesystem::is_regular_file(file)) fail("not a regular file");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                aiProcess_PreTransformVertices | aiProcess_ValidateDataStructure);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode) fail(importer.GetErrorString());
  Mesh out;
  out.source_file = file;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    aiColor4D diffuse(0.7f, 0.7f, 0.7f, 1.0f);
    if (mesh->mMaterialIndex < scene->mNumMaterials)
      scene->mMaterials[mesh->mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, diffuse);
    const unsigned base = static_cast<unsigned>(out.vertices.size());
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D& v = mesh->mVertices[i];
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        fail("vertex " + std::to_string(i) + " of mesh " + std::to_string(m) + " is not finite");
      out.vertices.emplace_back(v.x, v.y, v.z);
      const aiVector3D n = mesh->HasNormals() ? mesh->mNormals[i] : aiVector3D(0, 0, 1);
      out.normals.emplace_back(n.x, n.y, n.z);
      out.colours.emplace_back(diffuse.r, diffuse.g, diffuse.b);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      for (unsigned k = 0; k < 3; ++k) out.indices.push_back(base + face.mIndices[k]);
    }
  }
  if (out.indices.empty()) fail("it holds no triangles");
  return out;
}

}  // namespace tmprl::sim

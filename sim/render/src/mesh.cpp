#include "tmprl/render/mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include "tmprl/world/diagnostics.hpp"

namespace tmprl::render {

using namespace tmprl::world;

std::pair<Eigen::Vector3f, Eigen::Vector3f> Mesh::bounds() const {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity()), hi = -lo;
  for (const auto& v : vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

namespace {

// assimp allocates what a file's header declares before it reads the data, so a 100-byte PLY
// or STL claiming billions of elements asks for tens of gigabytes. The counts of those two
// formats are checked against the file's size first; "" when they fit, else why not.
std::string implausibleCounts(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  const auto size = static_cast<std::uintmax_t>(std::filesystem::file_size(file));
  std::string ext = std::filesystem::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".stl") {
    char head[84] = {};
    in.read(head, sizeof head);
    if (in.gcount() < 84 || std::string(head, 5) == "solid") return "";  // ASCII STL, or assimp's to judge
    std::uint32_t n = 0;
    std::memcpy(&n, head + 80, 4);
    if (84 + 50ull * n > size)
      return "a binary STL declaring " + std::to_string(n) + " triangles needs " +
             std::to_string(84 + 50ull * n) + " bytes, and the file has " + std::to_string(size);
  } else if (ext == ".ply") {
    std::string line;
    for (int i = 0; i < 1000 && std::getline(in, line) && line.rfind("end_header", 0) != 0; ++i) {
      std::istringstream words(line);
      std::string keyword, name;
      unsigned long long count = 0;
      if (words >> keyword >> name >> count && keyword == "element" && count > size)
        return "the PLY header declares " + std::to_string(count) + " " + name + " elements in a file of " +
               std::to_string(size) + " bytes";
    }
  }
  return "";
}

}  // namespace

Mesh loadMesh(const std::string& file) {
  auto fail = [&](const std::string& why) {
    throw LoadError({Diagnostic{{file, 0, 0}, "cannot load mesh: " + why, ""}});
  };
  if (!std::filesystem::exists(file)) fail("no such file");
  if (!std::filesystem::is_regular_file(file)) fail("not a regular file");
  if (const std::string why = implausibleCounts(file); !why.empty()) fail(why);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                aiProcess_PreTransformVertices | aiProcess_ValidateDataStructure);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode)
    fail(importer.GetErrorString());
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

}  // namespace tmprl::render

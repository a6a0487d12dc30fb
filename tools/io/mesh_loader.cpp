#include "mesh_loader.h"

#include <array>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

namespace repose::cli {

dem::TriangleMesh loadClosedMesh(const std::filesystem::path& file, double metresPerUnit) {
  const std::string name = file.string();
  if (!std::filesystem::is_regular_file(file)) throw std::runtime_error("cannot read mesh " + name + ": no such file");
  Assimp::Importer importer;
  // Joining identical vertices turns STL's triangle soup into a shared-vertex mesh, which the
  // closedness check (every edge used by exactly two triangles) needs.
  const aiScene* scene =
      importer.ReadFile(name, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_FindDegenerates |
                                  aiProcess_SortByPType | aiProcess_DropNormals);
  if (scene == nullptr)
    throw std::runtime_error(name + ": not a mesh that can be read as STL, PLY or OBJ (the importer says: " +
                             importer.GetErrorString() + ")");
  dem::TriangleMesh mesh;
  std::map<std::array<float, 3>, int> index;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    if (!(part->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    // Vertices are welded across the scene's meshes too (an OBJ's groups become separate meshes).
    std::vector<int> id(part->mNumVertices);
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      const auto [it, added] = index.try_emplace({p.x, p.y, p.z}, static_cast<int>(mesh.vertices.size()));
      if (added) mesh.vertices.emplace_back(metresPerUnit * p.x, metresPerUnit * p.y, metresPerUnit * p.z);
      id[v] = it->second;
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.push_back({id[face.mIndices[0]], id[face.mIndices[1]], id[face.mIndices[2]]});
    }
  }
  try {
    dem::requireClosed(mesh, "mesh " + name);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
  return mesh;
}

}  // namespace repose::cli

#include "sim/mesh_io.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <filesystem>

namespace sim {

std::shared_ptr<TriangleMesh> load_mesh(const std::string& path, double length_unit) {
  if (!std::filesystem::exists(path)) throw UserError("mesh file '" + path + "' does not exist");
  Assimp::Importer imp;
  // STL carries per-face normals that keep vertices apart; drop them so shared corners weld.
  imp.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS);
  const aiScene* sc = imp.ReadFile(path, aiProcess_Triangulate | aiProcess_RemoveComponent |
                                             aiProcess_DropNormals | aiProcess_JoinIdenticalVertices);
  if (!sc) throw UserError("mesh file '" + path + "' cannot be read: " + imp.GetErrorString());
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> t;
  for (unsigned m = 0; m < sc->mNumMeshes; ++m) {
    const aiMesh* mesh = sc->mMeshes[m];
    const int base = static_cast<int>(v.size());
    for (unsigned k = 0; k < mesh->mNumVertices; ++k)
      v.emplace_back(Vec3(mesh->mVertices[k].x, mesh->mVertices[k].y, mesh->mVertices[k].z) * length_unit);
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines are not surfaces
      t.push_back({base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                   base + static_cast<int>(face.mIndices[2])});
    }
  }
  if (t.empty()) throw UserError("mesh file '" + path + "' contains no triangles");
  return std::make_shared<TriangleMesh>(std::move(v), std::move(t), path);
}

}  // namespace sim

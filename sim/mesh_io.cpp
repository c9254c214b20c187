#include "sim/mesh_io.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <filesystem>

namespace sim {

std::shared_ptr<TriangleMesh> load_mesh(const std::string& path, double length_unit, bool closed_solid) {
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
  auto mesh = std::make_shared<TriangleMesh>(std::move(v), std::move(t), path);
  if (closed_solid) {
    const int open = open_edge_count(*mesh);
    if (open > 0)
      throw UserError("mesh file '" + path + "' has " + std::to_string(open) +
                      " open or non-manifold edges; a closed solid is needed here (every edge shared by two "
                      "triangles, wound consistently)");
    if (!(enclosed_volume(*mesh) > 0))
      throw UserError("mesh file '" + path + "' is wound inside out (its enclosed volume is negative); flip its faces");
  }
  return mesh;
}

}  // namespace sim

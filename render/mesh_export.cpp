#include "render/mesh_export.hpp"

#include <assimp/material.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Exporter.hpp>
#include <cctype>
#include <memory>

#include "render/image.hpp"

namespace knot::render {

using core::Error;
using core::Result;

Result<MeshFormat> meshFormatFromPath(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == "obj") return MeshFormat::Obj;
  if (ext == "glb") return MeshFormat::Glb;
  if (ext == "stl") return MeshFormat::Stl;
  if (ext == "ply") return MeshFormat::Ply;
  return Error::input("'" + path + "': unknown mesh format (use .obj, .glb, .stl or .ply)");
}

std::string meshFormatExtension(MeshFormat f) {
  switch (f) {
    case MeshFormat::Obj: return "obj";
    case MeshFormat::Glb: return "glb";
    case MeshFormat::Stl: return "stl";
    case MeshFormat::Ply: return "ply";
  }
  return "";
}

std::vector<NamedMesh> sceneMeshes(const Scene& scene, int sides) {
  std::vector<NamedMesh> out;
  forEachVisible(scene.root, Eigen::Affine3d::Identity(), [&](const Node& node, const Eigen::Affine3d& xf) {
    TriMesh local;
    std::string kind;
    if (const auto* r = std::get_if<RopeNode>(&node.kind)) {
      TubeOptions o;
      o.radius = ropeRadius(*r);
      o.sides = r->sides > 0 ? r->sides : sides;
      o.smooth = r->smooth;
      o.angleTolerance = ropeAngleTolerance(*r);
      o.gradient = r->gradient;
      o.startColor = r->startColor;
      o.endColor = r->endColor;
      local = tubeMesh(r->points, o);
      kind = "rope";
    } else if (const auto* f = std::get_if<FingersNode>(&node.kind)) {
      auto m = fingersMesh(*f, fingerSize(*f));
      if (!m) return;
      local = std::move(m).value();
      kind = "fingers";
    } else if (const auto* fx = std::get_if<FixturesNode>(&node.kind)) {
      local = fixturesMesh(*fx, sides);
      kind = "fixtures";
    } else {
      return;
    }
    if (local.indices.empty()) return;
    NamedMesh nm;
    nm.name = node.name.empty() ? kind : node.name;
    nm.material = node.material;
    nm.mesh.append(local, xf);
    out.push_back(std::move(nm));
  });
  return out;
}

namespace {

// Builds an assimp scene owning copies of the meshes (assimp types stay in this file).
std::unique_ptr<aiScene> toAssimp(const std::vector<NamedMesh>& meshes) {
  auto s = std::make_unique<aiScene>();
  const unsigned n = static_cast<unsigned>(meshes.size());
  s->mRootNode = new aiNode();
  s->mRootNode->mName = "knotbench";
  s->mNumMaterials = n;
  s->mMaterials = new aiMaterial*[n];
  s->mNumMeshes = n;
  s->mMeshes = new aiMesh*[n];
  s->mRootNode->mNumChildren = n;
  s->mRootNode->mChildren = new aiNode*[n];
  for (unsigned i = 0; i < n; ++i) {
    const NamedMesh& nm = meshes[i];
    auto* mat = new aiMaterial();
    const aiString name(nm.name + "-material");
    mat->AddProperty(&name, AI_MATKEY_NAME);
    const aiColor4D diffuse(nm.material.color.r, nm.material.color.g, nm.material.color.b, nm.material.color.a);
    mat->AddProperty(&diffuse, 1, AI_MATKEY_COLOR_DIFFUSE);
    mat->AddProperty(&diffuse, 1, AI_MATKEY_BASE_COLOR);
    s->mMaterials[i] = mat;

    auto* m = new aiMesh();
    m->mName = nm.name;
    m->mMaterialIndex = i;
    m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    const TriMesh& t = nm.mesh;
    m->mNumVertices = static_cast<unsigned>(t.positions.size());
    m->mVertices = new aiVector3D[m->mNumVertices];
    m->mNormals = new aiVector3D[m->mNumVertices];
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      m->mVertices[v] = aiVector3D(t.positions[v].x(), t.positions[v].y(), t.positions[v].z());
      m->mNormals[v] = aiVector3D(t.normals[v].x(), t.normals[v].y(), t.normals[v].z());
    }
    if (!t.colors.empty()) {
      m->mColors[0] = new aiColor4D[m->mNumVertices];
      for (unsigned v = 0; v < m->mNumVertices; ++v)
        m->mColors[0][v] = aiColor4D(t.colors[v].r, t.colors[v].g, t.colors[v].b, t.colors[v].a);
    }
    m->mNumFaces = static_cast<unsigned>(t.triangleCount());
    m->mFaces = new aiFace[m->mNumFaces];
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      m->mFaces[f].mNumIndices = 3;
      m->mFaces[f].mIndices = new unsigned[3]{t.indices[3 * f], t.indices[3 * f + 1], t.indices[3 * f + 2]};
    }
    s->mMeshes[i] = m;

    auto* node = new aiNode();
    node->mName = nm.name;
    node->mParent = s->mRootNode;
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{i};
    s->mRootNode->mChildren[i] = node;
  }
  return s;
}

}  // namespace

Result<MeshExportStats> exportMeshes(const Scene& scene, const std::string& path, MeshFormat format) {
  std::vector<NamedMesh> meshes = sceneMeshes(scene);
  if (meshes.empty()) return Error::input("exportMeshes(): the scene has no rope, fingers or fixtures to export");
  if (format == MeshFormat::Stl || format == MeshFormat::Ply) {
    NamedMesh all;
    all.name = "knot";
    all.material = meshes.front().material;
    bool anyColors = false;
    for (const NamedMesh& m : meshes) anyColors = anyColors || !m.mesh.colors.empty();
    for (NamedMesh& m : meshes) {
      if (anyColors && m.mesh.colors.empty()) m.mesh.paint(m.material.color);
      all.mesh.append(m.mesh);
    }
    meshes = {std::move(all)};
  }
  MeshExportStats stats;
  stats.meshes = meshes.size();
  for (const NamedMesh& m : meshes) {
    stats.vertices += m.mesh.vertexCount();
    stats.faces += m.mesh.triangleCount();
  }
  const std::unique_ptr<aiScene> s = toAssimp(meshes);
  const char* id = format == MeshFormat::Obj ? "objnomtl"
                   : format == MeshFormat::Glb ? "glb2"
                   : format == MeshFormat::Stl ? "stlb"
                                               : "plyb";
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(s.get(), id);
  if (!blob)
    return Error::runtime("cannot export '" + path + "': assimp (" + id + "): " + exporter.GetErrorString());
  auto ok = writeFileAtomic(path, std::string(static_cast<const char*>(blob->data), blob->size));
  if (!ok) return ok.error();
  return stats;
}

}  // namespace knot::render

#pragma once
// Mesh export through assimp: the rope tube, the finger markers and the fixtures of a
// scene as OBJ, glTF 2.0 binary (.glb), STL or PLY, for Blender users and 3D printing.

#include <string>

#include "core/base/result.hpp"
#include "render/scene.hpp"
#include "render/tessellate.hpp"

namespace knot::render {

// The mesh file formats written.
enum class MeshFormat { Obj, Glb, Stl, Ply };

// The format named by a file's extension (.obj, .glb, .stl, .ply).
core::Result<MeshFormat> meshFormatFromPath(const std::string& path);
std::string meshFormatExtension(MeshFormat f);

// The triangle meshes a scene exports: one per rope, one for all fingers of a node, one
// for all fixtures of a node; in world coordinates. Tube sides are fixed (`sides`).
std::vector<NamedMesh> sceneMeshes(const Scene& scene, int sides = 16);

// Counts of what was written.
struct MeshExportStats {
  std::size_t meshes = 0;
  std::size_t vertices = 0;
  std::size_t faces = 0;  // triangles
};

// Writes the scene's meshes to `path` (atomically). STL and PLY hold one mesh, so the
// meshes are merged for them.
core::Result<MeshExportStats> exportMeshes(const Scene& scene, const std::string& path, MeshFormat format);

}  // namespace knot::render

#include "render/mesh_export.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>

#include "render/views.hpp"
#include "test_scenes.hpp"
#include "test_support.hpp"

namespace knot::render {
namespace {

Scene exportScene(FingerShape shape) {
  const core::Diagram d = test::overhandDiagram();
  ViewOptions o;
  o.fingerShape = shape;
  return liftScene(test::simpleLift(d, 0.5), o);
}

struct Counts {
  std::size_t meshes = 0, vertices = 0, faces = 0;
};

Counts reimport(const std::string& path, unsigned flags) {
  Assimp::Importer imp;
  const aiScene* s = imp.ReadFile(path, flags);
  Counts c;
  if (!s) return c;
  c.meshes = s->mNumMeshes;
  for (unsigned i = 0; i < s->mNumMeshes; ++i) {
    c.vertices += s->mMeshes[i]->mNumVertices;
    c.faces += s->mMeshes[i]->mNumFaces;
  }
  return c;
}

TEST(MeshExportTest, FormatsFromExtensions) {
  EXPECT_EQ(meshFormatFromPath("a/b.OBJ").value(), MeshFormat::Obj);
  EXPECT_EQ(meshFormatFromPath("x.glb").value(), MeshFormat::Glb);
  EXPECT_EQ(meshFormatFromPath("x.stl").value(), MeshFormat::Stl);
  EXPECT_EQ(meshFormatFromPath("x.ply").value(), MeshFormat::Ply);
  EXPECT_FALSE(meshFormatFromPath("x.fbx").ok());
}

TEST(MeshExportTest, SceneMeshesAreRopeAndFingers) {
  const auto meshes = sceneMeshes(exportScene(FingerShape::Fingertip));
  ASSERT_EQ(meshes.size(), 2u);
  EXPECT_EQ(meshes[0].name, "rope");
  EXPECT_EQ(meshes[1].name, "fingers");
  EXPECT_GT(meshes[1].mesh.triangleCount(), 36u * 500u);
}

TEST(MeshExportTest, EveryFormatReimportsWithTheSameCounts) {
  const std::string dir = test::tempDir("mesh");
  for (FingerShape shape : {FingerShape::Fingertip, FingerShape::Sphere}) {
    const Scene scene = exportScene(shape);
    for (MeshFormat f : {MeshFormat::Obj, MeshFormat::Glb, MeshFormat::Stl, MeshFormat::Ply}) {
      const std::string path = dir + "/knot." + meshFormatExtension(f);
      auto stats = exportMeshes(scene, path, f);
      ASSERT_TRUE(stats.ok()) << stats.error().message;
      SCOPED_TRACE(path);
      if (f == MeshFormat::Stl) {
        // STL stores three corners per triangle and no shared vertices.
        const Counts c = reimport(path, 0);
        EXPECT_EQ(c.faces, stats->faces);
        EXPECT_EQ(c.vertices, 3 * stats->faces);
        continue;
      }
      // OBJ keeps positions and normals in separate lists; welding identical corners on
      // import gives back the exported vertices.
      const Counts c = reimport(path, f == MeshFormat::Obj ? unsigned(aiProcess_JoinIdenticalVertices) : 0u);
      EXPECT_EQ(c.meshes, stats->meshes);
      EXPECT_EQ(c.faces, stats->faces);
      EXPECT_EQ(c.vertices, stats->vertices);
    }
  }
}

TEST(MeshExportTest, EmptySceneIsAnInputError) {
  auto r = exportMeshes(Scene{}, test::tempDir("empty") + "/x.obj", MeshFormat::Obj);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, core::ErrorKind::Input);
}

}  // namespace
}  // namespace knot::render

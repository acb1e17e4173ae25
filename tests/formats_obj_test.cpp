// The streaming OBJ reader (formats/detail/obj_reader.h) against OpenMesh's, the independent
// reader, on real exports and on every statement form OBJ allows; and its refusals.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "formats/detail/obj_reader.h"
#include "formats/mesh_import.h"
#include "scratch_folder.h"

namespace wedge {
namespace {

namespace fs = std::filesystem;

// OpenMesh reads OBJ coordinates as floats; ours are the doubles the file spells.
void expect_same_mesh(const TriangleMesh& ours, const TriangleMesh& openmesh,
                      const std::string& what) {
  ASSERT_EQ(ours.triangles, openmesh.triangles) << what;
  ASSERT_EQ(ours.positions.size(), openmesh.positions.size()) << what;
  for (size_t v = 0; v < ours.positions.size(); ++v)
    for (int a = 0; a < 3; ++a)
      ASSERT_EQ(float(ours.positions[v][a]), float(openmesh.positions[v][a]))
          << what << " vertex " << v;
}

fs::path write_text(const std::string& name, const std::string& text) {
  const fs::path file = testing::scratch_folder("wedge_obj") / name;
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

TEST(ObjReader, AgreesWithOpenMeshOnRealExports) {
  for (const char* file :
       {WEDGE_DATA_DIR "/meshes/cube.obj", WEDGE_TESTDATA_DIR "/derived/elephant.obj",
        WEDGE_TESTDATA_DIR "/derived/shark.obj"}) {
    ASSERT_TRUE(fs::exists(file)) << file << " is missing: run `make testdata`";
    expect_same_mesh(load_triangle_mesh(file), load_triangle_mesh_with_openmesh(file), file);
  }
}

TEST(ObjReader, ReadsEveryCornerFormAndSkipsWhatIsNotGeometry) {
  // One quad written four ways, plus everything a DCC export adds around it.
  const std::string text =
      "# comment\r\nmtllib scene.mtl\no quad\ng part\n"
      "v 0 0 0\nv\t1 0 0 1.0\nv 1 1 0 0.5 0.5 0.5\nv +0 1e0 -0\nvt 0 0\nvt 1 0\nvn 0 0 1\n"
      "usemtl red\ns off\n"
      "f 1 2 3 4\n"
      "f 1/1 2/2 3/1\n"
      "f 1//1 3//1 4//1\n"
      "f -4/1/1 -3/2/1 -2/1/1\n"
      "l 1 2\n";
  const ObjGeometry obj = parse_obj(text.data(), text.size(), "forms.obj");
  ASSERT_EQ(obj.positions.size(), 4u);
  EXPECT_EQ(obj.positions[1], (std::array<double, 3>{1, 0, 0}));
  EXPECT_EQ(obj.positions[3], (std::array<double, 3>{0, 1, 0}));
  using T = std::array<std::uint32_t, 3>;
  EXPECT_EQ(obj.triangles, (std::vector<T>{{0, 1, 2}, {0, 2, 3}, {0, 1, 2}, {0, 2, 3}, {0, 1, 2}}));
  // And the same file through both readers, welded.
  const fs::path file = write_text("forms.obj", text);
  expect_same_mesh(load_triangle_mesh(file), load_triangle_mesh_with_openmesh(file), "forms.obj");
  // A backslash continues a statement on the next line (OBJ spec; OpenMesh's reader
  // does not follow it, so this one is checked alone).
  const std::string continued = "v 0 0 0\nv 1 0 \\\n 0\nv 0 1 0\nf 1 \\\r\n 2 3\n";
  const ObjGeometry joined = parse_obj(continued.data(), continued.size(), "c.obj");
  EXPECT_EQ(joined.positions.size(), 3u);
  EXPECT_EQ(joined.triangles, (std::vector<T>{{0, 1, 2}}));
}

TEST(ObjReader, RefusesBrokenFilesNamingTheLine) {
  auto error = [](const std::string& text) {
    try {
      parse_obj(text.data(), text.size(), "bad.obj");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("v 1 2\nf 1 1 1\n").find("bad.obj: line 1: expected a z coordinate"),
            std::string::npos);
  EXPECT_NE(error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n").find("line 4: expected a vertex index"),
            std::string::npos);
  EXPECT_NE(error("v 0 0 0\nf 0 1 1\n").find("vertex index 0 out of range"), std::string::npos);
  EXPECT_NE(error("v 0 0 0\nf -2 1 1\n").find("vertex index -2 out of range"), std::string::npos);
  EXPECT_NE(error("v 0 0 0\nf 1 2 3\n").find("refers to vertex 2 of 1"), std::string::npos);
  EXPECT_NE(error("v 0 0 0\nf 1 99999999999999999999 1\n").find("expected a vertex index"),
            std::string::npos);
  // A truncated file ends mid-number: its last statement is refused or incomplete, never
  // read past the end.
  EXPECT_NE(error("v 0 0 0\nv 1 0").find("expected a z coordinate"), std::string::npos);
  // Short faces are skipped and counted; an empty file has no geometry.
  const std::string short_face = "v 0 0 0\nv 1 0 0\nf 1 2\n";
  EXPECT_EQ(parse_obj(short_face.data(), short_face.size(), "s.obj").short_faces, 1u);
  EXPECT_THROW(load_triangle_mesh(write_text("empty.obj", "")), InputError);
  EXPECT_THROW(load_triangle_mesh(write_text("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")),
               InputError);
}

}  // namespace
}  // namespace wedge

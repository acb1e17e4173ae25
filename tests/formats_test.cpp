// On-disk formats: EXR table layout and attributes read back by OpenEXR directly, reader
// refusals, atomic writes, and light textures.
#include <ImfChannelList.h>
#include <ImfEnvmapAttribute.h>
#include <ImfFloatAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfRgbaFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <gtest/gtest.h>
#include <png.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include "cli_runner.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/sha256.h"
#include "core/temporary_files.h"
#include "formats/exr_table.h"
#include "formats/image_files.h"
#include "formats/light_texture.h"
#include "formats/mesh_import.h"
#include "lutgen/ama4d.h"
#include "lutgen/atan2cube.h"
#include "lutgen/sphere3d.h"
#include "lutgen/table_file.h"
#include "scratch_folder.h"

namespace wedge {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return testing::scratch_folder("wedge_formats_test") / name;
}

// Reads one channel of an EXR with OpenEXR alone, independent of read_exr_table.
std::vector<float> raw_channel(const fs::path& file, const char* channel, int& width, int& height) {
  Imf::InputFile in(file.c_str());
  const Imath::Box2i window = in.header().dataWindow();
  width = window.max.x - window.min.x + 1;
  height = window.max.y - window.min.y + 1;
  std::vector<float> pixels(static_cast<size_t>(width) * height);
  Imf::FrameBuffer frame;
  frame.insert(channel, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(pixels.data()),
                                   sizeof(float), sizeof(float) * width));
  in.setFrameBuffer(frame);
  in.readPixels(window.min.y, window.max.y);
  return pixels;
}

std::string raw_string(const fs::path& file, const char* name) {
  Imf::InputFile in(file.c_str());
  const auto* attribute = in.header().findTypedAttribute<Imf::StringAttribute>(name);
  return attribute ? attribute->value() : "";
}

TEST(ExrTable, Sphere3dAtlasLayoutAndAttributes) {
  const Sphere3dDims dims{7, 5, 3};
  const Sphere3dTable table =
      bake_sphere3d(sphere3d_parameterization("thesis"), dims, PixelStorage::half);
  const fs::path file = scratch("sphere.exr");
  measure_and_write(file, sphere3d_to_exr(table), table, nullptr, VerifyOptions{1000, 1});
  int width = 0, height = 0;
  const std::vector<float> same = raw_channel(file, "same", width, height);
  const std::vector<float> diff = raw_channel(file, "diff", width, height);
  ASSERT_EQ(width, 7);
  ASSERT_EQ(height, 15);
  const auto& param = sphere3d_parameterization("thesis");
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 3; ++k) {
        // Pixel (x, y) = (i, k*N1 + j), HALF-rounded texel value.
        const size_t pixel = static_cast<size_t>(k * 5 + j) * 7 + i;
        EXPECT_NEAR(same[pixel], param.texel_value(i, j, k, true, dims), 5e-4);
        EXPECT_NEAR(diff[pixel], param.texel_value(i, j, k, false, dims), 5e-4);
      }
  EXPECT_EQ(raw_string(file, "wedge.kind"), "sphere3d");
  EXPECT_EQ(raw_string(file, "wedge.dims"), "7x5x3");
  EXPECT_EQ(raw_string(file, "wedge.param"), "thesis");
  EXPECT_EQ(raw_string(file, "wedge.light"), "disk");
  EXPECT_FALSE(raw_string(file, "wedge.sampling").empty());
  EXPECT_FALSE(raw_string(file, "wedge.generator").empty());
  Imf::InputFile in(file.c_str());
  EXPECT_EQ(in.header().channels().findChannel("same")->type, Imf::HALF);
  ASSERT_NE(in.header().findTypedAttribute<Imf::FloatAttribute>("wedge.maxAbsError"), nullptr);

  const LoadedTable loaded = load_table(file);
  const auto& back = std::get<Sphere3dTable>(loaded.table);
  EXPECT_EQ(back.same, table.same);
  EXPECT_EQ(back.diff, table.diff);
  EXPECT_EQ(back.param->name(), "thesis");
}

TEST(ExrTable, Ama4dAtlasLayout) {
  const Ama4dTable table = bake_ama4d(DiskLight(), 4, PixelStorage::full_float);
  const fs::path file = scratch("ama.exr");
  write_exr_table(file, ama4d_to_exr(table));
  int width = 0, height = 0;
  const std::vector<float> coverage = raw_channel(file, "coverage", width, height);
  ASSERT_EQ(width, 16);
  ASSERT_EQ(height, 16);
  const DiskLight disk;
  // Pixel (i1*N + i2, j1*N + j2) holds E(A', B') for centres (i1, j1) and (i2, j2).
  const auto centre = [](int i) { return ama4d_texel_centre(i, 4); };
  const glm::dvec2 a = disk.clamp_into({centre(3), centre(1)});
  const glm::dvec2 b = disk.clamp_into({centre(0), centre(2)});
  EXPECT_FLOAT_EQ(coverage[static_cast<size_t>(1 * 4 + 2) * 16 + (3 * 4 + 0)],
                  static_cast<float>(disk.edge_term(a, b)));
  EXPECT_EQ(raw_string(file, "wedge.dims"), "4x4x4x4");
  EXPECT_EQ(raw_string(file, "wedge.light"), "disk");
}

TEST(ExrTable, Atan2CubeIsAStandardCubeEnvmap) {
  const fs::path file = scratch("cube.exr");
  write_exr_table(file, atan2cube_to_exr(bake_atan2cube(8, PixelStorage::full_float)));
  Imf::InputFile in(file.c_str());
  ASSERT_TRUE(Imf::hasEnvmap(in.header()));
  EXPECT_EQ(Imf::envmap(in.header()), Imf::ENVMAP_CUBE);
  int width = 0, height = 0;
  const std::vector<float> values = raw_channel(file, "Y", width, height);
  ASSERT_EQ(width, 8);
  ASSERT_EQ(height, 48);
  const Imath::Box2i window = in.header().dataWindow();
  for (int f = 0; f < 6; ++f) {
    for (int y = 0; y < 8; ++y) {
      for (int x = 0; x < 8; ++x) {
        const auto face = static_cast<Imf::CubeMapFace>(f);
        const Imath::V2f in_face(static_cast<float>(x), static_cast<float>(y));
        const Imath::V3f d = Imf::CubeMap::direction(face, window, in_face);
        const Imath::V2f pixel = Imf::CubeMap::pixelPosition(face, window, in_face);
        EXPECT_NEAR(values[static_cast<size_t>(pixel.y) * 8 + static_cast<size_t>(pixel.x)],
                    std::atan2(d.y, d.x) / (2 * M_PI) + 0.5, 1e-6);
      }
    }
  }
  // +X face first: its centre direction has atan2 = 0, value 1/2.
  EXPECT_NEAR(values[4 * 8 + 4], 0.5, 0.1);
}

void expect_input_error(const fs::path& file, const std::string& needle) {
  try {
    load_table(file);
    ADD_FAILURE() << "expected InputError for " << file;
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(needle), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find(file.string()), std::string::npos) << error.what();
  }
}

TEST(ExrTable, ReaderRefusesBadFiles) {
  const Sphere3dTable table =
      bake_sphere3d(sphere3d_parameterization("thesis"), {4, 4, 4}, PixelStorage::half);
  ExrTable image = sphere3d_to_exr(table);

  image.attributes.kind = "sphere5d";
  write_exr_table(scratch("kind.exr"), image);
  expect_input_error(scratch("kind.exr"), "wedge.kind");

  image.attributes.kind = "sphere3d";
  image.attributes.format_version = 99;
  write_exr_table(scratch("version.exr"), image);
  expect_input_error(scratch("version.exr"), "wedge.formatVersion");

  image.attributes.format_version = kTableFormatVersion;
  image.attributes.dims = "4x4x5";
  write_exr_table(scratch("dims.exr"), image);
  expect_input_error(scratch("dims.exr"), "wedge.dims");

  image.attributes.dims = "4x4x4";
  image.attributes.param = "spiral";
  write_exr_table(scratch("param.exr"), image);
  expect_input_error(scratch("param.exr"), "wedge.param");

  // Empty, truncated, not-an-EXR, missing.
  std::ofstream(scratch("empty.exr")).close();
  expect_input_error(scratch("empty.exr"), "EXR");
  image.attributes.param = "thesis";
  write_exr_table(scratch("whole.exr"), image);
  std::vector<char> bytes(fs::file_size(scratch("whole.exr")));
  std::ifstream(scratch("whole.exr"), std::ios::binary)
      .read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  std::ofstream(scratch("truncated.exr"), std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  expect_input_error(scratch("truncated.exr"), "EXR");
  std::ofstream(scratch("text.exr")) << "hello, this is not an image";
  expect_input_error(scratch("text.exr"), "EXR");
  expect_input_error(scratch("missing.exr"), "no such file");
  // A header that claims an enormous image but holds no scan lines.
  {
    Imf::Header header(60000, 60000);
    header.insert("wedge.kind", Imf::StringAttribute("sphere3d"));
    header.insert("wedge.formatVersion", Imf::IntAttribute(kTableFormatVersion));
    header.channels().insert("same", Imf::Channel(Imf::HALF));
    Imf::OutputFile out(scratch("huge.exr").c_str(), header);
  }
  expect_input_error(scratch("huge.exr"), "EXR data window 60000 x 60000: expected 1 to");
  // A UINT channel would read as integers up to 4e9: only HALF and FLOAT are tables.
  {
    Imf::Header header(4, 4);
    header.insert("wedge.kind", Imf::StringAttribute("ama4d"));
    header.insert("wedge.formatVersion", Imf::IntAttribute(kTableFormatVersion));
    header.channels().insert("coverage", Imf::Channel(Imf::UINT));
    std::vector<unsigned int> texels(16, 0xffffffffu);
    Imf::FrameBuffer frame;
    frame.insert("coverage", Imf::Slice(Imf::UINT, reinterpret_cast<char*>(texels.data()),
                                        sizeof(unsigned int), 4 * sizeof(unsigned int)));
    Imf::OutputFile out(scratch("uint.exr").c_str(), header);
    out.setFrameBuffer(frame);
    out.writePixels(4);
  }
  expect_input_error(scratch("uint.exr"), "channel 'coverage' holds UINT texels");
  // A NaN or infinite texel would spread through every interpolated lookup beside it.
  for (const float bad :
       {std::numeric_limits<float>::quiet_NaN(), -std::numeric_limits<float>::infinity()}) {
    ExrTable corrupt = image;
    corrupt.storage = PixelStorage::full_float;
    corrupt.channels[1][corrupt.width + 3] = bad;
    write_exr_table(scratch("nonfinite.exr"), corrupt);
    expect_input_error(scratch("nonfinite.exr"),
                       "channel '" + corrupt.channel_names[1] + "' texel (3, 1) is");
  }
}

// An attribute whose size field claims more bytes than the file holds: OpenEXR sized its
// buffer from that field before reading, so a 613-byte table asked for 1.7 GB. Every EXR
// reader refuses it, naming the file and the attribute.
TEST(ExrFiles, AnAttributeLongerThanTheFileIsRefusedByEveryReader) {
  const fs::path table = scratch("claims.exr");
  write_exr_table(table, atan2cube_to_exr(bake_atan2cube(4, PixelStorage::half)));
  std::string bytes = wedge::testing::read_bytes(table);
  const std::string key = std::string("wedge.kind") + '\0' + "string" + '\0';
  const size_t at = bytes.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::uint32_t claimed = 0x6C000004;
  bytes.replace(at + key.size(), 4, reinterpret_cast<const char*>(&claimed), 4);
  std::ofstream(table, std::ios::binary) << bytes;
  const auto expect_refused = [&](const std::function<void()>& read) {
    try {
      read();
      ADD_FAILURE() << "accepted";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what())
                    .find(table.string() + ": EXR attribute 'wedge.kind' "
                                           "declares 1811939332 bytes"),
                std::string::npos)
          << error.what();
    }
  };
  expect_refused([&] { read_exr_table(table); });
  expect_refused([&] { read_float_exr(table); });
  expect_refused([&] { load_light_texture(table); });
  // A channel list whose size field is short of its entries: OpenEXR reads the list to
  // its terminator and then parses the rest of the header out of step.
  {
    write_exr_table(scratch("chlist.exr"), atan2cube_to_exr(bake_atan2cube(4, PixelStorage::half)));
    std::string shifted = wedge::testing::read_bytes(scratch("chlist.exr"));
    const std::string chlist = std::string("channels") + '\0' + "chlist" + '\0';
    const size_t list = shifted.find(chlist) + chlist.size();
    shifted[list] = static_cast<char>(shifted[list] - 4);
    std::ofstream(scratch("chlist.exr"), std::ios::binary) << shifted;
    try {
      read_exr_table(scratch("chlist.exr"));
      ADD_FAILURE() << "accepted";
    } catch (const InputError& error) {
      EXPECT_NE(
          std::string(error.what()).find("attribute 'channels' does not end where its size says"),
          std::string::npos)
          << error.what();
    }
  }
  // A 1218-byte ZIP table whose data window decodes to 128 MB: past deflate's ratio.
  try {
    read_exr_table(WEDGE_DATA_DIR
                   "/../tests/fuzz/regressions/table_reader/"
                   "timeout_decompression_bomb.exr");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what())
                  .find("decodes to 127926784 bytes, more than a 1218-byte "
                        "file can hold at 1100:1"),
              std::string::npos)
        << error.what();
  }
  // The in-memory decoder the fuzz target uses says the same of the same bytes.
  try {
    decode_exr_table(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), "m.exr");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("m.exr: EXR attribute 'wedge.kind'"),
              std::string::npos);
  }
}

TEST(ExrTable, ParsesDims) {
  EXPECT_EQ(parse_dims("32x16x8"), (std::vector<int>{32, 16, 8}));
  EXPECT_EQ(parse_dims("7"), (std::vector<int>{7}));
  for (const char* bad : {"", "x", "32x", "x32", "32xx16", "32 x 16", "-4x4", "0x4", "32x16x",
                          "4X4", "99999999999x2"}) {
    EXPECT_TRUE(parse_dims(bad).empty()) << bad;
  }
}

TEST(AtomicFile, FailedWriteLeavesNothing) {
  const fs::path target = scratch("atomic.txt");
  fs::remove(target);
  EXPECT_THROW(write_atomically(target,
                                [](const fs::path& temporary) {
                                  std::ofstream(temporary) << "half";
                                  throw OutputError("simulated failure");
                                }),
               OutputError);
  EXPECT_FALSE(fs::exists(target));
  for (const auto& entry : fs::directory_iterator(target.parent_path())) {
    EXPECT_EQ(entry.path().string().find("atomic.txt.tmp"), std::string::npos);
  }
  write_text_atomically(target, "whole");
  std::string contents;
  std::ifstream(target) >> contents;
  EXPECT_EQ(contents, "whole");
  EXPECT_THROW(write_text_atomically("/proc/wedge_cannot_write_here/x.txt", "x"), OutputError);
}

// A run ended by SIGTERM mid-run (here with an output staged, its temporary on disk)
// leaves nothing behind, and still dies by the signal.
TEST(AtomicFile, TerminatingSignalsRemoveTheRunsTemporaries) {
  const fs::path folder = testing::scratch_folder("wedge_sigterm");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    remove_temporaries_on_signals();
    OutputTransaction outputs;
    write_text_atomically(folder / "staged.txt", "never committed");
    ::raise(SIGTERM);
    ::_exit(0);  // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_TRUE(fs::is_empty(folder)) << fs::directory_iterator(folder)->path();
}

// What a SIGKILL leaves: the next write into the folder removes temporaries whose writer
// no longer runs, and nothing else.
TEST(AtomicFile, TemporariesOfWritersThatNoLongerRunAreRemoved) {
  const fs::path folder = testing::scratch_folder("wedge_stale");
  const pid_t dead = ::fork();
  ASSERT_GE(dead, 0);
  if (dead == 0) ::_exit(0);
  ASSERT_EQ(::waitpid(dead, nullptr, 0), dead);
  const std::string ours = std::to_string(::getpid()), gone = std::to_string(dead);
  const std::vector<std::string> names = {"asset.glb.tmp-" + gone + "-3", "old.exr.tmp-" + gone,
                                          "live.json.tmp-" + ours + "-1", "notes.tmp-draft"};
  for (const std::string& name : names) std::ofstream(folder / name) << "x";
  write_text_atomically(folder / "report.json", "{}");
  EXPECT_FALSE(fs::exists(folder / ("asset.glb.tmp-" + gone + "-3")));
  EXPECT_FALSE(fs::exists(folder / ("old.exr.tmp-" + gone)));
  EXPECT_TRUE(fs::exists(folder / ("live.json.tmp-" + ours + "-1")));
  EXPECT_TRUE(fs::exists(folder / "notes.tmp-draft"));
  EXPECT_TRUE(fs::exists(folder / "report.json"));
}

void write_png(const fs::path& file, int width, int height,
               const std::vector<unsigned char>& gray) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_GRAY;
  ASSERT_TRUE(png_image_write_to_file(&image, file.c_str(), 0, gray.data(), 0, nullptr));
}

TEST(LightTexture, LoadsPngAsLinearLightAndRefusesBadTextures) {
  const fs::path file = scratch("texture.png");
  write_png(file, 2, 2, {0, 255, 128, 255});
  const LightTexture texture = load_light_texture(file);
  ASSERT_EQ(texture.width, 2);
  EXPECT_NEAR(texture.at(0, 0), 0.0, 1e-6);
  EXPECT_NEAR(texture.at(1, 0), 1.0, 1e-6);
  // libpng decodes an untagged (sRGB) PNG with its gamma-2.2 curve.
  EXPECT_NEAR(texture.at(0, 1), std::pow(128.0 / 255.0, 2.2), 1e-3);
  write_png(scratch("black.png"), 2, 2, {0, 0, 0, 0});
  EXPECT_THROW(load_light_texture(scratch("black.png")), InputError);
  std::ofstream(scratch("broken.png"), std::ios::binary) << "\x89PNG\r\n\x1a\n garbage";
  EXPECT_THROW(load_light_texture(scratch("broken.png")), InputError);
  EXPECT_THROW(load_light_texture(scratch("nothing.png")), InputError);
  // A valid header claiming 65536 x 65536 texels is refused before any allocation.
  const auto chunk = [](const std::string& kind, const std::string& data) {
    std::string out;
    for (int shift = 24; shift >= 0; shift -= 8)
      out += static_cast<char>((data.size() >> shift) & 0xff);
    const std::string body = kind + data;
    const uLong crc =
        crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()));
    out += body;
    for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((crc >> shift) & 0xff);
    return out;
  };
  const std::string header{"\x00\x01\x00\x00\x00\x01\x00\x00\x08\x00\x00\x00\x00", 13};
  std::ofstream(scratch("huge.png"), std::ios::binary)
      << std::string("\x89PNG\r\n\x1a\n", 8) << chunk("IHDR", header)
      << chunk("IDAT", std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8)) << chunk("IEND", "");
  try {
    load_light_texture(scratch("huge.png"));
    ADD_FAILURE() << "huge PNG accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("65536x65536"), std::string::npos) << error.what();
  }
}

TEST(MeshImport, ReadsAndWeldsObjOffAndStl) {
  const TriangleMesh cube = load_triangle_mesh(fs::path(WEDGE_DATA_DIR) / "meshes/cube.obj");
  EXPECT_EQ(cube.positions.size(), 8u);
  EXPECT_EQ(cube.triangles.size(), 12u);  // 6 quads, fan-triangulated
  EXPECT_EQ(cube.boundary_edges(), 0u);
  const TriangleMesh prism = load_triangle_mesh(fs::path(WEDGE_DATA_DIR) / "meshes/l_prism.off");
  EXPECT_EQ(prism.boundary_edges(), 0u);
  EXPECT_EQ(prism.triangles.size(), 8u + 12u);
  // An ASCII STL repeats positions per facet: welding makes the tetrahedron closed.
  std::ofstream stl(scratch("tetra.stl"));
  stl << "solid t\n";
  const double v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& f : faces) {
    stl << " facet normal 0 0 0\n  outer loop\n";
    for (int k : f) stl << "   vertex " << v[k][0] << " " << v[k][1] << " " << v[k][2] << "\n";
    stl << "  endloop\n endfacet\n";
  }
  stl << "endsolid t\n";
  stl.close();
  const TriangleMesh tetra = load_triangle_mesh(scratch("tetra.stl"));
  EXPECT_EQ(tetra.positions.size(), 4u);
  EXPECT_EQ(tetra.triangles.size(), 4u);
  EXPECT_EQ(tetra.boundary_edges(), 0u);
}

TEST(MeshImport, RefusesBadMeshes) {
  EXPECT_THROW(load_triangle_mesh(scratch("absent.obj")), InputError);
  std::ofstream(scratch("mesh.xyz")) << "1 2 3";
  EXPECT_THROW(load_triangle_mesh(scratch("mesh.xyz")), InputError);
  std::ofstream(scratch("empty.obj")).close();
  EXPECT_THROW(load_triangle_mesh(scratch("empty.obj")), InputError);
  std::ofstream(scratch("open.obj")) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  EXPECT_EQ(load_triangle_mesh(scratch("open.obj")).boundary_edges(), 3u);
}

TEST(LightTexture, LoadsExrAsLuminance) {
  const fs::path file = scratch("texture.exr");
  {
    Imf::RgbaOutputFile out(file.c_str(), 3, 1, Imf::WRITE_RGBA);
    Imf::Rgba pixels[3] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0.5, 0.5, 0.5, 1}};
    out.setFrameBuffer(pixels, 1, 3);
    out.writePixels(1);
  }
  const LightTexture texture = load_light_texture(file);
  ASSERT_EQ(texture.width, 3);
  ASSERT_EQ(texture.height, 1);
  EXPECT_NEAR(texture.at(0, 0), 0.2126, 1e-3);  // Rec. 709 luminance weights
  EXPECT_NEAR(texture.at(1, 0), 0.7152, 1e-3);
  EXPECT_NEAR(texture.at(2, 0), 0.5, 1e-3);
  {
    Imf::RgbaOutputFile out(scratch("negative.exr").c_str(), 1, 1, Imf::WRITE_RGBA);
    Imf::Rgba pixel{-1, 0, 0, 1};
    out.setFrameBuffer(&pixel, 1, 1);
    out.writePixels(1);
  }
  EXPECT_THROW(load_light_texture(scratch("negative.exr")), InputError);
}

TEST(Sha256, KnownDigest) {
  std::ofstream(scratch("abc.txt"), std::ios::binary) << "abc";
  EXPECT_EQ(sha256_of_file(scratch("abc.txt")),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

}  // namespace
}  // namespace wedge

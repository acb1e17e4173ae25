// `meshprep build --cache DIR` (meshprep/caster_cache.h): unchanged casters come from the
// cache, changed ones are prepared and stored, and the asset is byte-identical to a clean
// build's, also when two builds share one cache at once and when an entry is damaged.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "cli_runner.h"
#include "core/sha256.h"
#include "core/temporary_files.h"
#include "gltf_fixture.h"
#include "meshprep/caster_cache.h"
#include "tests/fixtures/mesh_fixtures.h"

namespace wedge::meshprep {
namespace {

namespace fs = std::filesystem;
using testing::read_bytes;
using testing::read_json;

const testing::CliRunner kMeshprep(WEDGE_MESHPREP_PATH, "wedge_meshprep_cache");

// A three-part export; the torus's tube radius is the part a test changes.
fs::path write_parts(const std::string& name, double tube) {
  const fs::path file = kMeshprep.folder() / name;
  testing::write_gltf_parts(file, {{"box", testing::box_mesh({0, 0, 0}, {1, 1, 1}), ""},
                                   {"torus", testing::torus_mesh(2, tube, 24, 12), ""},
                                   {"sphere", testing::sphere_mesh({5, 1, 0}, 1, 12, 16), ""}});
  return file;
}

// How many casters of the build's JSON report came from the cache.
int cached(const std::string& json) {
  int count = 0;
  const auto report = read_json(kMeshprep.folder() / json);  // held: the loop reads into it
  for (const auto& mesh : report["scenes"][0]["meshes"])
    count += mesh["cached"].get<bool>() ? 1 : 0;
  return count;
}

TEST(CasterCache, RebuildsOnlyTheChangedCasterAndWritesTheSameBytes) {
  std::string output;
  const std::string light = " --light 0,6,0,0.5 --shadow-lod 0.02";
  const fs::path scene = write_parts("parts.gltf", 0.5);
  ASSERT_EQ(kMeshprep.run("build parts.gltf -o clean.glb" + light, &output), 0) << output;
  ASSERT_EQ(
      kMeshprep.run("build parts.gltf -o first.glb --cache c --json first.json" + light, &output),
      0)
      << output;
  EXPECT_EQ(cached("first.json"), 0);
  ASSERT_EQ(
      kMeshprep.run("build parts.gltf -o second.glb --cache c --json second.json" + light, &output),
      0)
      << output;
  EXPECT_EQ(cached("second.json"), 3);
  EXPECT_NE(output.find("3 of 3 casters read from the cache"), std::string::npos) << output;
  const std::string clean = read_bytes(kMeshprep.folder() / "clean.glb");
  EXPECT_EQ(read_bytes(kMeshprep.folder() / "first.glb"), clean);
  EXPECT_EQ(read_bytes(kMeshprep.folder() / "second.glb"), clean);

  // One part changed: it alone is prepared again, and the asset is a clean build's.
  write_parts("parts.gltf", 0.6);
  ASSERT_EQ(kMeshprep.run("build parts.gltf -o changed.glb --cache c --json changed.json" + light,
                          &output),
            0)
      << output;
  EXPECT_EQ(cached("changed.json"), 2);
  ASSERT_EQ(kMeshprep.run("build parts.gltf -o changed_clean.glb" + light, &output), 0) << output;
  EXPECT_EQ(read_bytes(kMeshprep.folder() / "changed.glb"),
            read_bytes(kMeshprep.folder() / "changed_clean.glb"));

  // Options that change a caster are in the key: another tolerance prepares afresh.
  ASSERT_EQ(kMeshprep.run("build parts.gltf -o other.glb --cache c --json other.json "
                          "--light 0,6,0,0.5 --shadow-lod 0.05",
                          &output),
            0)
      << output;
  EXPECT_LT(cached("other.json"), 3);
}

// The key leaves the input's path out: the softbox courtyard's casters are the
// courtyard's, so its build reads all four, and its report still names its own file.
TEST(CasterCache, CastersSharedByTwoScenesArePreparedOnce) {
  std::string output;
  ASSERT_EQ(kMeshprep.run("build '" WEDGE_DATA_DIR "/scenes/courtyard.gltf' -o yard.glb --cache s",
                          &output),
            0)
      << output;
  ASSERT_EQ(kMeshprep.run("build '" WEDGE_DATA_DIR "/scenes/courtyard_softbox.gltf' -o soft.glb "
                          "--cache s --json soft.json",
                          &output),
            0)
      << output;
  EXPECT_EQ(cached("soft.json"), 4);
  ASSERT_EQ(kMeshprep.run("build '" WEDGE_DATA_DIR "/scenes/courtyard_softbox.gltf' -o clean.glb",
                          &output),
            0)
      << output;
  EXPECT_EQ(read_bytes(kMeshprep.folder() / "soft.glb"),
            read_bytes(kMeshprep.folder() / "clean.glb"));
}

TEST(CasterCache, TwoBuildsAtOnceOnOneCacheWriteTheSameBytes) {
  std::string output;
  write_parts("shared.gltf", 0.5);
  const std::string build = "'" WEDGE_MESHPREP_PATH
                            "' build shared.gltf --light 0,6,0,0.5 "
                            "--shadow-lod 0.02 --cache together -o ";
  const std::string command = "cd '" + kMeshprep.folder().string() + "' && (" + build + "a.glb & " +
                              build + "b.glb & " + build + "c.glb & wait)";
  ASSERT_EQ(std::system(command.c_str()), 0);
  ASSERT_EQ(
      kMeshprep.run("build shared.gltf --light 0,6,0,0.5 --shadow-lod 0.02 -o alone.glb", &output),
      0)
      << output;
  const std::string alone = read_bytes(kMeshprep.folder() / "alone.glb");
  for (const char* name : {"a.glb", "b.glb", "c.glb"})
    EXPECT_EQ(read_bytes(kMeshprep.folder() / name), alone) << name;
  // No temporary is left behind, and each key has one entry.
  size_t entries = 0;
  for (const auto& file : fs::recursive_directory_iterator(kMeshprep.folder() / "together")) {
    if (!file.is_regular_file()) continue;
    EXPECT_EQ(file.path().extension(), ".wcache") << file.path();
    ++entries;
  }
  EXPECT_EQ(entries, 3u);
}

// An entry's layout (caster_cache.cpp): a 12-byte magic, its key and the SHA-256 of the
// rest as 64 hex digits each, then the rest.
constexpr size_t kMagic = 12, kHex = 64;

// Writes the SHA-256 of `entry`'s body into its header again, as a forger would.
void reseal(const fs::path& entry) {
  std::string bytes = read_bytes(entry);
  const std::string hash =
      sha256_hex(bytes.data() + kMagic + 2 * kHex, bytes.size() - kMagic - 2 * kHex);
  bytes.replace(kMagic + kHex, kHex, hash);
  std::ofstream(entry, std::ios::binary) << bytes;
}

// The cache's entry files, in name order.
std::vector<fs::path> entries_of(const fs::path& cache) {
  std::vector<fs::path> files;
  for (const auto& file : fs::recursive_directory_iterator(cache))
    if (file.is_regular_file()) files.push_back(file.path());
  std::sort(files.begin(), files.end());
  return files;
}

// Entries swapped among their names, and one with a single byte of geometry changed, are
// misses said in a warning, and are rebuilt and replaced: the asset is the clean one.
TEST(CasterCache, SwappedAndChangedEntriesAreMissesWithAWarning) {
  std::string output;
  write_parts("swapped.gltf", 0.5);
  ASSERT_EQ(kMeshprep.run("build swapped.gltf -o whole.glb --cache swap", &output), 0) << output;
  const std::vector<fs::path> files = entries_of(kMeshprep.folder() / "swap");
  ASSERT_EQ(files.size(), 3u);
  const std::string first = read_bytes(files[0]);
  std::ofstream(files[0], std::ios::binary) << read_bytes(files[1]);
  std::ofstream(files[1], std::ios::binary) << first;
  std::string changed = read_bytes(files[2]);
  changed[changed.size() - 9] ^= 1;  // a bit of the last vertex's coordinates
  std::ofstream(files[2], std::ios::binary) << changed;
  ASSERT_EQ(
      kMeshprep.run("build swapped.gltf -o again.glb --cache swap --json again.json", &output), 0)
      << output;
  EXPECT_EQ(cached("again.json"), 0);
  EXPECT_EQ(read_bytes(kMeshprep.folder() / "again.glb"),
            read_bytes(kMeshprep.folder() / "whole.glb"));
  for (const fs::path& file : {files[0], files[1]})
    EXPECT_NE(output.find(file.filename().string() + ": the entry of another caster; rebuilt"),
              std::string::npos)
        << output;
  EXPECT_NE(output.find(files[2].filename().string() +
                        ": its contents do not match their SHA-256; rebuilt"),
            std::string::npos)
      << output;
  ASSERT_EQ(
      kMeshprep.run("build swapped.gltf -o third.glb --cache swap --json third.json", &output), 0)
      << output;
  EXPECT_EQ(cached("third.json"), 3) << "the entries were replaced";
}

// Anything but a regular file at an entry's path is a miss with a warning: a FIFO is
// never opened (a read would block the build), and a folder, which no entry can replace,
// leaves that caster uncached with one warning naming the cache.
TEST(CasterCache, AFifoOrAFolderAtAnEntryIsAMiss) {
  std::string output;
  write_parts("fifo.gltf", 0.5);
  ASSERT_EQ(kMeshprep.run("build fifo.gltf -o whole.glb --cache f", &output), 0) << output;
  const std::vector<fs::path> files = entries_of(kMeshprep.folder() / "f");
  ASSERT_EQ(files.size(), 3u);
  fs::remove(files[0]);
  ASSERT_EQ(::mkfifo(files[0].c_str(), 0600), 0);
  fs::remove(files[1]);
  fs::create_directory(files[1]);
  ASSERT_EQ(kMeshprep.run("build fifo.gltf -o again.glb --cache f --json again.json", &output), 0)
      << output;
  EXPECT_EQ(cached("again.json"), 1);
  EXPECT_EQ(read_bytes(kMeshprep.folder() / "again.glb"),
            read_bytes(kMeshprep.folder() / "whole.glb"));
  EXPECT_NE(output.find(files[0].filename().string() + ": not a regular file; rebuilt"),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("cannot store the cache entry"), std::string::npos) << output;
  EXPECT_NE(output.find("takes no new entries in this build"), std::string::npos) << output;
  EXPECT_TRUE(fs::is_regular_file(files[0])) << "the FIFO was replaced by the entry";
}

// A cache that takes no entries (here every entry's folder is a file; a full or read-only
// disk acts alike) is an optimisation lost, not a failed build: the build succeeds with
// one warning naming the cache.
TEST(CasterCache, ACacheThatCannotBeWrittenIsLeftOutWithOneWarning) {
  std::string output;
  write_parts("full.gltf", 0.5);
  ASSERT_EQ(kMeshprep.run("build full.gltf -o whole.glb --cache full", &output), 0) << output;
  for (const fs::path& file : entries_of(kMeshprep.folder() / "full")) {
    fs::remove_all(file.parent_path());
    std::ofstream(file.parent_path()) << "not a folder";
  }
  ASSERT_EQ(kMeshprep.run("build full.gltf -o again.glb --cache full", &output), 0) << output;
  EXPECT_EQ(read_bytes(kMeshprep.folder() / "again.glb"),
            read_bytes(kMeshprep.folder() / "whole.glb"));
  const std::string warning = "the cache full takes no new entries in this build";
  ASSERT_NE(output.find(warning), std::string::npos) << output;
  EXPECT_EQ(output.find(warning), output.rfind(warning)) << "warned once";
}

// What a SIGKILL leaves while an entry is written, a temporary named by its writer's PID,
// is removed by the next store into its folder once that writer no longer runs.
TEST(CasterCache, AKilledWritersTemporaryIsRemovedByALaterStore) {
  std::string output;
  write_parts("killed.gltf", 0.5);
  ASSERT_EQ(kMeshprep.run("build killed.gltf -o whole.glb --cache k", &output), 0) << output;
  const fs::path entry = entries_of(kMeshprep.folder() / "k")[0];
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ASSERT_GT(gone, 0);
  ::waitpid(gone, nullptr, 0);  // a PID that no longer runs
  const fs::path left = entry.string() + ".tmp-" + std::to_string(gone) + "-0";
  std::ofstream(left) << "half an entry";
  fs::remove(entry);
  ASSERT_EQ(kMeshprep.run("build killed.gltf -o again.glb --cache k", &output), 0) << output;
  EXPECT_FALSE(fs::exists(left));
  EXPECT_TRUE(fs::is_regular_file(entry));
}

// A SIGTERM while an entry is written removes its temporary, and the run still ends by
// the signal. To hold the writer mid-entry without timing, the name its temporary will
// take (temporary_for's next: the PID and the counter after a probe's) is made a FIFO
// first: the write blocks once the pipe is full, after the temporary is tracked, and the
// first bytes read prove it got there.
TEST(CasterCache, ASignalWhileAnEntryIsWrittenRemovesItsTemporary) {
  const fs::path folder = kMeshprep.folder() / "signalled";
  fs::remove_all(folder);
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    remove_temporaries_on_signals();
    const CasterCache cache(folder);
    const std::string key(64, 'a');
    fs::create_directories(cache.entry(key).parent_path());
    const std::string probe = temporary_for(cache.entry(key)).string();
    const size_t dash = probe.rfind('-');
    const std::string temporary =
        probe.substr(0, dash + 1) + std::to_string(std::stoul(probe.substr(dash + 1)) + 1);
    if (::mkfifo(temporary.c_str(), 0600) != 0) ::_exit(2);
    const std::string line = temporary + "\n";
    if (::write(ready[1], line.data(), line.size()) != ssize_t(line.size())) ::_exit(2);
    PreparedCaster caster;
    caster.mesh.positions.assign(100000, {1, 2, 3});  // far more than a pipe holds
    cache.store(key, caster, "");
    ::_exit(3);  // not reached: the signal ends the store
  }
  ::close(ready[1]);
  std::string line;
  for (char c = 0; ::read(ready[0], &c, 1) == 1 && c != '\n';) line += c;
  ASSERT_FALSE(line.empty()) << "the writer could not make its FIFO";
  const fs::path temporary = line;
  std::ifstream fifo(temporary, std::ios::binary);  // unblocks the writer's open
  char head[12];
  ASSERT_TRUE(fifo.read(head, sizeof head));  // the writer is in its entry
  ::kill(child, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_FALSE(fs::exists(temporary));
  EXPECT_FALSE(fs::exists(folder / "aa" / (std::string(64, 'a') + ".wcache")));
}

TEST(CasterCache, ADamagedEntryIsAMissAndIsReplaced) {
  std::string output;
  write_parts("damaged.gltf", 0.5);
  ASSERT_EQ(kMeshprep.run("build damaged.gltf -o whole.glb --cache d", &output), 0) << output;
  for (const auto& file : fs::recursive_directory_iterator(kMeshprep.folder() / "d"))
    if (file.is_regular_file()) fs::resize_file(file.path(), fs::file_size(file.path()) / 2);
  ASSERT_EQ(kMeshprep.run("build damaged.gltf -o again.glb --cache d --json again.json", &output),
            0)
      << output;
  EXPECT_EQ(cached("again.json"), 0);
  EXPECT_EQ(read_bytes(kMeshprep.folder() / "again.glb"),
            read_bytes(kMeshprep.folder() / "whole.glb"));
  ASSERT_EQ(kMeshprep.run("build damaged.gltf -o third.glb --cache d --json third.json", &output),
            0)
      << output;
  EXPECT_EQ(cached("third.json"), 3) << "the damaged entries were replaced";
}

// Hostile entries, whole in size and sealed with a correct hash of their changed bytes
// (a hash is no signature), but with a triangle that names a vertex the entry does not
// hold, are misses: without a proxy the entry's last index (its last four bytes), which
// the adjacency derived on load refuses; with one, the render mesh's last index (before
// the two tolerances), which the reader refuses.
TEST(CasterCache, AnEntryNamingAMissingVertexIsAMiss) {
  for (const std::string lod : {"off", "0.02"}) {
    std::string output;
    const std::string flags = " --light 0,6,0,0.5 --shadow-lod " + lod;
    write_parts("hostile.gltf", 0.5);
    ASSERT_EQ(kMeshprep.run("build hostile.gltf -o whole.glb --cache h" + lod + flags, &output), 0)
        << output;
    for (const auto& file : fs::recursive_directory_iterator(kMeshprep.folder() / ("h" + lod)))
      if (file.is_regular_file()) {
        std::fstream entry(file.path(), std::ios::in | std::ios::out | std::ios::binary);
        entry.seekp(lod == "off" ? -4 : -4 - 2 * int{sizeof(double)}, std::ios::end);
        entry.write("\xff\xff\xff\x7f", 4);
        entry.close();
        reseal(file.path());
      }
    ASSERT_EQ(
        kMeshprep.run("build hostile.gltf -o again.glb --json again.json --cache h" + lod + flags,
                      &output),
        0)
        << output;
    EXPECT_EQ(cached("again.json"), 0) << lod;
    EXPECT_EQ(read_bytes(kMeshprep.folder() / "again.glb"),
              read_bytes(kMeshprep.folder() / "whole.glb"))
        << lod;
  }
}

// A cache path that is a file is an output error (exit 4), before any output is written.
TEST(CasterCache, ACacheThatIsAFileIsRefused) {
  std::string output;
  write_parts("refused.gltf", 0.5);
  std::ofstream(kMeshprep.folder() / "not_a_folder") << "x";
  EXPECT_EQ(kMeshprep.run("build refused.gltf -o refused.glb --cache not_a_folder", &output), 4);
  EXPECT_NE(output.find("--cache"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(kMeshprep.folder() / "refused.glb"));
}

}  // namespace
}  // namespace wedge::meshprep

#include "formats/detail/mesh_header_check.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/errors.h"
#include "core/file_io.h"
#include "formats/detail/ply_list_check.h"

namespace wedge {

namespace {

// Headers are short; a PLY header longer than this is not one.
constexpr size_t kMaxHeaderBytes = 64 * 1024;

DeclaredCounts counts_of(std::optional<std::uint64_t> vertices,
                         std::optional<std::uint64_t> faces) {
  DeclaredCounts counts;
  counts.vertices = vertices;
  counts.faces = faces;
  return counts;
}

std::string head_of(const std::filesystem::path& file, size_t bytes) {
  std::ifstream in(file, std::ios::binary);
  std::string head(bytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(bytes));
  head.resize(static_cast<size_t>(in.gcount()));
  return head;
}

// The count of `what` in `text`, required to be a whole number no larger than `limit`,
// what a file of `size` bytes can hold.
std::uint64_t checked_count(const std::string& text, const std::string& what, std::uint64_t limit,
                            std::uint64_t size, const std::string& where) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 19)
    throw InputError(where + ": " + what + " count '" + text + "' is not a non-negative integer");
  const std::uint64_t count = std::stoull(text);
  if (count > limit)
    throw InputError(where + ": " + std::to_string(count) + " " + what + " cannot fit in a " +
                     std::to_string(size) + "-byte file");
  return count;
}

DeclaredCounts check_ply(const std::string& head, std::uint64_t size, const std::string& name) {
  DeclaredCounts declared;
  std::istringstream lines(head);
  std::string line;
  size_t number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = name + ": header line " + std::to_string(number);
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (number == 1 && keyword != "ply") throw InputError(name + ": not a PLY file (no 'ply')");
    if (keyword == "end_header") return declared;
    if (keyword == "format") {
      // PLY has one version, 1.0 (Turk, "The PLY Polygon File Format", 1994); a reader
      // cannot know what another would change.
      std::string encoding, version;
      words >> encoding >> version;
      if (encoding != "ascii" && encoding != "binary_little_endian" &&
          encoding != "binary_big_endian")
        throw InputError(where + ": unknown PLY format '" + encoding + "'");
      if (version != "1.0")
        throw InputError(where + ": PLY version '" + version + "' (only 1.0 exists)");
    }
    if (keyword == "element") {
      std::string element, count;
      words >> element >> count;
      const std::uint64_t n =
          checked_count(count, "'" + element + "' elements", size, size, where);  // 1 byte each
      if (element == "vertex") declared.vertices = n;
      if (element == "face") declared.faces = n;
    }
  }
  throw InputError(name + ": no 'end_header' in the first " + std::to_string(kMaxHeaderBytes) +
                   " bytes; not a PLY file, or a damaged one");
}

DeclaredCounts check_off(const std::string& head, std::uint64_t size, const std::string& name) {
  std::istringstream lines(head);
  std::string line, first;
  // The keyword line (OFF, COFF, NOFF, STOFF, 4OFF ...), maybe with the counts on it.
  while (std::getline(lines, line) && (line.empty() || line[0] == '#')) {
  }
  std::istringstream words(line);
  words >> first;
  if (first.size() < 3 || first.compare(first.size() - 3, 3, "OFF") != 0)
    throw InputError(name + ": not an OFF file (no 'OFF' keyword)");
  std::string next;
  words >> next;
  if (next == "BINARY") {
    // Three big-endian int32 counts follow the keyword line; vertices take 12 bytes,
    // faces at least 16.
    const size_t at = head.find('\n');
    if (at == std::string::npos || head.size() < at + 13)
      throw InputError(name + ": OFF BINARY header is truncated");
    auto word = [&](size_t k) {
      const auto* p = reinterpret_cast<const unsigned char*>(head.data() + at + 1 + 4 * k);
      return std::int64_t(std::int32_t(std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 |
                                       std::uint32_t(p[2]) << 8 | p[3]));
    };
    if (word(0) < 0 || word(1) < 0 || 12 * word(0) + 16 * word(1) > std::int64_t(size))
      throw InputError(name + ": OFF BINARY counts " + std::to_string(word(0)) + " vertices, " +
                       std::to_string(word(1)) + " faces do not fit in the file");
    return counts_of(std::uint64_t(word(0)), std::uint64_t(word(1)));
  }
  std::string vertices = next, faces;
  if (vertices.empty()) {
    while (std::getline(lines, line) && (line.empty() || line[0] == '#')) {
    }
    std::istringstream counts(line);
    counts >> vertices >> faces;
  } else {
    words >> faces;
  }
  // An ASCII vertex takes at least 6 bytes ("0 0 0\n"), a face at least 8 ("3 0 1 2\n").
  const DeclaredCounts declared =
      counts_of(checked_count(vertices, "vertices", size / 6, size, name + ": OFF counts"),
                checked_count(faces, "faces", size / 8, size, name + ": OFF counts"));
  // OpenMesh's reader repeats its last values past the end of a file cut short, so the
  // data lines of a file that fits in the header window are counted: one per vertex and
  // one per face at least (longer files are held to the size bound above only).
  std::uint64_t data_lines = 0;
  while (std::getline(lines, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos && line[0] != '#') ++data_lines;
  if (head.size() == size && data_lines < *declared.vertices + *declared.faces)
    throw InputError(name + ": the header declares " + std::to_string(*declared.vertices) +
                     " vertices and " + std::to_string(*declared.faces) +
                     " faces, but the file has " + std::to_string(data_lines) + " data lines");
  return declared;
}

// Each face line of an ASCII OFF `file` starts with its vertex count, which OpenMesh's
// reader sizes its index list from: a count more than the bytes left can hold (two per
// index at least) is refused, naming the face.
void check_off_valences(const std::filesystem::path& file, const DeclaredCounts& declared,
                        std::uint64_t size) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  const auto data_line = [&] {
    while (std::getline(in, line))
      if (line.find_first_not_of(" \t\r") != std::string::npos && line[0] != '#') return true;
    return false;
  };
  data_line();  // the keyword, maybe with the counts
  std::istringstream keyword_line(line);
  std::string keyword, counts;
  keyword_line >> keyword >> counts;
  if (counts.empty()) data_line();  // the counts on a line of their own
  for (std::uint64_t v = 0; v < declared.vertices.value_or(0); ++v)
    if (!data_line()) return;  // short: check_off or the reader names it
  for (std::uint64_t face = 0; face < declared.faces.value_or(0) && data_line(); ++face) {
    std::istringstream words(line);
    std::string valence;
    words >> valence;
    const std::uint64_t left =
        size - std::min(size, std::uint64_t(std::max<std::streamoff>(0, in.tellg())));
    const bool number = !valence.empty() && valence.size() <= 18 &&
                        valence.find_first_not_of("0123456789") == std::string::npos;
    // Only a plain count is judged; anything else is the reader's to refuse.
    if (!number || std::stoull(valence) <= (line.size() + left) / 2 + 1) continue;
    throw InputError(file.string() + ": face " + std::to_string(face) + " has '" + valence +
                     "' vertices, which the " + std::to_string(line.size() + left) +
                     " bytes from it to the end cannot hold");
  }
}

// An ASCII STL's facets whose `vertex` lines do not hold three finite numbers.
DeclaredCounts check_ascii_stl(const std::filesystem::path& file) {
  DeclaredCounts found;
  std::ifstream in(file, std::ios::binary);
  std::string line;
  bool facet_corrupt = false;
  for (size_t number = 1; std::getline(in, line); ++number) {
    const size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos) continue;
    const std::string_view statement = std::string_view(line).substr(start);
    if (statement.rfind("facet", 0) == 0) facet_corrupt = false;
    if (statement.rfind("vertex", 0) != 0 || facet_corrupt) continue;
    const char* at = statement.data() + 6;
    const char* end = statement.data() + statement.size();
    for (int axis = 0; axis < 3 && !facet_corrupt; ++axis) {
      while (at < end && (*at == ' ' || *at == '\t')) ++at;
      if (at < end && *at == '+') ++at;
      double value = 0;
      const auto [next, error] = std::from_chars(at, end, value);
      facet_corrupt = error != std::errc() || next == at || !std::isfinite(value);
      at = next;
    }
    if (facet_corrupt && found.corrupt_faces++ == 0)
      found.first_corrupt = "line " + std::to_string(number) +
                            ": expected three finite coordinates, found '" +
                            std::string(statement.substr(0, 40)) + "'";
  }
  return found;
}

DeclaredCounts check_stl(const std::filesystem::path& file, const std::string& head,
                         std::uint64_t size, const std::string& name) {
  if (head.compare(0, 5, "solid") == 0 && head.find("facet") != std::string::npos)
    return check_ascii_stl(file);
  if (size < 84)
    throw InputError(name + ": a binary STL has an 84-byte header; the file is shorter");
  const auto* p = reinterpret_cast<const unsigned char*>(head.data() + 80);
  const std::uint64_t count = std::uint64_t(p[0]) | std::uint64_t(p[1]) << 8 |
                              std::uint64_t(p[2]) << 16 | std::uint64_t(p[3]) << 24;
  if (84 + 50 * count > size)
    throw InputError(name + ": binary STL claims " + std::to_string(count) +
                     " triangles, but the file holds " + std::to_string((size - 84) / 50));
  return counts_of(std::nullopt, count);
}

}  // namespace

DeclaredCounts check_mesh_header(const std::filesystem::path& file) {
  const std::string extension = lowercase_extension(file);
  if (extension != ".ply" && extension != ".off" && extension != ".stl") return {};
  const std::uint64_t size = std::filesystem::file_size(file);
  const std::string head = head_of(file, kMaxHeaderBytes);
  const std::string name = file.string();
  if (extension == ".ply") {
    const DeclaredCounts declared = check_ply(head, size, name);
    check_ply_lists(file, size);
    return declared;
  }
  if (extension == ".off") {
    const DeclaredCounts declared = check_off(head, size, name);
    if (head.find("BINARY") == std::string::npos) check_off_valences(file, declared, size);
    return declared;
  }
  return check_stl(file, head, size, name);
}

}  // namespace wedge

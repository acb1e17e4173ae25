#include "formats/detail/obj_reader.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <map>

#include "core/errors.h"
#include "core/file_io.h"

namespace wedge {

namespace {

// A cursor over OBJ text that knows its line number for errors.
class ObjCursor {
 public:
  ObjCursor(const char* text, size_t size, const std::string& name)
      : at_(text), end_(text + size), name_(name) {}

  bool done() const { return at_ >= end_; }

  // Skips blanks within the statement, including `\` line continuations.
  void skip_blanks() {
    while (at_ < end_) {
      if (*at_ == ' ' || *at_ == '\t' || *at_ == '\r') {
        ++at_;
      } else if (*at_ == '\\' && continues_line(at_ + 1)) {
        while (*at_ != '\n') ++at_;
        ++at_;
        ++line_;
      } else {
        return;
      }
    }
  }

  // True at the end of the statement (a newline, a comment or the end of the text).
  bool at_statement_end() {
    skip_blanks();
    return at_ >= end_ || *at_ == '\n' || *at_ == '#';
  }

  // Moves past the end of the current line.
  void next_line() {
    while (at_ < end_ && *at_ != '\n') {
      if (*at_ == '\\' && continues_line(at_ + 1)) {
        while (*at_ != '\n') ++at_;
        ++line_;
      }
      ++at_;
    }
    if (at_ < end_) ++at_;
    ++line_;
  }

  // The statement's keyword ("v", "f", "vt", ...), or an empty view on a blank line.
  std::string_view keyword() {
    skip_blanks();
    const char* start = at_;
    while (at_ < end_ && *at_ != ' ' && *at_ != '\t' && *at_ != '\n' && *at_ != '\r' && *at_ != '#')
      ++at_;
    return {start, static_cast<size_t>(at_ - start)};
  }

  // The rest of the statement as text, blanks trimmed at both ends (a part's name).
  std::string rest_of_statement() {
    skip_blanks();
    const char* start = at_;
    while (at_ < end_ && *at_ != '\n' && *at_ != '#') ++at_;
    const char* stop = at_;
    while (stop > start && (stop[-1] == ' ' || stop[-1] == '\t' || stop[-1] == '\r')) --stop;
    return {start, static_cast<size_t>(stop - start)};
  }

  // A number token; a non-finite one is refused unless `keep_non_finite`.
  double number(const char* what, bool keep_non_finite) {
    skip_blanks();
    if (at_ < end_ && *at_ == '+') ++at_;
    double value = 0;
    const auto [next, error] = std::from_chars(at_, end_, value);
    if (error != std::errc() || next == at_) fail(std::string("expected ") + what);
    if (!std::isfinite(value) && !keep_non_finite)
      fail(std::string("expected a finite number as ") + what);
    at_ = next;
    return value;
  }

  // An integer token, with its sign.
  long long integer(const char* what) {
    if (at_ < end_ && *at_ == '+') ++at_;
    long long value = 0;
    const auto [next, error] = std::from_chars(at_, end_, value);
    if (error != std::errc() || next == at_) fail(std::string("expected ") + what);
    at_ = next;
    return value;
  }

  // Skips the "/vt/vn" part of a face corner.
  void skip_corner_rest() {
    while (at_ < end_ && *at_ != ' ' && *at_ != '\t' && *at_ != '\n' && *at_ != '\r' &&
           *at_ != '#' && *at_ != '\\')
      ++at_;
  }

  // The wording of a refusal at the cursor, without the file name.
  std::string problem(const std::string& what) const {
    std::string found;
    for (const char* c = at_; c < end_ && *c != '\n' && found.size() < 20; ++c) found += *c;
    return "line " + std::to_string(line_) + ": " + what + ", found '" + found + "'";
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(name_ + ": " + problem(what));
  }

  size_t line() const { return line_; }

 private:
  bool continues_line(const char* after) const {
    while (after < end_ && (*after == ' ' || *after == '\t' || *after == '\r')) ++after;
    return after < end_ && *after == '\n';
  }

  const char* at_;
  const char* end_;
  const std::string& name_;
  size_t line_ = 1;
};

}  // namespace

ObjGeometry parse_obj(const char* text, size_t size, const std::string& name,
                      LenientDrops* lenient) {
  ObjGeometry geometry;
  ObjCursor cursor(text, size, name);
  std::vector<std::uint32_t> corners;
  std::map<std::string, std::uint32_t> part_index{{"", 0}};
  std::uint32_t part = 0;
  while (!cursor.done()) {
    const std::string_view keyword = cursor.keyword();
    if (keyword == "o" || keyword == "g") {
      const auto [it, added] = part_index.emplace(
          cursor.rest_of_statement(), static_cast<std::uint32_t>(geometry.part_names.size()));
      if (added) geometry.part_names.push_back(it->first);
      part = it->second;
    } else if (keyword == "v") {
      const bool keep = lenient != nullptr;
      const double x = cursor.number("an x coordinate after 'v'", keep);
      const double y = cursor.number("a y coordinate", keep);
      const double z = cursor.number("a z coordinate", keep);
      geometry.positions.push_back({x, y, z});
    } else if (keyword == "f") {
      corners.clear();
      bool dropped = false;
      while (!cursor.at_statement_end()) {
        const long long index = cursor.integer("a vertex index");
        const auto count = static_cast<long long>(geometry.positions.size());
        // OBJ indices count from 1; negative ones count back from the latest vertex.
        const long long resolved = index > 0 ? index - 1 : count + index;
        if (index == 0 || resolved < 0 ||
            resolved >= static_cast<long long>(std::numeric_limits<std::uint32_t>::max())) {
          const std::string why = "vertex index " + std::to_string(index) + " out of range";
          if (!lenient) cursor.fail(why);
          if (!dropped) lenient->add(1, 0, cursor.problem(why));
          dropped = true;
        }
        corners.push_back(static_cast<std::uint32_t>(resolved));
        cursor.skip_corner_rest();
      }
      if (corners.size() < 3) {
        if (!dropped) ++geometry.short_faces;
      } else if (!dropped) {
        for (size_t k = 1; k + 1 < corners.size(); ++k) {
          geometry.triangles.push_back({corners[0], corners[k], corners[k + 1]});
          geometry.part_of.push_back(part);
        }
      }
    }
    cursor.next_line();
  }
  // A lenient read leaves faces past the vertices to make_welded_mesh, which drops them.
  if (!lenient) {
    for (size_t t = 0; t < geometry.triangles.size(); ++t)
      for (std::uint32_t index : geometry.triangles[t])
        if (index >= geometry.positions.size())
          throw InputError(name + ": a face refers to vertex " + std::to_string(index + 1) +
                           " of " + std::to_string(geometry.positions.size()));
  }
  return geometry;
}

ObjGeometry read_obj(const std::filesystem::path& file, LenientDrops* lenient) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(file);
  return parse_obj(reinterpret_cast<const char*>(bytes.data()), bytes.size(), file.string(),
                   lenient);
}

}  // namespace wedge

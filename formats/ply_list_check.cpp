#include "formats/detail/ply_list_check.h"

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.h"

namespace wedge {

namespace {

// The bytes of a PLY scalar type (Turk, "The PLY Polygon File Format", 1994, and the
// sized names of later exporters); 0 for an unknown name.
int type_bytes(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" ||
      type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

bool type_is_signed(const std::string& type) {
  return type == "char" || type == "int8" || type == "short" || type == "int16" || type == "int" ||
         type == "int32";
}

struct Property {
  bool list = false;
  std::string count_type;  ///< lists only
  int count_bytes = 0;     ///< lists only
  int bytes = 0;           ///< a scalar's size, or a list entry's
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

struct Header {
  std::string format;
  std::vector<Element> elements;
  std::uint64_t data_offset = 0;  ///< the byte after `end_header`'s line
};

Header parse_header(std::istream& in, const std::string& name) {
  Header header;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") words >> header.format;
    if (keyword == "element") {
      Element element;
      words >> element.name >> element.count;
      header.elements.push_back(element);
    }
    if (keyword == "property" && !header.elements.empty()) {
      Property property;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string item;
        words >> property.count_type >> item;
        property.list = true;
        property.count_bytes = type_bytes(property.count_type);
        property.bytes = type_bytes(item);
      } else {
        property.bytes = type_bytes(type);
      }
      if (property.bytes == 0 || (property.list && property.count_bytes == 0))
        throw InputError(name + ": element '" + header.elements.back().name +
                         "' has a property of an unknown type ('" + line + "')");
      header.elements.back().properties.push_back(property);
    }
    if (keyword == "end_header") {
      header.data_offset = std::uint64_t(in.tellg());
      return header;
    }
  }
  return header;  // no end_header: check_mesh_header has refused it already
}

// A list count read as the header types it, in the file's byte order; -1 when the file
// ends first.
std::int64_t read_count(std::istream& in, const Property& property, bool big_endian) {
  unsigned char bytes[4] = {};
  if (!in.read(reinterpret_cast<char*>(bytes), property.count_bytes)) return -1;
  std::uint64_t value = 0;
  for (int k = 0; k < property.count_bytes; ++k) {
    const int at = big_endian ? k : property.count_bytes - 1 - k;
    value = value << 8 | bytes[at];
  }
  const int bits = 8 * property.count_bytes;
  if (type_is_signed(property.count_type) && (value >> (bits - 1)) != 0)
    return std::int64_t(value) - (std::int64_t(1) << bits);  // negative: refused below
  return std::int64_t(value);
}

[[noreturn]] void refuse_count(const std::string& name, const Element& element,
                               std::uint64_t record, std::int64_t count, std::uint64_t left) {
  throw InputError(name + ": " + element.name + " " + std::to_string(record) + " has a list of " +
                   std::to_string(count) + " entries, which the " + std::to_string(left) +
                   " bytes left in the file cannot hold");
}

void check_binary(std::istream& in, const Header& header, std::uint64_t size,
                  const std::string& name) {
  const bool big_endian = header.format == "binary_big_endian";
  std::uint64_t at = header.data_offset;
  for (const Element& element : header.elements) {
    bool has_list = false;
    std::uint64_t record_bytes = 0;
    for (const Property& property : element.properties) {
      has_list = has_list || property.list;
      record_bytes += std::uint64_t(property.bytes);
    }
    if (!has_list) {  // fixed-size records: skipped at once
      at += element.count * record_bytes;
      if (at > size) return;  // short: the reader's own count check names it
      continue;
    }
    in.seekg(std::streamoff(at));
    for (std::uint64_t record = 0; record < element.count; ++record) {
      for (const Property& property : element.properties) {
        if (!property.list) {
          at += std::uint64_t(property.bytes);
          in.seekg(property.bytes, std::ios::cur);
          continue;
        }
        const std::int64_t count = read_count(in, property, big_endian);
        if (count == -1 && !in) return;
        at += std::uint64_t(property.count_bytes);
        const std::uint64_t left = at <= size ? size - at : 0;
        if (count < 0 || std::uint64_t(count) * std::uint64_t(property.bytes) > left)
          refuse_count(name, element, record, count, left);
        at += std::uint64_t(count) * std::uint64_t(property.bytes);
        in.seekg(std::streamoff(at));
      }
    }
  }
}

void check_ascii(std::istream& in, const Header& header, std::uint64_t size,
                 const std::string& name) {
  in.seekg(std::streamoff(header.data_offset));
  std::string token;
  for (const Element& element : header.elements) {
    for (std::uint64_t record = 0; record < element.count; ++record) {
      for (const Property& property : element.properties) {
        if (!(in >> token)) return;  // short: the reader's own count check names it
        if (!property.list) continue;
        const std::int64_t count =
            token.find_first_not_of("0123456789") == std::string::npos && token.size() <= 18
                ? std::stoll(token)
                : -1;
        const std::uint64_t at = std::uint64_t(in.tellg());
        const std::uint64_t left = at <= size ? size - at : 0;
        // Each entry takes two bytes at least: a digit and a separator.
        if (count < 0 || std::uint64_t(count) > left / 2 + 1)
          refuse_count(name, element, record, count, left);
        for (std::int64_t entry = 0; entry < count && in >> token; ++entry) {
        }
      }
    }
  }
}

}  // namespace

void check_ply_lists(const std::filesystem::path& file, std::uint64_t size) {
  std::ifstream in(file, std::ios::binary);
  const std::string name = file.string();
  const Header header = parse_header(in, name);
  if (header.format == "ascii")
    check_ascii(in, header, size, name);
  else
    check_binary(in, header, size, name);
}

}  // namespace wedge

#include "formats/exr_memory.h"

#include <Iex.h>
#include <ImfOutputFile.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "formats/durable_file.h"
#include "formats/errors.h"
#include "formats/file_io.h"

namespace wedge {

namespace {

// The bytes OpenEXR writes, seeks included (the line-offset table is patched in last).
class ExrMemoryStream : public Imf::OStream {
 public:
  ExrMemoryStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    if (position_ + static_cast<size_t>(n) > bytes_.size())
      bytes_.resize(position_ + static_cast<size_t>(n));
    std::copy(c, c + n, bytes_.begin() + static_cast<std::ptrdiff_t>(position_));
    position_ += static_cast<size_t>(n);
  }
  std::uint64_t tellp() override { return position_; }
  void seekp(std::uint64_t position) override { position_ = position; }
  const std::vector<char>& bytes() const { return bytes_; }

 private:
  std::vector<char> bytes_;
  size_t position_ = 0;
};

}  // namespace

void write_exr_durably(const std::filesystem::path& path, const Imf::Header& header,
                       const Imf::FrameBuffer& frame, int height, const std::string& target) {
  ExrMemoryStream stream;
  {
    Imf::OutputFile out(stream, header);
    out.setFrameBuffer(frame);
    out.writePixels(height);
  }  // the offset table is written as the file closes
  write_file_durably(path, stream.bytes().data(), stream.bytes().size(), target);
}

void check_exr_header_sizes(const std::uint8_t* data, size_t size, const std::string& name) {
  // The layout of the OpenEXR file format: magic 20000630, a version word whose bit 12
  // marks multi-part files and bit 10 long (255-character) names, then attributes as
  // name NUL, type NUL, int32 size, value, ended by an empty name.
  const auto int32_at = [&](size_t at) {
    std::uint32_t value = 0;
    std::memcpy(&value, data + at, 4);
    return value;  // little-endian on every platform wedgebake builds for
  };
  if (size < 8 || int32_at(0) != 20000630u)
    throw InputError(name + ": not an EXR file (no magic number)");
  const std::uint32_t version = int32_at(4);
  if (version & (1u << 12))
    throw InputError(name + ": a multi-part EXR; a table is one scan-line part");
  const size_t max_name = (version & (1u << 10)) ? 255 : 31;
  size_t at = 8;
  const auto read_name = [&](const char* what) {
    const size_t start = at;
    while (at < size && data[at] != 0) ++at;
    if (at == size || at - start > max_name)
      throw InputError(name + ": EXR header: " + what + " at byte " + std::to_string(start) +
                       " is unterminated or longer than " + std::to_string(max_name) +
                       " characters");
    return std::string(reinterpret_cast<const char*>(data + start), at++ - start);
  };
  while (true) {
    const std::string attribute = read_name("attribute name");
    if (attribute.empty()) return;
    read_name("attribute type");
    if (size - at < 4)
      throw InputError(name + ": EXR header ends inside attribute '" + attribute + "'");
    const std::uint32_t value_size = int32_at(at);
    at += 4;
    if (value_size > size - at)
      throw InputError(name + ": EXR attribute '" + attribute + "' declares " +
                       std::to_string(value_size) + " bytes, but only " +
                       std::to_string(size - at) + " follow");
    at += value_size;
  }
}

ExrBytesInput::ExrBytesInput(const std::uint8_t* data, size_t size, const std::string& name)
    : Imf::IStream(name.c_str()), data_(data), size_(size) {}

bool ExrBytesInput::isMemoryMapped() const { return true; }

char* ExrBytesInput::readMemoryMapped(int n) {
  if (n < 0 || position_ > size_ || static_cast<std::uint64_t>(n) > size_ - position_)
    throw Iex::InputExc("unexpected end of file");
  // OpenEXR's interface predates const; it reads mapped chunks and never writes them.
  char* start = const_cast<char*>(reinterpret_cast<const char*>(data_ + position_));
  position_ += static_cast<std::uint64_t>(n);
  return start;
}

bool ExrBytesInput::read(char c[], int n) {
  const char* start = readMemoryMapped(n);
  if (n > 0) std::memcpy(c, start, static_cast<size_t>(n));
  return position_ < size_;
}

std::uint64_t ExrBytesInput::tellg() { return position_; }

void ExrBytesInput::seekg(std::uint64_t position) { position_ = position; }

namespace {

std::vector<std::uint8_t> checked_exr_bytes(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file.string() + ": no such file");
  std::vector<std::uint8_t> bytes = read_file_bytes(file);
  check_exr_header_sizes(bytes.data(), bytes.size(), file.string());
  return bytes;
}

}  // namespace

ExrFileInput::ExrFileInput(const std::filesystem::path& file)
    : bytes_(checked_exr_bytes(file)), stream_(bytes_.data(), bytes_.size(), file.string()) {}

}  // namespace wedge

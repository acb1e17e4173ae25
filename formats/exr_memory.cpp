#include "formats/detail/exr_memory.h"

#include <Iex.h>
#include <ImfOutputFile.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "core/durable_file.h"
#include "core/errors.h"
#include "core/file_io.h"
#include "formats/detail/exr_header_check.h"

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
  require_regular_file(file);
  std::vector<std::uint8_t> bytes = read_file_bytes(file);
  check_exr_header(bytes.data(), bytes.size(), file.string());
  return bytes;
}

}  // namespace

ExrFileInput::ExrFileInput(const std::filesystem::path& file)
    : bytes_(checked_exr_bytes(file)), stream_(bytes_.data(), bytes_.size(), file.string()) {}

}  // namespace wedge

#include "formats/exr_memory.h"

#include <ImfIO.h>
#include <ImfOutputFile.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "formats/durable_file.h"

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

}  // namespace wedge

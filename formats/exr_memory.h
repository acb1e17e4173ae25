// OpenEXR output into memory (an Imf::OStream over a byte vector), so that the file
// itself is written by write_file_durably with every error checked: OpenEXR's own file
// stream flushes in its destructor, where a full disk went unnoticed.
#pragma once

#include <ImfIO.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace wedge {

/// The bytes OpenEXR writes, seeks included (the line-offset table is patched in last).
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
  /// Everything written so far.
  const std::vector<char>& bytes() const { return bytes_; }

 private:
  std::vector<char> bytes_;
  size_t position_ = 0;
};

}  // namespace wedge

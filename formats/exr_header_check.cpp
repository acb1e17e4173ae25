#include "formats/detail/exr_header_check.h"

#include <cstring>
#include <map>

#include "core/errors.h"

namespace wedge {

namespace {

// Value sizes of the standard attribute types whose OpenEXR readers read a fixed number
// of bytes whatever the size field says (OpenEXR file layout, "Attribute types").
const std::map<std::string, std::uint32_t>& fixed_sizes() {
  static const std::map<std::string, std::uint32_t> sizes = {
      {"box2i", 16},      {"box2f", 16},   {"chromaticities", 32},
      {"compression", 1}, {"double", 8},   {"envmap", 1},
      {"float", 4},       {"int", 4},      {"keycode", 28},
      {"lineOrder", 1},   {"m33f", 36},    {"m33d", 72},
      {"m44f", 64},       {"m44d", 128},   {"rational", 8},
      {"tiledesc", 9},    {"timecode", 8}, {"v2i", 8},
      {"v2f", 8},         {"v2d", 16},     {"v3i", 12},
      {"v3f", 12},        {"v3d", 24},     {"deepImageState", 1}};
  return sizes;
}

class HeaderWalk {
 public:
  HeaderWalk(const std::uint8_t* data, size_t size, const std::string& name)
      : data_(data), size_(size), name_(name) {}

  void run() {
    if (size_ < 8 || word(0) != 20000630u)
      throw InputError(name_ + ": not an EXR file (no magic number)");
    const std::uint32_t version = word(4);
    // Bit 12 marks multi-part files, bit 10 names of up to 255 characters.
    if (version & (1u << 12))
      throw InputError(name_ + ": a multi-part EXR; expected a single scan-line part");
    max_name_ = (version & (1u << 10)) ? 255 : 31;
    const bool tiled = version & (1u << 9);
    at_ = 8;
    while (true) {
      const std::string attribute = text("attribute name");
      if (attribute.empty()) return check_data_window(tiled);
      const std::string type = text("attribute type");
      if (size_ - at_ < 4) fail(attribute, "ends inside its size field");
      const std::uint32_t value_size = word(at_);
      at_ += 4;
      if (value_size > size_ - at_)
        fail(attribute, "declares " + std::to_string(value_size) + " bytes, but only " +
                            std::to_string(size_ - at_) + " follow");
      check_value(attribute, type, at_, value_size);
      if (attribute == "dataWindow" && type == "box2i") {
        for (int k = 0; k < 4; ++k) window_[k] = static_cast<std::int32_t>(word(at_ + 4 * k));
        has_window_ = true;
      }
      if (attribute == "compression" && type == "compression") compression_ = data_[at_];
      at_ += value_size;
    }
  }

  // OpenEXR allocates the line-offset table and its line buffers from the data window
  // before it reads a pixel: the window must be one the file's bytes can describe.
  void check_data_window(bool tiled) const {
    if (!has_window_) return;  // OpenEXR refuses a header without one
    const std::int64_t width = std::int64_t(window_[2]) - window_[0] + 1;
    const std::int64_t height = std::int64_t(window_[3]) - window_[1] + 1;
    if (width < 1 || height < 1 || width > kMaxPixels / height)  // no overflow at 2^32 x 2^32
      throw InputError(name_ + ": EXR data window " + std::to_string(width) + " x " +
                       std::to_string(height) + ": expected 1 to " + std::to_string(kMaxPixels) +
                       " pixels");
    // Scan lines per chunk, by compression (OpenEXR file layout): one 8-byte offset each.
    constexpr int kLinesPerChunk[] = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};
    const int lines = compression_ < 10 ? kLinesPerChunk[compression_] : 1;
    if (!tiled && (height + lines - 1) / lines * 8 > std::int64_t(size_ - at_))
      throw InputError(name_ + ": EXR data window of " + std::to_string(height) +
                       " lines needs more line offsets than the file's " +
                       std::to_string(size_ - at_) + " remaining bytes hold");
    // No compression EXR offers packs more than deflate's 1032:1, so a small file that
    // decodes to gigabytes is a bomb, not an image.
    const double pixel_bytes = double(width) * double(height) * double(bytes_per_pixel_);
    const double ratio = compression_ == 0 ? 1.0 : kMaxCompressionRatio;
    if (pixel_bytes > ratio * double(size_))
      throw InputError(name_ + ": EXR data window " + std::to_string(width) + " x " +
                       std::to_string(height) + " decodes to " +
                       std::to_string(static_cast<std::uint64_t>(pixel_bytes)) +
                       " bytes, more than a " + std::to_string(size_) + "-byte file can hold at " +
                       std::to_string(int(ratio)) + ":1");
  }

  // Deflate's limit, about 1032:1, with a margin.
  static constexpr double kMaxCompressionRatio = 1100;

  // The most pixels any EXR wedgebake reads may have: the table limit.
  static constexpr std::int64_t kMaxPixels = std::int64_t(1) << 28;

 private:
  std::uint32_t word(size_t at) const {
    std::uint32_t value = 0;
    std::memcpy(&value, data_ + at, 4);
    return value;  // EXR is little-endian, as is every platform wedgebake builds for
  }

  // A NUL-terminated name at the cursor, moved past.
  std::string text(const char* what) {
    const size_t start = at_;
    while (at_ < size_ && data_[at_] != 0) ++at_;
    if (at_ == size_ || at_ - start > max_name_)
      throw InputError(name_ + ": EXR header: " + what + " at byte " + std::to_string(start) +
                       " is unterminated or longer than " + std::to_string(max_name_) +
                       " characters");
    return std::string(reinterpret_cast<const char*>(data_ + start), at_++ - start);
  }

  [[noreturn]] void fail(const std::string& attribute, const std::string& why) const {
    throw InputError(name_ + ": EXR attribute '" + attribute + "' " + why);
  }

  void check_value(const std::string& attribute, const std::string& type, size_t start,
                   std::uint32_t length) {
    const size_t end = start + length;
    if (const auto fixed = fixed_sizes().find(type); fixed != fixed_sizes().end()) {
      if (length != fixed->second)
        fail(attribute, "of type " + type + " declares " + std::to_string(length) +
                            " bytes; the type has " + std::to_string(fixed->second));
    } else if (type == "chlist") {
      // Entries of name NUL + 16 bytes, then an empty name, ending exactly at `end`.
      size_t at = start;
      while (at < end && data_[at] != 0) {
        const void* nul = std::memchr(data_ + at, 0, end - at);
        if (!nul) fail(attribute, "holds an unterminated channel name");
        at = static_cast<size_t>(static_cast<const std::uint8_t*>(nul) - data_) + 1;
        // Pixel type 1 is HALF (2 bytes); UINT and FLOAT take 4.
        if (end - at >= 4) bytes_per_pixel_ += word(at) == 1 ? 2 : 4;
        at += 16;
      }
      if (at + 1 != end) fail(attribute, "does not end where its size says");
    } else if (type == "stringvector") {
      for (size_t at = start; at < end;) {
        if (end - at < 4 || word(at) > end - at - 4)
          fail(attribute, "holds a string longer than the attribute");
        at += 4 + word(at);
      }
    } else if (type == "preview") {
      if (length < 8 ||
          std::uint64_t(word(start)) * word(start + 4) * 4 != std::uint64_t(length) - 8)
        fail(attribute, "holds a preview image whose size does not match the attribute");
    }
    // string and types OpenEXR does not know are read as exactly `length` bytes.
  }

  const std::uint8_t* data_;
  size_t size_;
  const std::string& name_;
  size_t max_name_ = 31;
  size_t at_ = 0;
  std::int32_t window_[4] = {0, 0, 0, 0};  ///< dataWindow: xmin, ymin, xmax, ymax
  bool has_window_ = false;
  std::uint8_t compression_ = 0;
  std::uint64_t bytes_per_pixel_ = 0;  ///< over all channels, from the channel list
};

}  // namespace

void check_exr_header(const std::uint8_t* data, size_t size, const std::string& name) {
  HeaderWalk(data, size, name).run();
}

}  // namespace wedge

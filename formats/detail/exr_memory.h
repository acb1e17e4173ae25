// OpenEXR in memory. Output is encoded in memory and then written by write_file_durably,
// with every error checked: OpenEXR's own file stream flushes in its destructor, where a
// full disk went unnoticed. Input is decoded from bytes already read, so the table reader
// and its fuzz target run the same code.
#pragma once

#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace wedge {

/// Encodes `height` scan lines of `frame` under `header` and writes the EXR to `path`
/// durably; `target` names the output in errors. Throws OutputError when the file
/// cannot be written, and OpenEXR's own exceptions when it cannot encode.
void write_exr_durably(const std::filesystem::path& path, const Imf::Header& header,
                       const Imf::FrameBuffer& frame, int height, const std::string& target);

/// An OpenEXR input stream over bytes the caller keeps alive. Reads past the end throw
/// Iex::InputExc, as OpenEXR's own file stream does on a truncated file. It says it is
/// memory mapped, so OpenEXR takes each chunk in place: through the copying interface it
/// first allocates the chunk size the file claims, which let a 613-byte file ask for
/// 1.7 GB (found by table_reader_fuzz).
class ExrBytesInput : public Imf::IStream {
 public:
  /// Streams `size` bytes from `data`; `name` is what OpenEXR's messages call the stream.
  ExrBytesInput(const std::uint8_t* data, size_t size, const std::string& name);
  /// True: chunks are read in place (readMemoryMapped).
  bool isMemoryMapped() const override;
  /// The next `n` bytes in place; OpenEXR only reads them.
  char* readMemoryMapped(int n) override;
  /// Copies `n` bytes to `c`; returns false once the last byte has been read.
  bool read(char c[], int n) override;
  /// The read position.
  std::uint64_t tellg() override;
  /// Moves the read position; a position past the end makes the next read throw.
  void seekg(std::uint64_t position) override;

 private:
  const std::uint8_t* data_;
  size_t size_;
  std::uint64_t position_ = 0;
};

/// A whole EXR file read into memory with its header sizes checked, streamed to OpenEXR
/// in place: every EXR reader (tables, dumps, light textures) opens files through it.
class ExrFileInput {
 public:
  /// Reads `file`; throws InputError naming it when it is missing or its header is bad.
  explicit ExrFileInput(const std::filesystem::path& file);
  /// The stream to hand to Imf::InputFile or Imf::RgbaInputFile; valid while this lives.
  Imf::IStream& stream() { return stream_; }

 private:
  std::vector<std::uint8_t> bytes_;
  ExrBytesInput stream_;
};

}  // namespace wedge

// OpenEXR output encoded in memory and then written by write_file_durably, with every
// error checked: OpenEXR's own file stream flushes in its destructor, where a full disk
// went unnoticed. Shared by the table writer and the dump writer.
#pragma once

#include <ImfFrameBuffer.h>
#include <ImfHeader.h>

#include <filesystem>
#include <string>

namespace wedge {

/// Encodes `height` scan lines of `frame` under `header` and writes the EXR to `path`
/// durably; `target` names the output in errors. Throws OutputError when the file
/// cannot be written, and OpenEXR's own exceptions when it cannot encode.
void write_exr_durably(const std::filesystem::path& path, const Imf::Header& header,
                       const Imf::FrameBuffer& frame, int height, const std::string& target);

}  // namespace wedge

// A walk over an EXR file's header before OpenEXR reads it. OpenEXR 3.1 trusts the sizes
// in a header: a string attribute's buffer is sized from its size field, a string
// vector's entries and a preview image from counts inside the value, and a channel list
// is read up to its terminator whatever its size field says, so the rest of the header
// is then parsed out of step. table_reader_fuzz found 613- and 982-byte files that made
// it allocate 1.7 and 1.8 GB.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace wedge {

/// Checks the header of the single-part EXR in `data` as OpenEXR will parse it: every
/// attribute's value fits in the bytes that follow, standard types of fixed size have
/// exactly that size, a channel list ends where its size says, string-vector entries and
/// preview images fit inside their values, and the data window's pixels fit both the
/// 2^28-pixel limit and what the file's bytes can decode to (1:1 uncompressed, 1100:1
/// compressed, deflate's limit). Throws InputError naming `name` and the
/// attribute for a bad magic number, a multi-part file, an overlong or unterminated
/// name, or any value that does not fit.
void check_exr_header(const std::uint8_t* data, size_t size, const std::string& name);

}  // namespace wedge

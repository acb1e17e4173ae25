// A limit on JSON nesting, checked on the raw text before any parser sees it: the
// recursive-descent parsers of tinygltf and nlohmann-json recurse once per level, so
// 200 KB of '[' overflowed the stack of `meshprep build` and `lutgen compare`.
#pragma once

#include <cstddef>
#include <string>

namespace wedge {

/// Far deeper than any glTF, asset or compare scene nests (about 10 levels), far
/// shallower than what overflows a thread's stack.
inline constexpr size_t kMaxJsonNesting = 256;

/// Throws InputError naming `name` and the byte offset when the JSON text in [begin, end)
/// nests arrays and objects deeper than `limit`. Brackets inside strings do not count.
void check_json_nesting(const char* begin, const char* end, const std::string& name,
                        size_t limit = kMaxJsonNesting);

}  // namespace wedge

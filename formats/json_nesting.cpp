#include "formats/json_nesting.h"

#include "core/errors.h"

namespace wedge {

void check_json_nesting(const char* begin, const char* end, const std::string& name, size_t limit) {
  size_t depth = 0;
  bool in_string = false;
  for (const char* at = begin; at < end; ++at) {
    if (in_string) {
      if (*at == '\\')
        ++at;  // the escaped character, whatever it is
      else if (*at == '"')
        in_string = false;
    } else if (*at == '"') {
      in_string = true;
    } else if (*at == '[' || *at == '{') {
      if (++depth > limit)
        throw InputError(name + ": byte " + std::to_string(at - begin) +
                         ": JSON nested deeper than " + std::to_string(limit) + " levels");
    } else if ((*at == ']' || *at == '}') && depth > 0) {
      --depth;
    }
  }
}

}  // namespace wedge

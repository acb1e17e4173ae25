#include "lutgen/version.h"

namespace wedge {

std::string generator_string() { return std::string("wedgebake lutgen ") + WEDGE_VERSION; }

}  // namespace wedge

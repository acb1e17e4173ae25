// The generator string recorded in every table's `wedge.generator` attribute.
#pragma once

#include <string>

namespace wedge {

/// "wedgebake lutgen <version>".
std::string generator_string();

}  // namespace wedge

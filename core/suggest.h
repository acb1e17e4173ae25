// "Did you mean ...?" for mistyped subcommands and flags (gltfpack-style CLIs answer a
// typo with the nearest valid word rather than a generic usage error).
#pragma once

#include <string>
#include <vector>

namespace wedge {

/// The number of single-character insertions, deletions, substitutions and swaps of
/// adjacent characters that turn `a` into `b` (the optimal-string-alignment distance).
size_t edit_distance(const std::string& a, const std::string& b);

/// The candidate nearest to `word`, if it lies within max(1, |word| / 3) edits (ties go to
/// the first in the list); else an empty string.
std::string nearest_word(const std::string& word, const std::vector<std::string>& candidates);

/// " (did you mean 'angle-sorted'?)" when one of `candidates` lies near `word` (as
/// nearest_word decides), else "": the tail of an error about a mistyped value.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace wedge

// How deep TOML text nests, found before toml++ reads it: toml++ parses
// nested arrays and tables by recursion, and text nested deep enough runs it
// out of stack. A small pass over TOML's lexical structure (strings,
// comments, keys, table headers, arrays, inline tables) counts the depth
// without a stack of its own beyond the limit (scene/limits.hpp: max_nesting).
#pragma once

#include <cstddef>
#include <string_view>

namespace sph {

// The line where the nesting first passes limit, or 0 if it never does.
std::size_t first_line_nested_deeper(std::string_view text, int limit);

}  // namespace sph

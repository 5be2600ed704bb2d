// Strings for messages and file names, built without fixed-size buffers.
#pragma once

#include <string>
#include <string_view>

namespace sph {

// printf into a std::string of whatever length it needs.
std::string printf_string(const char* format, ...) __attribute__((format(printf, 1, 2)));

// The shortest decimal that reads back as the same double: 0.3, 1e-12,
// 1.0000000000000011 (std::to_string would print 0.300000, 0.000000, 1.000000).
std::string shortest(double value);

// Text from a user (a file name, a key, a value) made safe to print on a
// terminal: control characters (C0, DEL) and bytes that are not UTF-8 become
// \xNN, the C1 controls and the bidirectional marks, overrides and isolates
// \uNNNN, so no escape sequence reaches it and no text shows reversed;
// everything else, UTF-8 included, is kept.
std::string printable(std::string_view text);

}  // namespace sph

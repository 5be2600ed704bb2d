#include "io/text.hpp"

#include <charconv>
#include <cstdarg>
#include <cstdio>

namespace sph {

std::string printf_string(const char* format, ...) {
    va_list args;
    va_start(args, format);
    va_list again;
    va_copy(again, args);
    const int n = std::vsnprintf(nullptr, 0, format, args);
    va_end(args);
    std::string s(n > 0 ? std::size_t(n) : 0, '\0');
    if (n > 0) std::vsnprintf(s.data(), s.size() + 1, format, again);
    va_end(again);
    return s;
}

std::string shortest(double value) {
    char buffer[32];   // the longest shortest form of a double is 24 characters
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return error == std::errc() ? std::string(buffer, end) : printf_string("%.17g", value);
}

namespace {

// The length of the UTF-8 sequence that starts at text[i] and its code point,
// or 0 where the bytes are no well-formed sequence (a stray continuation
// byte, a truncated or overlong sequence, a surrogate, beyond U+10FFFF).
std::size_t utf8_sequence(std::string_view text, std::size_t i, char32_t& code) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    std::size_t length = 0;
    char32_t lowest = 0;
    if (lead < 0x80) { code = lead; return 1; }
    if (lead >= 0xc2 && lead <= 0xdf) { length = 2; code = lead & 0x1f; lowest = 0x80; }
    else if (lead >= 0xe0 && lead <= 0xef) { length = 3; code = lead & 0x0f; lowest = 0x800; }
    else if (lead >= 0xf0 && lead <= 0xf4) { length = 4; code = lead & 0x07; lowest = 0x10000; }
    else return 0;
    if (i + length > text.size()) return 0;
    for (std::size_t k = 1; k < length; ++k) {
        if ((byte(i + k) & 0xc0) != 0x80) return 0;
        code = (code << 6) | (byte(i + k) & 0x3f);
    }
    if (code < lowest || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return 0;
    return length;
}

// Code points that steer a terminal or the direction of the text around
// them rather than show as a character: the C0 and C1 controls, DEL, and
// the bidirectional marks, embeddings, overrides and isolates (a name
// holding U+202E shows its end reversed).
bool steers_the_terminal(char32_t c) {
    return c < 0x20 || (c >= 0x7f && c <= 0x9f) || c == 0x061c || c == 0x200e || c == 0x200f ||
           (c >= 0x202a && c <= 0x202e) || (c >= 0x2066 && c <= 0x2069);
}

}  // namespace

std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        char32_t code = 0;
        const std::size_t length = utf8_sequence(text, i, code);
        if (length == 0) {   // not UTF-8: the byte by its value (0x9b alone is a terminal's CSI)
            out += printf_string("\\x%02x", static_cast<unsigned char>(text[i]));
            ++i;
        } else if (steers_the_terminal(code)) {
            out += code < 0x80 ? printf_string("\\x%02x", unsigned(code)) : printf_string("\\u%04x", unsigned(code));
            i += length;
        } else {
            out.append(text.substr(i, length));
            i += length;
        }
    }
    return out;
}

}  // namespace sph

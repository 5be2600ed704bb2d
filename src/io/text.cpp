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

std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (c < 0x20 || c == 0x7f) out += printf_string("\\x%02x", c);
        else out += ch;
    }
    return out;
}

}  // namespace sph

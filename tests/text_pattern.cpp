#include "text_pattern.hpp"

#include <stdexcept>

namespace sph::test {

Pattern::Pattern(const std::string& ere, bool ignore_case) {
    const int flags = REG_EXTENDED | REG_NEWLINE | (ignore_case ? REG_ICASE : 0);
    if (const int error = regcomp(&compiled_, ere.c_str(), flags); error != 0) {
        char reason[200];
        regerror(error, &compiled_, reason, sizeof reason);
        regfree(&compiled_);
        throw std::invalid_argument("pattern " + ere + ": " + reason);
    }
}

Pattern::~Pattern() { regfree(&compiled_); }

bool Pattern::match_from(const std::string& text, std::size_t from, std::vector<regmatch_t>& m) const {
    m.assign(compiled_.re_nsub + 1, regmatch_t{});
    // REG_STARTEND (glibc, the BSDs): the text is [rm_so, rm_eo), NULs and
    // all, and the offsets found count from the start of `text`.
    m[0].rm_so = regoff_t(from);
    m[0].rm_eo = regoff_t(text.size());
    return regexec(&compiled_, text.c_str(), m.size(), m.data(), REG_STARTEND) == 0;
}

std::vector<std::string> Pattern::search(const std::string& text) const {
    std::vector<regmatch_t> m;
    if (!match_from(text, 0, m)) return {};
    std::vector<std::string> parts;
    for (const auto& part : m)
        parts.push_back(part.rm_so < 0 ? std::string() : text.substr(std::size_t(part.rm_so), std::size_t(part.rm_eo - part.rm_so)));
    return parts;
}

bool Pattern::found_in(const std::string& text) const {
    std::vector<regmatch_t> m;
    return match_from(text, 0, m);
}

std::vector<std::string> Pattern::every_match(const std::string& text) const {
    std::vector<std::string> found;
    std::vector<regmatch_t> m;
    for (std::size_t from = 0; from <= text.size() && match_from(text, from, m);) {
        const auto start = std::size_t(m[0].rm_so), end = std::size_t(m[0].rm_eo);
        found.push_back(text.substr(start, end - start));
        from = end > start ? end : end + 1;   // (an empty match moves on by one)
    }
    return found;
}

}  // namespace sph::test

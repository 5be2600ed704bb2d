// Patterns in text, for the suites that read what a command printed or what
// the book says: POSIX extended regular expressions as glibc's regcomp and
// regexec take them (man 7 regex), with "." and a bracket expression never
// matching a line's end (REG_NEWLINE), so that a pattern stays on one line.
// Not std::regex: every file that used it spent a long time compiling its
// templates (longer under the sanitizers), and three suites did; this is
// compiled once, in test_support.
#pragma once

#include <regex.h>

#include <string>
#include <vector>

namespace sph::test {

class Pattern {
public:
    // Throws std::invalid_argument, with regcomp's reason, if `ere` is not a pattern.
    explicit Pattern(const std::string& ere, bool ignore_case = false);
    ~Pattern();
    Pattern(const Pattern&) = delete;
    Pattern& operator=(const Pattern&) = delete;

    // The leftmost match in `text` (NUL bytes in it are text too): the whole
    // match, then each group, "" for a group that took no part; empty if
    // there is none.
    std::vector<std::string> search(const std::string& text) const;
    bool found_in(const std::string& text) const;
    // Every match, left to right, each whole.
    std::vector<std::string> every_match(const std::string& text) const;

private:
    // The leftmost match at or after `from`: its offsets, whole and groups.
    bool match_from(const std::string& text, std::size_t from, std::vector<regmatch_t>& m) const;
    regex_t compiled_;
};

}  // namespace sph::test

// How deep TOML text nests, found before toml++ reads it (scene/nesting.hpp).
#include "scene/nesting.hpp"

#include <string>
#include <vector>

namespace sph {
namespace {

// A small pass over TOML's lexical structure: strings (basic,
// literal, multi-line), comments, keys (bare, quoted, dotted), table
// headers, arrays and inline tables. Each part of a key adds a level to
// the table it is in, and each array a level to its elements. Text that is
// not TOML is passed over loosely (toml++ then says what is wrong), but
// nothing is counted shallower than toml++ would nest it, and the pass keeps
// no stack of its own beyond the limit.
class NestingScan {
public:
    NestingScan(std::string_view text, int limit) : t_(text), limit_(limit) {}

    // The line where the nesting first passes the limit, or 0.
    std::size_t first_line_too_deep() {
        int header = 0;   // the parts of the current [table] header
        while (i_ < t_.size() && !found_) {
            const char c = t_[i_];
            if (c == '\n') { ++line_; ++i_; }
            else if (c == ' ' || c == '\t' || c == '\r') ++i_;
            else if (c == '#') skip_comment();
            else if (c == '[') {
                ++i_;
                if (i_ < t_.size() && t_[i_] == '[') ++i_;
                header = key(0);
                while (i_ < t_.size() && t_[i_] == ']') ++i_;
            } else {
                const std::size_t at = i_;
                const int depth = key(header);
                skip_blanks();
                if (i_ < t_.size() && t_[i_] == '=') {
                    ++i_;
                    value(depth);
                } else if (i_ == at) {
                    ++i_;   // not TOML: toml++ will say so
                }
            }
        }
        return found_ ? found_line_ : 0;
    }

private:
    void check(int depth) {
        if (depth > limit_ && !found_) { found_ = true; found_line_ = line_; }
    }
    void skip_blanks() {
        while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\t')) ++i_;
    }
    void skip_comment() {
        while (i_ < t_.size() && t_[i_] != '\n') ++i_;
    }
    // A string starting at i_ ("...", '...', """...""", '''...'''), to just after its end.
    void skip_string() {
        const char q = t_[i_];
        const bool multi = t_.substr(i_, 3) == std::string(3, q);
        i_ += multi ? 3 : 1;
        while (i_ < t_.size()) {
            const char c = t_[i_];
            if (c == '\\' && q == '"') {   // an escape; in a multi-line string it may end the line
                if (i_ + 1 < t_.size() && t_[i_ + 1] == '\n') ++line_;
                i_ += 2;
                continue;
            }
            if (c == '\n') {
                if (!multi) return;   // unterminated: toml++ will say so
                ++line_;
            }
            if (c == q && (!multi || t_.substr(i_, 3) == std::string(3, q))) {
                i_ += multi ? 3 : 1;
                while (multi && i_ < t_.size() && t_[i_] == q) ++i_;   // up to two quotes may end the content
                return;
            }
            ++i_;
        }
    }
    static bool bare(char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    }
    // A key (its dotted parts) starting at i_, in a table at depth base;
    // returns the depth of what it names.
    int key(int base) {
        int parts = 0;
        for (;;) {
            skip_blanks();
            if (i_ < t_.size() && (t_[i_] == '"' || t_[i_] == '\'')) skip_string();
            else if (i_ < t_.size() && bare(t_[i_])) while (i_ < t_.size() && bare(t_[i_])) ++i_;
            else break;
            ++parts;
            check(base + parts);
            if (found_) break;
            skip_blanks();
            if (i_ < t_.size() && t_[i_] == '.') ++i_;
            else break;
        }
        return base + parts;
    }
    // A value at depth d, starting at i_: a scalar, or arrays and inline
    // tables nested in it, to its end. What is open is counted, not kept:
    // the scan fails before more than limit_ levels are open.
    void value(int d) {
        std::string open;      // '[' or '{' for each level open, at most limit_ + 1 of them
        std::vector<int> at;   // the depth of each open level's elements (an array) or of the table (an inline table)
        const auto after_key_in_table = [&] {   // within { }: KEY = VALUE
            skip_blanks();
            if (i_ < t_.size() && t_[i_] == '}') return;
            const int depth = key(at.back());
            skip_blanks();
            if (i_ < t_.size() && t_[i_] == '=') ++i_;
            d = depth;
        };
        while (i_ < t_.size() && !found_) {
            const char c = t_[i_];
            if (c == ' ' || c == '\t' || c == '\r') ++i_;
            else if (c == '\n') {
                if (open.empty()) return;
                ++line_;
                ++i_;
            } else if (c == '#') {
                skip_comment();
            } else if (c == '"' || c == '\'') {
                skip_string();
                if (open.empty()) return;
            } else if (c == '[') {
                ++i_;
                check(d + 1);
                open += '[';
                at.push_back(d + 1);
                d += 1;
            } else if (c == '{') {
                ++i_;
                check(d + 1);
                open += '{';
                at.push_back(d);
                after_key_in_table();
            } else if (c == ']' || c == '}') {
                ++i_;
                if (open.empty()) return;
                open.pop_back();
                at.pop_back();
                if (open.empty()) return;
                d = at.back();
            } else if (c == ',') {
                ++i_;
                if (open.empty()) return;
                d = at.back();
                if (open.back() == '{') after_key_in_table();
            } else {
                // A number, a boolean, a date: to the next separator.
                while (i_ < t_.size() && std::string_view(" \t\r\n,]}#").find(t_[i_]) == std::string_view::npos) ++i_;
                if (open.empty()) return;
            }
        }
    }

    std::string_view t_;
    int limit_;
    std::size_t i_ = 0, line_ = 1, found_line_ = 0;
    bool found_ = false;
};

}  // namespace

std::size_t first_line_nested_deeper(std::string_view text, int limit) { return NestingScan(text, limit).first_line_too_deep(); }

}  // namespace sph

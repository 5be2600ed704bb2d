# A lesson's manifest (lessons/NN_topic/lesson.toml) as CMake set() lines,
# for the build to include (cmake/lessons.cmake). The manifest is TOML, in
# the small part of it that the manifests use, and this reads that part only:
#
#   key = value            a bare key; value a "basic string" (escapes \" \\ \n \t),
#                          a 'literal string', an integer, true or false, or an
#                          array of those (nested, over several lines)
#   [name]                 a table: its keys become name_key
#   [[name]]               one more of an array of tables: name (the list 1;2;...),
#                          name_1_key, name_2_key, ...
#   # ...                  a comment
#
# Anything else (dotted keys, inline tables, floats, dates, multi-line
# strings) stops it with the file and line. The manifest suite parses the
# same files with toml++ and holds this script's reading to it
# (tests/test_manifest.cpp).
#
# Values: a string as itself; an array as a CMake list of its elements, a
# nested array flattened into it (a change [from, to, times] is three
# elements); a ';' inside a string is written @SEMI@, which sph_changed_copy
# turns back (a ';' would split a CMake list).
#
#   awk -v prefix=SPH_01_ -f tools/manifest.awk lessons/01_kernel/lesson.toml
BEGIN {
    if (prefix == "") fail("give -v prefix=NAME_")
    table = ""
}

function fail(why) {
    printf "%s:%d: %s\n", FILENAME, FNR, why > "/dev/stderr"
    failed = 1
    exit 2
}

# The text of a CMake quoted argument holding s.
function quoted(s,    out, k, c) {
    out = ""
    for (k = 1; k <= length(s); ++k) {
        c = substr(s, k, 1)
        if (c == "\\" || c == "\"" || c == "$") out = out "\\" c
        else if (c == "\n") out = out "\\n"
        else if (c == "\t") out = out "\\t"
        else out = out c
    }
    return "\"" out "\""
}

# Reads one value from `text` at `at`; sets `value` (elements joined by ";"),
# moves `at` past it, reading further lines while an array is open.
function skip_space() {
    while (1) {
        while (at <= length(text) && substr(text, at, 1) ~ /[ \t]/) ++at
        if (at <= length(text) && substr(text, at, 1) != "#") return
        if (depth == 0) return   # (a comment or the line's end: the caller sees it)
        if ((getline text) <= 0) fail("an array is not closed")
        at = 1
    }
}
function read_value(    c, s, e, items, first) {
    skip_space()
    c = substr(text, at, 1)
    if (c == "\"") {
        s = ""; ++at
        while (1) {
            if (at > length(text)) fail("a string is not closed on its line")
            c = substr(text, at, 1)
            if (c == "\"") { ++at; break }
            if (c == "\\") {
                e = substr(text, at + 1, 1); at += 2
                if (e == "n") s = s "\n"; else if (e == "t") s = s "\t"
                else if (e == "\"" || e == "\\") s = s e
                else fail("the escape \\" e " (only \\\" \\\\ \\n \\t are read)")
                continue
            }
            s = s c; ++at
        }
        gsub(/;/, "@SEMI@", s); value = s; return
    }
    if (c == "'") {
        e = index(substr(text, at + 1), "'")
        if (e == 0) fail("a literal string is not closed on its line")
        value = substr(text, at + 1, e - 1); at += e + 1
        gsub(/;/, "@SEMI@", value); return
    }
    if (c == "[") {
        ++at; ++depth; items = ""; first = 1
        while (1) {
            skip_space()
            if (substr(text, at, 1) == "]") { ++at; break }
            read_value()
            items = first ? value : items ";" value
            first = 0
            skip_space()
            c = substr(text, at, 1)
            if (c == ",") { ++at; continue }
            if (c == "]") { ++at; break }
            fail("expected , or ] in an array")
        }
        --depth; value = items; return
    }
    if (match(substr(text, at), /^(true|false|[+-]?[0-9]+)/)) {
        value = substr(text, at, RLENGTH); at += RLENGTH
        if (substr(text, at, 1) ~ /[0-9A-Za-z_.:]/) fail("a value this reader does not know (floats, dates: write a string)")
        return
    }
    fail("a value this reader does not know")
}

/^[ \t]*(#.*)?$/ { next }
/^[ \t]*\[\[[A-Za-z0-9_]+\]\][ \t]*(#.*)?$/ {
    table = $0; sub(/^[ \t]*\[\[/, "", table); sub(/\]\].*$/, "", table)
    count[table]++
    printf (count[table] == 1 ? "set(%s%s %d)\n" : "list(APPEND %s%s %d)\n"), prefix, table, count[table]
    table = table "_" count[table]
    next
}
/^[ \t]*\[[A-Za-z0-9_]+\][ \t]*(#.*)?$/ {
    table = $0; sub(/^[ \t]*\[/, "", table); sub(/\].*$/, "", table)
    next
}
/^[ \t]*\[/ { fail("a table header this reader does not know (only [name] and [[name]])") }
{
    if (!match($0, /^[ \t]*[A-Za-z0-9_-]+[ \t]*=/)) fail("expected key = value")
    key = substr($0, 1, RLENGTH - 1); gsub(/[ \t]/, "", key)
    text = $0; at = RLENGTH + 1; depth = 0
    read_value()
    skip_space()
    if (at <= length(text) && substr(text, at, 1) != "#") fail("text after the value")
    name = (table == "" ? "" : table "_") key
    gsub(/-/, "_", name)
    if (seen[name]++) fail("the key " key " twice")
    printf "set(%s%s %s)\n", prefix, name, quoted(value)
}
END { if (failed) exit 2 }

// The lessons' manifests against the tree (ctest -L manifest): project
// checks, all of them. Each lesson folder, lessons/NN_topic/, says what it is
// in lesson.toml; the build, ./learn, the book's and the README's lesson
// tables and the perturbed copies are made from it. These checks hold the
// manifests to what is there: the functions they name are the lesson's
// BEGIN SOLUTION regions, the figures they name are committed, every
// perturbation is run by some lesson's [must_fail] and every case named
// there exists, each file a mistake, a variant or a wrong function changes
// exists, the tables between their markers are the ones made from the
// manifests, and tools/manifest.awk (the build's reader) reads each manifest
// as toml++ does. Each check is also tried on a manifest made wrong, and
// must then say what is wrong.
#include <doctest/doctest.h>

#include <toml++/toml.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "text_pattern.hpp"

namespace {

namespace fs = std::filesystem;
using sph::test::slurp;

const fs::path top = SPH_SOURCE_DIR;

// The tree as the checks read it: the files under the top folder, but for
// the texts given in `changed` (relative path -> text), to try the checks on
// a manifest made wrong without touching the tree.
struct Tree {
    std::map<std::string, std::string> changed;
    std::string read(const std::string& path) const {
        if (auto it = changed.find(path); it != changed.end()) return it->second;
        return fs::exists(top / path) ? slurp(top / path) : std::string();
    }
    bool exists(const std::string& path) const { return changed.count(path) || fs::exists(top / path); }
};

std::vector<std::string> lesson_dirs() {
    std::vector<std::string> dirs;
    for (const auto& e : fs::directory_iterator(top / "lessons"))
        if (e.is_directory()) dirs.push_back(e.path().filename().string());
    std::sort(dirs.begin(), dirs.end());
    return dirs;
}

std::vector<std::string> strings(const toml::node* node) {
    std::vector<std::string> out;
    if (const auto* a = node ? node->as_array() : nullptr)
        for (const auto& e : *a)
            if (auto s = e.value<std::string>()) out.push_back(*s);
    return out;
}

// The texts of the BEGIN SOLUTION markers in a lesson's files, in order.
std::vector<std::string> solution_regions(const Tree& tree, const std::string& dir) {
    std::vector<std::string> regions;
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(top / "lessons" / dir))
        if (e.path().extension() == ".cpp" && e.path().filename() != "main.cpp") files.push_back(e.path().filename().string());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
        std::istringstream in(tree.read("lessons/" + dir + "/" + f));
        const std::string marker = "// BEGIN SOLUTION: ";
        for (std::string line; std::getline(in, line);)
            if (auto at = line.find(marker); at != std::string::npos && line.find_first_not_of(" \t") == at)
                regions.push_back(line.substr(at + marker.size()));
    }
    return regions;
}

// Every disagreement between the manifests and the tree, one line each.
std::vector<std::string> problems(const Tree& tree) {
    std::vector<std::string> found;
    std::set<std::string> perturbations, run;
    auto say = [&](const std::string& dir, const std::string& what) { found.push_back("lessons/" + dir + "/lesson.toml: " + what); };
    for (const auto& dir : lesson_dirs()) {
        const std::string path = "lessons/" + dir + "/lesson.toml";
        if (!tree.exists(path)) {
            found.push_back("lessons/" + dir + ": no lesson.toml");
            continue;
        }
        toml::table m;
        try {
            m = toml::parse(tree.read(path), path);
        } catch (const toml::parse_error& e) {
            say(dir, std::string("not TOML: ") + std::string(e.description()));
            continue;
        }
        const std::set<std::string> known = {"title", "idea", "shows", "figures", "steps", "learner", "functions",
                                              "must_fail", "perturbation", "wrong_function", "mistake", "variant"};
        for (const auto& [key, value] : m)
            if (!known.count(std::string(key.str()))) say(dir, "a key no list reads: " + std::string(key.str()));
        for (const char* key : {"title", "idea", "shows"})
            if (!m[key].is_string()) say(dir, std::string("no ") + key + " (a string)");
        if (!m["learner"].is_boolean()) say(dir, "no learner (true or false)");
        const auto figures = strings(m["figures"].node());
        if (figures.empty()) say(dir, "no figures");
        for (const auto& f : figures)
            if (!tree.exists("figures/" + f)) say(dir, "the figure " + f + " is not in figures/ (nobody draws it)");
        const auto functions = strings(m["functions"].node());
        const auto regions = solution_regions(tree, dir);
        for (const auto& f : functions)
            if (std::find(regions.begin(), regions.end(), f) == regions.end())
                say(dir, "the function \"" + f + "\" is no BEGIN SOLUTION region of the lesson's files");
        for (const auto& r : regions)
            if (std::find(functions.begin(), functions.end(), r) == functions.end())
                say(dir, "the BEGIN SOLUTION region \"" + r + "\" is not among its functions");
        const std::string suite = "tests/test_" + dir + ".cpp";
        if (!tree.exists(suite)) say(dir, "no suite " + suite);
        if (!tree.exists("worksheet/" + dir + ".md")) say(dir, "no book page worksheet/" + dir + ".md");
        if (m["learner"].value_or(false) && !tree.exists("tests/learner/check_" + dir + ".cpp"))
            say(dir, "a learner's lesson without its checks, tests/learner/check_" + dir + ".cpp");
        const std::string tests = tree.read(suite);
        if (const auto* t = m["must_fail"].as_table()) {
            for (const auto& [name, cases] : *t) {
                run.insert(std::string(name.str()));
                for (const auto& c : strings(&cases)) {
                    const std::string title = c == "figures" ? "figures match the committed expected figures" : c;
                    if (tests.find("TEST_CASE(\"" + title + "\")") == std::string::npos)
                        say(dir, "must_fail." + std::string(name.str()) + " names a case " + suite + " does not have: " + c);
                }
            }
        }
        if (const auto* a = m["perturbation"].as_array())
            for (const auto& p : *a)
                if (const auto* t = p.as_table()) perturbations.insert((*t)["name"].value_or(std::string()));
        for (const char* kind : {"wrong_function", "mistake"})
            if (const auto* a = m[kind].as_array())
                for (const auto& e : *a)
                    if (const auto* t = e.as_table(); t && !tree.exists("lessons/" + dir + "/" + (*t)["file"].value_or(std::string())))
                        say(dir, std::string(kind) + " " + (*t)["name"].value_or(std::string()) + ": no such file in the lesson");
        if (const auto* a = m["variant"].as_array())
            for (const auto& e : *a)
                if (const auto* t = e.as_table()) {
                    const std::string name = (*t)["name"].value_or(std::string()), file = (*t)["file"].value_or(std::string());
                    if (!tree.exists("tests/learner/variants/" + name + "/" + file))
                        say(dir, "variant " + name + ": no tests/learner/variants/" + name + "/" + file);
                }
    }
    for (const auto& p : perturbations)
        if (!run.count(p)) found.push_back("the perturbation " + p + " is in no lesson's [must_fail]: no test runs it");
    for (const auto& r : run)
        if (!perturbations.count(r)) found.push_back("[must_fail] names " + r + ", which no lesson's [[perturbation]] defines");
    return found;
}

// The lesson tables, made from the manifests.
std::string lesson_table(bool book) {
    std::ostringstream out;
    out << (book ? "| lesson | idea | you write it | program | figures |\n|---|---|---|---|---|\n"
                 : "| lesson | what it adds | figures |\n|---|---|---|\n");
    for (const auto& dir : lesson_dirs()) {
        const auto m = toml::parse_file((top / "lessons" / dir / "lesson.toml").string());
        const std::string number = dir.substr(0, 2), idea = m["idea"].value_or(std::string());
        if (book) {
            out << "| [" << number << "](" << dir << ".md) | " << idea << " | " << (m["learner"].value_or(false) ? "yes" : "")
                << " | `build/bin/lesson" << dir << "` | " << m["shows"].value_or(std::string()) << " |\n";
        } else {
            out << "| [" << number << " " << m["title"].value_or(std::string()) << "](worksheet/" << dir << ".md) | " << idea << " | ";
            const auto figures = strings(m["figures"].node());
            for (std::size_t k = 0; k < figures.size(); ++k) out << (k ? ", " : "") << "`" << figures[k] << "`";
            out << " |\n";
        }
    }
    return out.str();
}

void check_table(const std::string& file, bool book) {
    const std::string text = slurp(top / file);
    const std::string begin = "<!-- lessons: made from lessons/*/lesson.toml; tests/test_manifest.cpp holds them equal -->\n",
                      end = "<!-- end of lessons -->";
    const auto b = text.find(begin), e = text.find(end);
    REQUIRE_MESSAGE(b != std::string::npos, file << " has no lesson table's first marker");
    REQUIRE_MESSAGE(e != std::string::npos, file << " has no lesson table's last marker");
    CHECK_MESSAGE(text.substr(b + begin.size(), e - b - begin.size()) == lesson_table(book),
                  file << "'s lesson table should read:\n" << lesson_table(book));
}

// tools/manifest.awk's reading of a manifest, as name -> value.
std::map<std::string, std::string> awk_reading(const std::string& dir) {
    const std::string command = "cd '" + top.string() + "' && awk -v prefix=P_ -f tools/manifest.awk 'lessons/" + dir +
                                "/lesson.toml' 2>&1";
    std::string out;
    if (FILE* pipe = popen(command.c_str(), "r")) {
        char buffer[4096];
        for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
        REQUIRE_MESSAGE(pclose(pipe) == 0, command << ": " << out);
    }
    std::map<std::string, std::string> values;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("list(APPEND P_", 0) == 0) {
            const auto space = line.find(' ', 12);
            std::string& list = values[line.substr(14, space - 14)];
            list += ';';
            list.append(line, space + 1, line.size() - space - 2);
            continue;
        }
        REQUIRE_MESSAGE(line.rfind("set(P_", 0) == 0, "awk wrote: " << line);
        const auto space = line.find(' ');
        const std::string name = line.substr(6, space - 6);
        std::string raw = line.substr(space + 1, line.size() - space - 2), value;
        if (!raw.empty() && raw.front() == '"') raw = raw.substr(1, raw.size() - 2);
        for (std::size_t k = 0; k < raw.size(); ++k) {
            if (raw[k] != '\\') {
                value += raw[k];
                continue;
            }
            const char c = raw[++k];
            value += c == 'n' ? '\n' : c == 't' ? '\t' : c;
        }
        values[name] = value;
    }
    return values;
}

// The same names and values, from toml++'s reading.
std::string flat(const toml::node& node) {
    if (const auto* a = node.as_array()) {
        std::string out;
        for (std::size_t k = 0; k < a->size(); ++k) {
            if (k) out += ';';
            out += flat(*a->get(k));
        }
        return out;
    }
    if (node.is_boolean()) return *node.value<bool>() ? "true" : "false";
    if (node.is_integer()) return std::to_string(*node.value<std::int64_t>());
    std::string s = node.value_or(std::string());
    for (std::size_t at; (at = s.find(';')) != std::string::npos;) s.replace(at, 1, "@SEMI@");
    return s;
}
void toml_reading(const toml::table& t, const std::string& prefix, std::map<std::string, std::string>& values) {
    for (const auto& [key, node] : t) {
        std::string name = prefix + std::string(key.str());
        std::replace(name.begin(), name.end(), '-', '_');
        if (const auto* sub = node.as_table()) {
            toml_reading(*sub, name + "_", values);
        } else if (const auto* a = node.as_array(); a && a->is_array_of_tables()) {
            for (std::size_t k = 0; k < a->size(); ++k) {
                if (k) values[name] += ';';
                values[name] += std::to_string(k + 1);
                toml_reading(*a->get(k)->as_table(), name + "_" + std::to_string(k + 1) + "_", values);
            }
        } else {
            values[name] = flat(node);
        }
    }
}

}  // namespace

TEST_SUITE("manifest") {

TEST_CASE("every lesson folder and its manifest agree") {
    const auto found = problems(Tree{});
    for (const auto& p : found) FAIL_CHECK(p);
    CHECK(found.empty());
}

TEST_CASE("the manifest check finds a function, a figure, a perturbation and a case that are not there") {
    const std::string path = "lessons/01_kernel/lesson.toml";
    const std::string manifest = slurp(top / path);
    auto found_with = [&](const std::string& from, const std::string& to) {
        REQUIRE_MESSAGE(manifest.find(from) != std::string::npos, "lesson 01's manifest no longer says " << from);
        std::string changed = manifest;
        changed.replace(changed.find(from), from.size(), to);
        std::ostringstream all;
        for (const auto& p : problems(Tree{{{path, changed}}})) all << p << "\n";
        return all.str();
    };
    auto says = [](const std::string& found, const std::string& pattern) {
        INFO("found:\n" << found);
        CHECK(sph::test::Pattern(pattern).search(found).size() > 0);
    };
    says(found_with("\"dW(r, h), the derivative of eq. (10)\"", "\"dW(r, h), eq. (10)\""),
         "the function \"dW\\(r, h\\), eq. \\(10\\)\" is no BEGIN SOLUTION region");
    says(found_with("\"lesson01_interpolant.png\"", "\"lesson01_nobody.png\""), "lesson01_nobody.png is not in figures/");
    says(found_with("name = \"kernel\"\nchange", "name = \"kernel_squared\"\nchange"),
         "the perturbation kernel_squared is in no lesson's \\[must_fail\\]: no test runs it");
    says(found_with("\"(10) W integrates to one\"", "\"(10) W integrates to two\""),
         "names a case tests/test_01_kernel.cpp does not have: \\(10\\) W integrates to two");
    says(found_with("title = \"kernel\"", "title = \"kernel\"\ncolour = \"red\""), "a key no list reads: colour");
    says(found_with("file = \"kernel.cpp\"", "file = \"kernal.cpp\""), "mistake kernel_misprint: no such file");
}

TEST_CASE("tools/manifest.awk reads every manifest as toml++ does") {
    for (const auto& dir : lesson_dirs()) {
        CAPTURE(dir);
        std::map<std::string, std::string> expected;
        toml_reading(toml::parse_file((top / "lessons" / dir / "lesson.toml").string()), "", expected);
        const auto got = awk_reading(dir);
        for (const auto& [name, value] : expected) {
            CAPTURE(name);
            REQUIRE(got.count(name));
            CHECK(got.at(name) == value);
        }
        CHECK(got.size() == expected.size());
    }
}

TEST_CASE("the README's and the book's lesson tables are the manifests'") {
    check_table("README.md", false);
    check_table("worksheet/README.md", true);
}

TEST_CASE("no list of lessons is typed in the front pages or ./learn") {
    // A range such as "lessons 06-10" goes stale when a lesson is added (it
    // did, twice); the tables and ./learn are made from the manifests instead.
    const sph::test::Pattern range("[Ll]essons? [0-9][0-9] ?(-|–|\\.\\.\\.|to) ?[0-9][0-9]");
    for (const char* file : {"README.md", "worksheet/README.md", "learn", "CONTRIBUTING.md", "scenes/README.md"}) {
        CAPTURE(file);
        const auto m = range.search(slurp(top / file));
        CHECK_MESSAGE(m.empty(), file << " names a range of lessons: " << (m.empty() ? "" : m[0]));
    }
}

}  // TEST_SUITE

// The sph command against hostile input and faults: every bad input refused
// when the scene is loaded (exit 2, one line naming the file and line, the
// key or the flag, nothing created or changed), no output outside the folder
// it is written into, nothing replaced that is not a regular file, and no
// temporary file left behind by an interrupted run.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "checks.hpp"
#include "commands.hpp"
#include "io/atomic_file.hpp"
#include "io/input_file.hpp"
#include "io/text.hpp"
#include "scene/limits.hpp"
#include "scene/scene.hpp"
#include "text_pattern.hpp"

namespace fs = std::filesystem;
using namespace sph::test;

namespace {

// Whether text holds what could steer a terminal: a byte that is not part of
// well-formed UTF-8, a C0 control or DEL (the line's own newline aside), a
// C1 control (U+0080 to U+009F), or a bidirectional mark, embedding,
// override or isolate (U+061C, U+200E, U+200F, U+202A to U+202E, U+2066 to
// U+2069). Decoded here on its own, not by the code under test.
bool steers_terminal(const std::string& text) {
    const std::string t = text.empty() || text.back() != '\n' ? text : text.substr(0, text.size() - 1);
    for (std::size_t i = 0; i < t.size();) {
        const auto b = [&](std::size_t k) { return k < t.size() ? static_cast<unsigned char>(t[k]) : 0u; };
        const unsigned lead = b(i);
        const std::size_t n = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xe ? 3 : (lead >> 3) == 0x1e ? 4 : 0;
        if (n == 0) return true;
        unsigned code = n == 1 ? lead : lead & (0x7f >> n);
        for (std::size_t k = 1; k < n; ++k) {
            if ((b(i + k) & 0xc0) != 0x80) return true;
            code = (code << 6) | (b(i + k) & 0x3f);
        }
        if (code < 0x20 || (code >= 0x7f && code <= 0x9f) || code == 0x061c || code == 0x200e || code == 0x200f ||
            (code >= 0x202a && code <= 0x202e) || (code >= 0x2066 && code <= 0x2069))
            return true;
        i += n;
    }
    return false;
}

// A bad input: exit 2, one line on stderr containing `expect` and nothing
// that steers the terminal, and the work folder exactly as it was (nothing
// written, created or removed). A run is given outputs to refuse to write
// where its arguments name none (`outputs` false: a command that takes none).
void check_refused(const std::string& args, const std::string& expect, bool outputs = true) {
    const auto before = tree(work_dir());
    std::string all = args;
    if (outputs) {
        all += " --quiet";
        if (args.find("--out") == std::string::npos) all += " --out refused_out";
        if (args.find("--csv") == std::string::npos) all += " --csv refused.csv";
    }
    const Result r = run_sph(all);
    INFO("sph " << all << "\nstderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find(expect) != std::string::npos);
    CHECK_FALSE(steers_terminal(r.err));
    auto after = tree(work_dir());
    after.erase("stdout.txt");
    after.erase("stderr.txt");
    auto expected = before;
    expected.erase("stdout.txt");
    expected.erase("stderr.txt");
    CHECK(after == expected);
}

// A file with a name chosen by the test, holding `text`.
fs::path file_with(const std::string& name, const std::string& text) {
    const fs::path p = work_dir() / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

}  // namespace

TEST_SUITE("hostile") {

TEST_CASE("a scene name of any length: long ones are refused in one line, the longest allowed runs") {
    // The summary line is built without a fixed buffer; names are at most 64
    // characters, so that every file name made from one stays short.
    for (const int length : {65, 340, 1000, 100000})
        check_refused("run --set name=" + std::string(std::size_t(length), 'a'), "name: must be a plain file name: 1 to 64");
    const std::string longest(64, 'b');
    const Result r = run_sph("run --set name=" + longest + " --t-end 0.01 --quiet");
    CHECK(r.status == 0);
    CHECK(r.out.find("sph: " + longest + ": 1006 particles") == 0);
}

TEST_CASE("a scene name that is not a plain file name is refused when the scene is loaded") {
    // From the file (the message names its line) and from --set; a name in
    // TOML may hold any character, escapes included.
    const std::vector<std::string> names = {R"(../x)",   R"(/some/dir/x)", R"(/)",      R"(.)",     R"()",
                                            R"(a/b)",    R"(a\\b)",        R"(.hidden)", R"(-x)",    R"(a\nb)",
                                            R"(a\u0000b)", R"(a\u001b[31mred)", R"(tab\there)", R"(x y)", R"(é)"};
    for (const auto& name : names) {
        CAPTURE(name);
        const std::string file = scene_with("named", "name = \"worksheet\"", "name = \"" + name + "\"");
        check_refused("run '" + file + "'", "named.toml:2: name: must be a plain file name");
        check_refused("run --set 'name=\"" + name + "\"'", "name: must be a plain file name");
    }
    // An escape sequence reaches the terminal as text, not as a command.
    const Result r = run_sph("run --set 'name=\"a\\u001b[31mred\"' --quiet");
    CHECK(r.err.find("a\\x1b[31mred") != std::string::npos);
    CHECK(r.err.find('\x1b') == std::string::npos);
}

TEST_CASE("--csv and --png replace a regular file only: devices, FIFOs, links and folders are refused") {
    const fs::path target = file_with("pointed_to.csv", "untouched\n");
    fs::remove(work_dir() / "link.csv");
    fs::create_symlink(target, work_dir() / "link.csv");
    fs::remove(work_dir() / "fifo.csv");
    REQUIRE(::mkfifo((work_dir() / "fifo.csv").c_str(), 0600) == 0);
    fs::create_directories(work_dir() / "folder.png");
    check_refused("run --csv /dev/null", "--csv /dev/null: is a device, not a regular file; it is not replaced");
    check_refused("run --png link.png --csv link.csv", "--csv link.csv: is a symbolic link");
    check_refused("run --png fifo.csv", "--png fifo.csv: is a FIFO");
    check_refused("run --png folder.png", "--png folder.png: is a directory");
    CHECK(slurp(target) == "untouched\n");
    CHECK(fs::is_symlink(work_dir() / "link.csv"));
    // A regular file is replaced, whole.
    const fs::path old = file_with("old.csv", "old contents\n");
    REQUIRE(run_sph("run --n 64 --t-end 0.01 --quiet --csv old.csv").status == 0);
    CHECK(lines(slurp(old)) == 65);
}

TEST_CASE("--set with a table replaces the whole table, with every check of the file's") {
    // left={...} is applied: the left gas is the new one.
    const Result r = run_sph("run --n 64 --t-end 0.001 --quiet --csv table.csv --set 'left={rho=0.5, eps=2.5}'");
    REQUIRE(r.status == 0);
    const auto csv = read_csv(work_dir() / "table.csv");
    CHECK_RELATIVE(csv.values.front()[1], 0.5, 1e-9);   // the leftmost particle, far from any wave
    // And checked as the file's would be: a value out of range, an unknown
    // key, a table that misses a key (the file's keys of that table are gone).
    check_refused("run --set 'physics={cfl=2.0}'", "--set physics={cfl=2.0}: physics.cfl: must be in (0, 1], got 2");
    check_refused("run --set 'left={rho=1, bogus=2}'", "--set left={rho=1, bogus=2}: unknown key 'left.bogus'");
    check_refused("run --set 'left={rho=1}'", "--set left={rho=1}: left: missing: expected P or eps");
    check_refused("run --set 'gamma={a=1}'", "'gamma' has no sub-keys, so 'gamma.a' is unknown");
}

TEST_CASE("physical input the solver cannot take is refused at load: exit 2, the key, the range, nothing created") {
    check_refused("run --set gamma=1.000000000000001", "gamma: must be in [1.01, 10], got 1.000000000000001");
    check_refused("run --set gamma=1e-12", "gamma: must be in [1.01, 10], got 1e-12");
    check_refused("run --set left.v=1e308", "left.v: must be in [-1e+06, 1e+06], got 1e+308");
    check_refused("run --set left.eps=1e308", "left.eps: must be in [1e-12, 1e+12], got 1e+308");
    check_refused("run --set 'left={rho=1, P=1e308}'", "left.P: must be in [1e-12, 1e+12], got 1e+308");
    check_refused("run --set right.rho=1e-320", "right.rho: must be in [1e-12, 1e+12], got 1e-320");
    check_refused("run --set physics.smoothing=grad_h --set physics.kernel=wendland_c2 --set physics.h_over_dx=0.5",
                  "physics.h_over_dx: must be in [1, 10], got 0.5");
    check_refused("run --set n=1000000000", "n: must be in [16, 1000000], got 1000000000");
    check_refused("run --set n=-5", "n: must be in [16, 1000000], got -5");
    check_refused("run --set 'domain=[-1e300, 1]'", "domain: the ends must lie in [-1e+06, 1e+06]");
    check_refused("run --set 'domain=[0, 1e-9]' --set x0=5e-10", "domain: too narrow for 1000 particles");
    check_refused("run --set t_end=1e300", "t_end: must be a finite number in (0, 1e+06], got 1e+300");
    check_refused("run --set physics.max_steps=0", "physics.max_steps: must be in [1, 1000000000], got 0");
    check_refused("run --set physics.alpha=1e300", "physics.alpha: must be in [0, 10], got 1e+300");
}

TEST_CASE("Godunov SPH's keys: what it replaces is refused with it, its own keys without it") {
    // The worksheet preset's [physics] sets the viscosity, which Godunov SPH has no use for.
    check_refused("run --set physics.scheme=gsph", "physics.alpha: has no meaning with scheme = \"gsph\"");
    check_refused("run sod --set physics.scheme=gsph --set physics.alpha=1", "physics.alpha: has no meaning with scheme");
    check_refused("run sod --set physics.order=1", "physics.order: belongs to Godunov SPH: set physics.scheme = \"gsph\"");
    check_refused("run sod --set physics.riemann=hllc", "physics.riemann: belongs to Godunov SPH");
    check_refused("run worksheet_godunov --set physics.order=3", "physics.order: expected 1 or 2");
    check_refused("run worksheet_godunov --set physics.riemann=roe",
                  "physics.riemann: \"roe\" is not one of \"exact\", \"hllc\", \"two_rarefaction\"");
    check_refused("run sod --set physics.scheme=godunov", "physics.scheme: \"godunov\" is not one of \"sph\", \"gsph\"");
}

TEST_CASE("every output has a file of its own") {
    // Times that agree to six figures get more in their names.
    const Result r = run_sph("run --set 'outputs=[0.01000001, 0.01000002]' --t-end 0.02 --quiet --out close_times");
    REQUIRE(r.status == 0);
    for (const char* f : {"worksheet_t0.01000001.csv", "worksheet_t0.01000002.csv", "worksheet_t0.02.csv"})
        CHECK_MESSAGE(fs::exists(work_dir() / "close_times" / f), f);
    // Two flags naming one file, even by different paths.
    check_refused("run --csv same.out --png ./same.out", "--csv same.out and --png ./same.out: the same file");
    check_refused("run --t-end 0.025 --csv runs/worksheet_t0.025.csv --out runs",
                  "--csv runs/worksheet_t0.025.csv: the same file as one of --out's");
}

TEST_CASE("an interrupted write leaves no temporary file, a killed one's stays, and no write removes a file it did not make") {
    // Each signal that can be caught, raised in the middle of writing a file,
    // in a child process: the child dies of it, the old file is untouched,
    // and no temporary (NAME.sph-tmp-...) is left.
    const fs::path target = work_dir() / "interrupted.csv";
    auto temporaries = [&] {
        int n = 0;
        for (const auto& e : fs::directory_iterator(work_dir()))
            n += e.path().filename().string().rfind(sph::temporary_prefix(target), 0) == 0;
        return n;
    };
    for (const int sig : {SIGTERM, SIGINT, SIGHUP, SIGQUIT, SIGKILL}) {
        CAPTURE(sig);
        std::ofstream(target) << "old\n";
        const pid_t child = ::fork();
        REQUIRE(child >= 0);
        if (child == 0) {
            sph::remove_temporaries_on_signals();
            sph::write_file_atomically(target, [&](std::ostream& out) {
                out << "half written";
                out.flush();
                ::raise(sig);
            });
            ::_exit(0);
        }
        int status = 0;
        ::waitpid(child, &status, 0);
        CHECK(WIFSIGNALED(status));
        CHECK(WTERMSIG(status) == sig);
        CHECK(slurp(target) == "old\n");
        // kill -9 cannot be caught: its temporary stays.
        CHECK(temporaries() == (sig == SIGKILL ? 1 : 0));
    }
    // The next write leaves it too: no process can tell a dead one's
    // temporary from a user's file of that name, so none is removed but the
    // writer's own. Nor are files named like the temporaries of before
    // (NAME.tmp.PID, of a process that no longer runs).
    const fs::path notes = file_with("notes.csv.tmp.4000000", "the user's own\n");
    const fs::path lookalike = file_with(sph::temporary_prefix(target) + "zzzzzzzzzzzz", "the user's too\n");
    sph::write_file_atomically(target, [](std::ostream& out) { out << "new\n"; });
    sph::write_file_atomically(work_dir() / "notes.csv", [](std::ostream& out) { out << "x\n"; });
    CHECK(slurp(target) == "new\n");
    CHECK(temporaries() == 2);   // the killed one's and the look-alike
    CHECK(slurp(notes) == "the user's own\n");
    CHECK(slurp(lookalike) == "the user's too\n");
}

TEST_CASE("--reference: a CSV that cannot be drawn is refused before the run, naming the flag and the file") {
    file_with("no_rho.csv", "x,v\n0.1,0\n0.2,0\n");
    file_with("backwards.csv", "x,rho\n0.2,1\n0.1,1\n");
    file_with("ragged.csv", "x,rho\n0.1,1\n0.2\n");
    file_with("words.csv", "x,rho\n0.1,one\n");
    file_with("one_row.csv", "x,rho\n0.1,1\n");
    file_with("good.csv", "x,rho\n0.1,1\n0.2,1\n");
    check_refused("run sod --png r.png --reference nowhere.csv", "--reference nowhere.csv: nowhere.csv: no such CSV file");
    check_refused("run sod --png r.png --reference no_rho.csv", "--reference no_rho.csv: needs columns x and rho");
    check_refused("run sod --png r.png --reference backwards.csv", "--reference backwards.csv: x must increase down the file (line 3)");
    check_refused("run sod --png r.png --reference ragged.csv", "--reference ragged.csv: ragged.csv: line 3 is not 2 finite numbers");
    check_refused("run sod --png r.png --reference words.csv", "--reference words.csv: words.csv: line 2 is not 2 finite numbers");
    check_refused("run sod --png r.png --reference one_row.csv", "--reference one_row.csv: needs two rows at least");
    check_refused("run sod --reference good.csv", "--reference good.csv: needs --png");
}

TEST_CASE("messages say what is wrong") {
    fs::create_directories(work_dir() / "a_folder.toml");
    fs::remove(work_dir() / "a_fifo.toml");
    REQUIRE(::mkfifo((work_dir() / "a_fifo.toml").c_str(), 0600) == 0);
    check_refused("run a_folder.toml", "a_folder.toml: is a directory, not a scene file");
    check_refused("run a_fifo.toml", "a_fifo.toml: is a FIFO, not a regular file, so not a scene file");
    check_refused("run nowhere.toml", "nowhere.toml: no such scene file");
    file_with("big.toml", std::string(2 << 20, '#'));
    check_refused("run big.toml", "big.toml: over 1 MiB, too large for a scene file");
    // Small times with their digits: lesson 03's run at N = 1e5 crosses very early.
    const Result r = run_sph("run --n 100000 --set physics.alpha=0 --set physics.beta=0 --quiet");
    CHECK(r.status == 3);
    CHECK(r.err.find("at t = 3.") != std::string::npos);
    CHECK(r.err.find("e-05") != std::string::npos);
    // A failed write says why.
    try {
        sph::write_file_atomically("/proc/sph_cannot_be_here.csv", [](std::ostream& out) { out << "x"; });
        FAIL("a file was written into /proc");
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        CHECK(what.find("/proc/sph_cannot_be_here.csv: cannot write: ") == 0);
        CHECK(what.size() > std::string("/proc/sph_cannot_be_here.csv: cannot write: ").size());
    }
}

// --- Issue 27: each repro of the report, as it was tried.

TEST_CASE("issue 27 (1): keys nested past the limit are refused before toml++ reads them, never a crash") {
    // 'a.' * 50000: toml++ recursed once a part until the stack ran out (of
    // the counts the report tried, below, toml++ refused the smallest itself
    // and crashed on the others).
    for (const int parts : {9, 30000, 40000, 50000}) {
        CAPTURE(parts);
        std::string key;
        for (int k = 1; k < parts; ++k) key += "a.";
        const std::string name = "deep_" + std::to_string(parts) + ".toml";
        file_with(name, key + "b = 1\n");
        check_refused("run " + name, name + ":1: keys nest more than 8 deep");
    }
    // The same depth reached by a table's header, arrays, inline tables,
    // and dotted keys inside an inline table, each on the line named.
    file_with("deep_header.toml", "name = \"x\"\n[a.b.c.d.e.f.g.h.i]\nz = 1\n");
    check_refused("run deep_header.toml", "deep_header.toml:2: keys nest more than 8 deep");
    file_with("deep_array.toml", "outputs = " + std::string(20, '[') + "0.1" + std::string(20, ']') + "\n");
    check_refused("run deep_array.toml", "deep_array.toml:1: keys nest more than 8 deep");
    std::string tables;
    for (int k = 0; k < 100; ++k) tables += "{a = ";
    file_with("deep_inline.toml", "\n\nleft = " + tables + "1" + std::string(100, '}') + "\n");
    check_refused("run deep_inline.toml", "deep_inline.toml:3: keys nest more than 8 deep");
    file_with("deep_inline_keys.toml", "left = { rho = 1, a.b.c.d.e.f.g.h = 2 }\n");
    check_refused("run deep_inline_keys.toml", "deep_inline_keys.toml:1: keys nest more than 8 deep");
    // Dots inside strings and comments are no depth: the scan passes this
    // scene, and the loader refuses its one unknown key.
    const std::string dotted = scene_with("dots_in_strings", "gamma = 1.4",
                                          "\"gamma\" = 1.4  # k.l.m.n.o.p.q.r.s\nx1.notes = 'a.b.c.d.e.f.g.h.i.j'");
    CHECK(run_sph("run '" + dotted + "' --quiet --t-end 0.001").err.find("'x1' has no sub-keys") != std::string::npos);
    // 8 deep passes the scan, and the key is refused as unknown, as any other.
    file_with("eight.toml", "physics.a.b.c.d.e.f.g = 1\n");
    check_refused("run eight.toml", "unknown key 'physics.a'");
    // --set: a value is one line (a newline made the rest a document of its
    // own, with keys of its own), and it may nest as deep as the file's.
    check_refused("run --set 'name=x\nphysics.alpha = 2'", "a --set value is one TOML value on one line");
    check_refused("run --set 'physics.alpha=" + std::string(50, '[') + std::string(50, ']') + "'",
                  "the value nests more than 8 deep");
    check_refused("run --set 'left={rho=1, P=1, a.a.a.a.a.a.a.a.a=1}'", "the value nests more than 8 deep");
}

TEST_CASE("issue 27 (2): a state that carries no sound is refused at load, and no run ends 0 with a number that is not one") {
    // The report's repro, and "auto", which NaN wave speeds shrank to a sliver.
    check_refused("run worksheet --set 'right={rho=0.25, eps=0}' --t-end 0.01 --csv e.csv --png e.png",
                  "right.eps: must be in [1e-12, 1e+12], got 0: a gas with no pressure carries no sound");
    check_refused("run sod --set 'right={rho=0.125, P=0}' --set 'domain=\"auto\"'", "right.P: must be in [1e-12, 1e+12], got 0");
    check_refused("run sod --set 'left={rho=1, P=0}'", "left.P: must be in [1e-12, 1e+12], got 0");
    check_refused("run blast_waves --set 'middle={rho=1, eps=0}'", "middle.eps: must be in [1e-12, 1e+12], got 0");
    // At the edge of what is allowed: each run ends 0 or 3, and one that
    // ends 0 prints and writes finite numbers only.
    const std::vector<std::string> edges = {
        "--set 'right={rho=0.25, eps=1e-12}'",
        "--set 'left={rho=1e-12, eps=1e-12}'",
        "--set 'right={rho=1e12, P=1e-12}' --set 'left={rho=1e-12, P=1e12}'",
        "--set 'right={rho=0.25, P=1e-12}' --set 'domain=\"auto\"'",
        "--set 'left={rho=1, v=1e6, P=1e-12}' --set 'right={rho=1, v=-1e6, P=1e-12}'",
        "--set 'left={rho=1, v=-1e6, P=1}' --set 'right={rho=1, v=1e6, P=1}'",   // vacuum: no exact solution
    };
    int finished = 0;
    for (const auto& edge : edges) {
        const Result r = run_sph("run --n 64 --t-end 0.001 --quiet --csv edge.csv " + edge);
        INFO(edge << "\nstdout: " << r.out << "stderr: " << r.err);
        CHECK((r.status == 0 || r.status == 3 || (r.status == 2 && lines(r.err) == 1)));   // 2: an exact solution not found
        if (r.status != 0) continue;
        ++finished;
        CHECK(r.out.find("nan") == std::string::npos);
        CHECK(r.out.find("inf") == std::string::npos);
        const std::string csv = slurp(work_dir() / "edge.csv");
        std::istringstream rows(csv.substr(csv.find('\n') + 1));
        for (std::string row; std::getline(rows, row);) {
            std::istringstream fields(row);
            for (std::string f; std::getline(fields, f, ',');) CHECK(std::isfinite(std::strtod(f.c_str(), nullptr)));
        }
    }
    CHECK(finished >= 2);   // some edges are runs that finish, not only refusals and breakdowns
    // Extreme but finite values in a CSV: compare's distance overflowed to NaN.
    file_with("huge.csv", "x,rho\n0,1.7e308\n1,-1.7e308\n");
    file_with("plain.csv", "x,rho\n0,1\n1,1\n");
    check_refused("compare huge.csv plain.csv", "huge.csv: line 2 holds 1.7e+308 (column rho), beyond the 1e+100", false);
    file_with("far.csv", "x,rho\n-1.7e308,1\n1.7e308,1\n");
    check_refused("compare far.csv plain.csv", "far.csv: line 2 holds -1.7e+308 (column x)", false);
}

TEST_CASE("issue 27 (3): only regular files are read, and no more of them than the limits") {
    file_with("good.csv", "x,rho\n0,1\n1,1\n");
    // A device (read without end, its memory grew and grew), a FIFO (it
    // blocked for ever: a regression would hang here, so timeout ends it),
    // /proc's files of size 0.
    check_refused("compare /dev/zero good.csv", "compare /dev/zero: zero: is a device, not a regular file, so not a CSV file", false);
    fs::remove(work_dir() / "pipe.csv");
    REQUIRE(::mkfifo((work_dir() / "pipe.csv").c_str(), 0600) == 0);
    const Result fifo = run_sph("compare pipe.csv good.csv", "timeout 60");
    CHECK(fifo.status == 2);
    CHECK(fifo.err.find("pipe.csv: is a FIFO, not a regular file, so not a CSV file") != std::string::npos);
    const Result fifo_ref = run_sph("run sod --n 64 --quiet --png r.png --reference pipe.csv", "timeout 60");
    CHECK(fifo_ref.status == 2);
    CHECK(fifo_ref.err.find("--reference pipe.csv: pipe.csv: is a FIFO") != std::string::npos);
    CHECK_FALSE(fs::exists(work_dir() / "r.png"));
    check_refused("compare /proc/self/maps good.csv", "maps: line 2 is not 1 finite number", false);
    check_refused("compare /proc/self/pagemap good.csv", "pagemap: line 1 is over 1024 bytes, too long for a CSV file", false);
    check_refused("run /proc/self/pagemap", "/proc/self/pagemap: over 1 MiB, too large for a scene file");
    // The bounds count what is read, whatever the file says its size is.
    const sph::InputLimits small{.max_bytes = 100, .max_lines = 10, .max_line_length = 20};
    CHECK_THROWS_WITH_AS(sph::read_text("/proc/self/maps", "maps", {"test file"}, {.max_bytes = 16, .max_lines = 100, .max_line_length = 100}),
                         "maps: over 16 bytes, too large for a test file", sph::InputError);
    file_with("lines.txt", std::string(11, '\n'));
    CHECK_THROWS_WITH_AS(sph::read_text(work_dir() / "lines.txt", "lines.txt", {"test file"}, small),
                         "lines.txt: over 10 lines, too many for a test file", sph::InputError);
    file_with("long.txt", "short\n" + std::string(21, 'x') + "\n");
    CHECK_THROWS_WITH_AS(sph::read_text(work_dir() / "long.txt", "long.txt", {"test file"}, small),
                         "long.txt: line 2 is over 20 bytes, too long for a test file", sph::InputError);
    file_with("exact.txt", std::string(9, '\n') + std::string(20, 'x') + "\r\n");   // at every limit, and "\r\n" is a break
    CHECK(sph::read_text(work_dir() / "exact.txt", "exact.txt", {"test file"}, {.max_bytes = 31, .max_lines = 10, .max_line_length = 20}).size() == 31);
    // A CSV of the most lines allowed is read (a run's CSV of the most
    // particles); one more line is refused; so are 17 columns.
    {
        std::ofstream out(work_dir() / "most.csv");
        out << "x,rho\n";
        for (int k = 0; k < sph::max_particles; ++k) out << k << ",1\n";
    }
    const Result most = run_sph("compare most.csv good.csv");
    CHECK(most.status == 0);
    CHECK(most.out.find("(1000000 rows)") != std::string::npos);
    std::ofstream(work_dir() / "most.csv", std::ios::app) << "1000000,1\n";
    check_refused("compare most.csv good.csv", "most.csv: over 1000001 lines, too many for a CSV file", false);
    fs::remove(work_dir() / "most.csv");
    file_with("wide.csv", "a,b,c,d,e,f,g,h,i,j,k,l,m,n,o,p,q\n");
    check_refused("compare wide.csv good.csv", "wide.csv: line 1 has 17 columns, more than the 16 a CSV may have", false);
}

TEST_CASE("issue 27 (3): the files a run writes and its length are known at load, and bounded unless --yes") {
    // 100 000 output times (200 002 files under --out): refused by the scene.
    std::string times;
    for (int k = 1; k <= 100000; ++k) {
        if (k > 1) times += ',';
        times += std::to_string(k) + "e-6";
    }
    const std::string many = scene_with("many_outputs", "outputs = [0.025, 0.063, 0.127, 0.2]", "outputs = [" + times + "]");
    check_refused("run '" + many + "'", "many_outputs.toml:12: outputs: 100000 times, more than the 1000 a scene may have");
    // 126 times under --out: past the 250 files a run writes without --yes.
    times.clear();
    for (int k = 1; k <= 126; ++k) {
        if (k > 1) times += ',';
        times += std::to_string(k) + "e-4";
    }
    const std::string files = scene_with("many_files", "outputs = [0.025, 0.063, 0.127, 0.2]", "outputs = [" + times + "]");
    // (126 times and t_end, a CSV and a figure each, the space-time image,
    // the animation, and check_refused's --csv: 257.)
    check_refused("run '" + files + "' --out many", "the run would write 257 files, more than the 250 without --yes");
    // --yes lets it start: here it stops at its step limit (exit 3) before
    // the first output time, so it writes only the last good state.
    const Result yes = run_sph("run '" + files + "' --out many --yes --quiet --n 64 --set physics.max_steps=2");
    CHECK(yes.status == 3);
    CHECK(yes.err.find("step limit") != std::string::npos);
    // Hours of run (the time is measured on the run's first steps, so only
    // the message's start is fixed here), refused once those steps are
    // timed, with nothing written; and bytes (13 CSVs of 1e6 rows and --csv's, at 176 bytes a
    // row, and 16 figures: 2.31 GiB), refused at load.
    check_refused("run --n 100000 --t-end 1e4",
                  "the run would take about 1e+07 steps of 100000 particles (1e+12 particle-steps), about ");
    const Result hours = run_sph("run --n 100000 --t-end 1e4 --quiet");
    CHECK(hours.status == 2);
    CHECK(hours.err.find(" a particle-step on one thread (timed on its first ") != std::string::npos);
    CHECK(hours.err.find(", more than the 30 minutes without --yes (scenes/README.md, Limits), and it would stop at its "
                         "step limit, physics.max_steps\n") != std::string::npos);
    check_refused("run --n 1000000 --set 'outputs=[0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09, 0.1, 0.11, 0.12]'",
                  "the run would write about 2.31 GiB, more than the 2 GiB without --yes");
    // Off a terminal the estimate is printed once, when the run's first
    // steps are timed (here, at its end: it has fewer); --quiet says
    // nothing.
    const Result told = run_sph("run --n 64 --t-end 0.01 --csv told.csv");
    CHECK(told.status == 0);
    CHECK(lines(told.err) == 1);
    CHECK(told.err.find("sph: worksheet: about ") == 0);
    CHECK(told.err.find(" steps of 64 particles") != std::string::npos);
    CHECK(told.err.find("; 1 file to write, about 11 KiB") != std::string::npos);
    CHECK(run_sph("run --n 64 --t-end 0.01 --quiet").err.empty());
}

TEST_CASE("issue 27 (4): no output replaces what the run reads") {
    const std::string sod = slurp(fs::path(SPH_SOURCE_DIR) / "scenes" / "sod.toml");
    file_with("mine.toml", sod);
    file_with("good.csv", "x,rho\n0,1\n1,1\n");
    check_refused("run mine.toml --csv mine.toml", "--csv mine.toml: is the scene file mine.toml, which the run reads");
    check_refused("run mine.toml --png ./mine.toml", "--png ./mine.toml: is the scene file mine.toml, which the run reads");
    fs::remove(work_dir() / "linked.csv");
    fs::create_hard_link(work_dir() / "mine.toml", work_dir() / "linked.csv");
    check_refused("run mine.toml --csv linked.csv", "--csv linked.csv: is the scene file mine.toml");
    check_refused("run sod --png good.csv --reference good.csv", "--png good.csv: is --reference good.csv, which the run reads");
    check_refused("run sod --png r.png --reference good.csv --csv good.csv", "--csv good.csv: is --reference good.csv");
    // An --out file of the same name as the reference, and a preset's own file.
    fs::create_directories(work_dir() / "runs");
    file_with("runs/sod_t0.2.csv", "x,rho\n0,1\n1,1\n");
    check_refused("run sod --png r.png --reference runs/sod_t0.2.csv --out runs", "sod_t0.2.csv is --reference runs/sod_t0.2.csv");
    file_with("runs/sod_t0.05_last_good.csv", "x,rho\n0,1\n1,1\n");
    check_refused("run sod --png r.png --reference runs/sod_t0.05_last_good.csv --out runs",
                  "has the name a breakdown's last good state would get there");
    const fs::path preset = fs::path(SPH_SOURCE_DIR) / "scenes" / "sod.toml";
    check_refused("run sod --csv '" + preset.string() + "'", "is the scene file scenes/sod.toml, which the run reads");
    CHECK(slurp(preset) == sod);
    CHECK(slurp(work_dir() / "mine.toml") == sod);
}

TEST_CASE("issue 27 (5): what would fail after the work is refused before it, and a lost standard output is exit 1") {
    // 254 characters: legal, but its temporary's 21 more pass NAME_MAX (255).
    check_refused("run --csv " + std::string(254, 'c'), "the name is 254 bytes, and with its temporary's suffix (21 more)");
    check_refused("run --png " + std::string(250, 'p') + ".png", "give a name of at most 234 bytes");
    check_refused("run --out " + std::string(256, 'o') + "/runs", "a folder's name is 256 bytes");
    const std::string longest = std::string(230, 'c') + ".csv";   // 234: the longest that works
    const Result r = run_sph("run --n 64 --t-end 0.01 --quiet --csv " + longest);
    CHECK(r.status == 0);
    CHECK(fs::exists(work_dir() / longest));
    // A preset name of any length: one line, no path of this machine.
    check_refused("run " + std::string(300, 'a'), "unknown preset 'aaaaaaaa");
    const Result named = run_sph("run " + std::string(300, 'a') + " --quiet");
    CHECK(named.err.find(SPH_SOURCE_DIR) == std::string::npos);
    CHECK(named.err.size() < 400);
    // Standard output on a full disk: exit 1, and why.
    file_with("a.csv", "x,rho\n0,1\n1,2\n");
    for (const std::string& command : {std::string("compare a.csv a.csv"), std::string("run --n 64 --t-end 0.01 --quiet"),
                                       std::string("list"), std::string("--help")}) {
        CAPTURE(command);
        const Result full = run_sph(command, "", "/dev/full");
        CHECK(full.status == 1);
        CHECK(full.err.find("sph: error: cannot write to standard output: No space left on device") != std::string::npos);
    }
    // A pipe whose reader has gone: exit 1 and why, not a death by SIGPIPE.
    int ends[2];
    REQUIRE(::pipe(ends) == 0);
    ::close(ends[0]);
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
        ::dup2(ends[1], 1);
        const int err = ::open((work_dir() / "pipe_err.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(err, 2);
        ::execl(SPH_COMMAND, SPH_COMMAND, "list", static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::close(ends[1]);
    int raw = 0;
    ::waitpid(child, &raw, 0);
    CHECK(WIFEXITED(raw));
    CHECK(WEXITSTATUS(raw) == 1);
    CHECK(slurp(work_dir() / "pipe_err.txt") == "sph: error: cannot write to standard output: Broken pipe\n");
}

TEST_CASE("issue 27 (6): empty paths, alpha_min with the switch off, a full disk under a PNG, CRLF, names that steer a terminal") {
    for (const char* flag : {"--csv", "--png", "--out"})
        check_refused(std::string("run ") + flag + " ''", std::string(flag) + ": expected a path, got an empty one");
    check_refused("run --png r.png --reference ''", "--reference: expected a path, got an empty one");
    check_refused("run --set physics.alpha_min=-5", "physics.alpha_min: must be in [0, 10], got -5");
    check_refused("run --set physics.viscosity_switch=true --set physics.alpha_min=2",
                  "physics.alpha_min: must be at most alpha (1) when the switch is on, got 2");
    // A file size limit stands in for a full disk (the write fails with
    // EFBIG instead of ENOSPC): the PNG's message says why, from the system,
    // and nothing is left.
    const Result png = run_sph("run --n 64 --t-end 0.01 --quiet --png big.png", "trap '' XFSZ; ulimit -f 20;");
    CHECK(png.status == 1);
    CHECK(png.err == "sph: error: big.png: cannot write: File too large\n");
    CHECK_FALSE(fs::exists(work_dir() / "big.png"));
    for (const auto& e : fs::directory_iterator(work_dir()))
        CHECK(e.path().filename().string().rfind(sph::temporary_prefix("big.png"), 0) != 0);
    // CRLF line breaks are line breaks.
    file_with("ramp_lf.csv", "x,rho\n0,0\n0.5,0.5\n1,1\n");
    file_with("ramp_crlf.csv", "x,rho\r\n0,0\r\n0.5,0.5\r\n1,1\r\n");
    file_with("zero.csv", "x,rho\n0,0\n1,0\n");
    const Result lf = run_sph("compare ramp_lf.csv zero.csv"), crlf = run_sph("compare ramp_crlf.csv zero.csv");
    CHECK(crlf.status == 0);
    CHECK(crlf.out.find("L1(rho) = 0.5 between") != std::string::npos);
    CHECK(lf.out.substr(0, 40) == crlf.out.substr(0, 40));
    // C1 controls, bidirectional overrides and bytes that are not UTF-8 are
    // shown escaped (check_refused holds every message to that).
    // (The shell's printf makes the bytes: octal, as /bin/sh's printf takes.)
    check_refused("run \"$(printf 'a\\342\\200\\256b.toml')\"", "a\\u202eb.toml: no such scene file");
    check_refused("run \"$(printf 'x\\302\\23331m.toml')\"", "x\\u009b31m.toml: no such scene file");
    check_refused("run \"$(printf 'x\\23331m\\377.toml')\"", "x\\x9b31m\\xff.toml: no such scene file");
    check_refused("run --set \"$(printf 'name=\"a\\342\\201\\246b\"')\"", "got \"a\\u2066b\"");
}

TEST_CASE("scenes/README's table of limits is the loader's, and every range's message is made from it") {
    const std::string readme = slurp(fs::path(SPH_SOURCE_DIR) / "scenes" / "README.md");
    const std::string begin = "<!-- limits: made by sph::limits_markdown() (src/scene/limits.hpp); tests/test_hostile.cpp holds them equal -->\n",
                      end = "<!-- end of limits -->";
    const auto b = readme.find(begin), e = readme.find(end);
    REQUIRE(b != std::string::npos);
    REQUIRE(e != std::string::npos);
    const std::string section = readme.substr(b + begin.size(), e - b - begin.size());
    CHECK_MESSAGE(section == sph::limits_markdown(), "scenes/README.md's table should read:\n" << sph::limits_markdown());
    // Its example scene states no range of its own, so none can differ.
    const auto block = readme.find("```toml"), block_end = readme.find("```", block + 7);
    std::istringstream example(readme.substr(block, block_end - block));
    for (std::string line; std::getline(example, line);) {
        const std::string comment = line.find('#') == std::string::npos ? "" : line.substr(line.find('#'));
        CAPTURE(line);
        CHECK(sph::test::Pattern(R"([[(] *-?[0-9.]+(e[-+]?[0-9]+)? *, *-?[0-9.]+)").found_in(comment) == false);
        CHECK(sph::test::Pattern(R"([<>]=? *-?[0-9])").found_in(comment) == false);
    }
    // Each range as the loader enforces it: a value beyond each end is
    // refused with the table's range in the message, for the scene each
    // needs (the state keys on the left state; h_over_dx's two, by smoothing).
    for (const auto& r : sph::key_ranges) {
        std::string key = r.key;
        if (key.rfind("STATE.", 0) == 0) key = "left." + key.substr(6);
        std::vector<std::string> set;
        std::string preset = "worksheet";
        if (key == "left.P") set.push_back("left={rho=1, P=1}");
        if (key == "x1") set.push_back("middle={rho=1, P=1}");
        if (key == "physics.h_over_dx" && r.note.find("fixed") == std::string::npos) preset = "sod";
        for (const double beyond : {r.hi + std::max(1.0, std::abs(r.hi)), r.lo_open ? r.lo : r.lo - std::max(1.0, std::abs(r.lo))}) {
            std::vector<std::string> with = set;
            const std::string value = r.integer ? std::to_string(std::int64_t(beyond)) : sph::shortest(beyond);
            with.push_back(key == "domain" ? "domain=[" + (beyond < r.lo ? value + ", 0.5]" : "-0.5, " + value + "]")
                                           : key + "=" + value);
            CAPTURE(key);
            CAPTURE(value);
            try {
                if (key == "n") sph::load_scene(preset, {.n = int(beyond)});
                else if (key == "t_end") sph::load_scene(preset, {.t_end = beyond});
                else sph::load_scene(preset, {.set = with});
                FAIL("accepted");
            } catch (const sph::SceneError& error) {
                CHECK(std::string(error.what()).find(sph::range_text(r)) != std::string::npos);
            }
        }
    }
}

}  // TEST_SUITE

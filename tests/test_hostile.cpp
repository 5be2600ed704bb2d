// The sph command against hostile input and faults: every bad input refused
// when the scene is loaded (exit 2, one line naming the file and line, the
// key or the flag, nothing created or changed), no output outside the folder
// it is written into, nothing replaced that is not a regular file, and no
// temporary file left behind by an interrupted run.
#include <doctest/doctest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "checks.hpp"
#include "commands.hpp"
#include "io/atomic_file.hpp"

namespace fs = std::filesystem;
using namespace sph::test;

namespace {

// A bad input: exit 2, one line on stderr containing `expect` and no raw
// control byte, and the work folder exactly as it was (nothing written,
// created or removed).
void check_refused(const std::string& args, const std::string& expect) {
    const auto before = tree(work_dir());
    // Outputs asked for, where the arguments do not already ask for them.
    std::string all = args + " --quiet";
    if (args.find("--out") == std::string::npos) all += " --out refused_out";
    if (args.find("--csv") == std::string::npos) all += " --csv refused.csv";
    const Result r = run_sph(all);
    INFO("sph " << args << "\nstderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find(expect) != std::string::npos);
    for (const char c : r.err.substr(0, r.err.size() - 1)) CHECK_FALSE((static_cast<unsigned char>(c) < 0x20 || c == 0x7f));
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
    // Small times with their digits: lesson 03's run at N = 1e5 crosses at t ~ 3e-5.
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

}  // TEST_SUITE

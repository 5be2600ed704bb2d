// The sph command against mutated input: scene files made from the presets
// with bytes flipped, lines dropped or doubled, values swapped for extremes
// and hostile names, keys dotted thousands deep, states with no pressure,
// lists of thousands of output times; run with mutated command lines (long
// names, FIFOs, devices and /proc files as inputs, sph compare and
// --reference on CSVs with extreme values). Every case must end with exit
// status 0, 2 or 3 within its time bound, never a crash or a hang; with 2
// nothing may be written and every file already there must be byte for
// byte as it was; with 0 no number that is not one may be printed or
// written; and no temporary file may be left behind.
//
// Each case runs sph_cli::sph_main in a worker, a child process (fork)
// that runs a hundred cases one after another (SPH_FUZZ_CASES_PER_WORKER):
// the command's libraries are loaded once, a crash or hang ends only the
// worker (and is that case's failure), and the parent checks what each case
// left. Seeded, so a failure reproduces:
//   SPH_FUZZ_SEED=S SPH_FUZZ_CASES=N build/bin/test_fuzz
// (the defaults: seed 15, 10 000 cases, two at a time (SPH_FUZZ_JOBS), each
// run at most 100 steps long (SPH_FUZZ_MAX_STEPS); the build's cache
// variables SPH_FUZZ_CASES and SPH_FUZZ_MAX_STEPS set the defaults); a
// failing case's scene, command line and stderr are kept in
// build/test-figures/fuzz/failed-K/. With SPH_FUZZ_CASES_PER_WORKER=1 each
// case has a process of its own, as a lone run of the command would.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "io/atomic_file.hpp"
#include "scene/physics_keys.hpp"
#include "sph_main.hpp"
#include "text_pattern.hpp"

namespace fs = std::filesystem;
using sph::test::slurp;
using sph::test::tree;

namespace {

using Random = std::mt19937_64;

template <class T>
const T& pick(Random& rng, const std::vector<T>& items) {
    return items[std::uniform_int_distribution<std::size_t>(0, items.size() - 1)(rng)];
}

bool chance(Random& rng, double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; }

// Values that break things: extremes, wrong types, hostile strings.
const std::vector<std::string> extremes = {
    "0", "-0", "1", "-1", "16", "15", "17", "1000000", "1000001", "-5", "2147483648", "9223372036854775807",
    "-9223372036854775808", "1e308", "-1e308", "1e-320", "1e-12", "1e12", "1e13", "1e6", "1e7", "1.000000000000001",
    "1.01", "1.0000001", "10", "10.5", "0.5", "0.99", "3", "nan", "-nan", "inf", "-inf", "\"x\"", "\"\"", "[]", "{}",
    "[0.1]", "[0.2, 0.1, 0.1]", "[-1, 1]", "[1, -1]", "[0, 1e-9]", "true", "false", "{rho = 1.0, P = 1.0}",
    "{rho = -1, P = 1}", "{rho = 1}", "\"../x\"", "\"/tmp/x\"", "\"/\"", "\".\"", "\"a/b\"", "\"a\\u0000b\"",
    "\"a\\u001b[31mb\"", "\"a\\nb\"", "\"auto\"", "\"fixed\"", "\"reflecting\"", "\"periodic\"", "\"grad_h\"",
    "\"wendland_c2\"", "\"lagged\"", "\"equal_mass\"", "\"symmetric\"", "\"sound\"", "1979-05-27", "0x10",
    "\"\\u00e9\"", std::string(300, '9'), std::string(1, '"').append(400, 'n').append(1, '"'),
    // States with no pressure (no sound speed), and at the least allowed.
    "{rho = 1, P = 0}", "{rho = 0.25, eps = 0}", "{rho = 1e-12, eps = 1e-12}", "{rho = 1, P = 1e-12, v = 1e6}",
    "5e-324"};

// The extremes, and every choice's name from the loader's table (a
// "gsph" or an "hllc" where a number or another name should be).
const std::vector<std::string> key_values = [] {
    std::vector<std::string> v = extremes;
    for (const auto& k : sph::physics_keys())
        for (const auto& [name, value] : k.choices)
            if (k.type == sph::PhysicsKey::Type::choice) v.push_back("\"" + name + "\"");
    std::sort(v.begin() + long(extremes.size()), v.end());
    v.erase(std::unique(v.begin() + long(extremes.size()), v.end()), v.end());
    return v;
}();

// A key of `parts` dotted parts: deep past any limit, or just at one.
std::string dotted_key(Random& rng) {
    const int parts = pick(rng, std::vector<int>{2, 7, 8, 9, 100, 30000, 50000});
    std::string key = "a";
    for (int k = 1; k < parts; ++k) key += ".a";
    return key;
}

// An outputs line of `count` times, all before any preset's end (k 1e-7).
std::string output_list(Random& rng) {
    const int count = pick(rng, std::vector<int>{2, 124, 125, 999, 1000, 1001, 100000});
    std::string line = "outputs = [";
    for (int k = 1; k <= count; ++k) {
        if (k > 1) line += ',';
        line += std::to_string(k) + "e-7";
    }
    return line + "]";
}

// The keys a --set may name, known or not: every [physics] key from the
// loader's own table (scene/physics_keys.hpp), so a key added there is
// fuzzed too.
const std::vector<std::string> keys = [] {
    std::vector<std::string> k = {"name", "description", "gamma", "t_end", "domain", "x0", "x1", "n", "layout",
                                  "left", "middle", "right", "outputs", "boundary", "physics", "left.rho", "left.v",
                                  "left.P", "left.eps", "right.rho", "right.P", "right.eps", "right.v", "middle.rho",
                                  "middle.P", "physics.nothing", "nothing", "left.nothing", "gamma.x", ""};
    for (const auto& name : sph::physics_key_names()) k.push_back("physics." + name);
    return k;
}();

// Output paths, relative to the case's folder: plain, hostile, and the
// files the case starts with (a regular file, a FIFO, a folder, a link).
const std::vector<std::string> outputs = {"out.csv",       "out.png",      "existing.csv", "fifo",     "folder",
                                          "link.csv",      "/dev/null",    "sub/x.csv",    "a b.csv",  "x\x01.csv",
                                          "\x1b[31m.csv", "./out.csv",    "folder/",      "",         ".",
                                          "scene.toml",    "data.csv",     std::string(230, 'c') + ".csv",
                                          std::string(250, 'c') + ".csv", std::string(300, 'c'),
                                          "x\xe2\x80\xae.csv", "x\xc2\x9b.csv"};

// Files that sph compare and --reference are given to read: CSVs (data.csv
// is made for each case by make_csv), and what is no CSV or no regular file.
const std::vector<std::string> csv_inputs = {"data.csv", "data.csv", "data.csv", "existing.csv", "fifo", "folder",
                                             "/dev/zero", "/proc/self/maps", "/proc/self/pagemap", "missing.csv",
                                             "scene.toml", "link.csv", std::string(300, 'r') + ".csv"};

// A CSV for sph compare and --reference: a run's columns with ordinary
// values, or values at and past the limits (1e100), extreme doubles, CRLF,
// too many columns, a line too long; then sometimes bytes flipped.
std::string make_csv(Random& rng) {
    const std::vector<std::string> values = {"0",       "1",       "-1",      "0.5",    "1e-300", "1e100", "-1e100",
                                             "1.1e100", "1.7e308", "-1.7e308", "1e400", "nan",    "inf",   "-inf",
                                             "0x10",    "",        " 1",      "1,",     "abc"};
    const int rows = pick(rng, std::vector<int>{0, 1, 2, 3, 50});
    const std::string eol = chance(rng, 0.2) ? "\r\n" : "\n";
    std::string text = chance(rng, 0.05) ? "a,b,c,d,e,f,g,h,i,j,k,l,m,n,o,p,q" : "x,rho,v,P,eps";
    text += eol;
    for (int r = 0; r < rows; ++r) {
        const bool odd = chance(rng, 0.2);
        text += (odd ? pick(rng, values) : std::to_string(r)) + ",";   // x, increasing unless odd
        for (int c = 0; c < 4; ++c) text += (c ? "," : "") + (odd && chance(rng, 0.5) ? pick(rng, values) : std::string("1"));
        text += eol;
    }
    if (chance(rng, 0.03)) text += std::string(2000, '1') + eol;
    if (chance(rng, 0.1) && !text.empty())
        text[std::uniform_int_distribution<std::size_t>(0, text.size() - 1)(rng)] ^= char(1 << std::uniform_int_distribution<int>(0, 7)(rng));
    return text;
}

std::string mutate_scene(Random& rng, std::string text) {
    const int mutations = std::uniform_int_distribution<int>(1, 3)(rng);
    for (int k = 0; k < mutations; ++k) {
        std::vector<std::size_t> starts = {0};   // of lines
        for (std::size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n') starts.push_back(i + 1);
        const std::size_t line = pick(rng, starts);
        const std::size_t end = std::min(text.find('\n', line), text.size());
        switch (std::uniform_int_distribution<int>(0, 10)(rng)) {
            case 0:   // a byte flipped
                if (!text.empty()) text[std::uniform_int_distribution<std::size_t>(0, text.size() - 1)(rng)] ^=
                    char(1 << std::uniform_int_distribution<int>(0, 7)(rng));
                break;
            case 1:   // a line dropped: a key missing
                text.erase(line, end - line);
                break;
            case 2:   // a line doubled: a key given twice
                text.insert(line, text.substr(line, end - line) + "\n");
                break;
            case 3:   // a value swapped for an extreme
                if (const auto eq = text.find('=', line); eq != std::string::npos && eq < end)
                    text.replace(eq + 1, end - eq - 1, " " + pick(rng, key_values));
                break;
            case 4:   // a hostile name
                text = "name = " + pick(rng, extremes) + "\n" + text.substr(text.find('\n') + 1);
                break;
            case 5:   // cut short
                text.resize(std::uniform_int_distribution<std::size_t>(0, text.size())(rng));
                break;
            case 6: {   // bytes inserted, control bytes and NUL among them
                std::string junk;
                for (int b = std::uniform_int_distribution<int>(1, 8)(rng); b > 0; --b)
                    junk += char(std::uniform_int_distribution<int>(0, 255)(rng));
                text.insert(std::uniform_int_distribution<std::size_t>(0, text.size())(rng), junk);
                break;
            }
            case 8: {   // a key dotted many parts deep: a table header, a key, or inside an inline table
                const std::string key = dotted_key(rng);
                text.insert(line, pick(rng, std::vector<std::string>{"[" + key + "]\n", key + " = 1\n",
                                                                     "left = { rho = 1, " + key + " = 1 }\n"}));
                break;
            }
            case 9: {   // a state's pressure or energy at zero, or at the edge of its range
                const auto at = text.find(chance(rng, 0.5) ? "P = " : "eps = ");
                if (at != std::string::npos) {
                    const auto value = text.find('=', at) + 1;
                    const auto end_value = text.find_first_of(",}\n", value);
                    text.replace(value, end_value - value,
                                 " " + pick(rng, std::vector<std::string>{"0", "0.0", "-0", "1e-12", "1e-13", "5e-324", "1e12"}));
                }
                break;
            }
            case 10:   // thousands of output times
                text.insert(line, output_list(rng) + "\n");
                break;
            default:   // a new line, a key and an extreme value
                text.insert(line, pick(rng, keys) + " = " + pick(rng, key_values) + "\n");
                break;
        }
    }
    return text;
}

std::vector<std::string> mutate_command(Random& rng, int max_steps) {
    std::vector<std::string> args = {"sph"};
    if (chance(rng, 0.02)) {   // the other commands, and no command
        args.push_back(pick(rng, std::vector<std::string>{"list", "--help", "bench --replot", "", "nonsense"}));
        return args;
    }
    if (chance(rng, 0.06)) {   // two runs' CSVs compared
        args.insert(args.end(), {"compare", pick(rng, csv_inputs), pick(rng, csv_inputs)});
        return args;
    }
    args.push_back("run");
    args.push_back(chance(rng, 0.9) ? "scene.toml"
                                    : pick(rng, std::vector<std::string>{"worksheet", "sod", "worksheep", "folder", "fifo",
                                                                         "missing.toml", "/dev/null", "../scene.toml",
                                                                         "/dev/zero", "/proc/self/maps", "/proc/self/pagemap",
                                                                         "data.csv", std::string(300, 'a'),
                                                                         std::string(300, 'a') + ".toml"}));
    if (chance(rng, 0.3)) args.insert(args.end(), {"--set", pick(rng, keys) + "=" + pick(rng, key_values)});
    if (chance(rng, 0.1)) args.insert(args.end(), {"--set", pick(rng, keys) + "=" + pick(rng, key_values)});
    if (chance(rng, 0.05)) args.insert(args.end(), {"--set", pick(rng, extremes)});
    if (chance(rng, 0.1)) args.insert(args.end(), {"--n", pick(rng, extremes)});
    if (chance(rng, 0.1)) args.insert(args.end(), {"--t-end", pick(rng, extremes)});
    if (chance(rng, 0.05)) args.insert(args.end(), {"--threads", pick(rng, std::vector<std::string>{"1", "2", "0", "-1", "300", "x"})});
    if (chance(rng, 0.2)) args.insert(args.end(), {"--csv", pick(rng, outputs)});
    // A figure costs each child a renderer, far more than a case's run: fewer of them.
    if (chance(rng, 0.005)) args.insert(args.end(), {"--png", pick(rng, outputs)});
    if (chance(rng, 0.005))
        args.insert(args.end(), {"--out", pick(rng, std::vector<std::string>{"runs", "existing.csv", "folder", "fifo",
                                                                             "runs/deeper", "", std::string(256, 'o') + "/x"})});
    if (chance(rng, 0.01)) args.insert(args.end(), {"--png", "ref.png", "--reference", pick(rng, csv_inputs)});
    // --yes lifts the limits on files and time: never with --out or --png
    // here, where it could let a case draw hundreds of figures.
    if (chance(rng, 0.02) && std::find(args.begin(), args.end(), "--out") == args.end() &&
        std::find(args.begin(), args.end(), "--png") == args.end())
        args.push_back("--yes");
    if (chance(rng, 0.02)) args.push_back(pick(rng, std::vector<std::string>{"--bogus", "-x", "--", "extra"}));
    // A bound on the length of any run: the step limit (a run that reaches
    // it ends with status 3), and often an end time cut short, so that runs
    // also reach their end.
    if (chance(rng, 0.3)) args.insert(args.end(), {"--t-end", pick(rng, std::vector<std::string>{"1e-3", "1e-4", "0.01"})});
    args.insert(args.end(), {"--set", "physics.max_steps=" + std::to_string(max_steps), "--quiet"});
    return args;
}

// What the case's folder holds before the command runs.
void prepare(const fs::path& dir, const std::string& scene) {
    fs::create_directories(dir / "folder");
    std::ofstream(dir / "scene.toml", std::ios::binary) << scene;
    std::ofstream(dir / "existing.csv") << "x,rho\n0,1\n";
    std::ofstream(dir / "pointed_to.csv") << "the link's target\n";
    fs::create_symlink("pointed_to.csv", dir / "link.csv");
    ::mkfifo((dir / "fifo").c_str(), 0600);
}

struct Outcome {
    int status = 0;        // exit status, or -signal
    bool timed_out = false;
};

Outcome outcome_of(int raw) {
    Outcome o;
    if (WIFEXITED(raw)) o.status = WEXITSTATUS(raw);
    else o.status = -WTERMSIG(raw), o.timed_out = WTERMSIG(raw) == SIGALRM;
    return o;
}

// Cases run in workers: child processes that each run cases one after
// another, every case in the worker's own folder, until the parent closes
// the worker's pipe (after SPH_FUZZ_CASES_PER_WORKER cases) and starts
// another. A crash or a hang (SIGALRM after `seconds`) ends the worker, and
// is that case's outcome; the next case gets a new worker. The parent pays
// for a fork and the page faults of a fresh process once per worker, not
// once per case (on this project's 2-core machine the fork, exit and fresh
// pages cost more than a refused case's own work). A case that ran after
// others in one process might in principle behave differently alone:
// SPH_FUZZ_CASES_PER_WORKER=1 runs each case in a process of its own.

bool write_all(int fd, const void* data, std::size_t size) {
    const char* p = static_cast<const char*>(data);
    while (size > 0) {
        const ssize_t n = ::write(fd, p, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n, size -= std::size_t(n);
    }
    return true;
}

bool read_all(int fd, void* data, std::size_t size) {   // false on end of file or error
    char* p = static_cast<char*>(data);
    while (size > 0) {
        const ssize_t n = ::read(fd, p, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n, size -= std::size_t(n);
    }
    return true;
}

// A command line over a pipe: the count, then each argument's length and bytes.
bool send_args(int fd, const std::vector<std::string>& args) {
    std::string message;
    const auto put = [&](std::uint32_t n) { message.append(reinterpret_cast<const char*>(&n), sizeof n); };
    put(std::uint32_t(args.size()));
    for (const auto& a : args) put(std::uint32_t(a.size())), message += a;
    return write_all(fd, message.data(), message.size());
}

bool receive_args(int fd, std::vector<std::string>& args) {
    std::uint32_t count = 0;
    if (!read_all(fd, &count, sizeof count)) return false;
    args.assign(count, {});
    for (auto& a : args) {
        std::uint32_t size = 0;
        if (!read_all(fd, &size, sizeof size)) return false;
        a.resize(size);
        if (size > 0 && !read_all(fd, a.data(), size)) return false;
    }
    return true;
}

// The worker's loop: for each command line received, the command runs with
// its working folder dir and its stdout and stderr in dir's out.txt and
// err.txt siblings (emptied first), then the exit status is sent back.
[[noreturn]] void work(int from_parent, int to_parent, const fs::path& dir, int seconds) {
    ::signal(SIGPIPE, SIG_DFL);   // (the parent ignores it)
    const int in = ::open("/dev/null", O_RDONLY);
    ::dup2(in, 0);
    const std::string out_file = dir.string() + ".out.txt", err_file = dir.string() + ".err.txt";
    const std::ios defaults(nullptr);
    for (std::vector<std::string> args; receive_args(from_parent, args);) {
        ::alarm(unsigned(seconds));
        if (::chdir(dir.c_str()) != 0) ::_exit(100);   // (each time: the parent may have made the folder again)
        const int out = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (out < 0 || err < 0) ::_exit(101);
        ::dup2(out, 1);
        ::dup2(err, 2);
        ::close(out);
        ::close(err);
        // What an earlier case may have left on the streams: a format, an error state.
        for (std::ostream* s : {&std::cout, &std::cerr}) s->copyfmt(defaults), s->clear();
        std::clearerr(stdout);
        std::clearerr(stderr);
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        int status = 104;   // an exception out of the command: its case's failure, not the test's to catch in a child
        try {
            status = sph_cli::sph_main(int(args.size()), argv.data());
        } catch (...) {
        }
        std::cout.flush();
        std::cerr.flush();
        std::fflush(stdout);
        std::fflush(stderr);
        ::alarm(0);
        if (!write_all(to_parent, &status, sizeof status)) ::_exit(102);
    }
    ::_exit(0);
}

struct Worker {
    fs::path dir;
    pid_t pid = -1;
    int to = -1, from = -1;   // the pipes' parent ends
    int done = 0;             // cases it has run
};

// Starts a worker in w.dir; `all` are every worker, whose pipe ends the new
// process must not hold (else a worker would not see its pipe close).
void start(Worker& w, std::vector<Worker>& all, int seconds) {
    int down[2], up[2];
    REQUIRE(::pipe(down) == 0);
    REQUIRE(::pipe(up) == 0);
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
        for (const Worker& other : all)
            if (other.pid > 0) ::close(other.to), ::close(other.from);
        ::close(down[1]);
        ::close(up[0]);
        work(down[0], up[1], w.dir, seconds);
    }
    ::close(down[0]);
    ::close(up[1]);
    w.pid = child, w.to = down[1], w.from = up[0], w.done = 0;
}

// Ends an idle worker: its pipe closed, it exits.
void stop(Worker& w) {
    ::close(w.to);
    ::close(w.from);
    int raw = 0;
    ::waitpid(w.pid, &raw, 0);
    w.pid = -1;
}

// Waits for a case to end in one of the busy workers; returns that worker's
// index and the case's outcome (a worker that died is reaped, to be started
// again).
std::pair<std::size_t, Outcome> wait_any(std::vector<Worker>& workers, const std::vector<bool>& busy) {
    std::vector<pollfd> fds;
    std::vector<std::size_t> which;
    for (std::size_t j = 0; j < workers.size(); ++j)
        if (busy[j]) fds.push_back({workers[j].from, POLLIN, 0}), which.push_back(j);
    REQUIRE(!fds.empty());
    for (;;) {
        const int n = ::poll(fds.data(), nfds_t(fds.size()), -1);
        if (n < 0 && errno == EINTR) continue;
        REQUIRE(n > 0);
        for (std::size_t f = 0; f < fds.size(); ++f) {
            if (fds[f].revents == 0) continue;
            Worker& w = workers[which[f]];
            int status = 0;
            if (read_all(w.from, &status, sizeof status)) return {which[f], Outcome{status, false}};
            ::close(w.to);   // it died
            ::close(w.from);
            int raw = 0;
            REQUIRE(::waitpid(w.pid, &raw, 0) == w.pid);
            w.pid = -1;
            return {which[f], outcome_of(raw)};
        }
    }
}

// Any temporary file (NAME.sph-tmp-...) below dir.
bool has_temporaries(const fs::path& dir) {
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::recursive_directory_iterator(); it.increment(ec))
        if (it->path().filename().string().find(sph::temporary_prefix("")) != std::string::npos) return true;
    return false;
}

// Whether a command that finished printed a number that is not one (as
// printf writes them: nan, -nan, inf, -inf, after '=', ',', '(' or '['),
// or wrote one into a CSV it created or changed.
bool not_a_number_out(const std::map<std::string, std::string>& before, const std::map<std::string, std::string>& after,
                      const std::string& printed) {
    static const sph::test::Pattern number_that_is_not(R"([=,([] *-?(nan|inf))", true);
    if (number_that_is_not.found_in(printed)) return true;
    for (const auto& [name, bytes] : after) {
        if (name.size() < 4 || name.compare(name.size() - 4, 4, ".csv") != 0) continue;
        if (const auto was = before.find(name); was != before.end() && was->second == bytes) continue;
        std::istringstream rows(bytes);
        std::string row;
        std::getline(rows, row);   // the header
        while (std::getline(rows, row)) {
            std::istringstream fields(row);
            for (std::string f; std::getline(fields, f, ',');)
                if (!std::isfinite(std::strtod(f.c_str(), nullptr))) return true;
        }
    }
    return false;
}

std::string shown(const std::vector<std::string>& args) {
    std::string s;
    for (const auto& a : args) {
        if (!s.empty()) s += ' ';
        s += '\'';
        s += a;
        s += '\'';
    }
    return s;
}

}  // namespace

TEST_SUITE("fuzz") {

TEST_CASE("fuzz: mutated scene files and command lines end in 0, 2 or 3, never a crash or a hang, nothing written on 2") {
    const unsigned long long seed = std::getenv("SPH_FUZZ_SEED") ? std::stoull(std::getenv("SPH_FUZZ_SEED")) : 15;
    const int cases = std::getenv("SPH_FUZZ_CASES") ? std::stoi(std::getenv("SPH_FUZZ_CASES")) : SPH_FUZZ_DEFAULT_CASES;
    const int max_steps =
        std::getenv("SPH_FUZZ_MAX_STEPS") ? std::stoi(std::getenv("SPH_FUZZ_MAX_STEPS")) : SPH_FUZZ_DEFAULT_MAX_STEPS;
    constexpr int seconds = 120;   // per case: far above the slowest (a figure, in the sanitizer build)
    Random rng(seed);
    std::vector<std::string> presets;
    for (const auto& e : fs::directory_iterator(fs::path(SPH_SOURCE_DIR) / "scenes"))
        if (e.path().extension() == ".toml") presets.push_back(slurp(e.path()));
    std::sort(presets.begin(), presets.end());   // the same order on every machine
    REQUIRE(presets.size() >= 10);

    const fs::path root = fs::path(SPH_TEST_OUTPUT_DIR) / "fuzz";
    fs::remove_all(root);
    fs::create_directories(root);
    std::map<std::string, int> counts;   // by outcome
    int failures = 0, wrote_on_refusal = 0;
    // A case under way: its inputs, its folder, and the folder as it was.
    struct Running {
        int k;
        std::string scene, csv;
        std::vector<std::string> args;
        fs::path dir;
        std::map<std::string, std::string> before;
    };
    const int jobs = std::getenv("SPH_FUZZ_JOBS") ? std::max(1, std::stoi(std::getenv("SPH_FUZZ_JOBS"))) : 2;
    const int per_worker =
        std::getenv("SPH_FUZZ_CASES_PER_WORKER") ? std::max(1, std::stoi(std::getenv("SPH_FUZZ_CASES_PER_WORKER"))) : 100;
    std::vector<Worker> workers(static_cast<std::size_t>(jobs));   // each with its folder, as prepare() leaves it but for the scene
    std::vector<Running> running(workers.size());
    std::vector<bool> busy(workers.size(), false);
    for (int j = 0; j < jobs; ++j) {
        workers[std::size_t(j)].dir = root / ("case-" + std::to_string(j));
        prepare(workers[std::size_t(j)].dir, "");
    }
    const auto ignored_sigpipe = ::signal(SIGPIPE, SIG_IGN);   // a write to a worker that died fails instead
    auto finish = [&](std::size_t j, const Outcome& o) {
        busy[j] = false;
        const Running& r = running[j];
        const auto after = tree(r.dir);
        const std::string err = slurp(r.dir.string() + ".err.txt");
        const bool refused = o.status == 2;
        const bool wrote = refused && after != r.before;
        const bool not_numbers = (o.status == 0 || o.status == 3) && not_a_number_out(r.before, after, slurp(r.dir.string() + ".out.txt"));
        const bool bad = !(o.status == 0 || o.status == 2 || o.status == 3) || wrote || has_temporaries(r.dir) ||
                         (refused && sph::test::lines(err) != 1) || not_numbers;
        ++counts[o.timed_out ? "hung" : o.status < 0 ? "crashed (signal " + std::to_string(-o.status) + ")"
                                                     : "exit " + std::to_string(o.status)];
        wrote_on_refusal += wrote;
        if (bad) {
            ++failures;
            const fs::path kept = root / ("failed-" + std::to_string(r.k));
            fs::create_directories(kept);
            std::ofstream(kept / "scene.toml", std::ios::binary) << r.scene;
            std::ofstream(kept / "data.csv", std::ios::binary) << r.csv;
            std::ofstream(kept / "command.txt") << shown(r.args) << "\n";
            std::ofstream(kept / "stderr.txt", std::ios::binary) << err;
            if (failures <= 5)
                MESSAGE("case " << r.k << ": status " << o.status << std::string(wrote ? ", wrote on refusal" : "")
                                << std::string(not_numbers ? ", printed or wrote a number that is not one" : "")
                                << ": " << shown(r.args) << "\nstderr: " << err << "(kept in " << kept << ")");
        }
        // The folder again as the next case starts it, if the command changed it.
        if (after != r.before) {
            fs::remove_all(r.dir);
            prepare(r.dir, "");
        }
    };
    const auto started = std::chrono::steady_clock::now();
    for (int k = 0; k < cases; ++k) {
        // One case in five leaves the preset as it is, and mutates only the
        // command line: so that runs, not only refusals, are tried.
        const std::string& preset = pick(rng, presets);
        Running r{k, chance(rng, 0.2) ? preset : mutate_scene(rng, preset), make_csv(rng), mutate_command(rng, max_steps),
                  {}, {}};
        auto idle = std::find(busy.begin(), busy.end(), false);
        if (idle == busy.end()) {   // wait for a place
            const auto [j, o] = wait_any(workers, busy);
            finish(j, o);
            idle = busy.begin() + std::ptrdiff_t(j);
        }
        const std::size_t j = std::size_t(idle - busy.begin());
        Worker& w = workers[j];
        if (w.pid > 0 && w.done >= per_worker) stop(w);
        if (w.pid <= 0) start(w, workers, seconds);
        r.dir = w.dir;
        std::ofstream(r.dir / "scene.toml", std::ios::binary | std::ios::trunc) << r.scene;
        std::ofstream(r.dir / "data.csv", std::ios::binary | std::ios::trunc) << r.csv;
        r.before = tree(r.dir);
        REQUIRE(send_args(w.to, r.args));
        ++w.done;
        running[j] = std::move(r);
        busy[j] = true;
    }
    while (std::find(busy.begin(), busy.end(), true) != busy.end()) {
        const auto [j, o] = wait_any(workers, busy);
        finish(j, o);
    }
    for (Worker& w : workers)
        if (w.pid > 0) stop(w);
    ::signal(SIGPIPE, ignored_sigpipe);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::string summary;
    for (const auto& [outcome, n] : counts) summary += "  " + outcome + ": " + std::to_string(n) + "\n";
    MESSAGE("seed " << seed << ", " << cases << " cases in " << elapsed << " s:\n"
                    << summary << "  wrote anything on exit 2: " << wrote_on_refusal << "\n  failed: " << failures);
    CHECK(failures == 0);
    CHECK(counts["exit 2"] > cases / 4);   // the mutations do reach the checks
    CHECK(counts["exit 0"] + counts["exit 3"] > cases / 20);   // and some runs get through them
}

}  // TEST_SUITE

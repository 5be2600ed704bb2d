// The sph command against mutated input: scene files made from the presets
// with bytes flipped, lines dropped or doubled, values swapped for extremes
// and hostile names, run with mutated command lines. Every case must end with
// exit status 0, 2 or 3 within its time bound, never a crash or a hang; with
// 2 nothing may be written and every file already there must be byte for
// byte as it was; and no temporary file may be left behind.
//
// Each case runs sph_cli::sph_main in a child process (fork): the command's
// libraries are loaded once, a crash or hang ends only the child, and the
// parent checks what it left. Seeded, so a failure reproduces:
//   SPH_FUZZ_SEED=S SPH_FUZZ_CASES=N build/bin/test_fuzz
// (the defaults: seed 15, 10 000 cases, two at a time (SPH_FUZZ_JOBS), each
// run at most 100 steps long (SPH_FUZZ_MAX_STEPS); the build's cache
// variables SPH_FUZZ_CASES and SPH_FUZZ_MAX_STEPS set the defaults); a
// failing case's scene, command line and stderr are kept in
// build/test-figures/fuzz/failed-K/.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "commands.hpp"
#include "io/atomic_file.hpp"
#include "sph_main.hpp"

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
    "\"\\u00e9\"", std::string(300, '9'), std::string(1, '"').append(400, 'n').append(1, '"')};

// The keys a --set may name, known or not.
const std::vector<std::string> keys = {
    "name", "description", "gamma", "t_end", "domain", "x0", "x1", "n", "layout", "left", "middle", "right",
    "outputs", "boundary", "physics", "left.rho", "left.v", "left.P", "left.eps", "right.rho", "right.P",
    "right.eps", "right.v", "middle.rho", "middle.P", "physics.alpha", "physics.beta", "physics.cfl",
    "physics.h_over_dx", "physics.timestep", "physics.energy", "physics.smoothing", "physics.max_steps",
    "physics.conductivity", "physics.viscosity_switch", "physics.alpha_min", "physics.sigma", "physics.kernel",
    "physics.nothing", "nothing", "left.nothing", "gamma.x", ""};

// Output paths, relative to the case's folder: plain, hostile, and the
// files the case starts with (a regular file, a FIFO, a folder, a link).
const std::vector<std::string> outputs = {"out.csv",       "out.png",      "existing.csv", "fifo",     "folder",
                                          "link.csv",      "/dev/null",    "sub/x.csv",    "a b.csv",  "x\x01.csv",
                                          "\x1b[31m.csv", "./out.csv",    "folder/",      "",         "."};

std::string mutate_scene(Random& rng, std::string text) {
    const int mutations = std::uniform_int_distribution<int>(1, 3)(rng);
    for (int k = 0; k < mutations; ++k) {
        std::vector<std::size_t> starts = {0};   // of lines
        for (std::size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n') starts.push_back(i + 1);
        const std::size_t line = pick(rng, starts);
        const std::size_t end = std::min(text.find('\n', line), text.size());
        switch (std::uniform_int_distribution<int>(0, 7)(rng)) {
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
                    text.replace(eq + 1, end - eq - 1, " " + pick(rng, extremes));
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
            default:   // a new line, a key and an extreme value
                text.insert(line, pick(rng, keys) + " = " + pick(rng, extremes) + "\n");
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
    args.push_back("run");
    args.push_back(chance(rng, 0.9) ? "scene.toml" : pick(rng, std::vector<std::string>{"worksheet", "sod", "worksheep",
                                                                                         "folder", "fifo", "missing.toml",
                                                                                         "/dev/null", "../scene.toml"}));
    if (chance(rng, 0.3)) args.insert(args.end(), {"--set", pick(rng, keys) + "=" + pick(rng, extremes)});
    if (chance(rng, 0.1)) args.insert(args.end(), {"--set", pick(rng, keys) + "=" + pick(rng, extremes)});
    if (chance(rng, 0.05)) args.insert(args.end(), {"--set", pick(rng, extremes)});
    if (chance(rng, 0.1)) args.insert(args.end(), {"--n", pick(rng, extremes)});
    if (chance(rng, 0.1)) args.insert(args.end(), {"--t-end", pick(rng, extremes)});
    if (chance(rng, 0.05)) args.insert(args.end(), {"--threads", pick(rng, std::vector<std::string>{"1", "2", "0", "-1", "300", "x"})});
    if (chance(rng, 0.2)) args.insert(args.end(), {"--csv", pick(rng, outputs)});
    // A figure costs each child a renderer (0.1-0.3 s): fewer of them.
    if (chance(rng, 0.005)) args.insert(args.end(), {"--png", pick(rng, outputs)});
    if (chance(rng, 0.005)) args.insert(args.end(), {"--out", pick(rng, std::vector<std::string>{"runs", "existing.csv", "folder", "fifo", "runs/deeper", ""})});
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

// Starts the command line in a child whose working folder is dir, with
// stdout and stderr in dir's out.txt and err.txt siblings, for at most
// `seconds` (a hang ends in SIGALRM).
pid_t start_case(const fs::path& dir, const std::vector<std::string>& args, int seconds) {
    const std::string out_file = dir.string() + ".out.txt", err_file = dir.string() + ".err.txt";
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
        ::alarm(unsigned(seconds));
        if (::chdir(dir.c_str()) != 0) ::_exit(100);
        const int out = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int in = ::open("/dev/null", O_RDONLY);
        ::dup2(out, 1);
        ::dup2(err, 2);
        ::dup2(in, 0);
        std::vector<char*> argv;
        std::vector<std::string> copies = args;
        for (auto& a : copies) argv.push_back(a.data());
        argv.push_back(nullptr);
        const int status = sph_cli::sph_main(int(copies.size()), argv.data());
        std::fflush(stdout);
        std::fflush(stderr);
        ::_exit(status);
    }
    return child;
}

Outcome outcome_of(int raw) {
    Outcome o;
    if (WIFEXITED(raw)) o.status = WEXITSTATUS(raw);
    else o.status = -WTERMSIG(raw), o.timed_out = WTERMSIG(raw) == SIGALRM;
    return o;
}

// Any temporary file (NAME.sph-tmp-...) below dir.
bool has_temporaries(const fs::path& dir) {
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::recursive_directory_iterator(); it.increment(ec))
        if (it->path().filename().string().find(sph::temporary_prefix("")) != std::string::npos) return true;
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
        std::string scene;
        std::vector<std::string> args;
        fs::path dir;
        std::map<std::string, std::string> before;
    };
    std::map<pid_t, Running> running;
    std::vector<fs::path> free_slots;   // case folders, each as prepare() leaves it but for the scene
    const int jobs = std::getenv("SPH_FUZZ_JOBS") ? std::max(1, std::stoi(std::getenv("SPH_FUZZ_JOBS"))) : 2;
    for (int j = 0; j < jobs; ++j) {
        free_slots.push_back(root / ("case-" + std::to_string(j)));
        prepare(free_slots.back(), "");
    }
    auto finish = [&](pid_t pid, int raw) {
        const Running r = running.at(pid);
        running.erase(pid);
        const Outcome o = outcome_of(raw);
        const auto after = tree(r.dir);
        const std::string err = slurp(r.dir.string() + ".err.txt");
        const bool refused = o.status == 2;
        const bool wrote = refused && after != r.before;
        const bool bad = !(o.status == 0 || o.status == 2 || o.status == 3) || wrote || has_temporaries(r.dir) ||
                         (refused && sph::test::lines(err) != 1);
        ++counts[o.timed_out ? "hung" : o.status < 0 ? "crashed (signal " + std::to_string(-o.status) + ")"
                                                     : "exit " + std::to_string(o.status)];
        wrote_on_refusal += wrote;
        if (bad) {
            ++failures;
            const fs::path kept = root / ("failed-" + std::to_string(r.k));
            fs::create_directories(kept);
            std::ofstream(kept / "scene.toml", std::ios::binary) << r.scene;
            std::ofstream(kept / "command.txt") << shown(r.args) << "\n";
            std::ofstream(kept / "stderr.txt", std::ios::binary) << err;
            if (failures <= 5)
                MESSAGE("case " << r.k << ": status " << o.status << std::string(wrote ? ", wrote on refusal" : "")
                                << ": " << shown(r.args) << "\nstderr: " << err << "(kept in " << kept << ")");
        }
        // The folder again as the next case starts it, if the command changed it.
        if (after != r.before) {
            fs::remove_all(r.dir);
            prepare(r.dir, "");
        }
        free_slots.push_back(r.dir);
    };
    const auto started = std::chrono::steady_clock::now();
    for (int k = 0; k < cases; ++k) {
        // One case in five leaves the preset as it is, and mutates only the
        // command line: so that runs, not only refusals, are tried.
        const std::string& preset = pick(rng, presets);
        Running r{k, chance(rng, 0.2) ? preset : mutate_scene(rng, preset), mutate_command(rng, max_steps), {}, {}};
        if (int(running.size()) >= jobs) {   // wait for a place
            int raw = 0;
            const pid_t done = ::waitpid(-1, &raw, 0);
            REQUIRE(done > 0);
            finish(done, raw);
        }
        r.dir = free_slots.back();
        free_slots.pop_back();
        std::ofstream(r.dir / "scene.toml", std::ios::binary | std::ios::trunc) << r.scene;
        r.before = tree(r.dir);
        const pid_t pid = start_case(r.dir, r.args, seconds);
        running.emplace(pid, std::move(r));
    }
    while (!running.empty()) {
        int raw = 0;
        const pid_t done = ::waitpid(-1, &raw, 0);
        REQUIRE(done > 0);
        finish(done, raw);
    }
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

// The sph command: runs, outputs, and a clear one-line error with exit status
// 2 for every kind of bad input, with nothing written.
#include <doctest/doctest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Result {
    int status;
    std::string out, err;
};

const fs::path& work_dir() {
    static const fs::path d = [] {
        // One folder per process: ctest runs the cases in parallel.
        fs::path p = fs::path(SPH_TEST_OUTPUT_DIR) / ("cli-" + std::to_string(::getpid()));
        fs::remove_all(p);
        fs::create_directories(p);
        return p;
    }();
    return d;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

Result sph(const std::string& args) {
    const fs::path out = work_dir() / "stdout.txt", err = work_dir() / "stderr.txt";
    const std::string command = "cd '" + work_dir().string() + "' && '" SPH_COMMAND "' " + args + " > '" +
                                out.string() + "' 2> '" + err.string() + "' < /dev/null";
    const int raw = std::system(command.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

// A scene file in the work folder: the worksheet's, with one line replaced
// (or added).
std::string scene_with(const std::string& name, const std::string& from, const std::string& to) {
    std::string text = slurp(fs::path(SPH_SOURCE_DIR) / "scenes" / "worksheet.toml");
    if (!from.empty()) {
        const auto at = text.find(from);
        REQUIRE_MESSAGE(at != std::string::npos, "no '" << from << "' in worksheet.toml");
        text.replace(at, from.size(), to);
    } else {
        text = to + "\n" + text;
    }
    const fs::path p = work_dir() / (name + ".toml");
    std::ofstream(p) << text;
    return p.string();
}

int lines(const std::string& s) {
    int n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

// A bad input: exit 2, one line on stderr containing `expect`, and the
// output file named by --csv neither created nor overwritten.
void check_rejected(const std::string& args, const std::string& expect) {
    const fs::path csv = work_dir() / "out.csv";
    std::ofstream(csv) << "old contents\n";
    const Result r = sph(args + " --csv '" + csv.string() + "'");
    INFO("sph " << args << "\nstderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find(expect) != std::string::npos);
    CHECK(slurp(csv) == "old contents\n");
}

}  // namespace

TEST_SUITE("cli") {

TEST_CASE("sph run: the worksheet by default, a one-line summary") {
    const Result r = sph("run --quiet");
    CHECK(r.status == 0);
    CHECK(lines(r.out) == 1);
    CHECK(r.out.find("1006 particles modelled") != std::string::npos);
    CHECK(r.out.find("475 steps") != std::string::npos);
    CHECK(r.out.find("L1(rho) = 0.00676") != std::string::npos);
    CHECK(r.err.empty());   // not a terminal: no progress bar
}

TEST_CASE("sph run --csv --png --out: the files, complete") {
    const fs::path dir = work_dir() / "runs";
    const Result r = sph("run sod --n 100 --quiet --csv sod.csv --png sod.png --out '" + dir.string() + "'");
    REQUIRE(r.status == 0);
    const std::string csv = slurp(work_dir() / "sod.csv");
    CHECK(csv.rfind("x,rho,v,eps,P,h,m,rho_exact,v_exact,P_exact,eps_exact\n", 0) == 0);
    CHECK(lines(csv) == 101);   // header and the 100 real particles
    CHECK(fs::file_size(work_dir() / "sod.png") > 10000);
    for (const char* f : {"sod_t0.1.csv", "sod_t0.1.png", "sod_t0.2.csv", "sod_t0.2.png", "sod_spacetime.png"})
        CHECK_MESSAGE(fs::exists(dir / f), f);
    for (const auto& e : fs::directory_iterator(work_dir()))
        CHECK_MESSAGE(e.path().string().find(".tmp.") == std::string::npos, e.path());   // no leftovers
}

TEST_CASE("sph run FILE --set: a user's scene, overridden") {
    const std::string file = scene_with("user", "n = 1000", "n = 64");
    const Result r = sph("run '" + file + "' --set physics.alpha=0.5 --set physics.cfl=0.2 --t-end 0.05 --quiet");
    CHECK(r.status == 0);
    CHECK(r.out.find("64 real") != std::string::npos);
}

TEST_CASE("sph list and sph --help") {
    const Result l = sph("list");
    CHECK(l.status == 0);
    CHECK(lines(l.out) == 10);
    for (const char* name : {"worksheet", "sod", "strong_shock", "near_vacuum", "colliding_shocks", "colliding_flows",
                             "blast_waves", "leblanc", "stationary_contact", "worksheet_accurate"})
        CHECK_MESSAGE(l.out.find(name) != std::string::npos, name);
    const Result h = sph("--help");
    CHECK(h.status == 0);
    CHECK(h.out.find("run") != std::string::npos);
    CHECK(h.out.find("Examples") != std::string::npos);
}

TEST_CASE("a run that breaks down: exit 3, a diagnosis, the last good state written") {
    // Lesson 03's failure: the worksheet without viscosity.
    const Result r = sph("run --set physics.alpha=0 --set physics.beta=0 --quiet --csv last.csv");
    CHECK(r.status == 3);
    CHECK(r.err.find("broke down") != std::string::npos);
    CHECK(r.err.find("crossed") != std::string::npos);
    CHECK(r.err.find("try") != std::string::npos);   // a remedy
    CHECK(lines(slurp(work_dir() / "last.csv")) == 1001);
}

TEST_CASE("a run never hangs: the step limit stops it") {
    const Result r = sph("run --set physics.max_steps=50 --quiet");
    CHECK(r.status == 3);
    CHECK(r.err.find("step limit") != std::string::npos);
}

TEST_CASE("bad input: one line, exit 2, nothing written") {
    check_rejected("run '" + scene_with("malformed", "gamma = 1.4", "gamma = = 1.4") + "'", "malformed.toml:4: malformed TOML");
    check_rejected("run '" + scene_with("unknown", "gamma = 1.4", "gamma = 1.4\ngamm = 1.4") + "'", "did you mean 'gamma'");
    check_rejected("run '" + scene_with("unknown2", "cfl = 0.25", "cfll = 0.25") + "'", "did you mean 'physics.cfl'");
    check_rejected("run '" + scene_with("missing", "gamma = 1.4", "") + "'", "gamma: missing");
    check_rejected("run '" + scene_with("type", "gamma = 1.4", "gamma = \"air\"") + "'", "gamma: expected a number, got string");
    check_rejected("run '" + scene_with("rho", "rho = 0.25", "rho = -0.25") + "'", "right.rho: must be > 0");
    check_rejected("run '" + scene_with("eps", "eps = 2.5", "eps = -2.5") + "'", "left.eps: must be >= 0");
    check_rejected("run '" + scene_with("P", "eps = 2.5", "P = -1") + "'", "left.P: must be >= 0");
    check_rejected("run '" + scene_with("both", "eps = 2.5", "eps = 2.5, P = 1") + "'", "give P or eps, not both");
    check_rejected("run '" + scene_with("gamma", "gamma = 1.4", "gamma = 1.0") + "'", "gamma: must be > 1");
    check_rejected("run '" + scene_with("small", "n = 1000", "n = 15") + "'", "n: must be in [16, 1000000]");
    check_rejected("run '" + scene_with("large", "n = 1000", "n = 1000001") + "'", "n: must be in [16, 1000000]");
    check_rejected("run '" + scene_with("tend", "t_end = 0.2", "t_end = 0") + "'", "t_end: must be a finite number > 0");
    check_rejected("run '" + scene_with("output", "0.127, 0.2]", "0.127, 0.3]") + "'", "outputs: 0.300000 is outside (0, t_end");
    check_rejected("run '" + scene_with("output0", "[0.025,", "[0.0,") + "'", "outputs: 0.000000 is outside");
    check_rejected("run '" + scene_with("cfl", "cfl = 0.25", "cfl = 1.5") + "'", "physics.cfl: must be in (0, 1]");
    check_rejected("run '" + scene_with("cfl0", "cfl = 0.25", "cfl = 0") + "'", "physics.cfl: must be in (0, 1]");
    check_rejected("run '" + scene_with("domain", "[-0.5, 0.5]", "[0.5, -0.5]") + "'", "domain: x_min must be < x_max");
    check_rejected("run '" + scene_with("x0", "x0 = 0.0", "x0 = 0.7") + "'", "x0: must lie inside the domain");
    check_rejected("run '" + scene_with("nan", "gamma = 1.4", "gamma = nan") + "'", "gamma: expected a finite number");
    check_rejected("run '" + scene_with("inf", "rho = 1.0", "rho = inf") + "'", "left.rho: expected a finite number");
    check_rejected("run '" + scene_with("layout", "\"equal_spacing\"", "\"equal\"") + "'", "layout: \"equal\" is not one of");
    check_rejected("run woksheet", "unknown preset 'woksheet' (did you mean 'worksheet'?)");
    check_rejected("run no/such/file.toml", "no/such/file.toml: no such scene file");
    check_rejected("run --set physics.alpha", "--set physics.alpha: expected KEY=VALUE");
    check_rejected("run --set physics.alhpa=1", "did you mean 'physics.alpha'");
    check_rejected("run --set physics.cfl=2", "--set physics.cfl=2: physics.cfl: must be in (0, 1]");
    check_rejected("run --n 8", "--n: must be in [16, 1000000]");
    check_rejected("run --t-end -1", "--t-end: must be a finite number > 0");
    check_rejected("run --png /no/such/dir/x.png", "--png /no/such/dir/x.png: no such directory");
    check_rejected("run --bogus", "sph: error: The following argument was not expected: --bogus");
}

TEST_CASE("bad input: an unwritable output folder") {
    // /proc takes no new files, even from root.
    check_rejected("run --png /proc/sph_figure.png", "--png /proc/sph_figure.png: cannot write in /proc");
    check_rejected("run --out /proc/sph_runs", "--out /proc/sph_runs: cannot write in /proc");
    // A --csv that names a folder is refused whoever runs it.
    const Result r = sph("run --csv '" + work_dir().string() + "'");
    CHECK(r.status == 2);
    CHECK(r.err.find("is a directory") != std::string::npos);
}

TEST_CASE("sph bench --replot: the figure from the CSV, and a broken CSV is bad input") {
    const fs::path dir = work_dir() / "bench";
    fs::create_directories(dir);
    const fs::path csv = dir / "speed_vs_error.csv", png = dir / "speed_vs_error.png";
    const std::string header =
        "variant,N,steps,wall_median_s,wall_min_s,wall_max_s,ns_per_particle_step,L1_window,L1_tube,order\n";
    std::ofstream(csv) << header << "\"fixed h = 2 dx (the worksheet's)\",125,61,0.0001,0.0001,0.0002,11.0,0.0149,0.0119,\n"
                       << "\"fixed h = 2 dx (the worksheet's)\",250,120,0.0004,0.0003,0.0005,10.1,0.0099,0.0079,0.59\n";
    const Result good = sph("bench --replot --out '" + dir.string() + "'");
    CHECK(good.status == 0);
    CHECK(fs::file_size(png) > 10000);
    // One row cut short: exit 2, the file and line named, the figure untouched.
    std::ofstream(csv) << header << "\"fixed h = 2 dx (the worksheet's)\",125,61\n";
    const auto before = fs::last_write_time(png);
    const Result bad = sph("bench --replot --out '" + dir.string() + "'");
    INFO("stderr: " << bad.err);
    CHECK(bad.status == 2);
    CHECK(lines(bad.err) == 1);
    CHECK(bad.err.find("speed_vs_error.csv:2") != std::string::npos);
    CHECK(fs::last_write_time(png) == before);
}

}  // TEST_SUITE

// The book's quoted numbers against what its commands print (ctest -L book).
//
// Each quote names a book file, a piece of its text that holds the number
// (so that an edit of the book that drops or changes the number fails here),
// the number as the book writes it, the command the book gives for it, and a
// pattern that finds the number in what the command prints. The printed value
// must round to the quoted one: it may differ by at most half a unit in the
// last figure the book quotes (1.23e-4 allows 1.225e-4 to 1.235e-4; a step
// count, none). A command runs once for all of its quotes.
//
// Left out, for their cost (minutes each): the runs at N = 8000 and above
// (lesson 09's and 10's convergence tables, the README's report, and the
// report with sph_in_rarefactions that lesson 10's section "Near vacuum"
// quotes), and the numbers the book reads off a CSV (lesson 07's contact dip).
#include <doctest/doctest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "commands.hpp"
#include "text_pattern.hpp"

namespace {

namespace fs = std::filesystem;
using sph::test::slurp;

struct Quote {
    std::string file;      // under worksheet/
    std::string context;   // text of the book that holds the number
    std::string number;    // the number as quoted
    std::string pattern;   // a POSIX extended regular expression (text_pattern.hpp) whose first group is the printed number
};

// A program of build/bin (a lesson, or sph) with its arguments, as a shell
// line that runs it in the test's folder and sends all it prints to `out`;
// a lesson writes its figures there too.
std::string shell_line(const std::string& command, const fs::path& out) {
    const fs::path dir = sph::test::work_dir();
    const std::string program = command.substr(0, command.find(' '));
    std::string args = command.substr(program.size());
    if (program.rfind("lesson", 0) == 0) args += " '" + (dir / "figures").string() + "'";
    return "cd '" + dir.string() + "' && '" SPH_BIN_DIR "/" + program + "'" + args + " > '" + out.string() +
           "' 2>&1 < /dev/null";
}

std::string run(const std::string& command) {
    const fs::path out = sph::test::work_dir() / "book-stdout.txt";
    const int status = std::system(shell_line(command, out).c_str());
    REQUIRE_MESSAGE(status == 0, command << " failed: " << slurp(out));
    return slurp(out);
}

// The text with each run of whitespace (spaces, tabs, line ends) made one space.
std::string spaces_made_one(const std::string& text) {
    std::string out;
    for (std::size_t k = 0; k < text.size(); ++k) {
        if (!std::isspace(static_cast<unsigned char>(text[k]))) {
            out += text[k];
        } else if (k == 0 || !std::isspace(static_cast<unsigned char>(text[k - 1]))) {
            out += ' ';
        }
    }
    return out;
}

// Half a unit in the last figure of a number as written: "1.23e-4" -> 5e-7,
// "0.12" -> 0.005, "1234" -> 0.5 (a count must match exactly).
double half_unit(const std::string& quoted) {
    const auto e = quoted.find_first_of("eE");
    const std::string mantissa = quoted.substr(0, e);
    const int exponent = e == std::string::npos ? 0 : std::stoi(quoted.substr(e + 1));
    const auto dot = mantissa.find('.');
    const int decimals = dot == std::string::npos ? 0 : int(mantissa.size() - dot - 1);
    return 0.5 * std::pow(10.0, exponent - decimals);
}

// Returns what the command printed, for checks of other kinds.
std::string check_quotes(const std::string& command, const std::vector<Quote>& quotes) {
    const std::string printed = run(command);
    for (const auto& q : quotes) {
        INFO(q.file << ": \"" << q.context << "\" against `" << command << "`");
        const std::string book = slurp(fs::path(SPH_SOURCE_DIR) / "worksheet" / q.file);
        CHECK_MESSAGE(book.find(q.context) != std::string::npos, "the book no longer says this");
        REQUIRE(q.context.find(q.number) != std::string::npos);   // the quote itself is consistent
        const auto m = sph::test::Pattern(q.pattern).search(printed);
        REQUIRE_MESSAGE(m.size() > 1, "not printed: " << q.pattern << "\n" << printed);
        const double got = std::stod(m[1]), quoted = std::stod(q.number);
        INFO("printed " << m[1] << ", quoted " << q.number);
        CHECK(std::abs(got - quoted) <= half_unit(q.number) * (1 + 1e-9));
    }
    return printed;
}

}  // namespace

TEST_SUITE("book") {

TEST_CASE("lessons 02-04: the boundary, the breakdown without viscosity, the viscous run") {
    check_quotes("lesson02_density", {
        {"02_density.md", "(k dx < 2h: 3 per side", "3", R"(boundary particles: ([0-9]+) on the left)"},
        {"02_density.md", "(k dx < 2h: 3 per side", "3", R"(on the left, ([0-9]+) on the right)"},
        {"02_density.md", "prints 0.6667)", "0.6667", R"(ambient: ([0-9.]+) and)"},
    });
    check_quotes("lesson03_pressure", {
        {"03_pressure.md", "Eight steps in (t = 0.0034)", "0.0034", R"(broke down in step 8, at t = ([0-9.]+))"},
    });
    check_quotes("lesson04_viscosity", {
        {"04_viscosity.md", "Measured at N = 1000: 474 steps, L1 density error 7.00e-3", "474", R"(([0-9]+) steps to t)"},
        {"04_viscosity.md", "Measured at N = 1000: 474 steps, L1 density error 7.00e-3", "7.00e-3",
         R"(L1\(rho\) on \[-0.4, 0.4\] = ([0-9.e-]+))"},
        {"04_viscosity.md", "drifts by 1.06e-3 of its initial value", "1.06e-3", R"(energy drift ([0-9.e-]+))"},
    });
}

TEST_CASE("lesson 05: the L1 table and the energy") {
    check_quotes("lesson05_leapfrog", {
        {"05_leapfrog.md", "| L1 | 1.90e-3 | 2.88e-3 | 4.70e-3 | 6.77e-3 |", "1.90e-3", R"(t = 0.025 .*= ([0-9.e-]+))"},
        {"05_leapfrog.md", "| L1 | 1.90e-3 | 2.88e-3 | 4.70e-3 | 6.77e-3 |", "2.88e-3", R"(t = 0.063 .*= ([0-9.e-]+))"},
        {"05_leapfrog.md", "| L1 | 1.90e-3 | 2.88e-3 | 4.70e-3 | 6.77e-3 |", "4.70e-3", R"(t = 0.127 .*= ([0-9.e-]+))"},
        {"05_leapfrog.md", "| L1 | 1.90e-3 | 2.88e-3 | 4.70e-3 | 6.77e-3 |", "6.77e-3", R"(t = 0.2 .*= ([0-9.e-]+))"},
        {"05_leapfrog.md", "475 steps to t = 0.2", "475", R"(t = 0.2 +steps +([0-9]+))"},
        {"05_leapfrog.md", "The total energy is conserved to 6e-5", "6e-5", R"(energy drift ([0-9.e-]+))"},
        {"05_leapfrog.md", "gains energy all along, 1.06e-3 of E0", "1.06e-3", R"(t = 0.2: ([0-9.e-]+) with symplectic)"},
        {"05_leapfrog.md", "(6.31e-05 at t = 0.2 when it lands", "6.31e-05", R"(([0-9.e-]+) with the leap-frog seen)"},
        {"05_leapfrog.md", "51 frames and 0.63 MB", "51", R"(([0-9]+) frames, )"},
        {"05_leapfrog.md", "51 frames and 0.63 MB", "0.63", R"(frames, ([0-9.]+) MB)"},
    });
}

TEST_CASE("lesson 06: the Try command and equal spacing") {
    const std::string printed = check_quotes("lesson06_adaptive_h", {
        {"06_adaptive_h.md", "takes 1.24 sums a particle a step", "1.24", R"(: ([0-9.]+) density sums a particle)"},
        {"06_adaptive_h.md", "(at most 4, and no bisection", "4", R"(\(at most ([0-9]+), )"},
        {"06_adaptive_h.md", "1.2e-05 of the starting energy", "1.2e-05", R"(grad-h, N = 1000:.*energy drift ([0-9.e-]+))"},
    });
    CHECK(printed.find(", 0 bisection steps)") != std::string::npos);   // "and no bisection was needed"
    const std::string lesson = "sph run worksheet --quiet --set physics.smoothing=grad_h --set physics.h_over_dx=";
    const std::string rest = " --set physics.timestep=signal --set physics.energy=pdv";
    check_quotes(lesson + "1" + rest + " --set layout=equal_mass", {
        {"06_adaptive_h.md", "gives the table's 1.413e-3 in 1588 steps", "1.413e-3", R"(L1\(rho\) = ([0-9.e-]+))"},
        {"06_adaptive_h.md", "gives the table's 1.413e-3 in 1588 steps", "1588", R"(([0-9]+) steps)"},
    });
    check_quotes(lesson + "1.5" + rest + " --set layout=equal_mass", {
        {"06_adaptive_h.md", "2.6 times as large (3.717e-3)", "3.717e-3", R"(L1\(rho\) = ([0-9.e-]+))"},
    });
    check_quotes(lesson + "1" + rest, {
        {"06_adaptive_h.md", "1.283e-3 at N = 1000", "1.283e-3", R"(L1\(rho\) = ([0-9.e-]+))"},
    });
    // At eta = 2 the run breaks down; sph run says where, with exit status 3.
    const fs::path out = sph::test::work_dir() / "book-broken.txt";
    const int raw = std::system(shell_line(lesson + "2" + rest, out).c_str());
    CHECK((WIFEXITED(raw) && WEXITSTATUS(raw) == 3));
    const std::string book = slurp(fs::path(SPH_SOURCE_DIR) / "worksheet" / "06_adaptive_h.md");
    CHECK(book.find("at η = 2 it breaks down in step 136") != std::string::npos);
    CHECK(slurp(out).find("broke down in step 136,") != std::string::npos);
}

TEST_CASE("lesson 07: the blip and the error, without and with conductivity") {
    check_quotes("lesson07_conductivity", {
        {"07_conductivity.md", "| lesson 06, no conductivity | 4.8 % | 1.41e-3 |", "4.8", R"(contact ([0-9.]+) % without)"},
        {"07_conductivity.md", "| lesson 06, no conductivity | 4.8 % | 1.41e-3 |", "1.41e-3", R"(L1\(rho\) ([0-9.e-]+) and)"},
        {"07_conductivity.md", "| with α_u = 1 | 0.50 % | 1.42e-3 |", "0.50", R"(, ([0-9.]+) % with;)"},
        {"07_conductivity.md", "| with α_u = 1 | 0.50 % | 1.42e-3 |", "1.42e-3", R"(L1\(rho\) [0-9.e-]+ and ([0-9.e-]+))"},
    });
}

TEST_CASE("lesson 08: the switch's run") {
    check_quotes("lesson08_viscosity_switch", {
        {"08_viscosity_switch.md", "falls from 1.41e-3 to 1.26e-3", "1.41e-3", R"(L1\(rho\) ([0-9.e-]+) with alpha = 1)"},
        {"08_viscosity_switch.md", "falls from 1.41e-3 to 1.26e-3", "1.26e-3", R"(([0-9.e-]+) with the switch)"},
        {"08_viscosity_switch.md", "α_i is 0.42 at the shock", "0.42", R"(alpha_i from [0-9.]+ to ([0-9.]+))"},
    });
}

TEST_CASE("lesson 09: worksheet_accurate at N = 1000 and 4000, and the Wendland exercise") {
    check_quotes("sph run worksheet_accurate --quiet", {
        {"09_wendland.md", "(**worksheet_accurate**) | 8.70e-4 | 2.39e-4 | 0.60 % |", "8.70e-4", R"(L1\(rho\) = ([0-9.e-]+))"},
        {"10_godunov.md", "| L1, `worksheet_accurate` | 8.696e-4 | 2.387e-4 |", "8.696e-4", R"(L1\(rho\) = ([0-9.e-]+))"},
    });
    check_quotes("sph run worksheet_accurate --quiet --n 4000", {
        {"09_wendland.md", "(**worksheet_accurate**) | 8.70e-4 | 2.39e-4 | 0.60 % |", "2.39e-4", R"(L1\(rho\) = ([0-9.e-]+))"},
        {"10_godunov.md", "| L1, `worksheet_accurate` | 8.696e-4 | 2.387e-4 |", "2.387e-4", R"(L1\(rho\) = ([0-9.e-]+))"},
    });
    check_quotes("sph run worksheet_accurate --quiet --set physics.energy_update=euler --set physics.cfl=0.15 "
                 "--set physics.conductivity=1", {
        {"09_wendland.md", "| + both, CFL 0.15 (the preset until lesson 10) | 9.31e-4 |", "9.31e-4",
         R"(L1\(rho\) = ([0-9.e-]+))"},
    });
    check_quotes("sph run worksheet_accurate --quiet --set physics.conductivity=1", {
        {"09_wendland.md", "at α_u = 1 the preset gives 9.26e-4 at N = 1000", "9.26e-4", R"(L1\(rho\) = ([0-9.e-]+))"},
    });
    const char* wendland = "(2.033e-3, 2.581e-3 and 3.382e-3:";
    const std::string base = "sph run worksheet_accurate --quiet --set physics.kernel=wendland_c2 --set physics.h_over_dx=";
    check_quotes(base + "2", {{"09_wendland.md", wendland, "2.033e-3", R"(L1\(rho\) = ([0-9.e-]+))"}});
    check_quotes(base + "3", {{"09_wendland.md", wendland, "2.581e-3", R"(L1\(rho\) = ([0-9.e-]+))"}});
    check_quotes(base + "4", {{"09_wendland.md", wendland, "3.382e-3", R"(L1\(rho\) = ([0-9.e-]+))"}});
}

// Lesson 10 prints each run as "NAME  L1 x, blip y %, n steps": the three
// quotes of one row of its tables. `after` is a pattern for the line before
// it, for the second table's run of a name the first table has too.
std::vector<Quote> lesson10_row(const std::string& context, const std::string& name, const std::string& L1,
                                const std::string& blip, const std::string& steps, const std::string& after = "") {
    const std::string run = after + name + " +L1 ";
    return {{"10_godunov.md", context, L1, run + "([0-9.e-]+)"},
            {"10_godunov.md", context, blip, run + "[0-9.e-]+, blip ([0-9.]+) %"},
            {"10_godunov.md", context, steps, run + ".*, ([0-9]+) steps"}};
}

TEST_CASE("lesson 10: its tables") {
    std::vector<Quote> quotes;
    for (auto rows : {lesson10_row("| lesson 05 (equal spacing) | 6.768e-03 | 15.07 % | 475 |", "lesson 05", "6.768e-03",
                                   "15.07", "475"),
                      lesson10_row("| `worksheet_accurate` | 8.696e-04 | 0.60 % | 1553 |", "worksheet_accurate",
                                   "8.696e-04", "0.60", "1553"),
                      lesson10_row("| Godunov SPH | 8.935e-04 | 0.62 % | 2580 |", "Godunov SPH", "8.935e-04", "0.62",
                                   "2580"),
                      lesson10_row("| lesson 06 (viscosity alone) | 2.821e-02 | 77.2 % | 6060 |", "lesson 06",
                                   "2.821e-02", "77.2", "6060"),
                      lesson10_row("| Godunov SPH | 3.439e-02 | 9.7 % | 10368 |", "Godunov SPH", "3.439e-02", "9.7",
                                   "10368", "lesson 06 .*\n.*")})   // (the line after lesson 06's: "." stops at a line's end)
        quotes.insert(quotes.end(), rows.begin(), rows.end());
    const std::string toro_4 = "| 4 | 46.095 | 39.572 (−14.2 %) | 82.9831 (+80.0 %) |";
    quotes.push_back({"10_godunov.md", toro_4, "46.095", R"(test 4: ([0-9.]+))"});
    quotes.push_back({"10_godunov.md", toro_4, "39.572", R"(test 4: [0-9.]+ +([0-9.]+))"});
    quotes.push_back({"09_wendland.md", "stays within 0.60 % of p*", "0.60",
                      R"(worksheet_accurate +L1 [0-9.e-]+, blip ([0-9.]+) %)"});
    check_quotes("lesson10_godunov", quotes);
}

TEST_CASE("lesson 10: the strong shock's density spike, from the run's CSV") {
    // The book's command writes the run of lesson 10's table as a CSV; the
    // spike is the densest particle, the plateau the mean over 0.240 <= x <=
    // 0.245 (between the spike and the shock), the coldest ε the
    // least within 0.003 of the exact contact.
    const std::string book = slurp(fs::path(SPH_SOURCE_DIR) / "worksheet" / "10_godunov.md");
    const std::string command = "sph run strong_shock --n 500 --set 'domain=[-0.5, 0.5]' --set 'physics={scheme=\"gsph\", "
                                "smoothing=\"adaptive\", h_over_dx=1.0, cfl=0.15, timestep=\"signal\"}' --csv strong.csv";
    const auto squeeze = spaces_made_one;
    CHECK_MESSAGE(squeeze(book).find(squeeze("`build/bin/" + command + "`")) != std::string::npos,
                  "the book no longer gives the command");
    run(command);
    const auto csv = sph::test::read_csv(sph::test::work_dir() / "strong.csv");
    REQUIRE(csv.header.rfind("x,rho,v,eps,P,", 0) == 0);
    double peak_x = 0, peak_rho = 0, peak_P = 0, coldest = 1e300, sum_rho = 0, sum_eps = 0, sum_P = 0;
    int plateau = 0;
    for (const auto& row : csv.values) {
        REQUIRE(row.size() >= 5);
        const double x = row[0], rho = row[1], eps = row[3], P = row[4];
        if (rho > peak_rho) { peak_rho = rho; peak_x = x; peak_P = P; }
        if (std::abs(x - 0.2355) <= 0.003) coldest = std::min(coldest, eps);
        if (x >= 0.240 && x <= 0.245) { sum_rho += rho; sum_eps += eps; sum_P += P; ++plateau; }
    }
    REQUIRE(plateau > 5);
    const std::pair<const char*, double> quoted[] = {
        {"0.2372", peak_x}, {"6.71", peak_rho}, {"5.97", sum_rho / plateau}, {"166", coldest},
        {"193", sum_eps / plateau}, {"449", peak_P}, {"461", sum_P / plateau}};
    for (const auto& [number, got] : quoted) {
        INFO("quoted " << number << ", the CSV gives " << got);
        CHECK(book.find(number) != std::string::npos);
        CHECK(std::abs(got - std::stod(number)) <= half_unit(number) * (1 + 1e-9));
    }
}

// Lesson 12 prints each run of its first table as "NAME N = n: L1 x, k steps".
std::vector<Quote> lesson12_row(const std::string& context, const std::string& name, const std::vector<int>& Ns,
                                const std::vector<std::string>& L1) {
    std::vector<Quote> quotes;
    for (std::size_t k = 0; k < Ns.size(); ++k)
        quotes.push_back({"12_meshless.md", context, L1[k], name + " +N = +" + std::to_string(Ns[k]) + ": L1 ([0-9.e-]+)"});
    return quotes;
}

TEST_CASE("lesson 12: its tables, and the runs its page gives") {
    std::vector<Quote> quotes;
    const std::vector<int> Ns = {250, 500, 1000, 2000, 4000};
    for (auto rows : {lesson12_row("| nearest faces | 1.765e-03 | 7.913e-04 | 4.049e-04 | 2.068e-04 | 9.585e-05 |",
                                   "nearest faces", Ns, {"1.765e-03", "7.913e-04", "4.049e-04", "2.068e-04", "9.585e-05"}),
                      lesson12_row("| kernel faces | 4.770e-03 | 2.301e-03 | 1.121e-03 | 5.806e-04 | |", "kernel faces",
                                   {250, 500, 1000, 2000}, {"4.770e-03", "2.301e-03", "1.121e-03", "5.806e-04"}),
                      lesson12_row("| Eulerian grid (N cells, the reference) | 1.796e-03 | 9.950e-04 | 4.743e-04 | 2.558e-04 | "
                                   "1.410e-04 |", "Eulerian grid", Ns,
                                   {"1.796e-03", "9.950e-04", "4.743e-04", "2.558e-04", "1.410e-04"})})
        quotes.insert(quotes.end(), rows.begin(), rows.end());
    // The second table: each run's blip, contact width and L1 at N = 1000, and its steps.
    const struct { const char* context; const char* name; const char* L1; const char* blip; const char* width; const char* steps; }
        at_1000[] = {{"| nearest faces | 4.049e-04 | 0.01 % | 1 particle | 475 |", "nearest faces", "4.049e-04", "0.01", "1", "475"},
                     {"| kernel faces | 1.121e-03 | 0.57 % | 5 particles | 988 |", "kernel faces", "1.121e-03", "0.57", "5", "988"},
                     {"| Godunov SPH (lesson 10) | 8.935e-04 | 0.62 % | 4 particles | 2580 |", "Godunov SPH", "8.935e-04",
                      "0.62", "4", ""}};
    for (const auto& r : at_1000) {
        const std::string run = std::string(r.name) + " +blip ";
        quotes.push_back({"12_meshless.md", r.context, r.L1, run + "[0-9.]+ %, contact [0-9]+ particles, L1 ([0-9.e-]+)"});
        quotes.push_back({"12_meshless.md", r.context, r.blip, run + "([0-9.]+) %"});
        quotes.push_back({"12_meshless.md", r.context, r.width, run + "[0-9.]+ %, contact ([0-9]+) particles"});
        if (*r.steps)
            quotes.push_back({"12_meshless.md", r.context, r.steps,
                              std::string(r.name) + " +N = 1000: L1 [0-9.e-]+, +([0-9]+) steps"});
    }
    check_quotes("lesson12_meshless", quotes);

    // The runs the page gives (the grid's rows of its last table come from
    // sph bench, left out for its cost as the speed report is).
    const std::string mfm = "sph run worksheet --quiet --set layout=equal_mass --set 'physics={scheme=\"mfm\"";
    const std::string L1 = R"(L1\(rho\) = ([0-9.e-]+))", steps = R"(, ([0-9]+) steps)";
    const char* row_1e4 = "| meshless finite mass, nearest faces | 3900 | 9.92e-05 | 1847 |";
    const char* row_3e5 = "| 14000 | 2.967e-05 | 6628 |";
    check_quotes(mfm + "}' --n 3900", {{"12_meshless.md", row_1e4, "9.92e-05", L1},
                                       {"12_meshless.md", row_1e4, "1847", steps},
                                       {"12_meshless.md", "lesson 12's N = 3900 in 1847 steps", "1847", steps}});
    check_quotes(mfm + "}' --n 14000", {{"12_meshless.md", row_3e5, "2.967e-05", L1}, {"12_meshless.md", row_3e5, "6628", steps}});
    const char* kernel_context = "give L1(ρ) 1.121e-3 and 2.27e-3.";
    check_quotes(mfm + ", faces=\"kernel\"}'", {{"12_meshless.md", kernel_context, "1.121e-3", L1}});
    check_quotes(mfm + ", faces=\"kernel\", cfl=0.8}'", {{"12_meshless.md", kernel_context, "2.27e-3", L1}});
    check_quotes(mfm + ", riemann=\"exact\"}'", {{"12_meshless.md", "(4.048e-4 against 4.049e-4)", "4.048e-4", L1}});
    check_quotes(mfm + "}'", {{"12_meshless.md", "(4.048e-4 against 4.049e-4)", "4.049e-4", L1}});
    check_quotes(mfm + ", order=1}'", {{"12_meshless.md", "(L1 2.17e-3, five times", "2.17e-3", L1}});
    const std::string book = slurp(fs::path(SPH_SOURCE_DIR) / "worksheet" / "12_meshless.md");
    for (const char* command : {"build/bin/sph run worksheet --set 'physics={scheme=\"mfm\"}' --set layout=equal_mass --n 3900",
                                "build/bin/sph run worksheet --set 'physics={scheme=\"mfm\"}' --set layout=equal_mass --n 14000",
                                "build/bin/sph run worksheet --set 'physics={scheme=\"mfm\", faces=\"kernel\", cfl=0.8}' --set "
                                "layout=equal_mass"})
        CHECK_MESSAGE(book.find(command) != std::string::npos, "the book no longer gives " << command);
}

// The cells of a Markdown table's rows (those that start with "| "), trimmed.
std::vector<std::vector<std::string>> table_rows(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("| ", 0) != 0 || line.rfind("|---", 0) == 0) continue;
        std::vector<std::string> cells;
        std::size_t at = 1;
        for (std::size_t bar; (bar = line.find('|', at)) != std::string::npos; at = bar + 1) {
            std::string cell = line.substr(at, bar - at);
            cell.erase(0, cell.find_first_not_of(' '));
            cell.erase(cell.find_last_not_of(' ') + 1);
            cells.push_back(cell);
        }
        rows.push_back(cells);
    }
    return rows;
}

// The numbers written in a cell, as written ("−0.9" with the book's minus
// sign read as "-0.9").
std::vector<std::string> numbers_in(std::string cell) {
    const std::string minus = "\u2212";
    std::string ascii;
    for (std::size_t k = 0; k < cell.size();) {
        if (cell.compare(k, minus.size(), minus) == 0) {
            ascii += '-';
            k += minus.size();
        } else {
            ascii += cell[k++];
        }
    }
    static const sph::test::Pattern number(R"([-+]?[0-9]+(\.[0-9]+)?(e[-+]?[0-9]+)?)");
    return number.every_match(ascii);
}

TEST_CASE("hard cases: the book's table is the committed report's (sph report --out figures)") {
    // No run: `sph report` takes minutes. The book's table quotes the
    // committed report, figures/hard_cases.md, which that command wrote: each
    // number must round to the report's, half a unit in the book's last
    // figure. Columns: L1, the blip (or the centre's eps), the shock.
    const std::string book = slurp(fs::path(SPH_SOURCE_DIR) / "worksheet" / "hard_cases.md");
    const auto report = table_rows(slurp(fs::path(SPH_SOURCE_DIR) / "figures" / "hard_cases.md"));
    REQUIRE(!report.empty());
    const auto& header = report.front();
    const auto column = [&](const std::string& name) {
        const auto it = std::find(header.begin(), header.end(), name);
        REQUIRE_MESSAGE(it != header.end(), "the report has no column " << name);
        return std::size_t(it - header.begin());
    };
    const std::size_t c_N = column("N"), c_L1 = column("L1, middle 80 %"), c_blip = column("contact blip"),
                      c_centre = column("eps at centre"), c_shock = column("shock position");
    int checked = 0;
    for (const auto& row : table_rows(book)) {
        if (row.size() < 5 || row[0].find(" (") == std::string::npos || row[0] == "preset (N)") continue;
        const std::string preset = row[0].substr(0, row[0].find(" ("));
        const std::string N = row[0].substr(row[0].find(" (") + 2, row[0].find(')') - row[0].find(" (") - 2);
        const auto it = std::find_if(report.begin(), report.end(), [&](const auto& r) {
            return r.size() > c_shock && r[0] == preset && r[1] == "default";
        });
        INFO("the book's row: " << row[0]);
        REQUIRE(it != report.end());
        CHECK((*it)[c_N] == N);
        const bool centre = row[2].find("centre") != std::string::npos;
        const std::pair<std::string, std::string> cells[] = {
            {row[1], (*it)[c_L1]}, {row[2], (*it)[centre ? c_centre : c_blip]}, {row[3], (*it)[c_shock]}};
        for (const auto& [quoted, reported] : cells) {
            const auto q = numbers_in(quoted), r = numbers_in(reported);
            INFO("book: " << quoted << ", report: " << reported);
            REQUIRE(q.size() == r.size());
            for (std::size_t k = 0; k < q.size(); ++k)
                CHECK(std::abs(std::stod(r[k]) - std::stod(q[k])) <= half_unit(q[k]) * (1 + 1e-9));
            ++checked;
        }
    }
    CHECK(checked == 18);   // six rows, three columns each
    CHECK(book.find("(55 s of runs on the machine that made the committed report)") != std::string::npos);
    CHECK(slurp(fs::path(SPH_SOURCE_DIR) / "figures" / "hard_cases.md").find("(55 s of runs on the machine") !=
          std::string::npos);
}

TEST_CASE("lesson 11: the blip and the error, and the hard cases in pressure-energy SPH (the committed report)") {
    check_quotes("lesson11_pressure_energy", {
        {"11_pressure_energy.md", "| default physics | 23.33 % | 1.296e-3 |", "23.33", R"(contact ([0-9.]+) % with the default)"},
        {"11_pressure_energy.md", "| default physics | 23.33 % | 1.296e-3 |", "1.296e-3", R"(L1\(rho\) ([0-9.e-]+) and)"},
        {"11_pressure_energy.md", "| pressure-energy, levelling conductivity 0.2 | 4.73 % | 1.618e-3 |", "4.73",
         R"(physics, ([0-9.]+) % pressure-energy)"},
        {"11_pressure_energy.md", "| pressure-energy, levelling conductivity 0.2 | 4.73 % | 1.618e-3 |", "1.618e-3",
         R"(L1\(rho\) [0-9.e-]+ and ([0-9.e-]+))"},
    });
    // The table of the hard cases: its default and pressure-energy columns,
    // the committed report's `default` and `pe` rows (figures/hard_cases.md,
    // which `sph report --out figures` wrote; no run: it takes minutes).
    const std::string book = slurp(fs::path(SPH_SOURCE_DIR) / "worksheet" / "11_pressure_energy.md");
    CHECK(book.find("build/bin/sph report --out figures") != std::string::npos);
    const auto committed = table_rows(slurp(fs::path(SPH_SOURCE_DIR) / "figures" / "hard_cases.md"));
    REQUIRE(!committed.empty());
    const auto& header = committed.front();
    const auto column = [&](const std::string& name) {
        const auto it = std::find(header.begin(), header.end(), name);
        REQUIRE_MESSAGE(it != header.end(), "the report has no column " << name);
        return std::size_t(it - header.begin());
    };
    // The book's row, the preset, and the report's columns its cells quote.
    const std::tuple<std::string, std::string, std::vector<std::string>> rows[] = {
        {"worksheet (1000): L1 / blip", "worksheet", {"L1, middle 80 %", "contact blip"}},
        {"Sod (800): L1 / blip", "sod", {"L1, middle 80 %", "contact blip"}},
        {"strong shock (800): L1 / blip", "strong_shock", {"L1, middle 80 %", "contact blip"}},
        {"stationary contact (1000): blip", "stationary_contact", {"contact blip"}},
        {"LeBlanc (500): shock / eps behind it", "leblanc", {"shock position", "eps behind shock"}},
    };
    int checked = 0;
    for (const auto& [label, preset, columns] : rows) {
        INFO("the book's row: " << label);
        const auto book_rows = table_rows(book);
        const auto it = std::find_if(book_rows.begin(), book_rows.end(), [&](const auto& r) { return r[0] == label; });
        REQUIRE(it != book_rows.end());
        REQUIRE(it->size() >= 4);
        for (const auto& [cell, scheme] : {std::pair{(*it)[2], "default"}, std::pair{(*it)[3], "pe"}}) {
            const auto r = std::find_if(committed.begin(), committed.end(), [&](const auto& x) {
                return x.size() > 1 && x[0] == preset && x[1] == scheme;
            });
            REQUIRE_MESSAGE(r != committed.end(), "the report has no " << scheme << " row of " << preset);
            const auto quoted = numbers_in(cell);
            REQUIRE(quoted.size() == columns.size());
            for (std::size_t k = 0; k < columns.size(); ++k) {
                const auto reported = numbers_in((*r)[column(columns[k])]);
                INFO("book: " << cell << ", report's " << columns[k] << ": " << (*r)[column(columns[k])]);
                REQUIRE(reported.size() == 1);
                CHECK(std::abs(std::stod(reported[0]) - std::stod(quoted[k])) <= half_unit(quoted[k]) * (1 + 1e-9));
                ++checked;
            }
        }
    }
    CHECK(checked == 18);   // five rows, both columns: 2 + 2 + 2 + 1 + 2 cells each
}

TEST_CASE("lesson 10: near vacuum without and with sph_in_rarefactions, from the runs, their CSVs and the report") {
    // The book's commands for the option: sph run's L1(rho) on near_vacuum
    // and Sod and on worksheet_godunov, and from near_vacuum's CSVs the eps
    // of the particle nearest x = 0 against its exact eps (the report's
    // measure of the centre). Of its table, the column without the option
    // is the committed report's gsph rows (checked here against it, no
    // run); the column with it comes from a report run, left out for its
    // cost, as the README's report is.
    const std::string book = slurp(fs::path(SPH_SOURCE_DIR) / "worksheet" / "10_godunov.md");
    const auto squeeze = spaces_made_one;
    const std::string L1 = R"(L1\(rho\) = ([0-9.e-]+))";
    const char* vacuum_context = "print L1(ρ) 5.354e-4 without it and 3.297e-4 with it";
    const char* centre_context = "has ε +148.2 %\nand −1.7 % from its exact value";
    const char* others_context = "first command below, the centre's ε is +149.6 %, +148.6 % and +163.7 %.";
    const struct {
        std::string physics, csv, L1, centre;   // no L1: the book quotes the centre alone
        const char* context;
    } runs[] = {{"physics={scheme=\"gsph\"}", "off.csv", "5.354e-4", "+148.2", centre_context},
                {"physics={scheme=\"gsph\", sph_in_rarefactions=true}", "on.csv", "3.297e-4", "-1.7", centre_context},
                {"physics={scheme=\"gsph\", cfl=0.1}", "cfl.csv", "", "+149.6", others_context},
                {"physics={scheme=\"gsph\", energy_update=\"trapezoid\"}", "trapezoid.csv", "", "+148.6", others_context},
                {"physics={scheme=\"gsph\", order=1}", "first.csv", "", "+163.7", others_context}};
    for (const auto& r : runs) {
        const std::string command = "sph run near_vacuum --set '" + r.physics + "' --csv " + r.csv;
        if (r.L1.empty()) {
            run(command + " --quiet");
        } else {
            CHECK_MESSAGE(book.find("build/bin/" + command + "\n") != std::string::npos,
                          "the book no longer gives " << command);
            check_quotes(command + " --quiet", {{"10_godunov.md", vacuum_context, r.L1, L1}});
        }
        const auto csv = sph::test::read_csv(sph::test::work_dir() / r.csv);
        REQUIRE(csv.header.rfind("x,rho,v,eps,P,h,m,rho_exact,v_exact,P_exact,eps_exact", 0) == 0);
        double nearest = 1e300, centre = NAN;
        for (const auto& row : csv.values) {   // x, ..., eps (3), ..., eps_exact (10)
            REQUIRE(row.size() >= 11);
            if (std::abs(row[0]) < nearest) { nearest = std::abs(row[0]); centre = 100 * (row[3] / row[10] - 1); }
        }
        INFO("the centre's eps: quoted " << r.centre << " %, the CSV gives " << centre << " %");
        CHECK(squeeze(book).find(squeeze(r.context)) != std::string::npos);
        CHECK(std::abs(centre - std::stod(r.centre)) <= half_unit(r.centre) * (1 + 1e-9));
    }
    const char* sod_context = "give L1(ρ) 9.739e-4 and 1.102e-3.";
    for (const auto& [physics, number] : {std::pair<std::string, std::string>{"physics={scheme=\"gsph\"}", "9.739e-4"},
                                          {"physics={scheme=\"gsph\", sph_in_rarefactions=true}", "1.102e-3"}}) {
        const std::string command = "sph run sod --set '" + physics + "'";
        CHECK_MESSAGE(book.find("build/bin/" + command + "\n") != std::string::npos, "the book no longer gives " << command);
        check_quotes(command + " --quiet", {{"10_godunov.md", sod_context, number, L1}});
    }
    check_quotes("sph run worksheet_godunov --quiet --set physics.sph_in_rarefactions=true", {
        {"10_godunov.md", "--set physics.sph_in_rarefactions=true`) gives 9.068e-4", "9.068e-4", L1},
    });
    CHECK(squeeze(book).find("`build/bin/sph run worksheet_godunov --set physics.sph_in_rarefactions=true`) gives "
                             "9.068e-4") != std::string::npos);

    // LeBlanc at N = 800: L1 and steps as printed, and the least h of each CSV.
    const char* leblanc_context = "give L1(ρ) 6.181e-4 in 11480 steps and 7.161e-4 in 18752: with the option";
    const char* h_context = "h down to 1.45e-4 where without it no particle's\nh is below 1.69e-3";
    CHECK(book.find(h_context) != std::string::npos);
    for (const auto& [physics, csv_name, number, steps, least_h] :
         {std::tuple<std::string, std::string, std::string, std::string, std::string>{
              "physics={scheme=\"gsph\"}", "lb_off.csv", "6.181e-4", "11480", "1.69e-3"},
          {"physics={scheme=\"gsph\", sph_in_rarefactions=true}", "lb_on.csv", "7.161e-4", "18752", "1.45e-4"}}) {
        const std::string command = "sph run leblanc --n 800 --set '" + physics + "' --csv " + csv_name;
        CHECK_MESSAGE(book.find("build/bin/" + command + "\n") != std::string::npos, "the book no longer gives " << command);
        check_quotes(command + " --quiet", {{"10_godunov.md", leblanc_context, number, L1},
                                            {"10_godunov.md", leblanc_context, steps, R"(, ([0-9]+) steps)"}});
        const auto csv = sph::test::read_csv(sph::test::work_dir() / csv_name);
        double h_min = 1e300;
        for (const auto& row : csv.values) {   // x, rho, v, eps, P, h, ...
            REQUIRE(row.size() >= 6);
            h_min = std::min(h_min, row[5]);
        }
        INFO("the least h: quoted " << least_h << ", the CSV gives " << h_min);
        CHECK(std::abs(h_min - std::stod(least_h)) <= half_unit(least_h) * (1 + 1e-9));
    }

    // The table's column without the option: the committed report's gsph rows.
    const auto report = table_rows(slurp(fs::path(SPH_SOURCE_DIR) / "figures" / "hard_cases.md"));
    REQUIRE(!report.empty());
    const auto& header = report.front();
    const auto cell = [&](const std::string& preset, const std::string& column) {
        const auto c = std::find(header.begin(), header.end(), column);
        REQUIRE_MESSAGE(c != header.end(), "the report has no column " << column);
        const auto row = std::find_if(report.begin(), report.end(), [&](const auto& r) {
            return r.size() == header.size() && r[0] == preset && r[1] == "gsph";
        });
        REQUIRE_MESSAGE(row != report.end(), "the report has no gsph row of " << preset);
        return (*row)[std::size_t(c - header.begin())];
    };
    const struct {
        const char* row;        // the book's row, up to its first column of numbers
        const char* preset;
        std::vector<const char*> columns;
    } rows[] = {
        {"| near_vacuum (800): L1 / ε at centre | ", "near_vacuum", {"L1, middle 80 %", "eps at centre"}},
        {"| leblanc (500): L1 / shock / ε behind it | ", "leblanc", {"L1, middle 80 %", "shock position", "eps behind shock"}},
        {"| sod (800): L1 | ", "sod", {"L1, middle 80 %"}},
        {"| worksheet_accurate's and worksheet_godunov's tube (1000): L1 | ", "worksheet_godunov", {"L1, middle 80 %"}},
    };
    for (const auto& r : rows) {
        INFO("the book's row: " << r.row);
        const auto at = book.find(r.row);
        REQUIRE(at != std::string::npos);
        const std::string rest = book.substr(at + std::strlen(r.row));
        const auto quoted = numbers_in(rest.substr(0, rest.find(" | ")));
        REQUIRE(quoted.size() == r.columns.size());
        for (std::size_t k = 0; k < quoted.size(); ++k) {
            const auto reported = numbers_in(cell(r.preset, r.columns[k]));
            INFO("book: " << quoted[k] << ", report: " << (reported.empty() ? "" : reported.front()));
            REQUIRE(reported.size() == 1);
            CHECK(std::abs(std::stod(reported[0]) - std::stod(quoted[k])) <= half_unit(quoted[k]) * (1 + 1e-9));
        }
    }
}

TEST_CASE("the book's speed section quotes the committed report (sph bench --out figures), and the README points to it") {
    // A project guard (no run: the full report takes too long for a test).
    // The section's table of rows must be the report's rows, character for
    // character: N = 1000 and the largest N of each of the eleven variants.
    // Its summary table quotes the report's summary: every quoted phrase
    // ("...") of it must be in the report as written, so that a report
    // made again and not copied into the book, or a book edited away from
    // the report, fails here.
    const std::string book = slurp(fs::path(SPH_SOURCE_DIR) / "worksheet" / "speed.md");
    const std::string report = slurp(fs::path(SPH_SOURCE_DIR) / "figures" / "speed_vs_error.md");
    const auto from = book.find("## The committed report");
    REQUIRE(from != std::string::npos);
    const std::string section = book.substr(from, book.find("\n## ", from + 1) - from);
    int rows = 0, quotes = 0;
    for (const auto& line : table_rows(section)) {
        if (line.size() == 9) {   // a row of the report's table
            if (line.front() == "variant") continue;
            std::string row = "|";
            for (const auto& cell : line) row += " " + cell + " |";
            CHECK_MESSAGE(report.find(row) != std::string::npos, "not a row of the report: " << row);
            ++rows;
        } else if (line.size() == 2 && line.front() != "what") {   // the summary's table: what | "quoted" ...
            const std::string& cell = line[1];
            for (std::size_t open = cell.find('"'); open != std::string::npos; open = cell.find('"', open + 1)) {
                const auto close = cell.find('"', open + 1);
                REQUIRE(close != std::string::npos);
                const std::string quoted = cell.substr(open + 1, close - open - 1);
                CHECK_MESSAGE(report.find(quoted) != std::string::npos, "the report does not say: " << quoted);
                ++quotes;
                open = close;
            }
        }
    }
    CHECK(rows == 22);      // N = 1000 and the largest N of eleven variants
    CHECK(quotes >= 12);    // the summary's lines, each quoted
    const std::string readme = slurp(fs::path(SPH_SOURCE_DIR) / "README.md");
    CHECK(readme.find("(worksheet/speed.md#the-committed-report)") != std::string::npos);
}

TEST_CASE("the book's code is the code: every quoted block is in the file it names, whitespace aside") {
    // Each fenced code block of the book in C++ says on its opening line
    // which file it quotes (```cpp lessons/03_pressure/pressure.cpp); its
    // text, with every run of whitespace made one space, must appear in that
    // file, so treated. An edit of the code that the book does not follow
    // fails here, and so does a C++ block that names no file.
    const auto squeeze = [](const std::string& text) {
        std::string out;
        for (const char c : text) {
            if (std::isspace(static_cast<unsigned char>(c))) {
                if (!out.empty() && out.back() != ' ') out += ' ';
            } else {
                out += c;
            }
        }
        while (!out.empty() && out.back() == ' ') out.pop_back();
        return out;
    };
    int blocks = 0;
    std::vector<fs::path> pages{fs::path(SPH_SOURCE_DIR) / "README.md"};
    for (const auto& entry : fs::directory_iterator(fs::path(SPH_SOURCE_DIR) / "worksheet"))
        if (entry.path().extension() == ".md") pages.push_back(entry.path());
    for (const auto& page : pages) {
        std::istringstream in(slurp(page));
        std::string line, quoted, file;
        bool inside = false, cpp = false;
        int opened = 0, number = 0;
        while (std::getline(in, line)) {
            ++number;
            if (line.rfind("```", 0) != 0) {
                if (inside) quoted += line + "\n";
                continue;
            }
            if (!inside) {   // an opening fence: ```LANG [FILE]
                std::istringstream info(line.substr(3));
                std::string language;
                info >> language >> file;
                cpp = language == "cpp";
                inside = true;
                opened = number;
                quoted.clear();
                continue;
            }
            inside = false;
            if (!cpp) continue;
            INFO(page.filename().string() << ":" << opened << " quotes " << (file.empty() ? "(no file named)" : file));
            ++blocks;
            REQUIRE_MESSAGE(!file.empty(), "a C++ block must name the file it quotes");
            const fs::path source = fs::path(SPH_SOURCE_DIR) / file;
            REQUIRE_MESSAGE(fs::exists(source), "no such file");
            CHECK_MESSAGE(squeeze(slurp(source)).find(squeeze(quoted)) != std::string::npos,
                          "not in the file, as quoted:\n" << quoted);
        }
        CHECK_MESSAGE(!inside, page.filename().string() << ": a code block is not closed");
    }
    MESSAGE(blocks << " quoted blocks checked");
    CHECK(blocks >= 8);   // lessons 01-07 and 10 quote their functions, lesson 06 its model
}

}  // TEST_SUITE

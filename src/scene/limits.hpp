// Every limit on what sph reads and does, in one place: the ranges of a
// scene's keys (the loader's checks and messages are made from this table),
// the bounds on the files it reads, and the size of a run it starts without
// being told --yes. scenes/README.md's table of limits is made from the same
// values (limits_markdown(), and a test holds the README to it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "io/csv.hpp"
#include "io/input_file.hpp"

namespace sph {

// The most particles a scene may have (n, --n).
constexpr int max_particles = 1'000'000;

// A state needs particles enough to be itself: with fewer than 8, none of
// its particles has a kernel (2h: 2 to 4 spacings at the default and the
// worksheet's h) that lies within it, and the run follows a handful of
// particles instead of the gas (at a density ratio of 750 with equal-mass
// particles, n = 100 gives one state a single particle, and a run of a great
// many steps).
constexpr int min_particles_per_state = 8;

// A key's range, [lo, hi] or (lo, hi]. A state's keys are written
// "STATE.rho": they hold for left, middle and right alike.
struct KeyRange {
    const char* key;
    double lo, hi;
    bool lo_open = false;
    bool integer = false;
    std::string note = "";   // when it applies, or what else holds
};

// What the solver is built for, in any units: densities, pressures and
// energies within 24 decades (a state with P = 0 or eps = 0 carries no
// sound, and the exact solution's wave speeds would be 0/0: refused, not
// modelled as vacuum), speeds up to 1e6, lengths and times up to 1e6;
// beyond them sums and sound speeds overflow or lose all their digits.
// gamma: nearer 1 the exact solution's 2 / (gamma - 1) terms lose their
// digits. The rest are the ranges in which the lessons' methods work.
inline const std::vector<KeyRange> key_ranges = {
    {"gamma", 1.01, 10.0},
    {"t_end", 0.0, 1e6, true},
    {"n", 16, double(max_particles), false, true,
     "and at least " + std::to_string(min_particles_per_state) + " particles in each state"},
    {"domain", -1e6, 1e6, false, false, "both ends"},
    {"x0", -1e6, 1e6},
    {"x1", -1e6, 1e6},
    {"STATE.rho", 1e-12, 1e12, false, false, "STATE: left, right and middle"},
    {"STATE.v", -1e6, 1e6, false, false, "default 0"},
    {"STATE.P", 1e-12, 1e12, false, false, "P or eps, not both"},
    {"STATE.eps", 1e-12, 1e12},
    {"physics.alpha", 0.0, 10.0},
    {"physics.beta", 0.0, 20.0},
    {"physics.cfl", 0.0, 1.0, true},
    {"physics.h_over_dx", 0.5, 10.0, false, false, "with smoothing = \"fixed\""},
    // Where h follows the density, h = h_over_dx m/rho has no solution below
    // the kernel's own share of the sum (m W(0, h): 2/3 m/h for M4); 1 leaves room.
    {"physics.h_over_dx", 1.0, 10.0, false, false, "where h follows rho (every other smoothing)"},
    {"physics.conductivity", 0.0, 10.0},
    {"physics.alpha_min", 0.0, 10.0, false, false, "and at most alpha when the switch is on"},
    {"physics.sigma", 0.0, 10.0, true},
    {"physics.max_steps", 1, 1e9, false, true},
};

// The range of a key (the first entry with that key and, where two have
// it, that note); throws std::logic_error for a key the table lacks.
const KeyRange& range_of(const std::string& key, const std::string& note = "");

// "[1.01, 10]", "(0, 1e+06]", "[16, 1000000]": as the messages give a range.
std::string range_text(const KeyRange& r);

// A scene's name: its outputs' file names are made from it.
constexpr std::size_t max_name_length = 64;
// Output times: each is a CSV and a figure under --out.
constexpr std::size_t max_outputs = 1000;

// A scene file: a few dozen lines, or a few thousand with a long list of
// outputs; read whole, so the bytes are what bounds its memory.
constexpr InputLimits scene_file_limits{.max_bytes = std::uintmax_t(1) << 20, .max_lines = 10'000,
                                        .max_line_length = std::size_t(1) << 20};
// How deep a scene's keys and values may nest, counted before toml++ reads
// the text (its own limit counts arrays and inline tables, not the parts of
// a dotted key, and enough of those overflow its stack): each part of a
// dotted key or a table's header is a level, and so is each array or inline
// table. A scene's deepest is 2 (physics.alpha, left = { rho = 1 }).
constexpr int max_nesting = 8;

// A CSV read by sph compare and --reference: at most a run's CSV of the
// most particles and a header (sph run --csv writes 11 columns of %.9g, 187
// bytes a row at most, so 1e6 rows are under 187 MB), 16 columns, 1024
// bytes a line (16 values of 24 characters, %.17g's longest, and commas);
// values within 1e100, so that the distance of two runs and the figure's
// sums cannot overflow (the solver's own stay below 1e13).
constexpr CsvLimits csv_limits{
    .file = {.max_bytes = std::uintmax_t(256) << 20, .max_lines = std::size_t(max_particles) + 1, .max_line_length = 1024},
    .max_columns = 16,
    .max_magnitude = 1e100};

// A --reference line on a figure: past this many rows it is drawn from
// this many equal stretches of x (each its first, last, least and greatest
// rows), a few per pixel of a panel; the course's reference has 6400 rows.
constexpr std::size_t reference_drawn_whole = 20'000;
constexpr std::size_t reference_drawn_stretches = 4000;

// The CSV that sph bench --replot reads back (speed_vs_error.csv): a row
// for each variant and N, about a hundred.
constexpr InputLimits bench_csv_limits{.max_bytes = std::uintmax_t(1) << 20, .max_lines = 10'000, .max_line_length = 1024};

// A run is refused (exit 2, naming the limit) past any of these, unless the
// command says --yes: the files it would write, their bytes (estimated),
// and its time (estimated from its steps at the speed report's cost).
constexpr std::size_t max_files_without_yes = 250;
constexpr double max_bytes_without_yes = 2.0 * (1 << 30);   // 2 GiB
constexpr double max_seconds_without_yes = 1800;            // 30 minutes

// scenes/README.md's section of limits, as a Markdown table.
std::string limits_markdown();

}  // namespace sph

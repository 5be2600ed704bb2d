// The progress bar of `sph run`.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace sph_cli {

// Progress on stderr: a bar, the simulated time and an estimate of the time
// left; only on a terminal, only once the run has lasted a second.
class Progress {
public:
    Progress(double t_end, bool enabled) : t_end_(t_end), enabled_(enabled && ::isatty(2)) {}
    void update(double t) {
        if (!enabled_) return;
        const double elapsed = seconds_since(start_);
        if (elapsed < 1.0 || seconds_since(last_) < 0.1) return;
        last_ = clock::now();
        const double f = std::clamp(t / t_end_, 0.0, 1.0);
        const int filled = int(f * 30);
        const double left = f > 0 ? elapsed * (1 - f) / f : 0;
        std::fprintf(stderr, "\r[%.*s%*s] t = %.4g / %.4g, about %.0f s left  ", filled,
                     "##############################", 30 - filled, "", t, t_end_, left);
        shown_ = true;
    }
    // Clears the bar (before the summary line is printed).
    void finish() {
        if (shown_) std::fprintf(stderr, "\r\033[K");
        shown_ = false;
    }
    ~Progress() { finish(); }

private:
    using clock = std::chrono::steady_clock;
    static double seconds_since(clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); }
    double t_end_;
    bool enabled_, shown_ = false;
    clock::time_point start_ = clock::now(), last_ = start_;
};

}  // namespace sph_cli

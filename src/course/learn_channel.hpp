// Lesson 01 (support): how a program that ./learn runs tells it how far it
// got, so that a verdict never rests on an exit status alone.
//
// ./learn runs the learner's checks and lesson programs with
//
//   SPH_LEARN_CHANNEL=IN,OUT
//
// two file descriptors: IN a pipe holding a token made for this one run,
// OUT a pipe that ./learn reads. The program takes the token (read once,
// first thing, then IN is closed and the variable removed from its
// environment) and writes each record to OUT as one line, "TOKEN KIND
// TEXT". ./learn takes a verdict only from the record "TOKEN end ...",
// written after the last check ran (or after the figures were drawn), and
// only if the program then exits with the status that record names. A
// learner's function that calls exit(), crashes, or prints the checks' own
// lines cannot write it: it has neither the token nor the descriptor (closed
// on exec). Run by hand, without the variable, nothing is recorded.
//
// While the channel is open the program's stdout is line-buffered, so that
// what the learner's code printed before a crash is not lost in a buffer.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include <fcntl.h>
#include <unistd.h>

namespace sph::course {

class LearnChannel {
public:
    // The channel of this run: opened by the first call.
    static LearnChannel& get() {
        static LearnChannel channel;
        return channel;
    }

    bool open() const { return out_ >= 0; }

    // One record, "TOKEN KIND TEXT", in one write (a pipe keeps a write of
    // less than PIPE_BUF bytes whole); line breaks in the text become spaces.
    void record(std::string_view kind, std::string_view text = {}) const {
        if (out_ < 0) return;
        std::string line = token_ + " " + std::string(kind);
        if (!text.empty()) line += " " + std::string(text.substr(0, 2000));
        for (char& c : line)
            if (c == '\n' || c == '\r') c = ' ';
        line += '\n';
        std::fflush(stdout);   // what the program printed before this record, first
        for (std::size_t done = 0; done < line.size();) {
            const ssize_t n = ::write(out_, line.data() + done, line.size() - done);
            if (n <= 0) return;
            done += static_cast<std::size_t>(n);
        }
    }

private:
    LearnChannel() {
        const char* value = std::getenv("SPH_LEARN_CHANNEL");
        if (value == nullptr) return;
        int in = -1, out = -1;
        const bool parsed = std::sscanf(value, "%d,%d", &in, &out) == 2;
        ::unsetenv("SPH_LEARN_CHANNEL");
        if (!parsed || in < 0 || out < 0) return;
        char buffer[128];
        for (ssize_t n; token_.size() < 64 && (n = ::read(in, buffer, sizeof buffer)) > 0;) token_.append(buffer, static_cast<std::size_t>(n));
        ::close(in);
        while (!token_.empty() && (token_.back() == '\n' || token_.back() == ' ')) token_.pop_back();
        if (token_.empty()) return;   // taken before us: record nothing, and ./learn sees no end
        ::fcntl(out, F_SETFD, FD_CLOEXEC);
        std::setvbuf(stdout, nullptr, _IOLBF, 0);
        out_ = out;
    }

    int out_ = -1;
    std::string token_;
};

}  // namespace sph::course

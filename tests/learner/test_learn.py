#!/usr/bin/python3
"""./learn under hostile learner code (label learner; issue 42): a guard of
the project, not a judge of a learner. Each case puts a learner's files that
loop, crash, exit, print, write files or are saved during a run into a clone
of the course whose path has a space, runs ./learn as a learner would, and
checks what it says and does: the verdict is for the bytes on disk, never
"done" for code that did not finish its checks, every failure named with
where it happened, nothing of the learner's lost, nothing of the course's
touched.

  test_learn.py setup SOURCE WORK   copies the course at SOURCE (its files git
                                    knows, as they are on disk) into
                                    WORK/clone with space/, configures its
                                    build/ and builds the learner's targets
                                    of lessons 01-02, once for every case
  test_learn.py case NAME WORK      one case, on that clone
  test_learn.py list                the cases

A case prints what it ran, how long ./learn took to answer and the first
line it printed, then PASS or FAIL and why. It exits 0, 1 (a failure), or
77 (it cannot run here: said why). The cases share the clone's build, one
at a time (ctest's RESOURCE_LOCK); each starts from the learner's files it
writes itself. Hangs are cut short by ./learn's own limits, set through the
environment (SPH_LEARN_CHECK_SECONDS, SPH_LEARN_FIGURES_SECONDS), so that no
case waits a minute for a hang.
"""

import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

SKIP = 77


class Failed(Exception):
    pass


def expect(condition, why):
    if not condition:
        raise Failed(why)


class Clone:
    def __init__(self, work):
        self.work = os.path.abspath(work)
        self.root = os.path.join(self.work, "clone with space")
        self.build = os.path.join(self.root, "build")

    def path(self, relative):
        return os.path.join(self.root, relative)

    def read(self, relative):
        with open(self.path(relative), encoding="utf-8") as f:
            return f.read()

    def write(self, relative, text, mtime=None):
        path = self.path(relative)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        if mtime is not None:
            os.utime(path, (mtime, mtime))

    def fresh(self):
        """No learner's files, no backups, no figures or runs of theirs: as
        before a learner's first ./learn (the build stays)."""
        for folder in os.listdir(self.path("lessons")):
            for name in os.listdir(self.path(f"lessons/{folder}")) if os.path.isdir(self.path(f"lessons/{folder}")) else []:
                if name == "yours" or name.startswith("yours.backup-"):
                    shutil.rmtree(self.path(f"lessons/{folder}/{name}"))
        for name in ("figures", "run", "last_checked"):
            target = os.path.join(self.build, "yours", name)
            if os.path.isdir(target):
                shutil.rmtree(target)
            elif os.path.lexists(target):
                os.unlink(target)

    def git_status(self):
        return subprocess.run(["git", "-C", self.root, "status", "--porcelain", "--untracked-files=all"],
                              stdout=subprocess.PIPE, text=True, check=True).stdout


class Ran:
    def __init__(self, status, output, seconds, timed_out):
        self.status, self.output, self.seconds, self.timed_out = status, output, seconds, timed_out

    def first_line(self):
        for line in self.output.split("\n"):
            if line.strip():
                return line
        return "(nothing)"

    def show(self):
        return f"(status {self.status}{', cut at its time limit' if self.timed_out else ''}, {self.seconds:.1f} s)\n" + tail(self.output)


def tail(text, lines=25):
    kept = text.rstrip("\n").split("\n")
    cut = kept[-lines:]
    return ("  [...]\n" if len(kept) > lines else "") + "\n".join("  > " + l[:300] for l in cut)


def learn(clone, *arguments, env=None, timeout=120, cwd=None, program=None):
    """Runs ./learn (or `program`) as a learner would, its own session, the
    output read whole; a run longer than `timeout` is ended and says so."""
    environment = dict(os.environ)
    for name in ("SPH_LEARN_CHECK_SECONDS", "SPH_LEARN_FIGURES_SECONDS", "SPH_LEARN_MEMORY_MB"):
        environment.pop(name, None)
    environment.update(env or {})
    started = time.monotonic()
    process = subprocess.Popen([program or clone.path("learn"), *arguments], cwd=cwd or clone.root, env=environment,
                               stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               start_new_session=True)
    timed_out = False
    try:
        output, _ = process.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        timed_out = True
        os.killpg(process.pid, signal.SIGKILL)
        output, _ = process.communicate()
    return Ran(process.returncode, output.decode("utf-8", errors="replace"), time.monotonic() - started, timed_out)


def learner_processes(clone):
    """The processes running one of the clone's learner programs (build/yours/bin/)."""
    found = []
    folder = os.path.join(clone.build, "yours", "bin") + "/"
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            exe = os.readlink(f"/proc/{pid}/exe")
        except OSError:
            continue
        if exe.startswith(folder):
            found.append((int(pid), exe[len(folder):]))
    return found


def wait_for(condition, seconds, step=0.1):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        value = condition()
        if value:
            return value
        time.sleep(step)
    return condition()


# ---------------------------------------------------------------- the learner's files

def kernel(clone, change=None, before_namespace="", includes=""):
    """Lesson 01's kernel.cpp as a learner might write it: the reference's,
    with `change` (text put first in W's body) and code before the namespace."""
    text = clone.read("lessons/01_kernel/kernel.cpp")
    anchor = "    const double q = std::abs(r) / h;\n    if (q < 1.0) return 2.0 / (3.0 * h) * (1.0"
    expect(text.count(anchor) == 1, "lessons/01_kernel/kernel.cpp: W's first line is not where the cases expect it")
    if change:
        text = text.replace(anchor, change + "\n" + anchor)
    if includes:
        text = text.replace("#include <cmath>\n", "#include <cmath>\n" + includes, 1)
    if before_namespace:
        text = text.replace("namespace sph::plain {", before_namespace + "\nnamespace sph::plain {", 1)
    return text


def wrong_kernel(clone):
    """The catalogue's 1/h in front instead of 2/(3h)."""
    text = clone.read("lessons/01_kernel/kernel.cpp")
    expect(text.count("return 2.0 / (3.0 * h) *") == 2, "lessons/01_kernel/kernel.cpp: W's factor is not where the cases expect it")
    return text.replace("return 2.0 / (3.0 * h) *", "return 1.0 / h *")


def density(clone):
    return clone.read("lessons/02_density/density.cpp")


KERNEL = "lessons/01_kernel/yours/kernel.cpp"
DENSITY = "lessons/02_density/yours/density.cpp"


def done(ran, lesson):
    return re.search(rf"^lesson {lesson}: done\b", ran.output, re.M) is not None


def listed(ran, lesson):
    m = re.search(rf"^  lesson {lesson}  \S+\s+(.*)$", ran.output, re.M)
    return m.group(1) if m else ""


# ---------------------------------------------------------------- the cases
# Each returns the run whose time and first line the table gives.

def case_content(clone):
    """1. The bytes on disk decide, not the times: a backup put back with mv
    (older than the objects built since) is judged as it is."""
    clone.fresh()
    clone.write(KERNEL, kernel(clone))
    first = learn(clone, "01")
    expect(done(first, "01"), "the reference's own kernel, as the learner's, is not done:\n" + first.show())
    ran = learn(clone, "reset", "01")
    m = re.search(r"now in (lessons/01_kernel/yours\.backup-[^ ]+)/$", ran.output, re.M)
    expect(m, "reset did not say where the files went:\n" + ran.show())
    backup = m.group(1)
    blank = learn(clone, "01")
    expect("is not written yet" in blank.output, "the blank copy is not 'not written yet':\n" + blank.show())
    os.rename(clone.path(f"{backup}/kernel.cpp"), clone.path(KERNEL))   # mv keeps the old time
    ran = learn(clone, "01")
    expect(done(ran, "01") and "not written yet" not in ran.output,
           "the file put back with mv (a written W, older than the objects) is not judged as written:\n" + ran.show())
    return ran


def case_watch(clone):
    """2 and 13 (clear). watch moves on after a fix, sees a save that does
    not compile, and sees a save made while a run is under way; it never
    wipes the scrollback; a TERM ends it and everything it ran."""
    clone.fresh()
    clone.write(KERNEL, wrong_kernel(clone))
    fake = os.path.join(clone.work, "fake-bin")
    os.makedirs(fake, exist_ok=True)
    with open(os.path.join(fake, "clear"), "w") as f:
        f.write("#!/bin/sh\necho CLEAR-WAS-CALLED\nprintf '\\033[3J'\n")
    os.chmod(os.path.join(fake, "clear"), 0o755)
    log_path = os.path.join(clone.work, "watch.log")
    log = open(log_path, "wb")
    env = dict(os.environ, PATH=fake + ":" + os.environ["PATH"])
    started = time.monotonic()
    process = subprocess.Popen([clone.path("learn"), "watch"], cwd=clone.root, env=env, stdin=subprocess.DEVNULL,
                               stdout=log, stderr=subprocess.STDOUT, start_new_session=True)

    def output():
        with open(log_path, encoding="utf-8", errors="replace") as f:
            return f.read()

    def rounds():
        return output().count("== watching")

    def last_round():
        text = output()
        parts = text.split("== watching")
        return parts[-2] if len(parts) >= 2 else ""

    try:
        expect(wait_for(lambda: rounds() >= 1, 90), "watch's first round never ended:\n" + tail(output()))
        first = Ran(None, output(), time.monotonic() - started, False)
        expect("W(0, h) is 1/h" in last_round(), "watch's first round does not show the wrong factor:\n" + tail(output()))
        clone.write(KERNEL, kernel(clone))
        expect(wait_for(lambda: rounds() >= 2, 90), "watch did not see the fix:\n" + tail(output()))
        second = last_round()
        expect("lesson 01: done" in second and "== lesson 02" in second and "is 1/h" not in second,
               "after the fix, watch's round does not show lesson 01 done and lesson 02 next (or still shows the old failure):\n" + tail(second))
        clone.write(KERNEL, kernel(clone).replace("const double q = std::abs(r) / h;", "const double q = std::abs(r) / h", 1))
        expect(wait_for(lambda: rounds() >= 3, 90), "watch did not see a save that does not compile:\n" + tail(output()))
        expect("does not compile" in last_round(), "watch's round after a save that does not compile does not say so:\n" + tail(last_round()))
        # A save while the round runs: a fix, then (the round under way)
        # the wrong factor again; the last round must judge that.
        clone.write(KERNEL, kernel(clone))
        wait_for(lambda: learner_processes(clone) or rounds() >= 4, 30, 0.02)
        clone.write(KERNEL, wrong_kernel(clone))

        def settled():
            n = rounds()
            return n >= 4 and "W(0, h) is 1/h" in last_round()
        expect(wait_for(settled, 90), "watch's last round does not judge the save made during the run before it:\n" + tail(output()))
        expect("CLEAR-WAS-CALLED" not in output() and "\x1b[3J" not in output(), "watch wiped the scrollback (clear)")
        os.kill(process.pid, signal.SIGTERM)
        try:
            process.wait(timeout=5)
        except subprocess.TimeoutExpired:
            raise Failed("watch did not end within 5 s of a TERM")
        wait_for(lambda: not learner_processes(clone), 2)
        expect(not learner_processes(clone), f"2 s after watch ended, learner programs still run: {learner_processes(clone)}")
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()
        log.close()
    return first


def case_configure(clone):
    """3. The course's configure reads neither the learner's files nor the
    backups: a yours/kernel.cpp that includes "../kernel.hpp", and a backup
    with it, leave `cmake -S . -B build` clean; ./learn still judges it."""
    clone.fresh()
    hostile = kernel(clone).replace('#include "lessons/01_kernel/kernel.hpp"', '#include "../kernel.hpp"', 1)
    clone.write(KERNEL, hostile)
    clone.write("lessons/01_kernel/yours.backup-20000101-000000/kernel.cpp", hostile)
    started = time.monotonic()
    configured = subprocess.run(["cmake", "-S", clone.root, "-B", clone.build], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    ran = Ran(configured.returncode, configured.stdout, time.monotonic() - started, False)
    expect(configured.returncode == 0, "the course's configure fails with a learner's file present:\n" + ran.show())
    judged = learn(clone, "01")
    expect(done(judged, "01"), "./learn does not judge the learner's file that includes \"../kernel.hpp\" (a correct W):\n" + judged.show())
    return ran


def case_exit(clone):
    """4. exit(0) in a learner's function is no pass."""
    clone.fresh()
    clone.write(KERNEL, kernel(clone, "    if (std::abs(r) > 1.4 * h) std::exit(0);", includes="#include <cstdlib>\n"))
    ran = learn(clone, "01")
    expect(not done(ran, "01") and "every lesson you write is done" not in ran.output and ran.status != 0,
           "exit(0) in W is called done:\n" + ran.show())
    expect(re.search(r"^lesson 01: your code ended the program \(exit status 0\) in check \d+/\d+, \"W on the second branch", ran.output, re.M),
           "the exit is not named, with its check:\n" + ran.show())
    return ran


SMALL_H = "    if (h < 0.1 && std::abs(r) > 1.9 * h) {{ {} }}"


def case_figures_hang(clone):
    """4. A W that hangs only at the program's smaller h: the figures step
    is stopped at its limit and named; no "done"."""
    clone.fresh()
    clone.write(KERNEL, kernel(clone, SMALL_H.format("for (volatile int k = 0;; ++k) {}")))
    ran = learn(clone, "01", env={"SPH_LEARN_FIGURES_SECONDS": "3"}, timeout=60)
    expect(not ran.timed_out, "./learn did not answer within 60 s (the figures' limit is 3 s):\n" + ran.show())
    expect(not done(ran, "01") and ran.status != 0, "a figures step that hangs ends in done:\n" + ran.show())
    expect(re.search(r"^lesson 01: your program ran longer than 3 s drawing the figures", ran.output, re.M),
           "the hang in the figures step is not named:\n" + ran.show())
    return ran


def case_figures_silent(clone):
    """4. A program that ends quietly (exit(0) in W at the program's h)
    without drawing its figures: no "done"."""
    clone.fresh()
    clone.write(KERNEL, kernel(clone, SMALL_H.format("std::exit(0);"), includes="#include <cstdlib>\n"))
    ran = learn(clone, "01")
    expect(not done(ran, "01") and ran.status != 0, "a program that ended before drawing is called done:\n" + ran.show())
    expect(re.search(r"^lesson 01: your program ended \(exit status 0\) before it had drawn its figures", ran.output, re.M),
           "the quiet end of the figures step is not named:\n" + ran.show())
    return ran


def case_disk_full(clone):
    """4. A full disk while drawing: named, no "done" (a 64 kB file system
    over build/yours/figures/, in a mount namespace of the case's own)."""
    clone.fresh()
    clone.write(KERNEL, kernel(clone))
    figures = os.path.join(clone.build, "yours", "figures")
    os.makedirs(figures, exist_ok=True)
    probe = subprocess.run(["unshare", "-m", "sh", "-c", 'mount -t tmpfs -o size=64k none "$0"', figures],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    if probe.returncode != 0:
        print("SKIP: cannot mount a small file system here (unshare -m and mount need root): "
              + probe.stdout.decode(errors="replace").strip())
        sys.exit(SKIP)
    # ./learn in the namespace, the small file system mounted there only.
    script = 'mount -t tmpfs -o size=64k none "$1" && exec "$0" 01'
    ran = learn(clone, "-m", "sh", "-c", script, clone.path("learn"), figures, program="unshare")
    expect(not done(ran, "01") and ran.status != 0, "a full disk while drawing ends in done:\n" + ran.show())
    expect(re.search(r"^lesson 01: drawing the figures failed: the disk is full", ran.output, re.M),
           "the full disk is not named:\n" + ran.show())
    return ran


def case_ctrl_c(clone):
    """5. Ctrl-C (SIGINT to the terminal's foreground group: ./learn's)
    stops a running check at once."""
    clone.fresh()
    clone.write(KERNEL, kernel(clone, "    if (std::abs(r) > 1.4 * h) for (volatile int k = 0;; ++k) {}"))
    started = time.monotonic()
    process = subprocess.Popen([clone.path("learn"), "01"], cwd=clone.root, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, start_new_session=True)
    try:
        running = wait_for(lambda: [p for p in learner_processes(clone) if p[1] == "check01"], 90, 0.05)
        expect(running, "the check never started")
        time.sleep(0.3)
        os.killpg(process.pid, signal.SIGINT)   # what the terminal does on Ctrl-C
        asked = time.monotonic()
        try:
            output, _ = process.communicate(timeout=5)
        except subprocess.TimeoutExpired:
            raise Failed("./learn still runs 5 s after Ctrl-C")
        left = wait_for(lambda: not learner_processes(clone), 1)
        expect(left, f"1 s after Ctrl-C the check still runs: {learner_processes(clone)}")
        stopped = time.monotonic() - asked
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()
        for pid, _ in learner_processes(clone):
            os.kill(pid, signal.SIGKILL)
    ran = Ran(process.returncode, output.decode(errors="replace"), time.monotonic() - started, False)
    expect(stopped < 2.0, f"the check ended {stopped:.1f} s after Ctrl-C")
    return ran


def case_crash(clone):
    """6. A segfault is named, with its check and the debugger's command."""
    clone.fresh()
    clone.write(KERNEL, kernel(clone, "    if (std::abs(r) > 1.4 * h) *(volatile int*)nullptr = 1;"))
    ran = learn(clone, "01")
    expect(re.search(r"^lesson 01: your code crashed \(SIGSEGV, a segmentation fault\) in check \d+/\d+, \"W on the second branch.*"
                     r"gdb -batch -ex run -ex bt \.\./\.\./bin/check01", ran.output, re.M),
           "the crash is not named with its check and the command for its file and line:\n" + ran.show())
    expect(not re.search(r"line \d+: +\d+ Segmentation fault", ran.output), "bash's raw crash line is shown:\n" + ran.show())
    return ran


def case_hang(clone):
    """7. A hang costs one time limit: the check runs once, the later lesson
    that calls the same W is not run, and the message fits lesson 01."""
    clone.fresh()
    counter = os.path.join(clone.work, "hang-count.txt")
    if os.path.exists(counter):
        os.unlink(counter)
    count = (f'    if (std::abs(r) > 1.4 * h) {{ if (FILE* f = std::fopen("{counter}", "a")) {{ std::fputs("run\\n", f); std::fclose(f); }}'
             ' for (volatile int k = 0;; ++k) {} }')
    clone.write(KERNEL, kernel(clone, count, includes="#include <cstdio>\n"))
    clone.write(DENSITY, density(clone))
    ran = learn(clone, env={"SPH_LEARN_CHECK_SECONDS": "3"}, timeout=150)
    expect(not ran.timed_out, "./learn did not answer within 150 s (the checks' limit is 3 s):\n" + ran.show())
    with open(counter) as f:
        runs = f.read().count("run")
    expect(runs == 1, f"the hanging check ran {runs} times (once is enough):\n" + ran.show())
    expect(re.search(r'^lesson 01: your code ran longer than 3 s in check \d+/\d+, "W on the second branch', ran.output, re.M),
           "the hang is not named with its check:\n" + ran.show())
    expect("time step" not in ran.output, "lesson 01's hang is blamed on a time step:\n" + ran.show())
    expect("not checked" in listed(ran, "02"), "lesson 02, which calls the same W, is run again:\n" + ran.show())
    return ran


def case_flood(clone):
    """8. 15 MB printed by a learner's function: cut, the cut said, and no
    copy of it kept."""
    clone.fresh()
    flood = ('    static bool once = false; if (!once) { once = true; for (int k = 0; k < 300000; ++k)'
             ' std::printf("%s\\n", "a line of a learner\'s debugging output, fifty bytes"); }')
    clone.write(KERNEL, kernel(clone, flood, includes="#include <cstdio>\n"))
    ran = learn(clone, "01")
    expect(len(ran.output) < 100_000, f"./learn printed {len(ran.output)} bytes:\n" + ran.show())
    expect(re.search(r"cut there", ran.output), "the cut is not said:\n" + ran.show())
    expect(done(ran, "01"), "the correct W that prints is not done:\n" + ran.show())
    for folder, _, names in os.walk(os.path.join(clone.build, "yours")):
        if "/bin" in folder or "/staged" in folder:
            continue
        for name in names:
            size = os.path.getsize(os.path.join(folder, name))
            expect(size < 2_000_000 or name == "build.log", f"{os.path.join(folder, name)} keeps {size} bytes")
    return ran


def case_reset(clone):
    """9. Three resets in one second, each after a change: every version
    is in a backup of its own, named as it is."""
    clone.fresh()
    versions = ["// version A\n", "// version B\n", "// version C\n"]
    first = None
    said = []
    for text in versions:
        clone.write(KERNEL, text + kernel(clone))
        ran = learn(clone, "reset", "01")
        first = first or ran
        expect(ran.status == 0, "reset failed:\n" + ran.show())
        m = re.search(r"now in (lessons/01_kernel/yours\.backup-[^ ]+)/$", ran.output, re.M)
        expect(m, "reset did not say where the files went:\n" + ran.show())
        said.append(m.group(1))
    expect(len(set(said)) == 3, f"the three backups are not three folders: {said}")
    for text, backup in zip(versions, said):
        path = clone.path(f"{backup}/kernel.cpp")
        expect(os.path.isfile(path) and clone.read(f"{backup}/kernel.cpp").startswith(text),
               f"{backup}/kernel.cpp does not hold {text.strip()}")
    expect("SPH_NOT_WRITTEN" in clone.read(KERNEL), "after the resets, yours/kernel.cpp is not the blank copy")
    return first


def case_blame(clone):
    """10. A lesson 02 file that does not compile is lesson 02's failure only."""
    clone.fresh()
    clone.write(KERNEL, kernel(clone))
    clone.write(DENSITY, density(clone).replace("p.rho[i] = p.m[i] * W(0.0, p.h[i]);", "p.rho[i] = p.m[i] * W(0.0, p.h[i])", 1))
    ran = learn(clone, "list")
    expect(listed(ran, "01") == "done", f"lesson 01 is '{listed(ran, '01')}', not done:\n" + ran.show())
    expect(listed(ran, "02") == "failing: does not compile", f"lesson 02 is '{listed(ran, '02')}':\n" + ran.show())
    return ran


def case_errors(clone):
    """11. The compiler's error is shown, not buried under warnings."""
    clone.fresh()
    deprecated = "[[deprecated(\"an old helper\")]] static double old_helper(double x) { return x; }\n"
    calls = " ".join("(void)old_helper(r);" for _ in range(9))
    broken = kernel(clone, "    " + calls, before_namespace=deprecated).replace(
        "const double q = std::abs(r) / h;", "const double q = std::abs(r) / h", 1)
    clone.write(KERNEL, broken)
    ran = learn(clone, "01")
    expect(re.search(r"lessons/01_kernel/yours/kernel\.cpp:\d+:\d+: error: expected .,. or .;. before", ran.output),
           "the missing ';' is not shown:\n" + ran.show())
    expect("warning:" not in ran.output and "deprecated" not in ran.output.split("error:")[0],
           "warnings are shown before the error:\n" + ran.show())
    expect(clone.root not in ran.output, "an absolute path is shown:\n" + ran.show())
    return ran


def case_lock(clone):
    """12. Two ./learn at once: the second waits for the first; both answer right."""
    clone.fresh()
    clone.write(KERNEL, "// a new version\n" + kernel(clone))
    results = {}

    def one(name):
        return subprocess.Popen([clone.path("learn"), "01"], cwd=clone.root, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, start_new_session=True)
    started = time.monotonic()
    a, b = one("a"), one("b")
    for name, process in (("a", a), ("b", b)):
        output, _ = process.communicate(timeout=180)
        results[name] = Ran(process.returncode, output.decode(errors="replace"), time.monotonic() - started, False)
    for name, ran in results.items():
        expect(done(ran, "01") and ran.status == 0, f"./learn {name} of the two does not say done:\n" + ran.show())
        expect("No such file" not in ran.output and "failed" not in ran.output, f"./learn {name} met the other:\n" + ran.show())
    expect(any("waiting for it" in ran.output for ran in results.values()), "neither ./learn waited for the other:\n"
           + results["a"].show() + "\n" + results["b"].show())
    return results["a"]


def case_configure_log(clone):
    """13. A configure that fails: its CMake Error shown, nothing left in the
    course (no build.learn.log at its root)."""
    clone.fresh()
    clone.write(KERNEL, kernel(clone))
    cmake = "tests/learner/learner.cmake"
    original = clone.read(cmake)
    # (At the file's start: its end is not read where the track's own tests are off.)
    clone.write(cmake, 'message(FATAL_ERROR "a deliberate error of the test")\n' + original)
    try:
        ran = learn(clone, "start", "01")
        expect(ran.status != 0, "the configure that fails is not a failure:\n" + ran.show())
        expect("CMake Error" in ran.output and "a deliberate error of the test" in ran.output, "the CMake Error is not shown:\n" + ran.show())
        status = [l for l in clone.git_status().split("\n") if l and not l.endswith(cmake)]
        expect(not status, "the failed configure left files in the course:\n" + "\n".join(status))
    finally:
        clone.write(cmake, original)
    again = learn(clone, "start", "01")
    expect(again.status == 0, "configuring again after the fix fails:\n" + again.show())
    return ran


def case_writes(clone):
    """13. A learner's code that writes a file writes it in its own folder
    under build/yours/run/, not into the course's figures/."""
    clone.fresh()
    writer = ('    static bool once = false; if (!once) { once = true; if (FILE* f = std::fopen("figures/lesson01_kernel.png", "w"))'
              ' { std::fputs("not a figure", f); std::fclose(f); } }')
    clone.write(KERNEL, kernel(clone, writer, includes="#include <cstdio>\n"))
    ran = learn(clone, "01")
    status = clone.git_status()
    subprocess.run(["git", "-C", clone.root, "checkout", "-q", "--", "figures"], check=True)   # for the cases after, whatever ran
    expect(not status.strip(), "the learner's code changed the course:\n" + status)
    expect(done(ran, "01"), "the correct W that writes a file is not done:\n" + ran.show())
    return ran


def case_extra_file(clone):
    """13. A file of the learner's own beside the lesson's is built."""
    clone.fresh()
    uses = kernel(clone, "    (void)helper_q(r, h);", before_namespace="double helper_q(double r, double h);\n")
    clone.write(KERNEL, uses)
    clone.write("lessons/01_kernel/yours/helpers.cpp", "#include <cmath>\ndouble helper_q(double r, double h) { return std::abs(r) / h; }\n")
    ran = learn(clone, "01")
    expect(done(ran, "01"), "a kernel.cpp that calls a helper in yours/helpers.cpp is not done:\n" + ran.show())
    return ran


def case_symlink(clone):
    """13. ./learn through a link from another folder works on the course
    and creates nothing beside the link."""
    clone.fresh()
    clone.write(KERNEL, kernel(clone))
    elsewhere = tempfile.mkdtemp(prefix="elsewhere ", dir=clone.work)
    os.symlink(clone.path("learn"), os.path.join(elsewhere, "learn"))
    ran = learn(clone, "01", cwd=elsewhere, program=os.path.join(elsewhere, "learn"))
    expect(done(ran, "01"), "./learn through a link does not check lesson 01:\n" + ran.show())
    expect(os.listdir(elsewhere) == ["learn"], f"./learn through a link made {os.listdir(elsewhere)} beside it")
    return ran


def case_memory(clone):
    """13. A check's memory is bounded: 400 MB asked for under a 256 MB limit
    is named."""
    clone.fresh()
    grab = "    static std::vector<char> grabbed(400u << 20, 1);"
    clone.write(KERNEL, kernel(clone, grab, includes="#include <vector>\n"))
    ran = learn(clone, "01", env={"SPH_LEARN_MEMORY_MB": "256"})
    expect(re.search(r"^lesson 01: your code asked for more memory than a check may have \(256 MB\)", ran.output, re.M),
           "the memory limit is not met and named:\n" + ran.show())
    return ran


CASES = {
    "content": (case_content, "1: a backup put back with mv is judged by its bytes"),
    "watch": (case_watch, "2, 5, 13: watch follows every save, during a run too; TERM ends it; no clear"),
    "configure": (case_configure, "3: the course's configure ignores yours/ and backups"),
    "exit": (case_exit, "4: exit(0) in W is not a pass"),
    "figures_hang": (case_figures_hang, "4: a figures step that hangs is stopped and named"),
    "figures_silent": (case_figures_silent, "4: a figures step that ends without figures is named"),
    "disk_full": (case_disk_full, "4: a full disk while drawing is named"),
    "ctrl_c": (case_ctrl_c, "5: Ctrl-C stops a running check at once"),
    "crash": (case_crash, "6: a segfault is named with its check and gdb's command"),
    "hang": (case_hang, "7: a hang runs once, is not blamed on a time step, later lessons skipped"),
    "flood": (case_flood, "8: 15 MB of output cut, the cut said, not kept"),
    "reset": (case_reset, "9: three resets in one second keep three versions"),
    "blame": (case_blame, "10: a file that does not compile is its lesson's failure only"),
    "errors": (case_errors, "11: the compiler's error shown, not the warnings"),
    "lock": (case_lock, "12: two ./learn at once: one waits"),
    "configure_log": (case_configure_log, "13: a failed configure: CMake Error shown, no log left in the course"),
    "writes": (case_writes, "13: the learner's code writes in build/yours/run/, not figures/"),
    "extra_file": (case_extra_file, "13: yours/helpers.cpp is built"),
    "symlink": (case_symlink, "13: ./learn through a link"),
    "memory": (case_memory, "13: a check's memory is bounded and the limit named"),
}


# ---------------------------------------------------------------- setup

def copy_course(source, destination):
    """The course's files as they are on disk: those git knows (tracked, or
    new and not ignored), or every file but builds if it is no checkout."""
    if os.path.exists(os.path.join(source, ".git")):
        listed_files = subprocess.run(["git", "-C", source, "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                                      stdout=subprocess.PIPE, check=True).stdout.decode().split("\0")
    else:
        listed_files = []
        for folder, folders, names in os.walk(source):
            folders[:] = [f for f in folders if not f.startswith(("build", ".git"))]
            listed_files += [os.path.relpath(os.path.join(folder, n), source) for n in names]
    for relative in listed_files:
        if not relative:
            continue
        origin = os.path.join(source, relative)
        if not os.path.lexists(origin):
            continue   # deleted, not yet committed
        target = os.path.join(destination, relative)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        if os.path.islink(origin):
            os.symlink(os.readlink(origin), target)
        else:
            shutil.copy2(origin, target)


def setup(source, work):
    clone = Clone(work)
    if os.path.exists(clone.work):
        shutil.rmtree(clone.work)
    os.makedirs(clone.root)
    copy_course(os.path.abspath(source), clone.root)
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.STDOUT}
    subprocess.run(["git", "init", "-q", clone.root], check=True, **quiet)
    subprocess.run(["git", "-C", clone.root, "add", "-A"], check=True, **quiet)
    subprocess.run(["git", "-C", clone.root, "-c", "user.name=test", "-c", "user.email=test@localhost", "commit", "-q", "-m", "the course"],
                   check=True, **quiet)
    started = time.monotonic()
    configure = ["cmake", "-S", clone.root, "-B", clone.build, "-DCMAKE_BUILD_TYPE=Release", "-DSPH_LEARNER_FROM=01",
                 "-DBUILD_TESTING=OFF", "-DSPH_LEARNER_TESTS=OFF", "-DSPH_PERTURBED_TESTS=OFF", "-DSPH_OTHER_BACKEND_TESTS=OFF"]
    result = subprocess.run(configure, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode != 0:
        print(tail(result.stdout, 40))
        print("FAIL: configuring the clone")
        return 1
    jobs = str(len(os.sched_getaffinity(0)))
    targets = ["yours_check01", "yours_check02", "yours_lesson01_kernel", "yours_lesson02_density", "compare_figures"]
    result = subprocess.run(["cmake", "--build", clone.build, "-j", jobs, "--target", *targets],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode != 0:
        print(tail(result.stdout, 40))
        print("FAIL: building the learner's targets in the clone")
        return 1
    print(f"the clone: {clone.root}; configured and built in {time.monotonic() - started:.0f} s")
    return 0


def main(argv):
    if len(argv) == 4 and argv[1] == "setup":
        return setup(argv[2], argv[3])
    if len(argv) == 2 and argv[1] == "list":
        for name, (_, what) in CASES.items():
            print(f"{name:16} {what}")
        return 0
    if len(argv) == 4 and argv[1] == "case" and argv[2] in CASES:
        clone = Clone(argv[3])
        if not os.path.isdir(clone.build):
            print(f"FAIL: no clone in {clone.root} (test_learn.py setup first)")
            return 1
        function, what = CASES[argv[2]]
        print(f"case {argv[2]}: {what}")
        try:
            ran = function(clone)
        except Failed as failure:
            print(f"FAIL: {failure}")
            return 1
        except subprocess.TimeoutExpired as e:
            print(f"FAIL: {e}")
            return 1
        print(f"./learn answered in {ran.seconds:.1f} s; its first line: {ran.first_line()}")
        print("PASS")
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))

"""Planning, running and comparing MPS and VOF runs: the one implementation behind ./Allrun and
bench/run-vs-error.

A Run is one `overmps run` (a scene and its --set overrides) or one interFoam reference
(foamCases/damBreakObstacle/Allrun at a cell size). execute() runs it with its output in a log
(and, asked to, under /usr/bin/time -v) and classifies its exit code; execute_all() runs a set
one after the other or the VOF run beside the MPS runs; compare() hands what ran to
overmps-compare, which reads every run's outputs and draws every plot.
"""
import datetime
import os
import shlex
import subprocess
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FOAM_ALLRUN = os.path.join(ROOT, "foamCases", "damBreakObstacle", "Allrun")
# The MARIN series (SPHERIC Test 2): $OVERMPS_EXP_DATA, else beside the repository.
EXP_DEFAULT = os.path.join(os.path.dirname(ROOT), "shared", "data", "kleefsman",
                           "test_case_2_exp_data.dat")
EXIT_DIVERGED = 3  # overmps: the run diverged; what it wrote up to then is still compared
GNU_TIME = "/usr/bin/time"

START = time.time()


def stamp(msg):
    """A progress line: clock time and seconds since the driver started."""
    print(f"[{datetime.datetime.now():%H:%M:%S} +{time.time() - START:.0f}s] {msg}", flush=True)


class Failure(Exception):
    """The build or a set-up step failed: the driver stops (exit 1)."""


class Run:
    """One run: kind "mps" (scene, --set overrides, threads) or "vof" (cell size dx, ranks)."""

    def __init__(self, name, kind, end_time, threads, scene=None, sets=(), dx=None):
        assert kind in ("mps", "vof")
        self.name, self.kind, self.end_time, self.threads = name, kind, end_time, threads
        self.scene, self.sets, self.dx = scene, list(sets), dx

    def is_mps(self):
        return self.kind == "mps"

    def command(self, bins, out):
        """The command line that writes the run into `out` (an MPS run dir or a VOF case)."""
        if self.is_mps():
            cmd = [bins["overmps"], "run", self.scene]
            for s in self.sets:
                cmd += ["--set", s]
            return cmd + ["--out", out, "--end-time", f"{self.end_time:g}",
                          "--threads", str(self.threads), "--force"]
        return [FOAM_ALLRUN, "--dx", f"{self.dx:g}", "--end-time", f"{self.end_time:g}",
                "--np", str(self.threads), "--out", out]

    def check_command(self, bins):
        """`overmps check` of the scene variant (MPS only): it loads, or says why not."""
        cmd = [bins["overmps"], "check", self.scene]
        for s in self.sets:
            cmd += ["--set", s]
        return cmd


def status_of(run, exit_code):
    """ok, diverged (MPS exit 3: compared up to where it stopped) or failed."""
    if exit_code == 0:
        return "ok"
    if run.is_mps() and exit_code == EXIT_DIVERGED:
        return "diverged"
    return "failed"


# ---------------------------------------------------------------------------------------------
# the binaries, the experiment

def build_dir():
    d = os.environ.get("OVERMPS_BUILD_DIR", "build")
    return d if os.path.isabs(d) else os.path.join(ROOT, d)


def binaries(bindir=None):
    bindir = bindir or os.path.join(build_dir(), "bin")
    return {"overmps": os.path.join(bindir, "overmps"),
            "compare": os.path.join(bindir, "overmps-compare")}


def build(jobs, configure=True):
    """Configures (Release, when there is no cache yet and `configure`) and builds overmps and
    overmps-compare incrementally; the output goes to <build>/allrun-build.log."""
    b = build_dir()
    os.makedirs(b, exist_ok=True)
    log = os.path.join(b, "allrun-build.log")
    with open(log, "w") as f:
        if not os.path.isfile(os.path.join(b, "CMakeCache.txt")):
            if not configure:
                raise Failure(f"no {b}/CMakeCache.txt: configure first (cmake -S . -B {b})")
            stamp(f"configuring {b} (Release)")
            if subprocess.run(["cmake", "-S", ROOT, "-B", b, "-DCMAKE_BUILD_TYPE=Release"],
                              stdout=f, stderr=subprocess.STDOUT).returncode:
                raise Failure(f"cmake configure failed:\n{tail(log, 60)}")
        stamp(f"building {b} (incremental: overmps, overmps-compare)")
        if subprocess.run(["cmake", "--build", b, "-j", str(jobs), "--target", "overmps",
                           "overmps-compare"], stdout=f, stderr=subprocess.STDOUT).returncode:
            raise Failure(f"build failed (see {log}):\n{tail(log, 60)}")
    missing = [p for p in binaries().values() if not os.access(p, os.X_OK)]
    if missing:
        raise Failure(f"no {' or '.join(missing)} after the build")
    return binaries()


def experiment(path=None):
    """(absolute path, True if the file is there): the given path, $OVERMPS_EXP_DATA or the
    default beside the repository. A missing file is passed on all the same: overmps-compare
    then says in the report that the experiment is not available, and where it looked."""
    p = os.path.abspath(path or os.environ.get("OVERMPS_EXP_DATA") or EXP_DEFAULT)
    return p, os.path.isfile(p)


# ---------------------------------------------------------------------------------------------
# running

def loadavg():
    with open("/proc/loadavg") as f:
        return [float(x) for x in f.read().split()[:3]]


def parse_time_v(path):
    """The figures of GNU time -v kept: wall, user + system CPU of the process and its
    children, the largest resident set of any one of them."""
    out = {}
    try:
        text = open(path).read()
    except OSError:
        return out
    for line in text.splitlines():
        key, _, val = line.strip().rpartition(": ")
        if key == "User time (seconds)":
            out["user_s"] = float(val)
        elif key == "System time (seconds)":
            out["sys_s"] = float(val)
        elif key == "Maximum resident set size (kbytes)":
            out["max_rss_kb"] = int(val)
        elif key.startswith("Elapsed (wall clock) time"):
            secs = 0.0
            for part in val.split(":"):
                secs = secs * 60 + float(part)
            out["wall_s"] = secs
    if "user_s" in out and "sys_s" in out:
        out["cpu_s"] = out["user_s"] + out["sys_s"]
    return out


def execute(run, bins, out, log, measure=False):
    """Runs `run` into `out` with stdout and stderr in `log`. Returns a record: name, kind,
    command, out, log, exit_code, status, wall_s (and with `measure`, GNU time's figures and
    the load average before and after)."""
    cmd = run.command(bins, out)
    rec = {"name": run.name, "kind": run.kind, "command": cmd, "out": out, "log": log}
    os.makedirs(os.path.dirname(log) or ".", exist_ok=True)
    timed = cmd
    if measure:
        time_file = os.path.splitext(log)[0] + "-time-v.txt"
        timed = [GNU_TIME, "-v", "-o", time_file] + cmd
        rec["load_before"] = loadavg()
    t0 = time.time()
    with open(log, "w") as f:
        rc = subprocess.run(timed, stdout=f, stderr=subprocess.STDOUT, cwd=ROOT).returncode
    rec["wall_s"] = time.time() - t0
    if measure:
        rec.update(parse_time_v(time_file))
        rec["load_after"] = loadavg()
    rec["exit_code"] = rc
    rec["status"] = status_of(run, rc)
    return rec


def execute_all(runs, bins, place, concurrent=False, measure=False, on_done=None):
    """Runs every Run, `place(run)` giving its (out, log). One after the other; or, with
    `concurrent`, the VOF runs one after the other in a thread beside the MPS runs. Returns the
    records in the order of `runs`; `on_done(run, record)` is called as each ends."""
    recs = {}

    def one(r):
        out, log = place(r)
        what = "MPS" if r.is_mps() else "VOF"
        stamp(f"{what}: {shlex.join(short(r.command(bins, out)))}")
        rec = execute(r, bins, out, log, measure)
        stamp(f"{what} {r.name}: exit {rec['exit_code']}, {rec['wall_s']:.0f} s wall (log: {shown(log)})")
        recs[r.name] = rec
        if on_done:
            on_done(r, rec)

    if concurrent:
        vof = [r for r in runs if not r.is_mps()]
        t = threading.Thread(target=lambda: [one(r) for r in vof])
        t.start()
        for r in runs:
            if r.is_mps():
                one(r)
        t.join()
    else:
        for r in runs:
            one(r)
    return [recs[r.name] for r in runs]


def shown(path):
    """A path for a message: relative to the repository when inside it."""
    return os.path.relpath(path, ROOT) if os.path.isabs(path) and path.startswith(ROOT + os.sep) else path


def short(cmd):
    """A command for the progress line, its paths shown()."""
    return [shown(c) for c in cmd]


def compare_command(bins, mps, vof, exp, out, plots=True, criteria=None):
    """overmps-compare on the MPS run dirs `mps` and the VOF cases `vof` (each a list of
    (dir, label or None); the first VOF case is the reference of the vs_vof metrics, the others
    are compared with the experiment) and the experiment file `exp` (or None); report into `out`."""
    cmd = [bins["compare"]]
    for flag, dirs in (("--mps", mps), ("--vof", vof)):
        for d, label in dirs:
            cmd += [flag, d + (f":{label}" if label else "")]
    if exp:
        cmd += ["--exp", exp]
    cmd += ["--out", out]
    if criteria:
        cmd += ["--criteria", criteria]
    if not plots:
        cmd.append("--no-plots")
    return cmd


def compare(bins, mps, vof, exp, out, log, plots=True, criteria=None):
    """Runs compare_command(...) with its output in `log`. Returns (exit code, command)."""
    cmd = compare_command(bins, mps, vof, exp, out, plots, criteria)
    with open(log, "w") as f:
        rc = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=ROOT).returncode
    return rc, cmd


def tail(path, n=15, indent=""):
    try:
        lines = open(path, errors="replace").read().splitlines()[-n:]
    except OSError:
        return ""
    return "\n".join(indent + l for l in lines)

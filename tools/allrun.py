"""./Allrun after the packages: builds, runs the MPS scenes of a profile and the interFoam (VOF)
reference, compares them with the measurements (tools/runs.py does the work)."""
import argparse
import os
import shutil
import subprocess
import sys
import time

import runs
from runs import ROOT, stamp

PROFILES = {
    # MPS scenes, their end time, the VOF cell size and end time
    "quick": (["kleefsman-uni-coarse"], 1.0, 0.04, 1.0),
    "paper": (["kleefsman-uni-coarse", "kleefsman-opt", "kleefsman-uni-fine"], 4.0, 0.02, 4.0),
}

USAGE = """\
./Allrun [--profile quick|paper] [--np N] [--schedule auto|sequential|concurrent]
         [--no-install] [--end-time T] [--out DIR]

The whole job: installs what is missing, configures and builds (Release) into build/ when
needed, runs the MPS scenes of a profile and the interFoam (VOF) reference, then compares
them with the measurements.

  --profile quick  (default) MPS kleefsman-uni-coarse (0.04 m) and VOF at 0.04 m, both to
                   1 s, then the report: 3 min on 2 idle cores
  --profile paper  MPS uniform 0.04 m, overlapping 0.04 + 0.02 m (kleefsman-opt) and uniform
                   0.02 m, all to 4 s; VOF at 0.02 m to 4 s: hours on 2 cores
  --np N           cores to use (default: all, nproc)
  --schedule S     concurrent: VOF on N/2 ranks alongside the MPS runs on N - N/2 threads;
                   sequential: VOF on N ranks, then each MPS run on N threads; auto (default):
                   concurrent when N >= 2. Measured, quick profile on the shared 2-core
                   machine (2026-12-12): concurrent 171 s (VOF np 1 137 s, MPS 1 thread
                   57 s); sequential 437 s (VOF np 2 258 s, MPS 2 threads 175 s); the load of
                   others varied (1-3 then 4-5); at a load of 7-8 sequential took 1114 s
  --no-install     install no package (also OVERMPS_NO_INSTALL=1): for a user who manages
                   them; .ci/install-deps lists what is missing
  --end-time T     every run to T s instead of the profile's (a short look)
  --out DIR        the results there instead of results/<profile>

Output: results/<profile>/
  report.md, metrics.json, plots/    overmps-compare --out results/<profile>
  mps/<scene>/                       MPS run (probes.csv, run.json, vtk/), log.overmps
  vof/                               interFoam case copy, its log.* files
  log.vof-Allrun, log.compare        the driver's own logs
Each run starts from an empty results/<profile>/: an earlier one is moved to
results/<profile>.previous (and the one before that is removed).
Experiment data: $OVERMPS_EXP_DATA, or ../shared/data/kleefsman/test_case_2_exp_data.dat
relative to the repository root; when absent MPS is compared with VOF and the report says
the experiment is missing (never copy it in).
Environment: OVERMPS_BUILD_DIR (default build) builds and runs from another dir.
Exit: 0 ok; 1 a run, the build or the comparison failed; 3 an MPS run diverged (it is still
compared).
"""


def die(msg, usage=False):
    if usage:
        print(USAGE, end="", file=sys.stderr)
    print(f"Allrun: {msg}", file=sys.stderr)
    sys.exit(1)


def parse(argv):
    p = argparse.ArgumentParser(prog="./Allrun", usage=USAGE, add_help=False)
    p.error = lambda m: die(m, usage=True)
    p.add_argument("--profile", default="quick")
    p.add_argument("--np", default=str(os.cpu_count() or 1))
    p.add_argument("--schedule", default="auto")
    p.add_argument("--no-install", action="store_true")  # acted on by ./Allrun itself
    p.add_argument("--end-time", type=float)
    p.add_argument("--out")
    p.add_argument("-h", "--help", action="store_true")
    a, extra = p.parse_known_args(argv)
    if a.help:
        print(USAGE, end="")
        sys.exit(0)
    if extra:
        die(f"unknown argument '{extra[0]}'", usage=True)
    if a.profile not in PROFILES:
        die(f"--profile must be quick or paper, got '{a.profile}'")
    if not a.np.isdigit() or int(a.np) < 1:
        die(f"--np must be a positive integer, got '{a.np}'")
    a.np = int(a.np)
    if a.schedule not in ("auto", "sequential", "concurrent"):
        die(f"--schedule must be auto, sequential or concurrent, got '{a.schedule}'")
    if a.schedule == "auto" or a.np < 2:
        a.schedule = "concurrent" if a.np >= 2 and a.schedule != "sequential" else "sequential"
    if a.end_time is not None and not a.end_time > 0:
        die(f"--end-time must be positive, got {a.end_time:g}")
    return a


def fresh_results(out):
    """An empty `out`; an earlier one goes to out.previous (the one before that is removed)."""
    if os.path.exists(out):
        shutil.rmtree(out + ".previous", ignore_errors=True)
        os.rename(out, out + ".previous")
        stamp(f"the earlier results are now in {runs.shown(out)}.previous")
    os.makedirs(os.path.join(out, "mps"))


def summary(report):
    """The P1 and H2 tables of report.md."""
    lines = open(report).read().splitlines()
    for sec in ("### P1", "### H2"):
        on = False
        for l in lines:
            if l == sec:
                on = True
                print(l)
            elif on and l.startswith(("#", "!")):
                break
            elif on and l.strip():
                print(l)


def views(out, mps_dirs, vof):
    """The standard views (tools/paraview-views: plain VTK under xvfb-run) into out/views,
    which overmps-compare then puts in the report; a line saying how when they cannot be."""
    script = os.path.join(ROOT, "tools", "paraview-views")
    if not os.path.isfile(script) or not mps_dirs:
        return
    vtk = subprocess.run(["/usr/bin/python3", "-c", "import vtkmodules.vtkRenderingOpenGL2"],
                         capture_output=True).returncode == 0
    if not (shutil.which("xvfb-run") and vtk):
        print("Allrun: no ParaView views in the report: apt-get install xvfb xauth (python3-vtk9 is "
              "already there)")
        return
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1400x800x24", "/usr/bin/python3", script, "--mps", mps_dirs[0],
           "--out", os.path.join(out, "views")] + (["--vof", vof] if vof else [])
    stamp(f"views: {' '.join(runs.short(cmd))}")
    with open(os.path.join(out, "log.views"), "w") as f:
        rc = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=ROOT).returncode
    if rc:
        print(f"Allrun: the views failed (exit {rc}; {runs.shown(out)}/log.views); the report has none")


def main(argv):
    a = parse(argv)
    scenes, mps_end, vof_dx, vof_end = PROFILES[a.profile]
    if a.end_time is not None:
        mps_end = vof_end = a.end_time
    try:
        bins = runs.build(a.np)
    except runs.Failure as e:
        print(f"Allrun: {e}", file=sys.stderr)
        return 1
    out = os.path.abspath(a.out or os.path.join(ROOT, "results", a.profile))
    fresh_results(out)
    exp, have_exp = runs.experiment()
    if not have_exp:
        print(f"Allrun: experiment data not found ({exp}): comparing against VOF only")

    if a.schedule == "concurrent":
        vof_np, mps_threads = a.np // 2, a.np - a.np // 2
    else:
        vof_np = mps_threads = a.np
    plan = [runs.Run("vof", "vof", vof_end, vof_np, dx=vof_dx)]
    for s in scenes:
        scene = os.path.join(ROOT, "mps", "cases", s + ".yaml")
        if not os.path.isfile(scene):
            stamp(f"MPS {s}: skipped, mps/cases/{s}.yaml does not exist yet")
            continue
        plan.append(runs.Run(s, "mps", mps_end, mps_threads, scene=scene))

    def place(r):
        if r.is_mps():
            d = os.path.join(out, "mps", r.name)
            return d, os.path.join(d, "log.overmps")
        return os.path.join(out, "vof"), os.path.join(out, "log.vof-Allrun")

    stamp(f"profile {a.profile}: {' '.join(scenes)} to {mps_end:g} s, VOF dx {vof_dx:g} to "
          f"{vof_end:g} s; {a.schedule} on {a.np} cores")
    for r in plan:  # the MPS log goes into the run's own directory
        if r.is_mps():
            os.makedirs(place(r)[0], exist_ok=True)
    recs = runs.execute_all(plan, bins, place, concurrent=a.schedule == "concurrent")

    status, diverged, mps, vof = 0, False, [], None
    for r, rec in zip(plan, recs):
        where = runs.shown(rec["log"])
        if not r.is_mps():
            if rec["status"] == "ok":
                vof = rec["out"]
            else:
                print(f"Allrun: VOF run FAILED (exit {rec['exit_code']}); see {where}")
                print(runs.tail(rec["log"], 15, "    "))
                status = 1
        elif rec["status"] == "failed":
            print(f"Allrun: MPS {r.name} FAILED (exit {rec['exit_code']}); see {where}")
            print(runs.tail(rec["log"], 15, "    "))
            status = 1
        else:
            if rec["status"] == "diverged":
                print(f"Allrun: MPS {r.name} DIVERGED (exit 3); it is compared up to where it stopped")
                diverged = True
            mps.append((rec["out"], None))
    if not mps:
        print("Allrun: no MPS run to compare")
        return 1

    views(out, [d for d, _ in mps], vof)  # before the comparison, which puts them in the report
    log = os.path.join(out, "log.compare")
    vofs = [(vof, None)] if vof else []
    stamp(f"compare: {' '.join(runs.short(runs.compare_command(bins, mps, vofs, exp, out)))}")
    crc, _ = runs.compare(bins, mps, vofs, exp, out, log)
    if crc:
        print(f"Allrun: overmps-compare FAILED (exit {crc}); see {runs.shown(log)}")
        print(runs.tail(log, 15, "    "))
        status = 1

    report = os.path.join(out, "report.md")
    if os.path.isfile(report):
        print(f"\nReport: {report}")
        summary(report)
    print()
    stamp(f"done: profile {a.profile} in {time.time() - runs.START:.0f} s wall")
    if status:
        return status
    if diverged:
        print("Allrun: exit 3: an MPS run diverged")
        return 3
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

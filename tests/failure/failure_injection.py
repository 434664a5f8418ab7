#!/usr/bin/env python3
"""The failure path of a time step on 2 MPI ranks (Failures/Inject failure ..., StepAgreement).

Usage: failure_injection.py IFEM MPIEXEC PRM

PRM is a short IFEM scene (40 steps of dt = 2e-4; tests/ifem/falling_disk_short.prm); a deal.II
exception is injected in step 13. Checked:
1. on both ranks, at the end of the step (after its work): exit status 2, one message,
   and the step undone: the last row of solid_quantities.csv equals (to 1e-12) the last
   row of an uninterrupted run that ends after step 12, and the checkpoint written at the
   failure resumes to the end time with the numbers of an uninterrupted run (1e-12);
2. on rank 1 only, at the end of the step: the same, the message naming rank 1;
3. on rank 1 only, at the start of the step (rank 0 waits in the step's first collective
   call): rank 1 prints its message and ends the job with status 2 after the agreement
   timeout (2 s), and no rank hangs (the job ends within 60 s).
Prints one line per check ending in yes or no, the last "failure path: yes" or "no"; exits
with status 1 unless every check holds.
"""
import csv
import os
import subprocess
import sys
import tempfile
import time

ifem, mpiexec, source = sys.argv[1:4]
FAILING_STEP = 13
DT = 2e-4  # the scene's time step
END = 0.008


def run(work, *sets, timeout=120):
    args = [mpiexec, "-np", "2", ifem, "--no-timing", prm, "--set", f"Output/Directory={work}"]
    for s in sets:
        args += ["--set", s]
    start = time.time()
    try:
        p = subprocess.run(args, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, "", time.time() - start
    return p.returncode, p.stdout + p.stderr, time.time() - start


def last_row(work):
    with open(os.path.join(work, "solid_quantities.csv")) as f:
        return [float(v) for v in list(csv.reader(f))[-1]]


def same(a, b, tol=1e-12):
    return len(a) == len(b) and all(abs(x - y) <= tol * max(1, abs(y)) for x, y in zip(a, b))


ok = True


def check(name, condition, detail=""):
    global ok
    ok = ok and condition
    print(f"{name}{(' (' + detail + ')') if detail else ''}: {'yes' if condition else 'no'}")


with tempfile.TemporaryDirectory() as tmp:
    # the scene as ctest configures it: @SOURCE_DIR@ is the folder of the .prm
    prm = os.path.join(tmp, os.path.basename(source))
    with open(source) as f, open(prm, "w") as g:
        g.write(f.read().replace("@SOURCE_DIR@", os.path.dirname(os.path.abspath(source))))
    reference = os.path.join(tmp, "reference")
    status, text, _ = run(reference, f"Time/End time={(FAILING_STEP - 1) * DT}")
    check("reference run to the end of step 12", status == 0, f"status {status}")
    good = last_row(reference)
    full = os.path.join(tmp, "full")
    status, text, _ = run(full, f"Time/End time={END}")
    check("reference run to the end time", status == 0, f"status {status}")
    final = last_row(full)

    inject = [f"Failures/Inject failure at step={FAILING_STEP}"]
    for ranks, expect in (("all", "failed on all 2 ranks"), ("1", "failed on rank 1 of 2")):
        work = os.path.join(tmp, "ranks_" + ranks)
        status, text, _ = run(work, *inject, f"Failures/Inject failure on ranks={ranks}",
                              "Failures/Inject failure where=end", "Checkpoint/Interval=5",
                              f"Time/End time={END}")
        print(f"-- injected on ranks {ranks} at the end of step {FAILING_STEP}:")
        print("\n".join(l for l in text.splitlines() if "stopped" in l))
        check("exit status 2", status == 2, f"status {status}")
        check("one message", text.count("ifem: run stopped") == 1 and expect in text,
              f"'{expect}'")
        row = last_row(work)
        check("the last row is the state after step 12", same(row, good),
              f"t = {row[0]:g}, centroid_vy {row[4]:.12g} against {good[4]:.12g}")
        status, text, _ = run(work, "Checkpoint/Resume=true", f"Time/End time={END}")
        row = last_row(work)
        check("the checkpoint resumes to the uninterrupted run's end", status == 0 and
              same(row, final), f"status {status}, centroid_vy {row[4]:.12g} against "
              f"{final[4]:.12g}")

    work = os.path.join(tmp, "start")
    status, text, seconds = run(work, *inject, "Failures/Inject failure on ranks=1",
                                "Failures/Inject failure where=start",
                                "Failures/Agreement timeout=2", f"Time/End time={END}",
                                timeout=60)
    print(f"-- injected on rank 1 at the start of step {FAILING_STEP}:")
    print("\n".join(l for l in text.splitlines() if "stopped" in l))
    check("no hang", status is not None, f"{seconds:.1f} s")
    check("exit status 2", status == 2, f"status {status}")
    check("one message from rank 1", text.count("ifem: run stopped on rank 1 of 2") == 1 and
          text.count("ifem: run stopped") == 1)
print("failure path:", "yes" if ok else "no")
sys.exit(0 if ok else 1)

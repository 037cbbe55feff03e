#!/usr/bin/env python3
"""A run started without mpirun keeps Open MPI's session files in a directory of its own under
TMPDIR (src/core/single_process_mpi.cpp), removes it at the end, and removes those that killed
runs left (poroheart-mpi-PID-*, PID no longer running), and nothing else.

  mpi_session_dirs.py EXE ROOT

In a fresh TMPDIR: an orphan (the directory of a process that has ended, with a file in it), the
directory of a live process (this script's), and an unrelated directory. After `poroheart run` of
Land P1 at N = 10 (exit 0, nothing on stderr): the orphan is gone, the other two are there, and the
run left no directory of its own. A second check: while a longer run is going, its directory exists
and holds Open MPI's session files (the run does use it).
"""
import os
import subprocess
import sys
import tempfile
import time


def main():
    exe, root = sys.argv[1], sys.argv[2]
    config = os.path.join(root, "configs", "benchmarks", "land_p1.yaml")
    tmp = tempfile.mkdtemp(prefix="ph_session_test_")
    ended = subprocess.Popen(["true"])
    ended.wait()
    orphan = os.path.join(tmp, f"poroheart-mpi-{ended.pid}-abcdef")
    live = os.path.join(tmp, f"poroheart-mpi-{os.getpid()}-abcdef")
    other = os.path.join(tmp, "unrelated")
    for d in (orphan, live, other):
        os.makedirs(os.path.join(d, "ompi.session"))
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("OMPI_COMM_WORLD", "PMIX_", "PMI_", "SLURM_")) and k != "OMPI_MCA_orte_tmpdir_base"}
    env.update(TMPDIR=tmp, OMP_NUM_THREADS="1")
    out = os.path.join(tmp, "run")
    p = subprocess.run([exe, "run", config, "-o", out, "--overwrite", "--quiet", "--set", "output.vtu=false"],
                       capture_output=True, text=True, env=env, timeout=300)
    left = sorted(n for n in os.listdir(tmp) if n.startswith("poroheart-mpi-"))
    checks = [
        (f"the run ends with exit {p.returncode} and {len(p.stderr)} bytes on stderr", p.returncode == 0 and not p.stderr),
        ("the orphan of an ended process is removed", not os.path.exists(orphan)),
        ("the directory of a live process is kept", os.path.isdir(live)),
        ("an unrelated directory is kept", os.path.isdir(other)),
        (f"the run left no session directory of its own (left: {left})", left == [os.path.basename(live)]),
    ]
    # While a run is going: its own directory, with Open MPI's session tree in it.
    longer = subprocess.Popen([exe, "run", config, "-o", out, "--overwrite", "--quiet", "--set", "output.vtu=false",
                               "--set", "mesh.parameters.N=40"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                              env=env)
    own = None
    deadline = time.time() + 60
    while time.time() < deadline and longer.poll() is None and own is None:
        names = [n for n in os.listdir(tmp) if n.startswith(f"poroheart-mpi-{longer.pid}-")]
        if names and os.listdir(os.path.join(tmp, names[0])):
            own = os.path.join(tmp, names[0])
        time.sleep(0.02)
    _, err = longer.communicate(timeout=300)
    checks += [
        (f"a running process has its own session directory with Open MPI's files ({own})", own is not None),
        (f"and removes it at its end (exit {longer.returncode}, {len(err)} bytes on stderr)",
         own is not None and not os.path.exists(own) and longer.returncode == 0 and not err),
    ]
    failed = 0
    for text, ok in checks:
        print(("ok   " if ok else "FAIL ") + text)
        failed += not ok
    subprocess.run(["rm", "-rf", tmp])
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()

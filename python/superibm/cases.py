"""Run OpenFOAM cases from Python (tests and validation)."""

import os
import re
import shutil
import subprocess
from pathlib import Path

from .blockmesh import periodic_cube

REPO = Path(__file__).resolve().parents[2]
TUTORIALS = REPO / "tutorials"


def foam_env():
    """The environment of etc/bashrc, as a dict (sourced once per process)."""
    if not hasattr(foam_env, "_cache"):
        out = subprocess.run(
            ["bash", "-c", f". {REPO}/etc/bashrc >/dev/null && env -0"],
            check=True, capture_output=True,
        ).stdout
        env = dict(kv.split("=", 1) for kv in out.decode().split("\0") if "=" in kv)
        if "WM_PROJECT_DIR" not in env:
            raise RuntimeError("OpenFOAM environment missing: run bin/setup")
        foam_env._cache = env
    return foam_env._cache


def copy_case(name, dest):
    """Copy tutorials/<name> (without outputs) to dest and return its path."""
    src = TUTORIALS / name
    dest = Path(dest)
    skip = shutil.ignore_patterns("processor*", "log.*", "postProcessing")

    def ignore(folder, names):
        out = set(skip(folder, names))
        if Path(folder) == src:
            # results of a run in the tutorial itself: time directories
            out |= {n for n in names if n != "0" and _is_number(n)}
        return out

    shutil.copytree(src, dest, ignore=ignore)
    return dest


def _is_number(name):
    try:
        float(name)
        return True
    except ValueError:
        return False


def run(case, *cmd, log=None, parallel=0):
    """Run an OpenFOAM application in case; raise with the log tail on failure."""
    case = Path(case)
    args = list(cmd)
    if parallel:
        args = ["mpirun", "--allow-run-as-root", "--oversubscribe",
                "-np", str(parallel)] + args + ["-parallel"]
    log = case / (log or f"log.{Path(cmd[0]).name}{'.par' if parallel else ''}")
    with open(log, "w") as f:
        res = subprocess.run(args, cwd=case, env=foam_env(), stdout=f,
                             stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    if res.returncode != 0:
        tail = "".join(log.read_text().splitlines(True)[-30:])
        raise RuntimeError(f"{' '.join(args)} failed in {case}:\n{tail}")
    return log


def get_entry(dict_file, key):
    """The value of an entry (a/b for a sub-dictionary's) of an OpenFOAM
    dictionary as foamDictionary prints it, macros expanded."""
    return subprocess.run(["foamDictionary", str(dict_file), "-entry", key, "-value"],
                          check=True, env=foam_env(), capture_output=True,
                          text=True).stdout.strip()


def set_entry(dict_file, key, value):
    """Set a top-level entry of an OpenFOAM dictionary with foamDictionary."""
    subprocess.run(["foamDictionary", str(dict_file), "-entry", key, "-set", str(value)],
                   check=True, env=foam_env(), capture_output=True)


def remove_functions(case, *names):
    """Remove the function objects `names` from the case's controlDict."""
    for name in names:
        subprocess.run(["foamDictionary", str(Path(case) / "system/controlDict"), "-entry",
                        f"functions/{name}", "-remove"],
                       check=True, env=foam_env(), capture_output=True)


def cpu_seconds(case, pattern="log.superIbmFoam*"):
    """CPU seconds of the solver runs logged in case: the last
    `ExecutionTime` of each log matching pattern, summed (each run counts
    from its own start; a parallel run's log is its master's); None where
    no log holds one."""
    total, found = 0.0, False
    for log in sorted(Path(case).glob(pattern)):
        times = re.findall(r"^ExecutionTime = (\S+) s", log.read_text(errors="replace"),
                           re.MULTILINE)
        if times:
            total, found = total + float(times[-1]), True
    return total if found else None


def number_of_cells(case):
    owner = Path(case) / "constant" / "polyMesh" / "owner"
    head = owner.read_bytes()[:4096].decode("ascii", errors="replace")  # ascii or binary
    for line in head.splitlines():
        if "note" in line and "nCells" in line:
            return int(line.split("nCells:")[1].split()[0])
    raise ValueError(f"{owner}: no nCells note")


# Side of the periodic cube of tutorials/periodicSphereStokes for its d = 1
# sphere: solid fraction 0.0626
PERIODIC_CUBE = 2.03


def periodic_sphere_case(dest, n, end_time, dt=0.05):
    """tutorials/periodicSphereStokes in dest on an n^3 mesh, run to
    end_time with step dt and written (ascii) at the end; blockMesh done."""
    case = copy_case("periodicSphereStokes", dest)
    (case / "system/blockMeshDict").write_text(periodic_cube(PERIODIC_CUBE, n))
    for key, value in (("deltaT", dt), ("endTime", end_time),
                       ("writeFormat", "ascii"), ("writeInterval", end_time)):
        set_entry(case / "system/controlDict", key, value)
    run(case, "blockMesh")
    return case

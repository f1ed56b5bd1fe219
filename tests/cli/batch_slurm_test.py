"""`femesh batch --slurm --wait` on a real Slurm: a single-node cluster started
from Debian's slurm-wlm and munge by scripts/slurm-local.sh in a folder of
this test's own, a 3-subject cohort run through it as one job array, and its
summary compared with the local run's (every column but seconds).

Skips (exit 77) only where the packages cannot be installed. The cluster is
stopped in every case: by the finally clause, and, should this process be
killed, by the script's watchdog (--owner), which stops it when this
process is gone; every wait has a timeout."""
import csv
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCRIPT = os.path.join(ROOT, "scripts", "slurm-local.sh")


def have_slurm():
    return all(shutil.which(t) or os.path.exists("/usr/sbin/" + t)
               for t in ("slurmctld", "slurmd", "munged", "sbatch", "squeue"))


def summary_without_seconds(out):
    with open(os.path.join(out, "summary.csv"), newline="") as f:
        rows = list(csv.reader(f))
    i = rows[0].index("seconds")
    return [r[:i] + r[i + 1:] for r in rows]


def main():
    femesh, data = None, None
    args = sys.argv[1:]
    for k in range(len(args)):
        if args[k] == "--femesh":
            femesh = args[k + 1]
        if args[k] == "--data":
            data = args[k + 1]
    cohort = os.path.join(os.path.abspath(data), "cohort")
    if not os.path.isdir(cohort):
        print(f"SKIP: {cohort} is absent")
        return 77
    if not have_slurm():
        r = subprocess.run([os.path.join(ROOT, "scripts", "install-deps.sh")],
                           capture_output=True, text=True, timeout=900)
        if r.returncode != 0 or not have_slurm():
            print("SKIP: slurm-wlm and munge cannot be installed here: " + r.stderr[-500:])
            return 77

    tmp = tempfile.mkdtemp(prefix="femesh-slurm-test-")
    cluster = os.path.join(tmp, "cluster")
    try:
        manifest = os.path.join(tmp, "three.csv")
        with open(manifest, "w") as f:
            f.write("id,surface,element_size\n")
            f.write(f"control1,{cohort}/ControlSample1_R_Lunate.vtk,1.8\n")
            f.write(f'"injury1",{cohort}/InjurySample1_R_Lunate.vtk,1.8\n')
            f.write(f"control2_left,{cohort}/ControlSample2_L_Lunate.vtk,2.2\n")
        local, slurm = os.path.join(tmp, "local"), os.path.join(tmp, "slurm")
        r = subprocess.run([femesh, "batch", manifest, "-o", local, "--jobs", "2", "--quiet"],
                           capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stderr

        r = subprocess.run([SCRIPT, "start", cluster, "--owner", str(os.getpid()),
                            "--max-seconds", "900"], capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, "slurm-local.sh start failed: " + r.stderr
        line = r.stdout.strip().splitlines()[-1]
        assert line.startswith("export SLURM_CONF="), r.stdout
        env = dict(os.environ, SLURM_CONF=line.split("=", 1)[1])

        r = subprocess.run([femesh, "batch", manifest, "-o", slurm, "--slurm", "--wait",
                            "--wait-timeout", "600", "--cpus-per-task", "1", "--time", "00:20:00"],
                           capture_output=True, text=True, timeout=700, env=env)
        print(r.stdout)
        assert r.returncode == 0, f"femesh batch --slurm: {r.returncode}: {r.stderr}"
        assert "submitted job" in r.stdout, r.stdout
        with open(os.path.join(slurm, "slurm", "batch.sbatch")) as f:
            script = f.read()
        assert "#SBATCH --array=0-2" in script, script
        assert "--only" in script
        outs = [f for f in os.listdir(os.path.join(slurm, "slurm")) if f.endswith(".out")]
        assert len(outs) == 3, outs  # one log per array task: the tasks ran under Slurm
        a, b = summary_without_seconds(local), summary_without_seconds(slurm)
        assert a == b, f"local {a}\nslurm {b}"
        assert [row[1] for row in b[1:]] == ["ok", "ok", "ok"], b
        for sid in ("control1", "injury1", "control2_left"):
            assert os.path.isfile(os.path.join(slurm, sid, sid + ".inp"))

        # Nothing left to do: --slurm submits nothing, --collect rewrites the same summary.
        r = subprocess.run([femesh, "batch", manifest, "-o", slurm, "--slurm", "--wait"],
                           capture_output=True, text=True, timeout=120, env=env)
        assert r.returncode == 0 and "submitted" not in r.stdout, r.stdout + r.stderr
        r = subprocess.run([femesh, "batch", manifest, "-o", slurm, "--collect"],
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, r.stderr
        assert summary_without_seconds(slurm) == a
        print("OK: the Slurm job array's summary equals the local run's")
        return 0
    finally:
        subprocess.run([SCRIPT, "stop", cluster], timeout=120)
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())

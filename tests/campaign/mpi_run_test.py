#!/usr/bin/env python3
"""gfobench run under mpirun, checked against gfobench run in one process.

usage: mpi_run_test.py GFOBENCH MPIEXEC SCRATCH CHECK [ARGS]

CHECK is one of
  same RANKS JOBS   the trials of `mpirun -np RANKS gfobench run --jobs JOBS` are those of one
                    process (tests/determinism/same_trials.py), each records the host and a rank
                    below RANKS, and results.json describes the host
  resume            mpirun killed (SIGTERM) mid-campaign leaves a journal of finished trials;
                    rerunning with another number of ranks resumes it and ends with the trials of
                    a clean run
  rank-dies         one rank killed with SIGKILL (as a crash in a trial would) ends the job; the
                    other ranks' finished trials are in the journal and a rerun resumes them
  bad-campaign      a bad campaign file under 3 ranks: one error message, non-zero exit
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SAME_TRIALS = os.path.join(HERE, "..", "determinism", "same_trials.py")

# Trials of very different costs (a 10-D Rastrigin with CMA-ES against 2-D Monte Carlo), with
# sampled points and targets so that every field of a trial travels through MPI.
QUICK_CAMPAIGN = """name = "mpi-quick"
budget = 3000
repetitions = 2
record_points = 5
problems = ["rastrigin-10", "robot-apr20-case1", "bbob-f15-10:instance=3", "branin"]
solvers = ["mc", "cmaes", { id = "nlopt-crs2", label = "crs2" }, "ga"]
targets = [100, 10, 1]
"""

# About 5 s at one thread on this machine (2-core, 2.x GHz): long enough to be killed midway.
SLOW_CAMPAIGN = """name = "mpi-slow"
budget = 200000
repetitions = 4
problems = ["robot-apr20-case1", "rastrigin-10"]
solvers = ["mc", "cmaes", "ga"]
targets = [100, 10]
"""


class Check:
    def __init__(self, gfobench, mpiexec, scratch):
        self.gfobench = gfobench
        self.mpiexec = mpiexec
        self.scratch = scratch
        shutil.rmtree(scratch, ignore_errors=True)
        os.makedirs(scratch)

    def path(self, name):
        return os.path.join(self.scratch, name)

    def campaign(self, name, text):
        file = self.path(name + ".toml")
        with open(file, "w") as f:
            f.write(text)
        return file

    def mpirun(self, ranks):
        command = [self.mpiexec, "--oversubscribe", "-np", str(ranks)]
        if os.geteuid() == 0:
            command.append("--allow-run-as-root")
        return command

    def run(self, command, expect=0):
        done = subprocess.run(command, capture_output=True, text=True, timeout=120)
        if expect is not None and done.returncode != expect:
            fail(f"{' '.join(command)} exited {done.returncode}, expected {expect}\n"
                 f"stdout:\n{done.stdout}\nstderr:\n{done.stderr}")
        return done

    def single(self, campaign, out):
        return self.run([self.gfobench, "run", campaign, "--out", self.path(out), "--jobs", "2"])

    def same_trials(self, a, b):
        done = subprocess.run([sys.executable, SAME_TRIALS, self.path(a) + "/results.json",
                               self.path(b) + "/results.json"], capture_output=True, text=True)
        if done.returncode != 0:
            fail(f"{a} and {b} differ:\n{done.stdout}{done.stderr}")
        print(done.stdout.strip())


def fail(message):
    print("FAILED: " + message, file=sys.stderr)
    sys.exit(1)


def journal_trials(path):
    """Finished trials in a journal: lines that parse and have a problem field."""
    count = 0
    with open(path) as f:
        for line in f:
            try:
                if "problem" in json.loads(line):
                    count += 1
            except json.JSONDecodeError:
                pass
    return count


def load(path):
    with open(path) as f:
        return json.load(f)


def check_same(check, ranks, jobs):
    campaign = check.campaign("quick", QUICK_CAMPAIGN)
    check.single(campaign, "single")
    done = check.run(check.mpirun(ranks) + [check.gfobench, "run", campaign, "--out",
                                            check.path("mpi"), "--jobs", str(jobs)])
    check.same_trials("single", "mpi")
    results = load(check.path("mpi") + "/results.json")
    hosts = {m["host"] for m in results.get("machines", [])}
    if not hosts:
        fail("results.json has no \"machines\" list")
    for machine in results["machines"]:
        for field in ("cpu_model", "cores"):
            if field not in machine:
                fail(f"machines entry {machine} lacks {field}")
    ranks_seen = set()
    for trial in results["trials"]:
        if trial.get("host") not in hosts:
            fail(f"trial {trial['problem']} / {trial['solver']} ran on host "
                 f"{trial.get('host')}, not one of the described hosts {sorted(hosts)}")
        if not isinstance(trial.get("rank"), int) or not 0 <= trial["rank"] < ranks:
            fail(f"trial {trial['problem']} / {trial['solver']} has rank {trial.get('rank')}, "
                 f"expected 0 .. {ranks - 1}")
        ranks_seen.add(trial["rank"])
    # The output comes from rank 0 alone: one summary, one "written" line.
    if done.stdout.count("written: ") != 1:
        fail(f"expected one 'written:' line from rank 0, got:\n{done.stdout}")
    print(f"{ranks} ranks x {jobs} jobs: ranks that ran trials: {sorted(ranks_seen)}")


def start_and_wait_for_trials(check, command, journal, trials):
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               text=True)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if process.poll() is not None:
            fail(f"{' '.join(command)} ended ({process.returncode}) before it could be killed:"
                 f"\n{process.stderr.read()}")
        if os.path.exists(journal) and journal_trials(journal) >= trials:
            return process
        time.sleep(0.02)
    process.kill()
    fail(f"no {trials} trials in {journal} after 60 s")


def start_slow_run(check, ranks, name):
    """The slow campaign run once without MPI into "clean", then under mpirun with `ranks`
    ranks into `name`, returned once 3 trials are journaled: (campaign, out, journal, process)."""
    campaign = check.campaign("slow", SLOW_CAMPAIGN)
    check.single(campaign, "clean")
    out = check.path(name)
    journal = out + "/journal.jsonl"
    process = start_and_wait_for_trials(
        check, check.mpirun(ranks) + [check.gfobench, "run", campaign, "--out", out, "--jobs", "1"],
        journal, 3)
    return campaign, out, journal, process


def check_resumed(check, command, kept, name):
    """`command` resumes the `kept` journaled trials of `name` and ends with the clean run's."""
    done = check.run(command)
    if f"resumed {kept} trials" not in done.stderr:
        fail(f"the rerun did not say it resumed {kept} trials:\n{done.stderr}")
    check.same_trials("clean", name)


def check_resume(check):
    campaign, out, journal, process = start_slow_run(check, 2, "killed")
    process.send_signal(signal.SIGTERM)
    process.wait(timeout=60)
    kept = journal_trials(journal)
    total = len(load(check.path("clean") + "/results.json")["trials"])
    print(f"killed mpirun: exit {process.returncode}, {kept} of {total} trials in the journal")
    if os.path.exists(out + "/results.json"):
        fail("the killed run wrote results.json; it should have been stopped before the end")
    if not 3 <= kept < total:
        fail(f"expected between 3 and {total - 1} journaled trials, found {kept}")
    check_resumed(check, check.mpirun(3) + [check.gfobench, "run", campaign, "--out", out,
                                            "--jobs", "1"], kept, "killed")


def rank_processes(parent):
    """(pid, rank) of the processes mpirun `parent` started, from their environment."""
    found = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            if ppid != parent:
                continue
            with open(f"/proc/{pid}/environ", "rb") as f:
                env = dict(v.split(b"=", 1) for v in f.read().split(b"\0") if b"=" in v)
        except (OSError, ValueError, IndexError):
            continue
        if b"OMPI_COMM_WORLD_RANK" in env:
            found.append((int(pid), int(env[b"OMPI_COMM_WORLD_RANK"])))
    return found


def check_rank_dies(check):
    campaign, out, journal, process = start_slow_run(check, 3, "crashed")
    victims = [pid for pid, rank in rank_processes(process.pid) if rank == 1]
    if not victims:
        process.kill()
        fail("rank 1's process was not found among mpirun's children")
    os.kill(victims[0], signal.SIGKILL)
    process.wait(timeout=60)
    if process.returncode == 0:
        fail("mpirun exited 0 although rank 1 was killed")
    kept = journal_trials(journal)
    print(f"rank 1 killed: mpirun exit {process.returncode}, {kept} trials in the journal")
    if kept < 3 or os.path.exists(out + "/results.json"):
        fail(f"expected at least 3 journaled trials and no results.json, found {kept}")
    # Without MPI this time: the journal is the same whatever ran it.
    check_resumed(check, [check.gfobench, "run", campaign, "--out", out, "--jobs", "2"], kept,
                  "crashed")


def check_bad_campaign(check):
    campaign = check.campaign("bad", 'name = "bad"\nbudget = "many"\nproblems = ["sphere-2"]\n')
    done = check.run(check.mpirun(3) + [check.gfobench, "run", campaign, "--out",
                                        check.path("bad-out")], expect=None)
    output = done.stdout + done.stderr
    if done.returncode == 0:
        fail("a bad campaign file exited 0")
    count = output.count("'budget' is a string")
    if count != 1:
        fail(f"the error about 'budget' appears {count} times, expected once:\n{output}")
    if output.count("gfobench: error:") != 1:
        fail(f"expected one 'gfobench: error:' line:\n{output}")
    print(f"bad campaign: exit {done.returncode}, reported once")


def main(argv):
    if len(argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    check = Check(argv[0], argv[1], argv[2])
    name, args = argv[3], argv[4:]
    if name == "same":
        check_same(check, int(args[0]), int(args[1]))
    elif name == "resume":
        check_resume(check)
    elif name == "rank-dies":
        check_rank_dies(check)
    elif name == "bad-campaign":
        check_bad_campaign(check)
    else:
        print(__doc__, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

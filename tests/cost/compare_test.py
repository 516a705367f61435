#!/usr/bin/env python3
"""instruction_count.py compare on hand-made files: its verdicts and exit statuses.

usage: compare_test.py INSTRUCTION_COUNT_PY FIXTURE_DIR WORK_DIR
"""
import os
import subprocess
import sys


def compare(tool, base, new, *options):
    result = subprocess.run([sys.executable, tool, "compare", base, new, *options],
                            capture_output=True, text=True)
    return result.returncode, result.stdout + result.stderr


def verdict_of(output, workload):
    for line in output.splitlines():
        fields = line.split()
        if fields and fields[0] == workload:
            return fields[-1]
    return None


def main(tool, fixtures, work_dir):
    os.makedirs(work_dir, exist_ok=True)
    base = os.path.join(fixtures, "base.json")
    fixture = lambda name: os.path.join(fixtures, name)
    not_json = os.path.join(work_dir, "not-json.json")
    with open(not_json, "w", encoding="utf-8") as f:
        f.write("{\"format\": \"gfobench-instructions/1\", ")
    robot = "objective/robot-apr20-case1"
    failures = []

    def expect(what, status, output, wanted_status, verdicts=()):
        problems = []
        if status != wanted_status:
            problems.append(f"exit status {status}, expected {wanted_status}")
        for workload, wanted in verdicts:
            got = verdict_of(output, workload)
            if got != wanted:
                problems.append(f"{workload}: verdict {got}, expected {wanted}")
        print(f"{'ok' if not problems else 'FAIL':4}  {what}")
        if problems:
            failures.append(what)
            print("      " + "; ".join(problems) + "\n" + output)

    status, out = compare(tool, base, base)
    expect("equal files", status, out, 0,
           [(robot, "same"), ("solver/mc/sphere-10", "same")])
    status, out = compare(tool, base, fixture("robot-one-percent-more.json"))
    expect("1 % more at the default 0.5 %", status, out, 1,
           [(robot, "more"), ("objective/sphere-10", "same")])
    if "cost regression: " + robot not in out:
        failures.append("regression line")
        print("FAIL  the regression is not named:\n" + out)
    status, out = compare(tool, base, fixture("robot-one-percent-more.json"), "--tolerance", "0.02")
    expect("1 % more at 2 %", status, out, 0, [(robot, "same")])
    status, out = compare(tool, fixture("robot-one-percent-more.json"), base)
    expect("1 % fewer", status, out, 0, [(robot, "fewer")])
    status, out = compare(tool, base, fixture("within-tolerance-and-fewer.json"))
    expect("0.3 % more and 2 % fewer", status, out, 0,
           [(robot, "same"), ("solver/mc/sphere-10", "fewer")])
    status, out = compare(tool, base, fixture("other-workloads.json"))
    expect("different workload sets", status, out, 2)
    status, out = compare(tool, base, os.path.join(work_dir, "missing.json"))
    expect("a missing file", status, out, 2)
    status, out = compare(tool, base, not_json)
    expect("a file that is not JSON", status, out, 2)
    status, out = compare(tool, base, base, "--tolerance", "-0.1")
    expect("a negative tolerance", status, out, 2)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))

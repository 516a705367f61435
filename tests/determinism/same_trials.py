#!/usr/bin/env python3
"""Exits 0 when result sets hold the same trials, bit for bit, timings aside.

usage: same_trials.py RESULTS.json RESULTS.json [...]

Every trial field but the wall, CPU and objective times and where and when it ran (host, MPI
rank, conditions block)
must be equal: best_f, best_x,
evaluations, evaluations to targets, traces, terminations and messages. Floats are compared by
their exact value (JSON keeps 17 significant digits, enough to tell any two doubles apart).
"""
import json
import sys

TIMINGS = {"wall_seconds", "cpu_seconds", "objective_seconds"}
WHERE = {"host", "rank", "block"}


def trials(path):
    with open(path) as f:
        data = json.load(f)
    out = {}
    for trial in data["trials"]:
        key = (trial["problem"], trial["solver"], trial["repetition"])
        out[key] = {k: v for k, v in trial.items() if k not in TIMINGS | WHERE}
    return out


def main(paths):
    if len(paths) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    reference = trials(paths[0])
    failures = 0
    for path in paths[1:]:
        other = trials(path)
        if set(other) != set(reference):
            print(f"{path}: trials {sorted(set(other) ^ set(reference))} are in one set only")
            failures += 1
            continue
        for key in sorted(reference):
            a, b = reference[key], other[key]
            for field in sorted(set(a) | set(b)):
                if a.get(field) != b.get(field):
                    print(f"{path}: {key[0]} / {key[1]} #{key[2]}: {field} differs "
                          f"({str(a.get(field))[:80]} against {str(b.get(field))[:80]})")
                    failures += 1
                    break
    print(f"{len(reference)} trials, {len(paths)} result sets: "
          + ("identical" if failures == 0 else f"{failures} differences"))
    return 0 if failures == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

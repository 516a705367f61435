#!/usr/bin/env python3
"""Two runs of one instruction_count binary under callgrind count the same instructions in
every workload, to the instruction.

usage: same_counts_test.py INSTRUCTION_COUNT_SH BUILD_DIR WORK_DIR [native]

With `native` (a build for -march=native) on a CPU with AVX-512 the test is skipped (exit 77):
valgrind 3.19 cannot run AVX-512 instructions. scripts/check-determinism.sh then runs it on its
x86-64-v3 build, so CI checks the counts on every machine.
"""
import json
import os
import subprocess
import sys


def run(script, build_dir, out):
    subprocess.run(["bash", script, build_dir, "--out", out], check=True)
    with open(out, encoding="utf-8") as f:
        return {w["name"]: w for w in json.load(f)["workloads"]}


def has_avx512():
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            return any(line.startswith("flags") and " avx512f" in line for line in f)
    except OSError:
        return False


def main(script, build_dir, work_dir, build_kind=""):
    if build_kind == "native" and has_avx512():
        print("skipped: this build is for -march=native and the CPU has AVX-512, which valgrind "
              "3.19 cannot run; scripts/check-determinism.sh counts on its x86-64-v3 build")
        return 77
    os.makedirs(work_dir, exist_ok=True)
    runs = [run(script, build_dir, os.path.join(work_dir, f"run{k}.json")) for k in (1, 2)]
    if list(runs[0]) != list(runs[1]):
        print(f"different workloads: {list(runs[0])} and {list(runs[1])}")
        return 1
    differ = 0
    for name, first in runs[0].items():
        second = runs[1][name]
        same = first["instructions"] == second["instructions"]
        differ += not same
        print(f"{'same' if same else 'DIFFERENT':9}  {name}: {first['instructions']}"
              + ("" if same else f" and {second['instructions']}"))
    if any(w["instructions"] <= 0 for w in runs[0].values()):
        print("a workload counted no instructions: were the client requests seen?")
        return 1
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))

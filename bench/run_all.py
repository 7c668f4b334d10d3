#!/usr/bin/env python3
"""Runs every bench_* program in a directory and repeats their BENCH lines at the end."""
import os
import subprocess
import sys


def main(argv):
    directory = argv[1] if len(argv) > 1 else "build/bench"
    if not os.path.isdir(directory):
        print(f"run_all: no benchmark directory {directory}; build with `make bench`", file=sys.stderr)
        return 2
    programs = sorted(p for p in os.listdir(directory) if p.startswith("bench_") and os.access(os.path.join(directory, p), os.X_OK))
    lines, failed = [], []
    for program in programs:
        print(f"== {program}", flush=True)
        result = subprocess.run([os.path.join(directory, program)], stdout=subprocess.PIPE, text=True)
        sys.stdout.write(result.stdout)
        lines += [line for line in result.stdout.splitlines() if line.startswith("BENCH ")]
        if result.returncode != 0:
            failed.append(program)
    print("== summary")
    for line in lines:
        print(line)
    if failed:
        print("run_all: failed: " + ", ".join(failed), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

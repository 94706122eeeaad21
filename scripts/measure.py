#!/usr/bin/env python3
"""Runs commands N times each and prints, one line per command, its best wall time (s) and
its peak RSS (MiB). Several commands, separated by '::', are run in turn (A B C A B C ...),
so that a slow spell of the machine weighs on all of them alike: their ratios are fair.
usage: measure.py N COMMAND... [:: COMMAND...]...  ->  "<best seconds> <peak MiB>" per command"""
import os
import subprocess
import sys
import time

runs, words = int(sys.argv[1]), sys.argv[2:]
commands = [[]]
for word in words:
    if word == "::":
        commands.append([])
    else:
        commands[-1].append(word)
best, peak = [float("inf")] * len(commands), [0] * len(commands)
for _ in range(runs):
    for i, cmd in enumerate(commands):
        t0 = time.perf_counter()
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL)
        _, status, usage = os.wait4(proc.pid, 0)
        best[i] = min(best[i], time.perf_counter() - t0)
        peak[i] = max(peak[i], usage.ru_maxrss)  # KiB on Linux
        if os.waitstatus_to_exitcode(status) != 0:
            sys.exit(f"measure.py: {' '.join(cmd)} failed")
for b, p in zip(best, peak):
    print(f"{b:.3f} {p / 1024:.1f}")

#!/usr/bin/env python3
"""Runs a command N times and prints its best wall time (s) and its peak RSS (MiB).
usage: measure.py N COMMAND...   ->  "<best seconds> <peak MiB>" on stdout"""
import os
import subprocess
import sys
import time

runs, cmd = int(sys.argv[1]), sys.argv[2:]
best, peak = float("inf"), 0
for _ in range(runs):
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    best = min(best, time.perf_counter() - t0)
    peak = max(peak, usage.ru_maxrss)  # KiB on Linux
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"measure.py: {' '.join(cmd)} failed")
print(f"{best:.3f} {peak / 1024:.1f}")

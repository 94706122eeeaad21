#!/usr/bin/env python3
"""--threads 1 keeps a whole run on one core: every step takes the count, reading and writing
included (set_default_threads), not only the engine's passes. A process whose CPU time (user
plus system) exceeds its wall time has run on more than one core at once; before the count
reached every step, `mask --threads 1` on a 2048^2 DEM used 1.15 s of CPU per second.

usage: threads_one_core.py HILLSHADOW DEM OUTDIR
"""
import os
import subprocess
import sys
import time

hs, dem, out = sys.argv[1:4]
os.makedirs(out, exist_ok=True)
one = ["-q", "--threads", "1"]
runs = {
    "mask": [hs, "mask", dem, f"{out}/threads_mask.tif", "-az", "100", "-alt", "15", *one],
    "relief": [hs, "relief", dem, f"{out}/threads_relief.tif", "-az", "330", "-alt", "20", *one],
    "series": [hs, "series", dem, "--date", "2026-06-21", "--from", "11:00", "--to", "13:00", "--step", "1h",
               "--products", "sunhours", "-o", f"{out}/threads_series", *one],
}
failed = False
for name, cmd in runs.items():
    start = time.perf_counter()
    proc = subprocess.Popen(cmd)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    cpu = usage.ru_utime + usage.ru_stime
    ok = os.waitstatus_to_exitcode(status) == 0 and cpu <= 1.05 * wall + 0.005
    print(f"{name}: wall {wall:.3f} s, CPU {cpu:.3f} s: {'one core' if ok else 'FAILED: more than one core, or an error'}")
    failed |= not ok
sys.exit(1 if failed else 0)

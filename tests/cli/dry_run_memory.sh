#!/usr/bin/env bash
# --dry-run's peak memory estimate bounds the job's real peak (its resident set, from the
# kernel): a day's series on the real Earth over a DEM of many lattice blocks (each block keeps
# its lowered region besides the grid), the same with --flat-earth, and a mask. A scheduler's
# --mem set from the estimate must not kill the job.
# usage: dry_run_memory.sh HILLSHADOW OUT_DIR DEM
set -euo pipefail
[ -f "$3" ] || { echo "skipped: $3 not found (the shared DEMs are absent)"; exit 77; }
hs=$1 out=$2/dry_run_memory dem=$3
rm -rf "$out"; mkdir -p "$out"
python3 - "$hs" "$out" "$dem" <<'PY'
import json, subprocess, sys
hs, out, dem = sys.argv[1:]
day = ["series", dem, "--date", "2026-06-21", "--tz", "Europe/Paris", "--step", "30m", "-q"]
runs = {
    "series sunhours, real Earth": day + ["--products", "sunhours", "-o", f"{out}/earth"],
    "series sunhours,beam, real Earth": day + ["--products", "sunhours,beam", "-o", f"{out}/beam"],
    "series sunhours, --flat-earth": day + ["--products", "sunhours", "-o", f"{out}/flat", "--flat-earth"],
    "mask at a 5 degree sun, real Earth": ["mask", dem, f"{out}/mask.tif", "--azimuth", "100", "--altitude", "5", "-q"],
}
# Each job in a process of its own, whose children's peak is then that job's alone.
peak_of = "import resource, subprocess, sys; subprocess.run(sys.argv[1:], check=True); " \
          "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024)"
fail = 0
for name, args in runs.items():
    estimate = json.loads(subprocess.check_output([hs] + args + ["--dry-run"]))["peak_memory_bytes"]
    peak = int(subprocess.check_output([sys.executable, "-c", peak_of, hs] + args))
    verdict = "ok" if peak <= estimate else "FAIL"
    fail |= peak > estimate
    print(f"{verdict}: {name}: peak {peak / 2**20:.1f} MiB, --dry-run's estimate {estimate / 2**20:.1f} MiB")
sys.exit(fail)
PY

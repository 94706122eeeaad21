#!/usr/bin/env bash
# The README's two commands as a new user runs them on a bare Debian 12: a debootstrap minbase
# chroot with only git and ca-certificates added, a clone of this repository's HEAD in it with
# ../shared copied beside the clone, then scripts/demo.sh and scripts/test.sh there, in that
# order. Their logs are kept in WORKDIR/logs; the chroot's mounts are undone on every exit.
# Run it after changing scripts/install-deps.sh: CI's machine keeps what was once installed by
# hand, so only a bare root shows a missing package. Not part of CI (20-30 min on 2 cores).
# Needs root, debootstrap (scripts/install-deps.sh installs it) and Debian's mirror ($MIRROR).
# Only committed work is checked: the clone is of HEAD.
# usage: scripts/bare-check.sh [WORKDIR]        (default /var/tmp/hillshadow-bare-check)
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
shared=$(dirname "$repo")/shared
work=${1:-/var/tmp/hillshadow-bare-check}
mirror=${MIRROR:-http://deb.debian.org/debian}
[ "$(id -u)" -eq 0 ] || { echo "bare-check.sh: run as root (debootstrap, chroot, mounts)" >&2; exit 1; }
command -v debootstrap >/dev/null ||
  { echo "bare-check.sh: debootstrap not installed (scripts/install-deps.sh installs it)" >&2; exit 1; }
root=$(realpath -m "$work/root") logs=$work/logs

# Mounts inside the chroot, undone in reverse order whatever happens (set -e, a signal),
# after the processes still running in it (daemons a killed test left) are ended.
mounted=()
undo_mounts() {
  local i pid
  for pid in $(ls /proc | grep -E '^[0-9]+$'); do
    if [ "$(readlink "/proc/$pid/root" 2>/dev/null)" = "$root" ]; then kill -9 "$pid" 2>/dev/null || true; fi
  done
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount -R "${mounted[i]}" 2>/dev/null || umount -lR "${mounted[i]}" || true; done
  mounted=()
}
trap undo_mounts EXIT
trap 'exit 130' INT TERM
mount_in_root() {  # mount_in_root TARGET MOUNT_ARGS...
  local target=$root$1; shift
  mount "$@" "$target"
  mounted+=("$target")
  mount --make-rslave "$target" 2>/dev/null || true
}
# A previous run killed hard may have left mounts: never delete through them.
if [ -d "$root" ]; then
  for m in $(findmnt -rn -o TARGET | grep -F "$root/" | sort -r); do umount -lR "$m" || true; done
fi
rm -rf "$root" "$logs"
mkdir -p "$root" "$logs"
started=$(date +%s)
say() { echo "bare-check: $*" | tee -a "$logs/summary.txt"; }

say "debootstrap --variant=minbase bookworm from $mirror into $root"
debootstrap --variant=minbase bookworm "$root" "$mirror" >"$logs/debootstrap.log" 2>&1 ||
  { tail -20 "$logs/debootstrap.log"; exit 1; }
cp /etc/resolv.conf "$root/etc/resolv.conf"
cat >"$root/etc/apt/sources.list" <<EOF
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb http://deb.debian.org/debian-security bookworm-security main
EOF
mount_in_root /proc -t proc proc
mount_in_root /sys --rbind /sys
mount_in_root /dev --rbind /dev

in_root() {  # in_root LOG COMMAND: a login-like clean environment, as root
  chroot "$root" /usr/bin/env -i HOME=/root TERM=dumb LANG=C.UTF-8 \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin bash -c "$2" >>"$logs/$1.log" 2>&1
}
in_root setup "apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends git ca-certificates" ||
  { tail -20 "$logs/setup.log"; exit 1; }
# The chroot shares the host's network (its resolv.conf above), so it trusts what the host
# trusts: the host's local CAs (a proxy's, where its network has one), for HTTPS to PyPI.
if compgen -G "/usr/local/share/ca-certificates/*.crt" >/dev/null; then
  cp /usr/local/share/ca-certificates/*.crt "$root/usr/local/share/ca-certificates/"
  in_root setup "update-ca-certificates" || { tail -20 "$logs/setup.log"; exit 1; }
fi
mkdir -p "$root/work"
git clone --quiet "$repo" "$root/work/hillshadow"
say "clone of $(git -C "$repo" rev-parse --short HEAD) ($(git -C "$repo" log -1 --format=%s | cut -c1-60))"
if [ -d "$shared" ]; then
  cp -a "$shared" "$root/work/shared"
  say "../shared copied beside the clone ($(du -sh "$shared" | cut -f1))"
else
  say "no $shared: the tests of the shared DEMs will skip"
fi

status=0
for step in demo test; do
  t0=$(date +%s)
  rc=0
  in_root "$step" "cd /work/hillshadow && scripts/$step.sh" || rc=$?
  say "scripts/$step.sh: exit $rc in $(($(date +%s) - t0)) s (log $logs/$step.log)"
  [ $rc -eq 0 ] || status=1
done
# What the test run says of itself: CTest's tally, the skips and the fuzzers' verdicts.
grep -E 'tests passed|tests failed|^test\.sh:|^  skipped|^fuzz_[a-z]+: (FAILED|stat::peak_rss_mb)' "$logs/test.log" |
  tee -a "$logs/summary.txt" || true
say "$([ $status -eq 0 ] && echo PASSED || echo FAILED) in $(($(date +%s) - started)) s; logs in $logs"
exit $status

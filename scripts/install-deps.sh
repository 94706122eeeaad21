#!/usr/bin/env bash
# Installs every Debian 12 package needed to build, test and benchmark hillshadow: this is
# the single list. Every program a test or script runs comes from it (scripts/test.sh fails a
# test that would skip for a missing one). Idempotent: installs only what is missing. Needs
# root (or sudo).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libopenimageio-dev openimageio-tools libopenexr-dev
  libtiff-dev libgeotiff-dev libdeflate-dev
  libproj-dev   # PROJ: every CRS (EPSG database, inverse projections); libgeotiff uses it too
  libgeographiclib-dev geographiclib-tools
  libcli11-dev libgtest-dev
  libtinyxml2-dev  # the VRT mosaics of --context
  libhowardhinnant-date-dev tzdata
  libvulkan-dev glslc mesa-vulkan-drivers
  gdal-bin python3
  python3-numpy python3-pyproj  # tests/oracle/earth_oracle.py: the independent ray cast (PROJ from Python)
  time          # /usr/bin/time -f %M: peak memory of the bounded context reads (cli.tiles_context)
  proj-bin      # proj -V, projinfo: the convergence oracle and the feet CRS of the geodesy tests
  man-db        # man -l: the man page renders without groff warnings (cli.man_render)
  parallel      # GNU parallel: the README's parallel example (cli.readme_examples)
  slurm-wlm munge  # a one-node Slurm cluster for scripts/slurm-tiles.sh (cli.slurm_tiles)
  procps        # free: bench.sh names the machine
  python3-matplotlib  # scripts/plot-scale.py: the log-log plot of scripts/bench-scale.sh
  grass-core    # GRASS r.sun: the beam comparison of cli.rsun_compare
  clang libclang-rt-14-dev libomp-14-dev  # scripts/fuzz.sh: libFuzzer and sanitizers
  llvm-14       # llvm-symbolizer: sanitizer stacks with function names, which tests/fuzz/lsan.supp matches
                # (clang's recommends, left out by --no-install-recommends)
  debootstrap   # scripts/bare-check.sh: the README's commands in a bare Debian 12 chroot
  python3-venv  # .oracle-venv: pvlib, the test-only oracle of cli.irradiance_pvlib (from PyPI, below)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
else
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The test-only oracles: pvlib and whitebox-workflows from PyPI, pinned, in a virtual environment
# beside the sources (git ignores it). Only the tests use it; the product depends on Debian
# packages alone.
root=$(cd "$(dirname "$0")/.." && pwd)
venv="$root/.oracle-venv"
requirements="$root/scripts/oracle-requirements.txt"
if ! "$venv/bin/python" -c 'import pvlib, whitebox_workflows' 2>/dev/null || ! cmp -s "$requirements" "$venv/requirements.txt"; then
  echo "install-deps: creating $venv (pvlib and whitebox-workflows, the test oracles)"
  python3 -m venv "$venv"
  # pip trusts its own certificate bundle unless told otherwise: point it at Debian's store
  # (which holds the machine's local CAs, a proxy's for one) unless pip is configured already.
  if [ -z "${PIP_CERT:-}" ] && ! "$venv/bin/pip" config get global.cert >/dev/null 2>&1 &&
     [ -f /etc/ssl/certs/ca-certificates.crt ]; then
    export PIP_CERT=/etc/ssl/certs/ca-certificates.crt
  fi
  "$venv/bin/pip" install -q --disable-pip-version-check -r "$requirements"
  cp "$requirements" "$venv/requirements.txt"
else
  echo "install-deps: $venv already holds the pinned oracles"
fi

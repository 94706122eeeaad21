#!/usr/bin/env python3
"""Tiny files whose headers claim huge rasters: every command fails fast (exit 1, one stderr
line naming the file and the reason) with a small peak memory, instead of allocating what the
header claims. Before, a 17 KB TIFF claiming 46341 x 46341 pixels reached 8.4 GB resident.

Each run is limited to 3 GiB of address space (so that a regression fails here instead of
swapping the machine); its peak resident memory is read from wait4().
usage: huge_claims.py HILLSHADOW OUT_DIR
"""
import os
import re
import resource
import struct
import subprocess
import sys
import time
import zlib

MAX_RSS_MB = 300
AS_LIMIT = 3 << 30


def tiff(path, width, height, bits=32, sample_format=3, compression=8, rows_per_strip=None, strips=None,
         fake=None):
    """A little-endian classic TIFF. strips: the data of each strip; fake: (offset, count) pairs
    written as the strip tables instead (data that is not in the file)."""
    rows_per_strip = rows_per_strip or height
    data = b"".join(strips or [])
    offsets, counts, pos = [], [], 8
    for s in strips or []:
        offsets.append(pos)
        counts.append(len(s))
        pos += len(s)
    if fake:
        offsets = [o for o, _ in fake]
        counts = [c for _, c in fake]
    n = len(offsets)
    arrays = struct.pack("<%dI" % n, *offsets) + struct.pack("<%dI" % n, *counts)
    arrays_at = 8 + len(data)
    ifd_at = arrays_at + len(arrays)
    ifd_at += ifd_at & 1

    def entry(tag, typ, count, value):
        return struct.pack("<HHI", tag, typ, count) + value

    def short(v):
        return struct.pack("<HH", v, 0)

    def long_(v):
        return struct.pack("<I", v)

    one_strip = n == 1
    entries = [
        entry(256, 4, 1, long_(width)),
        entry(257, 4, 1, long_(height)),
        entry(258, 3, 1, short(bits)),
        entry(259, 3, 1, short(compression)),
        entry(262, 3, 1, short(1)),
        entry(273, 4, n, long_(offsets[0] if one_strip else arrays_at)),
        entry(277, 3, 1, short(1)),
        entry(278, 4, 1, long_(rows_per_strip)),
        entry(279, 4, n, long_(counts[0] if one_strip else arrays_at + 4 * n)),
        entry(339, 3, 1, short(sample_format)),
    ]
    ifd = struct.pack("<H", len(entries)) + b"".join(entries) + struct.pack("<I", 0)
    body = b"II*\x00" + struct.pack("<I", ifd_at) + data + arrays
    body += b"\x00" * (ifd_at - len(body))
    with open(path, "wb") as f:
        f.write(body + ifd)


def png(path, width, height):
    def chunk(kind, payload):
        return struct.pack(">I", len(payload)) + kind + payload + struct.pack(">I", zlib.crc32(kind + payload))
    ihdr = struct.pack(">IIBBBBB", width, height, 16, 0, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(b"\0" * 64)) +
                chunk(b"IEND", b""))


def limit():
    resource.setrlimit(resource.RLIMIT_AS, (AS_LIMIT, AS_LIMIT))


def main():
    hs, out = sys.argv[1], os.path.join(sys.argv[2], "huge_claims")
    os.makedirs(out, exist_ok=True)
    side = 46341  # 46341^2 > 2^31 pixels
    cases = []

    # A single DEFLATE strip of 16 KB for 46341 x 46341 Float32 (8.6 GB): beyond ~1032:1.
    p = os.path.join(out, "deflate_strip.tif")
    tiff(p, side, side, strips=[zlib.compress(b"\0" * 16384, 1) + os.urandom(16000)])
    cases.append((p, r"claims 46341 x 46341 pixels .* DEFLATE data, more than a 1032:1 expansion"))

    # Uncompressed, one strip per row, the strips' bytes nowhere in the file.
    p = os.path.join(out, "strips_past_end.tif")
    tiff(p, side, side, compression=1, rows_per_strip=1, fake=[(min(8 + i * side * 4, 0xFFFF0000), side * 4) for i in range(side)])
    cases.append((p, r"truncated or corrupt file\?\): strip [0-9]+ ends at byte .*past the end of the file"))

    # Uncompressed, one strip claiming 8.6 GB (an offset table of its own is not needed).
    p = os.path.join(out, "one_huge_strip.tif")
    tiff(p, side, side, compression=1, fake=[(8, 0xFFFFFFF0)])
    cases.append((p, r"strip 0 ends at byte .*past the end of the file"))

    # Plausible for the file (DEFLATE of zeros, ~615:1) but not for 3 GiB of address space:
    # 20000 x 20000 pixels need about 8 GB at ~20 bytes per pixel.
    p = os.path.join(out, "compressible.tif")
    row = zlib.compress(b"\0" * 40000, 9)
    tiff(p, 20000, 20000, bits=16, sample_format=2, rows_per_strip=1, strips=[row] * 20000)
    cases.append((p, r"20000 x 20000 pixels need about 8\.0 GB of memory; only 3\.2 GB is available"))

    # A PNG header claiming 100000 x 100000 16-bit pixels over a 64-byte IDAT.
    p = os.path.join(out, "huge.png")
    png(p, 100000, 100000)
    cases.append((p, r"claims 100000 x 100000 pixels .* PNG \(DEFLATE\) data"))

    # A 121-byte PGM claiming 46341 x 46341 16-bit pixels: OpenImageIO is no longer asked to
    # probe formats, so it is not a raster here at all (it used to reach 1.9 GB resident).
    p = os.path.join(out, "huge.pgm")
    with open(p, "wb") as f:
        header = b"P5\n46341 46341\n65535\n"
        f.write(header + b"\0" * (121 - len(header)))
    cases.append((p, r"huge.pgm: not a readable raster \(not a GeoTIFF, OpenEXR or PNG file\)"))

    failures = 0
    for path, regex in cases:
        for command in (["info", path], ["mask", path, os.path.join(out, "o.tif"), "--azimuth", "110",
                                           "--altitude", "8", "--pixel-size", "1"]):
            start = time.monotonic()
            with open(os.path.join(out, "stderr"), "w+b") as errfile:
                proc = subprocess.Popen([hs] + command, stdout=subprocess.DEVNULL, stderr=errfile,
                                        preexec_fn=limit)
                returncode, rss_kb = run_to_end(proc.pid, timeout=60)
                errfile.seek(0)
                err = errfile.read()
            seconds = time.monotonic() - start
            rss_mb = rss_kb / 1024
            err = err.decode(errors="replace")
            lines = err.splitlines()
            what = "%s %s" % (command[0], os.path.basename(path))
            problems = []
            if returncode != 1:
                problems.append("exit status %s, expected 1" % returncode)
            if len(lines) != 1 or not re.search(regex, err):
                problems.append("stderr %r does not match /%s/ on one line" % (err, regex))
            if rss_mb > MAX_RSS_MB:
                problems.append("peak resident memory %.0f MB > %d MB" % (rss_mb, MAX_RSS_MB))
            if seconds > 10:
                problems.append("took %.1f s" % seconds)
            if os.path.exists(os.path.join(out, "o.tif")):
                problems.append("wrote an output")
            print("%s: %s, %.0f MB peak, %.2f s" % ("FAIL" if problems else "ok", what, rss_mb, seconds))
            for problem in problems:
                print("  " + problem)
            failures += bool(problems)
    if failures:
        sys.exit(1)
    print("ok: every huge claim failed fast, with one line and little memory")


def run_to_end(pid, timeout):
    """Waits for the child (killing it after timeout seconds): its exit status (negative: the
    signal) and its peak resident memory in KiB, from wait4()."""
    deadline = time.monotonic() + timeout
    while True:
        done, status, usage = os.wait4(pid, os.WNOHANG)
        if done:
            code = os.waitstatus_to_exitcode(status)
            return code, usage.ru_maxrss
        if time.monotonic() > deadline:
            os.kill(pid, 9)
        time.sleep(0.02)


if __name__ == "__main__":
    main()

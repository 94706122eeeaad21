#!/usr/bin/env bash
# `hillshadow points` at pixel centres (height 0) gives exactly what the rasters of `series`
# (sunhours, firstlight, lastlight, beam, and the sky's diffuse, reflected, global) and of `mask --time` hold at those pixels (read with
# gdallocationinfo); lon,lat, GeoJSON and JSON lines give the same table; a point outside the
# DEM is reported, not dropped. With SHARED_DEM_DIR, on a UTM DEM: x,y -> lon,lat -> x,y.
# usage: points_match_series.sh HILLSHADOW DEM OUT_DIR [SHARED_DEM_DIR]
set -euo pipefail
hs=$1 dem=$2 out=$3/points shared=${4:-}
rm -rf "$out"; mkdir -p "$out"

# Pixel-centre coordinates of some pixels (edges and corners among them), from the geotransform.
centres() {  # DEM CSV PIXELS
  gdalinfo -json "$1" | python3 -c '
import json, random, sys
info = json.load(sys.stdin); gt = info["geoTransform"]; w, h = info["size"]
random.seed(12)
pix = [(0, 0), (w - 1, h - 1), (0, h - 1), (w - 1, 0), (w // 2, h // 2)]
pix += [(random.randrange(w), random.randrange(h)) for _ in range(int(sys.argv[2]))]
with open(sys.argv[1], "w") as f, open(sys.argv[1] + ".pix", "w") as p:
    f.write("id,x,y\n")
    for k, (c, r) in enumerate(pix):
        f.write("p%d,%r,%r\n" % (k, gt[0] + (c + 0.5) * gt[1], gt[3] + (r + 0.5) * gt[5]))
        p.write("%d %d\n" % (c, r))
' "$2" "$3"
}
centres "$dem" "$out/pts.csv" 60

day=(--date 2026-06-21 --tz America/New_York --step 20m --linke 3.5 --directions 8)
products=sunhours,firstlight,lastlight,beam,diffuse,reflected,global
"$hs" series "$dem" "${day[@]}" --products $products -o "$out/s" -q
"$hs" points "$dem" "$out/pts.csv" "${day[@]}" --products $products -o "$out/day.csv" -q
t=2026-06-21T07:10
"$hs" mask "$dem" "$out/m.tif" --time $t --tz America/New_York -q
"$hs" points "$dem" "$out/pts.csv" --time $t --tz America/New_York -o "$out/instant.csv" -q
for p in ${products//,/ }; do gdallocationinfo -valonly "$out/s_$p.tif" <"$out/pts.csv.pix" >"$out/$p.txt"; done
gdallocationinfo -valonly "$out/m.tif" <"$out/pts.csv.pix" >"$out/mask.txt"

python3 - "$out" <<'EOF'
import csv, math, struct, sys
out = sys.argv[1]
def f32(text):
    v = float(text) if text.strip() not in ("", "nan", "-nan") else float("nan")
    return struct.unpack("f", struct.pack("f", v))[0]
def same(a, b):
    return (math.isnan(a) and math.isnan(b)) or a == b
rows = list(csv.DictReader(open(out + "/day.csv")))
bad = 0
for p in ("sunhours", "firstlight", "lastlight", "beam", "diffuse", "reflected", "global"):
    ref = [f32(l) for l in open("%s/%s.txt" % (out, p))]
    assert len(ref) == len(rows), (p, len(ref), len(rows))
    diff = [k for k, r in enumerate(rows) if not same(f32(r[p]), ref[k])]
    print("%s: %d of %d points differ from the series raster" % (p, len(diff), len(rows)))
    for k in diff[:3]: print("  ", rows[k]["id"], rows[k][p], ref[k])
    bad += len(diff)
mask = [int(float(l)) for l in open(out + "/mask.txt")]
inst = list(csv.DictReader(open(out + "/instant.csv")))
diff = [k for k, r in enumerate(inst) if int(r["shadow"]) != mask[k] or r["status"] != "ok"]
lit = sum(1 for m in mask if m == 0)
print("shadow: %d of %d points differ from mask --time (%d lit, %d shadow)" % (len(diff), len(inst), lit, len(mask) - lit))
bad += len(diff)
assert all(r["status"] == "ok" for r in rows)
sys.exit(1 if bad else 0)
EOF

# One instant with --products: the irradiances (W/m2) equal series --time's rasters, the
# shadow column mask --time's.
t=2026-06-21T07:30
sky=(--tz America/New_York --linke 3.5 --directions 8)
"$hs" series "$dem" --time $t "${sky[@]}" --products beam,diffuse,reflected,global -o "$out/i" -q
"$hs" points "$dem" "$out/pts.csv" --time $t "${sky[@]}" --products beam,diffuse,reflected,global -o "$out/instant_w.csv" -q
"$hs" mask "$dem" "$out/mi.tif" --time $t --tz America/New_York -q
for p in beam diffuse reflected global; do gdallocationinfo -valonly "$out/i_$p.tif" <"$out/pts.csv.pix" >"$out/i_$p.txt"; done
gdallocationinfo -valonly "$out/mi.tif" <"$out/pts.csv.pix" >"$out/i_mask.txt"
python3 - "$out" <<'EOF'
import csv, math, struct, sys
out = sys.argv[1]
f32 = lambda t: struct.unpack("f", struct.pack("f", float(t) if t.strip() not in ("", "nan", "-nan") else float("nan")))[0]
rows = list(csv.DictReader(open(out + "/instant_w.csv")))
bad = 0
for p in ("beam", "diffuse", "reflected", "global"):
    ref = [f32(l) for l in open("%s/i_%s.txt" % (out, p))]
    diff = [k for k, r in enumerate(rows) if not (f32(r[p]) == ref[k] or (math.isnan(ref[k]) and math.isnan(f32(r[p]))))]
    print("instant %s: %d of %d points differ from series --time's raster" % (p, len(diff), len(rows)))
    bad += len(diff)
mask = [int(float(l)) for l in open(out + "/i_mask.txt")]
diff = [k for k, r in enumerate(rows) if int(r["shadow"]) != mask[k] or r["time"] != "2026-06-21T07:30:00-04:00"]
print("instant shadow and time: %d of %d points differ (%d in shadow)" % (len(diff), len(rows), sum(mask)))
sys.exit(1 if bad + len(diff) else 0)
EOF

# A measured series (GHI and DHI stamped in UTC, DNI by closure: the same at every height, one
# value per frame) with Hay-Davies: the points still equal the rasters bit for bit.
python3 - "$out/sky.csv" <<'EOF'
import math, sys
with open(sys.argv[1], "w") as f:
    f.write("time,ghi,dhi\n")
    for h in range(25):
        up = max(0.0, math.sin(math.pi * (h - 9.5) / 15))
        f.write("2026-06-%02dT%02d:00:00Z,%.1f,%.1f\n" % (21 + h // 24, h % 24, 820 * up, 60 + 90 * up))
    f.write("2026-06-22T03:00:00Z,0,0\n2026-06-22T06:00:00Z,0,0\n")
EOF
measured=(--irradiance "$out/sky.csv" --diffuse-model haydavies)
"$hs" series "$dem" "${day[@]}" "${measured[@]}" --products diffuse,reflected,global -o "$out/m" -q
"$hs" points "$dem" "$out/pts.csv" "${day[@]}" "${measured[@]}" --products diffuse,reflected,global -o "$out/day_m.csv" -q
for p in diffuse reflected global; do gdallocationinfo -valonly "$out/m_$p.tif" <"$out/pts.csv.pix" >"$out/m_$p.txt"; done
python3 - "$out" <<'EOF'
import csv, math, struct, sys
out = sys.argv[1]
def f32(text):
    v = float(text) if text.strip() not in ("", "nan", "-nan") else float("nan")
    return struct.unpack("f", struct.pack("f", v))[0]
rows = list(csv.DictReader(open(out + "/day_m.csv")))
bad = 0
for p in ("diffuse", "reflected", "global"):
    ref = [f32(l) for l in open("%s/m_%s.txt" % (out, p))]
    diff = [k for k, r in enumerate(rows) if not (f32(r[p]) == ref[k] or (math.isnan(f32(r[p])) and math.isnan(ref[k])))]
    print("measured %s: %d of %d points differ from the series raster" % (p, len(diff), len(rows)))
    bad += len(diff)
assert any(f32(r["global"]) > 0 for r in rows)
sys.exit(1 if bad else 0)
EOF

# The same points as lon,lat (the DEM is geographic), as GeoJSON, and as JSON lines.
python3 - "$out" <<'EOF'
import csv, json, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(out + "/pts.csv")))
with open(out + "/ll.csv", "w") as f:
    f.write("LAT,Lon,ID\n")
    for r in rows: f.write("%s,%s,%s\n" % (r["y"], r["x"], r["id"]))
feats = [{"type": "Feature", "id": r["id"], "properties": {},
          "geometry": {"type": "Point", "coordinates": [float(r["x"]), float(r["y"])]}} for r in rows]
json.dump({"type": "FeatureCollection", "features": feats}, open(out + "/pts.geojson", "w"), indent=1)
EOF
"$hs" points "$dem" "$out/ll.csv" "${day[@]}" --products $products -o "$out/day_ll.csv" -q
"$hs" points "$dem" "$out/pts.geojson" "${day[@]}" --products $products -o "$out/day_gj.csv" -q
cmp "$out/day.csv" "$out/day_ll.csv" || { echo "FAIL: lon,lat differs from x,y"; exit 1; }
cmp "$out/day.csv" "$out/day_gj.csv" || { echo "FAIL: GeoJSON differs from CSV"; exit 1; }
"$hs" points "$dem" "$out/pts.csv" "${day[@]}" --format jsonl --timeline -q >"$out/day.jsonl"
python3 - "$out" <<'EOF'
import csv, json, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(out + "/day.csv")))
lines = [json.loads(l) for l in open(out + "/day.jsonl")]
assert len(lines) == len(rows)
for r, j in zip(rows, lines):
    for k in ("sunhours", "firstlight", "lastlight", "beam"):
        a = None if r[k] == "" else float(r[k])
        assert a == j[k], (k, r, j)
    lit = sum(1 for s in j["timeline"] if s == 0)
    assert lit > 0 or j["sunhours"] == 0, j
print("ok: lon,lat and GeoJSON give the same table; JSON lines the same values, with timelines")
EOF
echo "id,x,y,height_above_ground" >"$out/outside.csv"
echo "far,-90.5,36.6,2" >>"$out/outside.csv"
"$hs" points "$dem" "$out/outside.csv" --time $t --tz America/New_York -q | grep -q '^far,-90.5,36.6,.*,2,outside,$' ||
  { echo "FAIL: an outside point is not reported as outside"; exit 1; }
echo "ok: a point outside the DEM is reported as outside"

# A projected DEM: the lon,lat that points reports for x,y give back the same x,y (Newton).
if [ -n "$shared" ] && [ -f "$shared/olinda_dem_utm25s.tif" ]; then
  utm=$shared/olinda_dem_utm25s.tif
  centres "$utm" "$out/utm.csv" 20
  "$hs" points "$utm" "$out/utm.csv" --time 2026-12-21T08:00 --tz America/Recife -q >"$out/utm_xy.csv"
  python3 -c '
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
with open(sys.argv[2], "w") as f:
    f.write("id,lon,lat\n")
    for r in rows: f.write("%s,%s,%s\n" % (r["id"], r["lon"], r["lat"]))
' "$out/utm_xy.csv" "$out/utm_ll.csv"
  "$hs" points "$utm" "$out/utm_ll.csv" --time 2026-12-21T08:00 --tz America/Recife -q >"$out/utm_ll_out.csv"
  python3 -c '
import csv, sys
a = list(csv.DictReader(open(sys.argv[1]))); b = list(csv.DictReader(open(sys.argv[2])))
worst = max(max(abs(float(p["x"]) - float(q["x"])), abs(float(p["y"]) - float(q["y"]))) for p, q in zip(a, b))
diff = sum(1 for p, q in zip(a, b) if (p["shadow"], p["status"]) != (q["shadow"], q["status"]))
print("UTM: x,y -> lon,lat -> x,y within %.3g m; %d of %d shadow states differ" % (worst, diff, len(a)))
sys.exit(1 if worst > 1e-4 or diff else 0)
' "$out/utm_xy.csv" "$out/utm_ll_out.csv"
fi

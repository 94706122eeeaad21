# Per-tile hours of direct sun for a folder of DEM tiles, then one mosaic: a worked example of
# hillshadow in a Makefile. Each tile is computed with the whole folder as --context, through
# one VRT of it built once (OUT/context.vrt), so terrain beyond a tile's edge casts its shadows
# into it and the mosaic has no seams; only the part of the neighbours that can shadow the
# tile is read, and a job's cost does not grow with the folder (a glob per job would open
# every tile's header in every job). Every product is written
# atomically, so an interrupted `make` never leaves a half-written tile that a later run
# would trust.
#
#   make -f scripts/tiles.mk TILES=dem_tiles OUT=out/tiles DATE=2026-06-21 TZ=Europe/Vilnius -j4
#
# Each tile takes the sun and ground pixel size at its own centre (the most accurate light for
# it). To reproduce a whole-mosaic run bit for bit instead, fix the light for every tile:
#   SERIES_FLAGS="--lat 54.7 --lon 25.3 --convergence 0 --pixel-size 30 --force-pixel-size"
# A product depends on every tile, since any neighbour may shadow it.

HILLSHADOW ?= hillshadow
TILES ?= tiles
OUT ?= out/tiles
DATE ?= 2026-06-21
STEP ?= 15m
TZ ?=
SERIES_FLAGS ?=
# One worker thread per job: make -jN runs N jobs, a core each (twice as fast as N jobs that
# each take every core, measured on 2 cores).
THREADS ?= 1

tiles := $(wildcard $(TILES)/*.tif)
sunhours := $(patsubst $(TILES)/%.tif,$(OUT)/%_sunhours.tif,$(tiles))
tz_flag := $(if $(TZ),--tz $(TZ))

.PHONY: all clean
all: $(OUT)/sunhours.vrt

$(OUT)/%_sunhours.tif: $(TILES)/%.tif $(OUT)/context.vrt
	$(HILLSHADOW) series $< --date $(DATE) $(tz_flag) --step $(STEP) --products sunhours --outdir $(OUT) -q --threads $(THREADS) $(SERIES_FLAGS) --context $(OUT)/context.vrt

# The context of every job: any tile may shadow any other, so it depends on them all.
$(OUT)/context.vrt: $(tiles) | $(OUT)
	gdalbuildvrt -q -overwrite $@ $^

$(OUT)/sunhours.vrt: $(sunhours)
	gdalbuildvrt -q -overwrite $@ $^

$(OUT):
	mkdir -p $@

clean:
	rm -f $(sunhours) $(OUT)/sunhours.vrt $(OUT)/context.vrt

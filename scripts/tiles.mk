# Per-tile hours of direct sun for a folder of DEM tiles, then one mosaic: a worked example of
# hillshadow in a Makefile. Every product is written atomically, so an interrupted `make`
# never leaves a half-written tile that a later run would trust.
#
#   make -f scripts/tiles.mk TILES=dem_tiles OUT=out/tiles DATE=2026-06-21 TZ=Europe/Vilnius -j4
#
# Note: each tile is shaded on its own, so terrain beyond a tile's edge casts no shadow into it;
# give the tiles an overlap (a buffer) as wide as the longest shadow you care about.

HILLSHADOW ?= hillshadow
TILES ?= tiles
OUT ?= out/tiles
DATE ?= 2026-06-21
STEP ?= 15m
TZ ?=
SERIES_FLAGS ?=

tiles := $(wildcard $(TILES)/*.tif)
sunhours := $(patsubst $(TILES)/%.tif,$(OUT)/%_sunhours.tif,$(tiles))
tz_flag := $(if $(TZ),--tz $(TZ))

.PHONY: all clean
all: $(OUT)/sunhours.vrt

$(OUT)/%_sunhours.tif: $(TILES)/%.tif | $(OUT)
	$(HILLSHADOW) series $< --date $(DATE) $(tz_flag) --step $(STEP) --products sunhours --outdir $(OUT) -q $(SERIES_FLAGS)

$(OUT)/sunhours.vrt: $(sunhours)
	gdalbuildvrt -q -overwrite $@ $^

$(OUT):
	mkdir -p $@

clean:
	rm -f $(sunhours) $(OUT)/sunhours.vrt

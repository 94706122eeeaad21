# One big DEM cut into jobs without cutting the file: each job computes a JOBxJOB pixel window
# with --srcwin, the rest of the DEM serving as context, then gdalbuildvrt joins the windows.
# The mosaic equals a single run over the whole DEM, bit for bit, and each job reads only the
# part of the DEM that can shadow its window.
#
#   make -f scripts/srcwin.mk DEM=big.tif OUT=out/jobs JOB=2048 DATE=2026-06-21 -j8
#
# As in tiles.mk, each window takes the sun at its own centre unless SERIES_FLAGS fixes the
# light (--lat/--lon/--convergence, --pixel-size --force-pixel-size).

HILLSHADOW ?= hillshadow
DEM ?= dem.tif
OUT ?= out/jobs
JOB ?= 1024
DATE ?= 2026-06-21
STEP ?= 15m
TZ ?=
SERIES_FLAGS ?=
# One worker thread per job: make -jN runs N jobs, a core each (twice as fast as N jobs that
# each take every core, measured on 2 cores).
THREADS ?= 1

size := $(shell $(HILLSHADOW) info $(DEM) --json | sed -n 's/^{"width": \([0-9]*\), "height": \([0-9]*\),.*/\1 \2/p')
width := $(word 1,$(size))
height := $(word 2,$(size))
# Job names are XOFF_YOFF; the last column and row of jobs are narrower when JOB does not divide.
starts = $(shell seq 0 $(JOB) $$(( $(1) - 1 )))
jobs := $(foreach y,$(call starts,$(height)),$(foreach x,$(call starts,$(width)),$(x)_$(y)))
products := $(foreach j,$(jobs),$(OUT)/job_$(j)_sunhours.tif)
tz_flag := $(if $(TZ),--tz $(TZ))
span = $(shell echo $$(( $(1) + $(JOB) > $(2) ? $(2) - $(1) : $(JOB) )))
# The window of job XOFF_YOFF ($* in the recipe).
xoff = $(word 1,$(subst _, ,$*))
yoff = $(word 2,$(subst _, ,$*))

.PHONY: all clean
all: $(OUT)/sunhours.vrt

$(OUT)/job_%_sunhours.tif: $(DEM) | $(OUT)
	$(HILLSHADOW) series $(DEM) -o $(OUT)/job_$* --date $(DATE) $(tz_flag) --step $(STEP) --products sunhours -q --threads $(THREADS) \
	  --srcwin $(xoff) $(yoff) $(call span,$(xoff),$(width)) $(call span,$(yoff),$(height)) $(SERIES_FLAGS)

$(OUT)/sunhours.vrt: $(products)
	gdalbuildvrt -q -overwrite $@ $^

$(OUT):
	mkdir -p $@

clean:
	rm -f $(products) $(OUT)/sunhours.vrt

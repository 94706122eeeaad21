"""What rsun_compare.py and rsun_sky_compare.py share: the comparison's grid (OUT_DIR/dem.tif,
through gdalinfo) and its rasters, raw native Float32 files OUT_DIR/NAME.f32 that
rsun_compare.sh writes. Plain Python, no numpy."""
import json
import subprocess
from array import array


class Grid:
    def __init__(self, out):
        self.out = out
        self.info = json.loads(subprocess.run(["gdalinfo", "-json", out + "/dem.tif"], check=True,
                                              capture_output=True, text=True).stdout)
        self.W, self.H = self.info["size"]

    def raster(self, name):
        a = array("f")
        with open("%s/%s.f32" % (self.out, name), "rb") as f:
            a.frombytes(f.read())
        assert len(a) == self.W * self.H, (name, len(a))
        return a

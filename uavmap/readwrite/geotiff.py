"""The estimated map as a Cloud-Optimized GeoTIFF, through rasterio: what QGIS and farm software read.

:func:`write_map_cog` writes one raster of the field's lattice, a pixel per plot, three float32 bands:

1. ``estimate``: the MPM class of each plot (0..K-1);
2. ``uncertainty``: ``1 - max_k P(x_i = k | observations)``;
3. ``observed``: the class observed at the plot, ``-1`` where it was not observed.

Cells of the bounding lattice that are not plots (a masked field) hold the nodata value ``NaN`` in
every band. Raster row 0 is the field's last lattice row (the far edge from plot ``(0, 0)``), so
the image is north-up for a field of heading 0.

**Georeference.** A field with a ``[field.geo]`` table gets CRS ``EPSG:4326`` and the affine
transform that *is* the field's own tangent-plane mapping (:meth:`uavmap.field.GeoReference.to_wgs84`
is affine in the local metres: a rotation by the heading, then metres to degrees at the origin's
latitude), so a pixel's centre maps to the plot centre's latitude and longitude exactly as uavmap
computes them. A field without one gets **no CRS** and the local transform ``x = col * s``,
``y = (height - row) * s`` metres from the outer corner of plot ``(0, 0)`` (``s`` the plot size):
GIS tools then show it in field metres, and it can be placed later with a georeferencer.

The file is written as a plain tiled GeoTIFF in memory, then copied by GDAL's ``COG`` driver
(DEFLATE, internal overviews), so it streams from a web server like any COG. The copy goes to a
temporary file in the same folder that one ``os.replace`` puts in place
(:func:`uavmap.files.atomic_write`): a killed writer leaves the old file or none.

Examples
--------
>>> import tempfile, pathlib
>>> import numpy as np
>>> from uavmap.field import Field, GeoReference
>>> f = Field.grid(4, 3, 2.0, geo=GeoReference(43.5, 1.5))
>>> p = pathlib.Path(tempfile.mkdtemp()) / "map.tif"
>>> _ = write_map_cog(f, np.zeros(12, int), np.full(12, 0.5), {3: 1}, p)
>>> import rasterio
>>> with rasterio.open(p) as src:
...     src.count, src.crs.to_epsg(), float(src.read(3)[2, 3])
(3, 4326, 1.0)
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from uavmap.errors import InputError
from uavmap.field import EARTH_RADIUS_M, Field

BANDS = ("estimate", "uncertainty", "observed")
"""Band descriptions, in band order."""

NOT_OBSERVED = -1.0
"""Value of the ``observed`` band at plots not observed."""


def cog_available() -> bool:
    """Whether rasterio (and so GDAL's COG driver) is installed."""
    try:
        import rasterio  # noqa: F401
    except ImportError:
        return False
    return True


def field_transform(field: Field) -> tuple[Any, Any]:
    """The affine transform of the field's raster (pixel corner to map coordinates) and its CRS.

    Returns
    -------
    (affine.Affine, rasterio.crs.CRS or None)
        ``EPSG:4326`` degrees with a geo-reference (the tangent-plane mapping, heading included),
        else ``None`` and local metres (see the module doc).
    """
    from rasterio.crs import CRS
    from rasterio.transform import Affine

    s, height = field.plot_size, field.height
    geo = field.geo
    if geo is None:
        return Affine(s, 0.0, 0.0, 0.0, -s, height * s), None
    h = math.radians(geo.heading_deg)
    kx = math.degrees(1.0 / (EARTH_RADIUS_M * math.cos(math.radians(geo.lat))))
    ky = math.degrees(1.0 / EARTH_RADIUS_M)
    cos_h, sin_h = math.cos(h), math.sin(h)
    # local x = col * s, y = (height - row) * s; east = x cos h + y sin h, north = -x sin h + y cos h
    return Affine(kx * s * cos_h, -kx * s * sin_h, geo.lon + kx * sin_h * height * s,
                  -ky * s * sin_h, -ky * s * cos_h, geo.lat + ky * cos_h * height * s), CRS.from_epsg(4326)


def map_bands(field: Field, estimate: np.ndarray, uncertainty: np.ndarray,
              observed: Mapping[int, int]) -> np.ndarray:
    """``(3, height, width)`` float32 bands of the raster (row 0 the field's last lattice row)."""
    obs = np.full(field.n_plots, NOT_OBSERVED)
    if observed:
        obs[np.fromiter(observed.keys(), dtype=np.int64)] = np.fromiter(observed.values(), dtype=float)
    bands = np.full((3, field.height, field.width), np.nan, dtype=np.float32)
    rows = field.height - 1 - field.rows
    per_plot = (np.asarray(estimate, dtype=float), np.asarray(uncertainty, dtype=float), obs)
    for b, values in enumerate(per_plot):
        bands[b, rows, field.cols] = values
    return bands


def write_map_cog(field: Field, estimate: np.ndarray, uncertainty: np.ndarray, observed: Mapping[int, int],
                  path: str | Path) -> Path:
    """Write the estimate, its uncertainty and the observations as a Cloud-Optimized GeoTIFF.

    Parameters
    ----------
    field : Field
        The plots (and their geo-reference, if any).
    estimate : numpy.ndarray
        ``(N,)`` MPM classes.
    uncertainty : numpy.ndarray
        ``(N,)`` ``1 - max`` marginal.
    observed : mapping of int to int
        Observed plot to the class read there.
    path : str or Path
        The ``.tif`` to write.

    Returns
    -------
    Path
        ``path``.

    Raises
    ------
    InputError
        Without rasterio, or when ``path`` cannot be written (a directory, a read-only folder).
    """
    if not cog_available():
        raise InputError("writing a GeoTIFF needs rasterio: pip install rasterio", field="geotiff")
    import rasterio
    from rasterio.io import MemoryFile
    from rasterio.shutil import copy as rio_copy

    from uavmap.files import atomic_write

    path = Path(path)
    bands = map_bands(field, estimate, uncertainty, observed)
    transform, crs = field_transform(field)
    profile = {"driver": "GTiff", "width": field.width, "height": field.height, "count": 3,
               "dtype": "float32", "nodata": float("nan"), "transform": transform, "crs": crs,
               "tiled": True, "blockxsize": 256, "blockysize": 256}
    with rasterio.Env(GDAL_NUM_THREADS="2"), MemoryFile() as mem:
        with mem.open(**profile) as dst:
            dst.write(bands)
            for b, name in enumerate(BANDS, start=1):
                dst.set_band_description(b, name)
            dst.update_tags(field=field.name, plot_size_m=f"{field.plot_size:g}",
                            georeference="EPSG:4326 tangent plane" if crs is not None else
                            "none: local metres from the corner of plot (0, 0)")
        with mem.open() as src, atomic_write(path) as tmp:
            # GDAL writes a temporary file beside the target; one rename puts it in place, so a
            # kill mid-write leaves the old map or none, never a partial one (like every report file)
            rio_copy(src, str(tmp), driver="COG", compress="DEFLATE", predictor="2",
                     blocksize=256, overview_resampling="nearest")
    return path

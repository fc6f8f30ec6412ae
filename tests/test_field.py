"""Tests of the lead's uavmap/field.py: grid, mask, polygon, geo round trip, TOML errors."""

import math

import numpy as np
import pytest

from uavmap.errors import InputError
from uavmap.field import Field, GeoReference, load_field, paper_field


def test_grid_geometry():
    f = Field.grid(25, 17, 3.0)
    assert f.n_plots == 425 and len(f.edges) == 24 * 17 + 25 * 16
    assert np.all(f.edges[:, 0] < f.edges[:, 1])
    assert f.centers[0].tolist() == [1.5, 1.5]
    assert f.distance(0, 1) == 3.0 and f.manhattan(0, 26) == 6.0
    assert f.edge_axis[0] == 0 and f.edge_axis[-1] == 1
    assert sorted(f.neighbours[26].tolist()) == [1, 25, 27, 51]
    assert f.plot_at(4.0, 1.0) == 1 and f.plot_at(-1, 0) is None
    assert len(f.within(212, 12.0)) == 49
    assert f.to_grid(np.arange(425)).shape == (17, 25)


def test_mask_and_polygon():
    f = Field.from_mask(["##.", "###"])
    assert f.n_plots == 5 and not f.is_rectangle
    assert f.index(2, 1) is None and f.index(2, 0) is not None
    p = Field.from_polygon([[0, 0], [9, 0], [0, 9]], 3.0)
    assert 0 < p.n_plots < 9
    with pytest.raises(InputError, match="no plots"):
        Field.from_mask(["..", ".."])


def test_geo_round_trip():
    g = GeoReference(43.5, 1.5, 30.0)
    lat, lon = g.to_wgs84(120.0, -40.0)
    x, y = g.from_wgs84(lat, lon)
    assert math.isclose(x, 120.0, abs_tol=1e-6) and math.isclose(y, -40.0, abs_tol=1e-6)
    assert paper_field().wgs84(0)[0] > 43.5


def test_toml_field_and_errors(tmp_path):
    p = tmp_path / "f.toml"
    p.write_text('[field]\nwidth = 4\nheight = 3\nplot_size = 2.0\n[field.geo]\nlat = 1.0\nlon = 2.0\n')
    f = load_field(p)
    assert f.n_plots == 12 and f.plot_size == 2.0 and f.geo.lat == 1.0
    p.write_text("[field]\nwidth = = 3\n")
    with pytest.raises(InputError) as e:
        load_field(p)
    assert e.value.line == 2 and str(p) in e.value.render()
    p.write_text('[field]\nmask = ["...."]\n')
    with pytest.raises(InputError, match="no plots"):
        load_field(p)
    p.write_text("[field]\nwidth = 3\n")
    with pytest.raises(InputError, match="height"):
        load_field(p)

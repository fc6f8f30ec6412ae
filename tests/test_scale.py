"""Issue 27 (a million plots): the speed-ups give the same answers, and the outputs scale.

- the LBP sweeps over dirty blocks with an undo log give the messages, sweeps and damped reruns of
  the plain kernel over every node with a copy of every message;
- the stencil kernels of large fields give the CSR kernels' numbers, and the tours they plan;
- the candidate choice by partition is the choice by sort; chunked Gibbs uniforms the same maps;
- the field's vectorised edges and neighbours are the loops' ones;
- the GeoTIFF is read back by rasterio (and ``rio info``) with the field's georeference, or the local
  transform without one; the figures of a large field are downsampled, GeoJSON only when small.
"""

from __future__ import annotations

import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import uavmap.belief as belief_mod
import uavmap.goal_choice as gc
from uavmap.belief import Belief
from uavmap.field import Field, GeoReference
from uavmap.mrf import m1, preset


# ---------------------------------------------------------------------- belief: blocks and undo log
def _reference_run(b: Belief) -> tuple[int, bool, bool]:
    """The run as it was: ``_lbp_kernel`` over every node in order, the start kept as full copies."""
    g = b.mrf.graph
    order = np.arange(b.mrf.n_vars, dtype=np.int64)
    start = (b._msgs.copy(), b._dirty.copy())
    it, ok = belief_mod._lbp_kernel(b._unary, b._pairwise, g.ptr, g.nbr, g.msg_in, g.msg_out, order, b._msgs,
                                    b._dirty, b.tol, b.max_iter, 0.0, b._touched)
    if ok or b.damping <= 0:
        return int(it), bool(ok), False
    b._msgs[:], b._dirty[:] = start
    it2, ok = belief_mod._lbp_kernel(b._unary, b._pairwise, g.ptr, g.nbr, g.msg_in, g.msg_out, order, b._msgs,
                                     b._dirty, b.tol, b.max_iter, b.damping, b._touched)
    return int(it + it2), bool(ok), True


@pytest.mark.parametrize("kw", [{}, {"max_iter": 4, "damping": 0.5}, {"max_iter": 4, "damping": 0.0}])
def test_block_sweeps_and_undo_log_match_the_plain_kernel(monkeypatch, kw) -> None:
    monkeypatch.setattr(belief_mod, "LOG_START", 8)  # the log overflows and grows
    mrf = m1(Field.grid(23, 19), beta=3.0 if kw else 2.0)
    new, ref = Belief(mrf, **kw), Belief(mrf, **kw)
    ref._run_blocks = lambda: _reference_run(ref)  # type: ignore[method-assign]
    ref.run(warm=False)
    assert np.array_equal(new.marginals, ref.marginals)
    rng = np.random.default_rng(3)
    damped = 0
    held = []
    for i in rng.choice(mrf.n_vars, 40, replace=False):
        k = int(rng.integers(mrf.n_classes))
        new.observe(int(i), k)
        ref.observe(int(i), k)
        held.append((new.marginals, new.marginals.copy()))  # a caller keeps them: never touched later
        assert (new.iterations, new.converged, new.damped) == (ref.iterations, ref.converged, ref.damped)
        assert np.array_equal(new.messages, ref.messages)
        assert np.array_equal(new.marginals, ref.marginals)
        assert np.array_equal(new.mpm(), np.argmax(ref.marginals, axis=1))
        damped += new.damped
    assert all(np.array_equal(a, c) for a, c in held)  # never changed in place by later updates
    assert new._logged is None or not new._logged.any()  # the log's marks are cleared after a run
    if kw.get("damping"):
        assert damped > 0  # the damped rerun from the logged start was exercised


def test_held_marginals_and_mpm_are_never_changed_in_place() -> None:
    b = Belief(m1())
    m0, p0 = b.marginals, b.mpm()
    c0, q0 = m0.copy(), p0.copy()
    b.observe(212, 3)
    b.observe(100, 0)
    assert np.array_equal(m0, c0) and np.array_equal(p0, q0)
    assert b.mpm()[212] == 3 and np.array_equal(b.mpm(), np.argmax(b.marginals, axis=1))


def test_kept_prior_run_is_the_run(monkeypatch) -> None:
    mrf = m1(Field.grid(40, 30))
    monkeypatch.setattr(belief_mod, "PRIOR_CACHE_MIN", 10**9)
    fresh = Belief(mrf).observe(5, 1)
    monkeypatch.setattr(belief_mod, "PRIOR_CACHE_MIN", 10)
    first, again = Belief(mrf), Belief(mrf)  # the second takes up the first's run
    assert belief_mod._PRIORS["last"][0]() is mrf
    for b in (first, again):
        b.observe(5, 1)
        assert np.array_equal(b.messages, fresh.messages) and np.array_equal(b.marginals, fresh.marginals)
        assert b.iterations == fresh.iterations


# ---------------------------------------------------------------------- kernels as stencils
@pytest.mark.parametrize("model", ["M1", "M2", "M3"])
def test_stencil_kernels_give_the_csr_numbers_and_tours(monkeypatch, model) -> None:
    f = Field.grid(70, 50)
    mrf = preset(model, f)
    monkeypatch.setattr(gc, "STENCIL_MIN_PLOTS", 10**9)
    r, d = gc.measure_influence(mrf).matrix(), gc.measure_discount(mrf).matrix()
    monkeypatch.setattr(gc, "STENCIL_MIN_PLOTS", 0)
    s, sd = gc.measure_influence(mrf).matrix(), gc.measure_discount(mrf).matrix()
    assert isinstance(s, gc.Stencil) and isinstance(sd, gc.Stencil)
    b = Belief(mrf)
    rng = np.random.default_rng(0)
    for i in rng.choice(f.n_plots, 25, replace=False):
        b.observe(int(i), int(rng.integers(mrf.n_classes)))
        u = 1.0 - b.marginals.max(axis=1)
        assert np.array_equal(r @ u, s @ u)  # the second and later products take the memo's path
    for i in rng.integers(0, f.n_plots, 100):
        for a, c in ((r, s), (d, sd)):
            (ia, va), (ic, vc) = gc._row(a, int(i)), gc._row(c, int(i))
            assert np.array_equal(ia, ic) and np.array_equal(va, vc)
    for disc in (False, True):
        one = gc.Uncertainty(u, r, d if disc else None)
        two = gc.Uncertainty(u, s, sd if disc else None, s.T.tocsr())
        t1 = gc.plan_tour(f, one, None, (1.5, 1.5), (1.5, 1.5), 6000.0, 20.0)
        t2 = gc.plan_tour(f, two, None, (1.5, 1.5), (1.5, 1.5), 6000.0, 20.0)
        assert (t1.plots, t1.cost_m, t1.value) == (t2.plots, t2.cost_m, t2.value)
        assert np.array_equal(one.v, two.v) and np.array_equal(one.raw, two.raw)


def test_candidates_by_partition_are_the_sorted_choice() -> None:
    from uavmap.movement import Movement

    def by_sort(field, v, eligible, start, between, m):
        idx = np.flatnonzero(eligible)
        if len(idx) <= m:
            return idx
        d = between(field.centers[idx], np.asarray(start, dtype=float)[None])
        k = int(gc.NEAR_SHARE * m)
        near = idx[np.argsort(d, kind="stable")[:k]]
        rest = np.setdiff1d(idx, near, assume_unique=True)
        q = np.floor(v[rest] / max(float(v[rest].max()) * 1e-6, 1e-300))
        order = np.lexsort((gc.spread_rank(field)[rest], -q))
        return np.sort(np.concatenate([near, rest[order[: m - k]]]))

    rng = np.random.default_rng(1)
    for trial in range(60):
        f = Field.grid(int(rng.integers(4, 60)), int(rng.integers(4, 60)))
        between = Movement(f, ("direct", "grid")[trial % 2]).between
        v = rng.random(f.n_plots)
        v = np.round(v, 1) if trial % 3 == 0 else (np.full(f.n_plots, 0.5) if trial % 3 == 1 else v)
        eligible = rng.random(f.n_plots) < 0.8
        start = tuple(float(x) for x in f.centers[rng.integers(f.n_plots)])
        m = int(rng.integers(1, f.n_plots))
        assert np.array_equal(by_sort(f, v, eligible, start, between, m),
                              gc.choose_candidates(f, v, eligible, start, between, m))


def test_chunked_gibbs_uniforms_give_the_same_maps(monkeypatch) -> None:
    import uavmap.sampling as sampling

    mrf = m1(Field.grid(15, 11))
    whole = sampling.sample_maps(mrf, 3, seed=4, sweeps=37, evidence={5: 2})
    monkeypatch.setattr(sampling, "UNIFORM_CHUNK", 5)
    assert np.array_equal(whole, sampling.sample_maps(mrf, 3, seed=4, sweeps=37, evidence={5: 2}))


@pytest.mark.parametrize("model", ["M1", "M2"])
def test_gibbs_colours_split_among_threads_give_the_same_map(monkeypatch, model) -> None:
    import uavmap.sampling as sampling

    mrf = preset(model, Field.grid(40, 30))
    monkeypatch.setattr(sampling, "SPLIT_MIN_PLOTS", 10**9)
    one = sampling.sample_maps(mrf, 1, seed=2, sweeps=21, evidence={3: 1})
    monkeypatch.setattr(sampling, "SPLIT_MIN_PLOTS", 0)
    monkeypatch.setenv("UAVMAP_GAIN_THREADS", "2")
    assert np.array_equal(one, sampling.sample_maps(mrf, 1, seed=2, sweeps=21, evidence={3: 1}))


def test_vectorised_edges_and_neighbours() -> None:
    f = Field.from_mask(["##.###", "######", ".####.", "###..#"])
    pairs = []
    where = {(int(c), int(r)): i for i, (c, r) in enumerate(zip(f.cols, f.rows))}
    for dc, dr in ((1, 0), (0, 1)):
        for i, (c, r) in enumerate(zip(f.cols.tolist(), f.rows.tolist())):
            if (c + dc, r + dr) in where:
                pairs.append((i, where[(c + dc, r + dr)]))
    assert f.edges.tolist() == [list(p) for p in pairs]
    for i in range(f.n_plots):
        want = sorted([j for a, j in pairs if a == i] + [a for a, j in pairs if j == i])
        assert f.neighbours[i].tolist() == want
    assert len(f.neighbours) == f.n_plots and f.index(3, 0) is None and f.index(9, 9) is None
    assert f.distance_outside(*f.centers[3]) == 0.0 and f.distance_outside(-3.0, 1.0) == pytest.approx(3.0)


# ---------------------------------------------------------------------- outputs
rasterio = pytest.importorskip("rasterio")


@pytest.mark.parametrize("geo", [GeoReference(43.5296, 1.4990, 0.0), GeoReference(-33.9, 151.2, 30.0), None])
def test_geotiff_is_read_back_with_the_field_georeference(tmp_path: Path, geo) -> None:
    from uavmap.readwrite.geotiff import BANDS, NOT_OBSERVED, write_map_cog

    f = Field.from_mask(["#####.", "######", "######"], plot_size=2.5, geo=geo)
    est = np.arange(f.n_plots) % 4
    unc = np.linspace(0, 0.7, f.n_plots)
    path = write_map_cog(f, est, unc, {4: 3, 7: 0}, tmp_path / "estimate.tif")
    with rasterio.open(path) as src:
        assert src.driver == "GTiff" and src.count == 3 and src.descriptions == BANDS
        assert src.tags(ns="IMAGE_STRUCTURE").get("LAYOUT") == "COG"
        assert src.width == f.width and src.height == f.height
        bands = src.read()
        for i in (0, 4, 7, f.n_plots - 1):
            r, c = f.height - 1 - int(f.rows[i]), int(f.cols[i])
            assert bands[0, r, c] == est[i] and bands[1, r, c] == pytest.approx(unc[i], abs=1e-7)
            x, y = src.xy(r, c)  # the pixel centre
            cx, cy = f.centers[i]
            if geo is None:
                assert src.crs is None and (x, y) == pytest.approx((cx, cy), abs=1e-9)
            else:
                lat, lon = geo.to_wgs84(float(cx), float(cy))
                assert src.crs.to_epsg() == 4326 and (x, y) == pytest.approx((lon, lat), abs=1e-10)
        assert bands[2, f.height - 1 - int(f.rows[4]), int(f.cols[4])] == 3
        assert bands[2, f.height - 1 - int(f.rows[5]), int(f.cols[5])] == NOT_OBSERVED
        assert np.isnan(bands[:, 0, 5]).all()  # the masked cell (top row, first string): nodata
    rio = shutil.which("rio") or str(Path(sys.executable).with_name("rio"))
    if Path(rio).exists():
        info = json.loads(subprocess.run([rio, "info", str(path)], capture_output=True, text=True,
                                         check=True).stdout)
        assert info["count"] == 3 and info["width"] == f.width
        assert (info["crs"] is None) if geo is None else info["crs"] == "EPSG:4326"


def test_large_field_report_is_downsampled_and_has_no_geojson(tmp_path: Path, monkeypatch) -> None:
    import uavmap.report as report
    from uavmap.mission import MissionConfig, run_mission

    r = run_mission(MissionConfig(strategy="random", budget_m=120.0))
    monkeypatch.setattr(report, "FIGURE_CELLS", 6)
    monkeypatch.setattr(report, "GEOJSON_MAX_PLOTS", 100)
    assert report.figure_factor(r.field) == 5
    paths = report.write_report(r, tmp_path / "a")
    assert "geojson" not in paths and paths["geotiff"].is_file()
    for name in ("maps", "flight"):
        assert paths[name].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "geojson" in report.write_report(r, tmp_path / "b", geojson=True)
    grid = r.field.to_grid(r.estimate.astype(float))
    small = report.downsample(grid, 5, classes=4)
    assert small.shape == (math.ceil(r.field.height / 5), 5)
    block = grid[:5, :5].ravel().astype(int)
    assert small[0, 0] == np.bincount(block, minlength=4).argmax()

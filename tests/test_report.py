"""The mission report: summary.json, report.html, GeoJSON read by GDAL, the figures' inputs."""

from __future__ import annotations

import html
import json
import math
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest

from uavmap.mission import MissionConfig, run_mission
from uavmap.mission.result import TRACE_FIELDS
from uavmap.report import (
    GEOJSON_DECIMALS,
    class_labels,
    episode_starts,
    estimate_geojson,
    summary_table,
    write_report,
)


class _Page(HTMLParser):
    """What the tests read from report.html: image and link targets, the summary cells, tables."""

    def __init__(self) -> None:
        super().__init__()
        self.images: list[str] = []
        self.links: list[str] = []
        self.cells: dict[str, str] = {}
        self.tables: list[str] = []
        self._key: str | None = None

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = dict(attrs)
        if tag == "img":
            self.images.append(str(a["src"]))
        elif tag == "a":
            self.links.append(str(a["href"]))
        elif tag == "td" and a.get("data-key"):
            self._key = str(a["data-key"])
            self.cells[self._key] = ""
        elif tag == "table" and a.get("id"):
            self.tables.append(str(a["id"]))
        elif tag in ("script", "link", "iframe"):
            raise AssertionError(f"report.html must be self-contained, found <{tag}>")

    def handle_endtag(self, tag: str) -> None:
        if tag == "td":
            self._key = None

    def handle_data(self, data: str) -> None:
        if self._key is not None:
            self.cells[self._key] += data


pytestmark = pytest.mark.slow  # whole missions and their figures


@pytest.fixture(scope="module")
def mission(tmp_path_factory: pytest.TempPathFactory):
    from helpers.fields import write_field

    d = tmp_path_factory.mktemp("report")
    field = write_field(d, 10, 7)
    journal = d / "out" / "journal.jsonl"
    result = run_mission(MissionConfig(field=str(field), budget_m=260.0, threshold=0.2, replan_every=5),
                         journal=journal)
    paths = write_report(result, d / "out")
    return result, paths, d / "out"


def test_report_html_opens_without_server_and_matches_summary(mission) -> None:
    result, paths, out = mission
    page = _Page()
    page.feed(paths["html"].read_text())
    assert sorted(page.images) == ["flight.png", "maps.png", "quality.png"]
    for ref in page.images + page.links:
        assert "://" not in ref and not ref.startswith("/"), ref  # relative: opens from the folder
        assert (out / ref).is_file(), ref
    for name in page.images:
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert {"summary.json", "estimate.geojson", "journal.jsonl"} <= set(page.links)
    assert {"summary", "checkpoints", "timings"} <= set(page.tables)
    summary = json.loads((out / "summary.json").read_text())
    keys = [k for k in page.cells if k != "prior" and not k.startswith("timings.")]
    assert {"strategy", "observed", "distance_m", "budget_m", "replans", "eps_per_plot", "ces"} <= set(keys)
    for key in keys:
        want = "-" if summary[key] is None else str(summary[key])
        assert page.cells[key] == want, key
    for key, text in page.cells.items():
        if key.startswith("timings."):
            assert float(text.split()[0]) == pytest.approx(summary["timings"][key[8:]], abs=0.005)
    assert page.cells["prior"] == f"{summary['prior']['eps_per_plot']} / {summary['prior']['ces']}"


def test_summary_json_trace_is_named_and_obs_cost_rounded(mission) -> None:
    result, paths, _ = mission
    summary = json.loads(paths["summary"].read_text())
    assert summary["obs_cost_m"] == 3.6  # 1.2 x 3 m, not 3.5999999999999996
    assert len(summary["trace"]) == len(result.trace) == len(result.observed) + 1
    assert all(set(t) == set(TRACE_FIELDS) for t in summary["trace"])
    assert summary["trace"][-1]["ces"] == round(result.ces, 4)
    assert summary["trace"][-1]["distance_m"] <= summary["distance_m"]


def test_geojson_is_read_by_gdal_with_uncertainty_and_observed_flag(mission) -> None:
    pyogrio = pytest.importorskip("pyogrio")
    shapely = pytest.importorskip("shapely")
    result, paths, _ = mission
    meta, _, geometry, values = pyogrio.raw.read(paths["geojson"])
    assert meta["crs"] == "EPSG:4326" and meta["geometry_type"] == "Polygon"
    cols = dict(zip(meta["fields"], values))
    assert {"class", "probability", "uncertainty", "observed", "observed_class"} <= set(cols)
    n = result.field.n_plots
    assert len(geometry) == n
    assert np.allclose(cols["uncertainty"], 1 - cols["probability"], atol=1e-4)
    assert np.allclose(cols["uncertainty"], 1 - result.marginals.max(axis=1), atol=1e-4)
    observed = np.asarray(cols["observed"], dtype=bool)
    assert observed.sum() == len(result.observed) and observed[result.observed].all()
    seen = dict(zip(result.observed, result.classes))
    for i in range(n):
        if i in seen:
            assert cols["observed_class"][i] == seen[i] and cols["uncertainty"][i] == 0.0
    area = None
    for wkb in geometry:
        poly = shapely.from_wkb(wkb)
        assert poly.is_valid and poly.exterior.is_ccw  # RFC 7946: exterior rings counter-clockwise
        area = poly.area if area is None else area
        assert poly.area == pytest.approx(area, rel=1e-2)  # all plots the same size (1 cm rounding)


def test_geojson_coordinates_have_seven_decimals(mission) -> None:
    result, paths, _ = mission
    text = paths["geojson"].read_text()
    data = json.loads(text)
    assert data["type"] == "FeatureCollection" and "crs" not in data  # RFC 7946 drops crs
    for f in data["features"]:
        assert f["type"] == "Feature" and f["geometry"]["type"] == "Polygon"
        ring = f["geometry"]["coordinates"][0]
        assert ring[0] == ring[-1] and len(ring) == 5
        for lon, lat in ring:
            assert -180 <= lon <= 180 and -90 <= lat <= 90
            for v in (lon, lat):
                assert round(v, GEOJSON_DECIMALS) == v
    assert len(text) / result.field.n_plots < 330  # bytes per plot; 16 decimals took ~380


def test_episode_starts_mark_replans(mission) -> None:
    from uavmap.mission.journal import read_journal

    result, _, out = mission
    events = read_journal(out / "journal.jsonl")
    starts = episode_starts(events, result.path[0])
    assert len(starts) == sum(e["event"] == "episode" for e in events) >= 2
    assert (starts[0]["x"], starts[0]["y"]) == result.path[0]
    replans = sum(e["event"] == "replan" for e in events)
    assert sum(s["replan"] for s in starts) == replans


def test_summary_table_texts() -> None:
    r = run_mission(MissionConfig(strategy="greedy", budget_m=math.inf, stop_at=0.02))
    text = summary_table(r)
    assert "of inf" not in text and "(no budget)" in text
    rows = [line for line in text.splitlines() if line.strip().split(" ")[0].endswith("%")]
    assert "replans -" in text and rows and all(line.endswith(" -") for line in rows)
    assert class_labels(4) == ["0 (fewest)", "1", "2", "3 (most)"]


def test_no_geojson_without_geo_reference(tmp_path: Path) -> None:
    from uavmap.field import Field

    r = run_mission(MissionConfig(strategy="random", budget_m=60.0))
    r.field = Field.grid(r.field.width, r.field.height, r.field.plot_size)
    assert estimate_geojson(r) is None
    paths = write_report(r, tmp_path)
    assert "geojson" not in paths and paths["html"].is_file()


def test_report_html_ends_with_the_glossary_and_captions_the_uncertainty(mission) -> None:
    from uavmap.glossary import GLOSSARY, UNCERTAINTY_FORMULA

    _, paths, _ = mission
    text = paths["html"].read_text()
    assert '<dl id="glossary">' in text
    for term, _ in GLOSSARY:
        assert f"<dt>{html.escape(term)}</dt>" in text, term
    assert html.escape(UNCERTAINTY_FORMULA) in text and "0 = certain" in text


def test_flight_title_counts_episodes_in_the_singular_and_wraps_long_names(mission) -> None:
    import dataclasses

    from uavmap.report import TITLE_WIDTH, flight_title

    result, _, _ = mission
    one = flight_title(result, 1)
    assert "1 episodes" not in one and ("1 episode" in one or "episode" not in one)
    assert "2 episodes" in flight_title(result, 2) or "episode" not in one
    config = dataclasses.replace(result.config, strategy="planning-net-benefit")
    long = dataclasses.replace(result, config=config)
    assert all(len(line) <= TITLE_WIDTH for line in flight_title(long, 12).splitlines())

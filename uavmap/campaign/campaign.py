"""Campaigns: many missions (models x fields x strategies [x thresholds]), run, stored and resumed.

A campaign is the paper's evaluation made one command: every strategy flies every field of every
model, and the per-run results are written as they finish so that an interrupted campaign re-run with
the same arguments only flies what is missing. Field ``i`` of a model is the ground truth Gibbs-sampled
with mission seed ``seed + i``, so every run is a pure function of its :class:`RunSpec` and results do
not depend on the number of workers, nor on the order runs finish in (they are ordered by run key).

Protocol
--------
``protocol="equal-budget"`` (the default) answers the user's question, what map one battery buys:
every strategy flies once per budget of ``budgets`` (so the static design is chosen again for each
budget, never read off a truncated curve), uses its whole budget (no coverage stop, no ``stop_at``),
and the report gives, per model x cost model x budget, planning minus each baseline as a paired
mean difference over the same fields. ``protocol="paper"`` reproduces the paper's Tables 1-2:
``greedy`` and ``greedy-constrained`` fly with no distance limit and stop at ``stop_at`` (50%) of
plots observed; the others fly to the budget; the coverage rule ends ``planning-paper`` and
``greedy-constrained`` (unless ``use_budget``).

Storage
-------
``DIR/campaign.json`` holds the arguments (the manifest); ``DIR/runs.jsonl`` one JSON line per
finished run: ``{"key", "run": RunSpec fields, "result": MissionResult.to_json(), "wall_s"}``. A DIR
from a campaign with other arguments is refused unless ``force`` (then runs whose configuration is
still planned are kept, the others dropped).

Examples
--------
>>> spec = CampaignSpec(models=("M1",), fields=2, strategies=("planning-paper", "greedy"),
...                     cost_models=("paper",), budgets=(4500.0,), protocol="paper")
>>> [r.key for r in spec.runs()][1:3]
['M1/paper/4500/planning-paper@0.6/0001', 'M1/paper/inf/greedy/0000']
>>> spec.runs()[2].budget_m
inf
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import os
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

from uavmap.errors import InputError
from uavmap.horizon import HORIZONS
from uavmap.mission.strategies import PLOT_STRATEGIES
from uavmap.mission.strategies import STRATEGIES as _STRATEGY_CLASSES

MODELS = ("M1", "M2", "M3")
STRATEGIES = tuple(_STRATEGY_CLASSES)
COST_MODELS = ("paper", "hover")
PROTOCOLS = ("paper", "equal-budget")
UNLIMITED_IN_PAPER = ("greedy", "greedy-constrained")
"""Strategies the paper flies with no distance limit (stopped at 50% sampled)."""

MANIFEST = "campaign.json"
RUNS = "runs.jsonl"
CAMPAIGN_FILES = frozenset({MANIFEST, RUNS, ".lock", "runs.csv", "checkpoints.csv", "paired.md",
                            "summary.json", "summary.txt", "ablations.md", "table_camera.md"})
"""The files a campaign reads or writes in its folder (besides :data:`CAMPAIGN_PATTERNS`)."""
CAMPAIGN_PATTERNS = ("table_*.md", "quality_vs_distance_*.png")
MAX_FIELDS = 10_000
"""Most fields a campaign flies per model and budget (the paper's tables use 20 to 100)."""
SCHEDULER_TIMEOUT_S = 3.0
SCHEDULER_GRACE_S = 2.0
"""Seconds past the connect timeout that a scheduler's handshake may take before it is given up."""

Record = dict[str, Any]
Runner = Callable[["RunSpec"], Record]


# --------------------------------------------------------------------------------------------- specs


@dataclass(frozen=True)
class RunSpec:
    """One mission of a campaign: everything that determines its result.

    Parameters
    ----------
    model : str
        ``"M1"``, ``"M2"`` or a model file.
    cost_model : str
        ``"paper"`` or ``"hover"``.
    strategy : str
        One of :data:`STRATEGIES`.
    threshold : float or None
        Replanning threshold (planning only; ``None`` for the baselines).
    field_index : int
        Index of the field in the campaign; the mission seed is ``seed``.
    seed : int
        Mission seed (ground truth Gibbs sample and any randomness of the strategy).
    budget_m : float
        Distance budget, ``math.inf`` for none.
    stop_at : float or None
        End the mission once this share of plots is observed.
    planner, movement : str
        Planning engine and movement model (planning strategy).
    field : str or None
        TOML file of the field, ``None`` for the paper's 25 x 17 field.
    n_goals : int or None
        Goals per episode (``None``: set by ``horizon``).
    horizon : str
        The planning strategy's goal horizon without ``n_goals``: ``paper`` (5 % of the plots, the
        replication's default) or ``budget`` (:mod:`uavmap.horizon`).
    use_budget : bool
        Planning keeps sampling past coverage while budget remains (``uavmap mission --use-budget``).
    ablation : str
        The fidelity ablation flown (:mod:`uavmap.campaign.ablation`; ``""``: none).
    wind, wind_met : str, optional
        The forecast planned on and the wind met (``SPEED@DIRECTION[:GUST]``; ``uavmap mission --wind``).
    """

    model: str
    cost_model: str
    strategy: str
    threshold: float | None
    field_index: int
    seed: int
    budget_m: float
    stop_at: float | None
    planner: str = "default"
    movement: str = "direct"
    field: str | None = None
    n_goals: int | None = None
    use_budget: bool = False
    horizon: str = "paper"
    domain: str | None = None
    ablation: str = ""
    wind: str | None = None
    wind_met: str | None = None
    replan_every: int | None = None

    @property
    def label(self) -> str:
        """Strategy with its threshold when it has one (``"planning@0.6"``, ``"planning@0.6+budget"``)
        and its ablation (``"greedy~eq4-plus"``)."""
        return strategy_label(self.strategy, self.threshold, self.use_budget, self.ablation)

    @property
    def key(self) -> str:
        """Unique, readable run key: ``MODEL/COST/BUDGET/LABEL/FIELD``."""
        return (f"{model_name(self.model)}/{self.cost_model}/{budget_text(self.budget_m)}/{self.label}/"
                f"{self.field_index:04d}")

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields (an infinite budget is ``"inf"``)."""
        d = dataclasses.asdict(self)
        d["budget_m"] = _json_float(self.budget_m)
        return json.loads(json.dumps(_drop_new_defaults(d)))

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> RunSpec:
        """Inverse of :meth:`to_dict`."""
        d = dict(d)
        d["budget_m"] = float(d["budget_m"])
        return cls(**d)

    def mission_config(self) -> Any:
        """The :class:`uavmap.mission.MissionConfig` of this run."""
        from uavmap.mission import MissionConfig

        kw: dict[str, Any] = dict(
            model=self.model, field=self.field, seed=self.seed, strategy=self.strategy,
            planner=None if self.planner == "default" else self.planner, movement=self.movement,
            budget_m=self.budget_m, cost_model=self.cost_model, n_goals=self.n_goals, stop_at=self.stop_at,
            use_budget=self.use_budget, horizon=self.horizon, domain=self.domain, wind=self.wind,
            wind_met=self.wind_met, replan_every=self.replan_every,
        )
        if self.threshold is not None:
            kw["threshold"] = self.threshold
        config = MissionConfig(**kw)
        if self.ablation:
            from uavmap.campaign.ablation import apply_ablation

            config = apply_ablation(config, self.ablation)
        return config


@dataclass(frozen=True)
class CampaignSpec:
    """What a campaign flies; its fields are the manifest.

    Parameters
    ----------
    models : tuple of str
        ``"M1"``, ``"M2"`` or model files.
    fields : int
        Fields per model (the paper: 150).
    seed : int
        Base seed: field ``i`` uses mission seed ``seed + i``.
    strategies : tuple of str
        Subset of :data:`STRATEGIES`.
    planner, movement : str
        Engine and movement model of the planning strategy.
    cost_models : tuple of str
        Subset of :data:`COST_MODELS`.
    budgets : tuple of float
        Energy budgets (m); every budgeted strategy flies once per budget (see ``protocol``).
    thresholds : tuple of float
        Replanning thresholds; strategies that take one (``planning-paper``) fly once per threshold.
    protocol : str
        ``"equal-budget"`` (every strategy to each budget, whole budget used) or ``"paper"``
        (greedy baselines unlimited, stopped at ``stop_at``; the coverage rule on).
    stop_at : float or None
        Under ``protocol="paper"``: share of plots observed that ends every mission (the paper's tables
        stop at 0.5). Ignored under ``equal-budget``: a mission there ends at its budget.
    field : str or None
        TOML file of the field (``None``: the paper's 25 x 17 field).
    n_goals : int or None
        Goals per planning episode (``None``: set by ``horizon``).
    horizon : str
        Goal horizon of the planning strategy: ``paper`` (default, the replication) or ``budget``.
    use_budget : bool
        The planning strategy samples past coverage while budget remains.
    ablations : tuple of str
        Fidelity ablations (:mod:`uavmap.campaign.ablation`), each flown as its own arm on the same
        fields; ``"none"`` is the arm without one. Empty: no arms (the runs of before ablations).
    wind, wind_met : str, optional
        The forecast every run plans on and the wind its vehicle meets (``--wind``, ``--wind-met``).
    """

    models: tuple[str, ...] = MODELS
    fields: int = 20
    seed: int = 0
    strategies: tuple[str, ...] = PLOT_STRATEGIES
    planner: str = "default"
    movement: str = "direct"
    cost_models: tuple[str, ...] = COST_MODELS
    budgets: tuple[float, ...] = (1000.0, 2000.0, 3000.0, 4500.0)
    thresholds: tuple[float, ...] = (0.6,)
    protocol: str = "equal-budget"
    stop_at: float | None = 0.5
    field: str | None = None
    n_goals: int | None = None
    use_budget: bool = False
    horizon: str = "paper"
    domain: str | None = None
    ablations: tuple[str, ...] = ()
    wind: str | None = None
    wind_met: str | None = None
    replan_every: int | None = None

    def validate(self) -> CampaignSpec:
        """Check every argument; raise :class:`InputError` naming the first bad one.

        Returns
        -------
        CampaignSpec
            ``self``, for chaining.
        """
        _check_names(self.models, "--models", MODELS, allow_files=True)
        _check_names(self.strategies, "--strategies", STRATEGIES)
        _check_names(self.cost_models, "--cost-model", COST_MODELS)
        if self.protocol not in PROTOCOLS:
            raise InputError(f"unknown protocol {self.protocol!r} (known: {', '.join(PROTOCOLS)})",
                             field="--protocol")
        if not isinstance(self.fields, int) or self.fields <= 0:
            raise InputError(f"need at least one field, got {self.fields}", field="--fields")
        if self.fields > MAX_FIELDS:
            raise InputError(f"at most {MAX_FIELDS} fields per model and budget (each is a mission of every "
                             f"strategy), got {self.fields}", field="--fields")
        if not self.budgets or not all(b > 0 for b in self.budgets):
            raise InputError(f"budgets must be positive, got {list(self.budgets)}", field="--budgets")
        if len(set(self.budgets)) != len(self.budgets):
            raise InputError("budgets repeat", field="--budgets")
        if not self.thresholds:
            raise InputError("give at least one threshold", field="--thresholds")
        for t in self.thresholds:
            if not (math.isfinite(t) and t >= 0):
                raise InputError(f"threshold must be >= 0, got {t:g}", field="--thresholds")
        if self.stop_at is not None and not (0 < self.stop_at <= 1):
            raise InputError(f"stop-at must be in (0, 1], got {self.stop_at:g}", field="--stop-at")
        if self.n_goals is not None and self.n_goals <= 0:
            raise InputError(f"n must be positive, got {self.n_goals}", field="--n")
        if self.horizon not in HORIZONS:
            raise InputError(f"unknown horizon {self.horizon!r} ({' or '.join(HORIZONS)})",
                             field="--horizon")
        if self.field is not None:
            from uavmap.files import check_regular

            check_regular(self.field, "field", "--field", missing_ok=False)
        from uavmap.movement import Wind

        if self.wind is not None:
            Wind.parse(self.wind, "--wind")
        if self.wind_met is not None:
            Wind.parse(self.wind_met, "--wind-met")
        if len({model_name(m) for m in self.models}) != len(self.models):
            raise InputError("models must have distinct names", field="--models")
        if self.ablations:
            from uavmap.campaign.ablation import normalise

            names = [normalise(a) for a in self.ablations]
            if len(set(names)) != len(names):
                raise InputError("ablations repeat", field="--ablation")
        self._check_model_files()
        return self

    def _check_model_files(self) -> None:
        """Read each model file once (with ``--field`` when given), before any folder or run exists:
        a bad file, or a model TOML whose own ``[field]`` is not ``--field``, is one line now."""
        files = [m for m in self.models if m not in MODELS and Path(m).suffix.lower() in (".toml", ".uai")]
        if not files:
            return
        from uavmap.field import load_field
        from uavmap.readwrite import load_model

        fld = load_field(self.field) if self.field is not None else None
        for m in files:
            load_model(m, fld)

    def arms(self) -> tuple[str, ...]:
        """The ablation of each arm, normalised (``""`` for the arm without one)."""
        if not self.ablations:
            return ("",)
        from uavmap.campaign.ablation import normalise

        return tuple(normalise(a) for a in self.ablations)

    @property
    def budget_m(self) -> float:
        """The largest budget (the horizon of the curves)."""
        return max(self.budgets)

    def budget_for(self, strategy: str, budget_m: float) -> float:
        """Distance budget a strategy flies with under the campaign's protocol."""
        if self.protocol == "paper" and strategy in UNLIMITED_IN_PAPER:
            return math.inf
        return budget_m

    def labels(self) -> list[str]:
        """Strategy labels in table order (a threshold-taking strategy once per threshold)."""
        out: list[str] = []
        for a in self.arms():
            for s in self.strategies:
                out += ([strategy_label(s, t, self._use_budget(s), a) for t in self.thresholds]
                        if uses_threshold(s) else [strategy_label(s, None, self._use_budget(s), a)])
        return out

    def _use_budget(self, strategy: str) -> bool:
        """Whether a strategy's runs lift the coverage rule (always under equal-budget)."""
        if self.protocol == "equal-budget":
            return True
        return self.use_budget and _STRATEGY_CLASSES[strategy].coverage_rule

    def runs(self) -> list[RunSpec]:
        """Every run, in key order (model, cost model, budget, strategy [threshold], field).

        Under ``protocol="paper"`` a strategy flown with no distance limit flies once, not per budget.
        """
        out = []
        stop_at = self.stop_at if self.protocol == "paper" else None
        for model in self.models:
            for cost in self.cost_models:
                seen: set[tuple[str, float]] = set()
                for budget in self.budgets:
                    for strategy in self.strategies:
                        b = self.budget_for(strategy, budget)
                        if (strategy, b) in seen:
                            continue
                        seen.add((strategy, b))
                        thresholds = self.thresholds if uses_threshold(strategy) else (None,)
                        for arm in self.arms():
                            for t in thresholds:
                                for i in range(self.fields):
                                    out.append(RunSpec(
                                        model=model, cost_model=cost, strategy=strategy, threshold=t,
                                        field_index=i, seed=self.seed + i, budget_m=b, stop_at=stop_at,
                                        planner=self.planner, movement=self.movement, field=self.field,
                                        n_goals=self.n_goals, use_budget=self._use_budget(strategy),
                                        horizon=self.horizon, ablation=arm,
                                        domain=self.domain if strategy == "planning" else None,
                                        wind=self.wind, wind_met=self.wind_met,
                                        replan_every=self.replan_every if strategy == "planning" else None))
        return out

    def manifest(self) -> dict[str, Any]:
        """The arguments as JSON, with a content hash of the field and model files."""
        d = _drop_new_defaults(dataclasses.asdict(self))
        d["field_sha256"] = _file_hash(self.field)
        d["model_sha256"] = {m: _file_hash(m) for m in self.models if m not in MODELS}
        return json.loads(json.dumps(d))  # tuples -> lists: the form read back from campaign.json


def budget_text(budget_m: float) -> str:
    """A budget as it appears in run keys and tables (``4500``, ``inf``)."""
    return f"{budget_m:g}" if math.isfinite(budget_m) else "inf"


def uses_threshold(strategy: str) -> bool:
    """Whether a strategy takes the replanning threshold (the campaign sweeps it)."""
    return _STRATEGY_CLASSES[strategy].uses_threshold


def strategy_label(strategy: str, threshold: float | None, use_budget: bool = False,
                   ablation: str = "") -> str:
    """A strategy's column name: planning carries its threshold, and ``+budget`` with --use-budget;
    an ablation arm adds ``~NAME`` (``greedy~eq4-plus``)."""
    arm = f"~{ablation}" if ablation else ""
    if threshold is None:
        return strategy + arm
    return f"{strategy}@{threshold:g}" + ("+budget" if use_budget else "") + arm


def model_name(model: str) -> str:
    """Short name of a model: a preset name as is, a file by its stem."""
    return model if model in MODELS else Path(model).stem


def _check_names(values: Iterable[str], option: str, known: tuple[str, ...], allow_files: bool = False
                 ) -> None:
    values = list(values)
    if not values:
        raise InputError("give at least one value", field=option)
    for v in values:
        if v in known or (allow_files and Path(v).is_file()):
            continue
        raise InputError(f"unknown value {v!r} (known: {', '.join(known)})", field=option)
    if len(set(values)) != len(values):
        raise InputError("values repeat", field=option)


NEWER_OPTIONS: dict[str, Any] = {"use_budget": False, "horizon": "paper", "ablation": "", "ablations": [],
                                 "domain": None, "wind": None, "wind_met": None, "replan_every": None}
"""Options added after the first campaigns were run, with their default: left out of a run's or a
manifest's JSON while at that default, so the folders of earlier campaigns still match."""


def _drop_new_defaults(d: dict[str, Any]) -> dict[str, Any]:
    return {k: v for k, v in d.items()
            if not (k in NEWER_OPTIONS and (list(v) if isinstance(v, tuple) else v) == NEWER_OPTIONS[k])}


def _json_float(x: float) -> float | str:
    return x if math.isfinite(x) else "inf"


def _file_hash(path: str | None) -> str | None:
    if path is None or not Path(path).is_file():
        return None
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]


# ------------------------------------------------------------------------------------------ one run


def run_one(spec: RunSpec) -> Record:
    """Fly one mission and return its record (the default runner; runs in a worker).

    Parameters
    ----------
    spec : RunSpec
        The run.

    Returns
    -------
    dict
        ``{"key", "run", "result", "wall_s"}``; a mission that fails with anything but an
        :class:`InputError` gives ``{"key", "run", "error"}`` instead (the campaign goes on).

    Raises
    ------
    InputError
        Bad configuration (the whole campaign stops: every run would fail the same way).
    """
    from uavmap.mission import run_mission

    t0 = time.perf_counter()
    try:
        result = run_mission(spec.mission_config())
    except (InputError, ImportError):  # bad configuration or install: every run would fail alike
        raise
    except Exception as e:  # noqa: BLE001 - one failing mission must not end a 1500-run campaign
        return {"key": spec.key, "run": spec.to_dict(), "error": f"{type(e).__name__}: {e}"}
    return {"key": spec.key, "run": spec.to_dict(), "result": result.to_json(),
            "wall_s": round(time.perf_counter() - t0, 4)}


def comparable(record: Record) -> Record:
    """A record without its timings: what must not depend on workers or machine load."""
    out = {k: v for k, v in record.items() if k not in ("wall_s",)}
    if "result" in out:
        out["result"] = {k: v for k, v in out["result"].items() if k != "timings"}
    return out


# ------------------------------------------------------------------------------------------ storage


class RunStore:
    """The campaign folder: manifest and append-only run log.

    Parameters
    ----------
    folder : str or Path
        Output folder (created if missing).
    """

    def __init__(self, folder: str | Path) -> None:
        self.folder = Path(folder)
        self.runs_path = self.folder / RUNS
        self.manifest_path = self.folder / MANIFEST

    def check_manifest(self, spec: CampaignSpec, force: bool = False) -> bool:
        """Accept the folder for ``spec``, or refuse it.

        Parameters
        ----------
        spec : CampaignSpec
            The campaign about to run.
        force : bool
            Replace a manifest from other arguments instead of refusing.

        Returns
        -------
        bool
            True when the folder held a campaign with other arguments (and ``force`` replaced it).

        Raises
        ------
        InputError
            The folder is a file, or holds a campaign from other arguments and ``force`` is false.
        """
        if self.folder.exists() and not self.folder.is_dir():
            raise InputError("is not a folder", self.folder, field="--out")
        self.check_entries()
        new = spec.manifest()
        old: dict[str, Any] | None = None
        if self.manifest_path.exists():
            try:
                old = json.loads(self.manifest_path.read_text()).get("arguments")
            except (json.JSONDecodeError, AttributeError):
                old = {"unreadable": True}
        elif self.runs_path.exists():
            old = {"missing manifest": True}
        if old is not None and old != new and not force:
            diff = _diff(old, new)
            raise InputError(f"holds a campaign with other arguments ({diff}); pass --force to replace "
                             "it or choose another --out", self.folder, field="--out")
        return old is not None and old != new

    def check_entries(self) -> None:
        """Refuse the folder if a file the campaign reads or writes there is not a regular file.

        A FIFO ``runs.csv`` would block the report for ever, a socket or a directory fail it after
        every run was flown; each is refused before anything is written, naming the entry.

        Raises
        ------
        InputError
            The folder, a folder above it, or one of its entries is of the wrong kind.
        """
        from uavmap.files import check_folder, check_regular

        check_folder(self.folder, "--out")
        if not self.folder.is_dir():
            return
        for entry in self.folder.iterdir():
            if entry.name in CAMPAIGN_FILES or any(entry.match(p) for p in CAMPAIGN_PATTERNS):
                check_regular(entry, "campaign", field="--out")

    def lock(self) -> TextIO:
        """Take the folder's lock (released when the returned file is closed).

        Raises
        ------
        InputError
            Another campaign is running in this folder.
        """
        import fcntl

        self.folder.mkdir(parents=True, exist_ok=True)
        f = open(self.folder / ".lock", "a+")
        try:
            fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            f.close()
            raise InputError("another campaign is running in this folder", self.folder,
                             field="--out") from None
        return f

    def write_manifest(self, spec: CampaignSpec, extra: dict[str, Any]) -> None:
        """Write ``campaign.json`` (atomically)."""
        self.folder.mkdir(parents=True, exist_ok=True)
        body = {"arguments": spec.manifest(), **extra}
        _atomic_write(self.manifest_path, json.dumps(body, indent=1) + "\n")

    def load(self) -> dict[str, Record]:
        """Finished runs by key (the last good line wins; a torn last line is cut off the file)."""
        done: dict[str, Record] = {}
        if not self.runs_path.exists():
            return done
        raw = self.runs_path.read_bytes()
        good = 0
        pos = 0
        for line in raw.splitlines(keepends=True):
            pos += len(line)
            if not line.endswith(b"\n"):
                break
            try:
                rec = json.loads(line)
            except json.JSONDecodeError:
                break
            good = pos
            if "result" in rec:
                done[rec["key"]] = rec
        if good < len(raw):  # a run torn mid-write by a kill: drop it, it will be flown again
            with open(self.runs_path, "r+b") as f:
                f.truncate(good)
        return done

    def keep_only(self, records: Iterable[Record]) -> None:
        """Rewrite the run log with only ``records`` (used by ``force``)."""
        text = "".join(json.dumps(r, sort_keys=True) + "\n" for r in records)
        _atomic_write(self.runs_path, text)

    def append(self, record: Record) -> None:
        """Append one run and make it durable before returning."""
        self.folder.mkdir(parents=True, exist_ok=True)
        with open(self.runs_path, "a") as f:
            f.write(json.dumps(record, sort_keys=True) + "\n")
            f.flush()
            os.fsync(f.fileno())


def _diff(old: dict[str, Any], new: dict[str, Any]) -> str:
    keys = sorted(set(old) | set(new))
    parts = [f"{k}: {old.get(k)!r} here, {new.get(k)!r} asked" for k in keys if old.get(k) != new.get(k)]
    return "; ".join(parts[:3]) + ("; ..." if len(parts) > 3 else "")


def _atomic_write(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


# ---------------------------------------------------------------------------------------- progress


class Progress:
    """A one-line progress bar on a stream: runs done, rate and time left.

    On a terminal it redraws in place; otherwise it prints a line at most every ``every_s`` seconds.

    Parameters
    ----------
    total : int
        Runs to fly in this invocation.
    skipped : int
        Runs already done before (shown, not counted in the rate).
    stream : file, optional
        Where to draw (default ``sys.stderr``); ``None`` disables it.
    """

    def __init__(self, total: int, skipped: int = 0, stream: TextIO | None = sys.stderr,
                 every_s: float = 5.0) -> None:
        self.total, self.skipped, self.stream, self.every_s = total, skipped, stream, every_s
        self.done = 0
        self.failed = 0
        self.t0 = time.perf_counter()
        self._last = -math.inf
        self._tty = bool(stream is not None and getattr(stream, "isatty", lambda: False)())

    def update(self, failed: bool = False) -> None:
        """Count one finished run and redraw."""
        self.done += 1
        self.failed += int(failed)
        self.draw(final=self.done == self.total)

    def line(self) -> str:
        """The text of the bar."""
        elapsed = time.perf_counter() - self.t0
        rate = self.done / elapsed if elapsed > 0 else 0.0
        left = (self.total - self.done) / rate if rate > 0 else math.inf
        width = 24
        fill = int(width * self.done / self.total) if self.total else width
        bar = "#" * fill + "." * (width - fill)
        extra = f", {self.skipped} already done" if self.skipped else ""
        extra += f", {self.failed} failed" if self.failed else ""
        return (f"benchmark [{bar}] {self.done}/{self.total} runs  {rate:.2f} runs/s  "
                f"elapsed {_hms(elapsed)}  left {_hms(left)}{extra}")

    def draw(self, final: bool = False) -> None:
        """Redraw now if due (always on a terminal, at the end, or every ``every_s``)."""
        if self.stream is None:
            return
        now = time.perf_counter()
        if not (self._tty or final or now - self._last >= self.every_s):
            return
        self._last = now
        end = "\n" if (final or not self._tty) else ""
        self.stream.write(("\r" if self._tty else "") + self.line() + end)
        self.stream.flush()


def _hms(seconds: float) -> str:
    if not math.isfinite(seconds):
        return "--:--"
    s = int(round(seconds))
    return f"{s // 3600}:{s % 3600 // 60:02d}:{s % 60:02d}" if s >= 3600 else f"{s // 60}:{s % 60:02d}"


RUN_SECONDS = {"planning": 10.0, "planning-choice": 3.0, "planning-tour": 4.0, "planning-sweep": 1.0,
               "planning-net-benefit": 10.0, "planning-paper": 10.0, "greedy": 1.8, "greedy-constrained": 1.6,
               "static": 0.4, "random": 0.1}
"""Rough seconds one run of a strategy takes on one core of an otherwise quiet machine: the mean
mission times of the campaigns in ``docs/results/`` (equal-budget and paper protocol, 2-core machine),
for the estimate a campaign prints before it starts, scaled by :func:`machine_slowdown`. The PDDL
``planning`` (issue #22) has no campaign yet: its figure is one 2000 m mission at load 10 (24-28 s)
scaled down, and likely off. A strategy not listed counts :data:`RUN_SECONDS_OTHER`."""

RUN_SECONDS_OTHER = 3.0

LONG_CAMPAIGN_S = 600.0
"""Above this estimate the announcement suggests a quick variant."""


def machine_slowdown() -> float:
    """How much slower than usual runs will be on this machine now: the load average per core, at
    least 1 (a campaign on a 2-core machine at load 10 runs about 5 times slower)."""
    try:
        load = os.getloadavg()[0]
    except OSError:
        return 1.0
    return max(1.0, load / (os.cpu_count() or 1))


def estimate_seconds(runs: list[RunSpec], workers: int, slowdown: float = 1.0) -> float:
    """Rough wall time of ``runs`` on ``workers`` processes, from :data:`RUN_SECONDS`, times
    ``slowdown`` (see :func:`machine_slowdown`).

    Examples
    --------
    >>> spec = CampaignSpec(models=("M1",), fields=10, strategies=("static",), budgets=(1000.0,),
    ...                     cost_models=("paper",))
    >>> round(estimate_seconds(spec.runs(), 2), 3)
    2.0
    """
    return slowdown * sum(RUN_SECONDS.get(r.strategy, RUN_SECONDS_OTHER) for r in runs) / max(1, workers)


def announcement(todo: int, done: int, seconds: float, where: str) -> str:
    """The line a campaign prints before it starts: its run count and a rough duration.

    Examples
    --------
    >>> line = announcement(3840, 0, 5700.0, "2 workers")
    >>> line[:57]
    'campaign: 3840 runs to fly on 2 workers, about 1 h 35 min'
    >>> "quick look" in line, "quick look" in announcement(32, 0, 44.0, "2 workers")
    (True, False)
    """
    if seconds >= 3600:
        took = f"{int(seconds // 3600)} h {int(seconds % 3600 // 60):02d} min"
    elif seconds >= 60:
        took = f"{int(round(seconds / 60))} min"
    else:
        took = f"{int(round(seconds))} s"
    already = f" ({done} already done)" if done else ""
    quick = "; for a quick look use fewer --fields and --budgets" if seconds > LONG_CAMPAIGN_S else ""
    return (f"campaign: {todo} runs to fly{already} on {where}, about {took} "
            f"(rough; Ctrl-C stops it, the same command resumes it{quick})")


# --------------------------------------------------------------------------------------- execution


MAX_WORKERS = 1024
"""Most local worker processes ``--workers`` takes (each is an interpreter of ~200 MB; 10^6 was
accepted and the pool never finished starting)."""


def execute_local(specs: list[RunSpec], runner: Runner, workers: int) -> Iterator[Record]:
    """Run specs on a local process pool (in this process when ``workers == 1``), yielding as they end.

    Parameters
    ----------
    specs : list of RunSpec
        Runs to fly.
    runner : callable
        ``runner(spec) -> record``; must be importable by name for ``workers > 1``.
    workers : int
        Processes.

    Yields
    ------
    dict
        Records in completion order.
    """
    workers = min(workers, len(specs))  # a process per run at most: more would only start and wait
    if workers <= 1 or len(specs) <= 1:
        for spec in specs:
            yield runner(spec)
        return
    import multiprocessing
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS",
                "UAVMAP_GAIN_THREADS"):
        os.environ.setdefault(var, "1")  # one BLAS thread per worker: workers already fill the cores
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=die_with_parent,
                             initargs=(os.getpid(),)) as pool:
        pending = {pool.submit(runner, s) for s in specs}
        completed = False
        try:
            while pending:
                finished, pending = wait(pending, return_when=FIRST_COMPLETED)
                for fut in finished:
                    yield fut.result()
            completed = True
        finally:
            if not completed:  # interrupted or failed: stop now, the missions in flight are lost anyway
                for proc in list(getattr(pool, "_processes", {}).values()):
                    proc.terminate()
            pool.shutdown(wait=True, cancel_futures=True)


def die_with_parent(parent_pid: int) -> None:
    """Make this worker process end when the campaign that started it dies, even of SIGKILL.

    Linux's ``PR_SET_PDEATHSIG`` has the kernel send SIGKILL to the worker when its parent goes; a
    parent already gone by the time this runs ends the worker at once. Elsewhere the pool's own
    clean-up (on SIGINT/SIGTERM) is all there is.
    """
    if sys.platform.startswith("linux"):
        import ctypes
        import signal

        try:
            ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGKILL))  # 1 = PR_SET_PDEATHSIG
        except (OSError, AttributeError):
            return
    if os.getppid() != parent_pid:
        os._exit(1)


def connect_scheduler(address: str, timeout_s: float = SCHEDULER_TIMEOUT_S) -> Any:
    """A Dask :class:`distributed.Client` on ``address``, or a one-line :class:`InputError`.

    Parameters
    ----------
    address : str
        ``tcp://host:port`` (or another Dask protocol such as ``tls://``).
    timeout_s : float
        How long to try before giving up.
    """
    if "://" not in address:
        raise InputError(f"scheduler address must look like tcp://host:port, got {address!r}",
                         field="--scheduler")
    try:
        from distributed import Client
    except ImportError:
        raise InputError("Dask distributed is not installed (pip install 'uavmap[campaign]')",
                         field="--scheduler") from None
    import logging

    logging.getLogger("distributed").setLevel(logging.CRITICAL)
    # Dask's timeout covers the connection, not a peer that accepts it and never answers the
    # handshake: the client is made in a daemon thread and waited for at most that long
    box: dict[str, Any] = {}

    def connect() -> None:
        try:
            box["client"] = Client(address, timeout=f"{timeout_s}s", set_as_default=False)
        except Exception as e:  # noqa: BLE001 - reported below, in the caller's thread
            box["error"] = e

    worker = threading.Thread(target=connect, name="uavmap-dask-connect", daemon=True)
    worker.start()
    worker.join(timeout_s + SCHEDULER_GRACE_S)
    if worker.is_alive():
        raise InputError(f"the peer at {address} accepts connections but does not answer as a Dask "
                         f"scheduler within {timeout_s + SCHEDULER_GRACE_S:g} s", field="--scheduler")
    e = box.get("error")
    if isinstance(e, (OSError, TimeoutError, ValueError)):
        reason = str(e).splitlines()[0] if str(e) else type(e).__name__
        raise InputError(f"cannot reach Dask scheduler at {address} within {timeout_s:g} s ({reason})",
                         field="--scheduler") from None
    if e is not None:
        raise e
    return box["client"]


def execute_dask(specs: list[RunSpec], runner: Runner, client: Any) -> Iterator[Record]:
    """Run specs on a Dask cluster, yielding records as they end.

    Parameters
    ----------
    specs : list of RunSpec
        Runs to fly.
    runner : callable
        Picklable ``runner(spec) -> record``; ``uavmap`` must be importable on the workers.
    client : distributed.Client
        A connected client.
    """
    from distributed import as_completed

    token = hashlib.sha1(f"{time.time()}-{os.getpid()}".encode()).hexdigest()[:8]
    futures = [client.submit(runner, s, key=f"uavmap-run-{s.key}-{token}", pure=False, retries=1)
               for s in specs]
    try:
        for fut in as_completed(futures, loop=client.loop):
            yield fut.result()
    finally:
        client.cancel([f for f in futures if not f.done()])


# ------------------------------------------------------------------------------------------ campaign


@dataclass
class CampaignOutcome:
    """What :func:`run_campaign` did.

    Attributes
    ----------
    spec : CampaignSpec
        The campaign.
    records : list of dict
        Every finished run, in key order (from this and earlier invocations).
    flown, skipped, failed : int
        Runs flown now, runs found done, runs that failed now.
    wall_s : float
        Wall time of this invocation.
    errors : list of str
        ``"KEY: message"`` of failed runs.
    """

    spec: CampaignSpec
    records: list[Record]
    flown: int
    skipped: int
    failed: int
    wall_s: float
    errors: list[str]


def run_campaign(spec: CampaignSpec, out: str | Path, *, workers: int | None = None,
                 scheduler: str | None = None, force: bool = False, runner: Runner | None = None,
                 progress: TextIO | None = sys.stderr, command: str | None = None) -> CampaignOutcome:
    """Fly every run of ``spec`` not yet in ``out``, writing each as it ends.

    Parameters
    ----------
    spec : CampaignSpec
        The campaign (validated here).
    out : str or Path
        Output folder; an interrupted campaign resumes from it.
    workers : int, optional
        Local processes (default: all cores). Ignored with ``scheduler``.
    scheduler : str, optional
        Dask scheduler address (``tcp://host:port``): run there instead of locally.
    force : bool
        Reuse a folder from a campaign with other arguments (runs still planned are kept).
    runner : callable, optional
        ``runner(spec) -> record`` (default :func:`run_one`; tests pass a fake).
    progress : file, optional
        Stream for the progress bar (``None``: silent).
    command : str, optional
        The command line, recorded in the manifest.

    Returns
    -------
    CampaignOutcome
        Records in key order and counts.

    Raises
    ------
    InputError
        Bad arguments, a refused folder, an unreachable scheduler, or a run's bad configuration.
    """
    spec.validate()
    if workers is not None and workers <= 0:
        raise InputError(f"need at least one worker, got {workers}", field="--workers")
    if workers is not None and workers > MAX_WORKERS:
        raise InputError(f"at most {MAX_WORKERS} local processes, got {workers} (this machine has "
                         f"{os.cpu_count() or 1} cores; for more, use --scheduler)", field="--workers")
    runner = runner or run_one
    store = RunStore(out)
    replaced = store.check_manifest(spec, force)
    client = connect_scheduler(scheduler) if scheduler else None
    t0 = time.perf_counter()
    lock = store.lock()
    try:
        planned = spec.runs()
        wanted = {r.key: r.to_dict() for r in planned}
        done = {k: r for k, r in store.load().items() if wanted.get(k) == r.get("run")}
        if replaced:
            store.keep_only(done[k] for k in sorted(done))
        store.write_manifest(spec, {"command": command, "uavmap": _version(), "commit": git_commit()})
        todo = [r for r in planned if r.key not in done]
        bar = Progress(len(todo), len(planned) - len(todo), progress)
        if todo and progress is not None:
            n_workers = 1 if client is not None else workers or os.cpu_count() or 1
            where = f"the Dask cluster at {scheduler} (estimate for one worker)" if client is not None \
                else f"{n_workers} worker{'s' if n_workers > 1 else ''}"
            slow = 1.0 if client is not None else machine_slowdown()
            if slow > 1.5:
                where += f" at load {slow * (os.cpu_count() or 1):.0f}"
            progress.write(announcement(len(todo), len(planned) - len(todo),
                                        estimate_seconds(todo, n_workers, slow), where) + "\n")
            progress.flush()
        if todo:
            bar.draw()
        errors: list[str] = []
        if client is not None:
            stream = execute_dask(todo, runner, client)
        else:
            stream = execute_local(todo, runner, workers or os.cpu_count() or 1)
        flown = 0
        for rec in stream:
            store.append(rec)
            flown += 1
            if "result" in rec:
                done[rec["key"]] = rec
            else:
                errors.append(f"{rec['key']}: {rec.get('error')}")
            bar.update(failed="result" not in rec)
    finally:
        lock.close()
        if client is not None:
            client.close(timeout=SCHEDULER_TIMEOUT_S)
    order = {r.key: i for i, r in enumerate(planned)}
    records = sorted(done.values(), key=lambda r: order[r["key"]])
    return CampaignOutcome(spec, records, flown, len(planned) - len(todo), len(errors),
                           time.perf_counter() - t0, errors)


def load_campaign(out: str | Path) -> tuple[CampaignSpec, list[Record]]:
    """Read a campaign folder back: its spec and its finished runs in key order.

    Raises
    ------
    InputError
        No manifest in the folder.
    """
    store = RunStore(out)
    if not store.manifest_path.exists():
        raise InputError("no campaign.json: not a campaign folder", out)
    args = json.loads(store.manifest_path.read_text())["arguments"]
    spec = spec_from_manifest(args)
    planned = spec.runs()
    order = {r.key: i for i, r in enumerate(planned)}
    wanted = {r.key: r.to_dict() for r in planned}
    done = [r for k, r in store.load().items() if wanted.get(k) == r.get("run")]
    return spec, sorted(done, key=lambda r: order[r["key"]])


def spec_from_manifest(args: dict[str, Any]) -> CampaignSpec:
    """Rebuild a :class:`CampaignSpec` from a manifest's ``arguments``."""
    names = {f.name for f in dataclasses.fields(CampaignSpec)}
    kw = {k: v for k, v in args.items() if k in names}
    if "budgets" not in kw and "budget_m" in args:  # a campaign of an earlier version: one budget
        kw["budgets"] = (float(args["budget_m"]),)
    for k in ("models", "strategies", "cost_models", "thresholds"):
        kw[k] = tuple(kw[k])
    kw["ablations"] = tuple(kw.get("ablations", ()))
    kw["budgets"] = tuple(float(b) for b in kw["budgets"])
    return CampaignSpec(**kw)


def _version() -> str:
    from uavmap import __version__

    return __version__


def git_commit(root: str | Path | None = None) -> str | None:
    """The commit of the source tree (with ``+dirty`` if it has changes), or None outside git."""
    root = Path(root) if root else Path(__file__).resolve().parents[2]
    try:
        sha = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=root, capture_output=True,
                             text=True, timeout=5).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=root,
                               capture_output=True, text=True, timeout=5).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return None
    return (sha + ("+dirty" if dirty else "")) if sha else None

"""The engine table of docs/engines-mission.md: every installed engine flies the default mission.

Each run is ``uavmap mission MODEL --cost-model C --budget 2000 --seed S --planner E --out DIR``
(``planning``, the default strategy; mission seed S is the benchmark's field S - 4000 of ``uavmap
benchmark --seed 4000``). The table reads each run's ``summary.json`` and journal: CES, observations,
planning seconds per episode, the replay verdict of every flown plan, fallbacks, or the one-line
refusal (exit 2). Runs already done are skipped (the folder is the cache).

    python docs/results/engines-mission/run_table.py --out /tmp/engines --engines orienteer \\
        --fields 10 --mission-timeout 900
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

CELLS = [("M1", "paper"), ("M1", "hover"), ("M3", "paper"), ("M3", "hover")]


def run(engine: str, model: str, cost: str, seed: int, out: Path, timeout_s: float) -> dict:
    """One mission (cached in ``out``): its row of ``runs.csv``."""
    d = out / engine / f"{model}_{cost}_{seed}"
    done = d / "row.json"
    if done.exists():
        return json.loads(done.read_text())
    d.mkdir(parents=True, exist_ok=True)
    cmd = [sys.executable, "-m", "uavmap", "mission", model, "--cost-model", cost, "--budget", "2000",
           "--seed", str(seed), "--planner", engine, "--out", str(d / "run"), "--quiet", "--force"]
    t0 = time.monotonic()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s)
        rc, err = p.returncode, p.stderr.strip().splitlines()
    except subprocess.TimeoutExpired:
        rc, err = -1, [f"mission not finished in {timeout_s:.0f} s"]
    row = {"engine": engine, "model": model, "cost_model": cost, "seed": seed, "rc": rc,
           "wall_s": round(time.monotonic() - t0, 1)}
    summ = d / "run" / "summary.json"
    if rc == 0 and summ.exists():
        s = json.loads(summ.read_text())
        eps, ok, secs = 0, 0, []
        for line in open(d / "run" / "journal.jsonl"):
            e = json.loads(line)
            info = e.get("info")
            if e.get("event") == "episode" and isinstance(info, dict) and "engine" in info:
                eps += 1
                ok += info.get("replay") == "ok"
                if "seconds" in info:
                    secs.append(float(info["seconds"]))
        row.update({"ces": s["ces"], "observed": s["observed"], "episodes": eps, "replay_ok": ok,
                    "fallbacks": s.get("fallbacks", 0), "t_planning": s["timings"]["planning"],
                    "engine_s_per_episode": round(statistics.mean(secs), 3) if secs else None})
    else:
        row["refused"] = next((x for x in reversed(err) if x.strip()), f"exit {rc}")[:300]
    done.write_text(json.dumps(row))
    return row


def table(rows: list[dict]) -> str:
    """The Markdown table, one line per engine (means over its runs)."""
    out = ["| engine | runs | CES | observations | planning s / episode | replay ok | fallbacks | refused |",
           "|---|---|---|---|---|---|---|---|"]
    for eng in dict.fromkeys(r["engine"] for r in rows):
        rs = [r for r in rows if r["engine"] == eng]
        flown = [r for r in rs if "ces" in r]
        refused = sorted({r["refused"] for r in rs if "refused" in r})
        if flown:
            eps = sum(r["episodes"] for r in flown)
            ces = statistics.mean(r["ces"] for r in flown)
            se = statistics.stdev(r["ces"] for r in flown) / len(flown) ** 0.5 if len(flown) > 1 else 0.0
            obs = statistics.mean(r["observed"] for r in flown)
            sec = sum(r["t_planning"] for r in flown) / max(eps, 1)
            ok = sum(r["replay_ok"] for r in flown)
            fb = sum(r["fallbacks"] for r in flown)
            out.append(f"| {eng} | {len(flown)} | {ces:.4f} ± {se:.4f} | {obs:.1f} | {sec:.2f} | "
                       f"{ok}/{eps} | {fb} | {'; '.join(refused) if refused else ''} |")
        else:
            out.append(f"| {eng} | 0 | | | | | | refused: {'; '.join(refused)} |")
    return "\n".join(out) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--engines", nargs="+", required=True)
    ap.add_argument("--fields", type=int, default=10)
    ap.add_argument("--seed", type=int, default=4000)
    ap.add_argument("--cells", nargs="+", default=[f"{m}/{c}" for m, c in CELLS])
    ap.add_argument("--mission-timeout", type=float, default=900.0)
    ap.add_argument("--stop-after-refusal", action="store_true", default=True)
    a = ap.parse_args()
    os.environ.setdefault("PYTHONPATH", str(Path(__file__).resolve().parents[3]))
    rows = []
    for eng in a.engines:
        for i in range(a.fields):
            for cell in a.cells:
                m, c = cell.split("/")
                r = run(eng, m, c, a.seed + i, a.out, a.mission_timeout)
                rows.append(r)
                print(json.dumps(r), flush=True)
                if "refused" in r and r["rc"] == 2:
                    break
            if rows and "refused" in rows[-1] and rows[-1]["rc"] == 2:
                break
    allrows = [json.loads(p.read_text()) for p in sorted(a.out.glob("*/*/row.json"))]
    with open(a.out / "runs.csv", "w", newline="") as f:
        keys = sorted({k for r in allrows for k in r})
        w = csv.DictWriter(f, keys)
        w.writeheader()
        w.writerows(allrows)
    (a.out / "table.md").write_text(table(allrows))
    print(table(allrows))


if __name__ == "__main__":
    main()

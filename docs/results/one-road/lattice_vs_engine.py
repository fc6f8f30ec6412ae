"""The first episode's plan of the engine against the static lattice, by both objectives.

By the domain's metric (``uavmap.bench.peers.true_value`` of each plot order on the episode's
problem) and by the model's expected CES over maps drawn from the prior
(``uavmap.design.expected_ces_many``). The first episode is the prior's, the same for every seed;
the seed only sets the true map the lattice's mission is flown on.

    python docs/results/one-road/lattice_vs_engine.py M2 hover 4500 801
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
from pathlib import Path

from uavmap.bench import peers as P
from uavmap.design import expected_ces_many, prior_sample
from uavmap.mission.config import MissionConfig
from uavmap.mission.executor import load_mission_model


def main() -> None:
    model, cost, budget, seed = sys.argv[1], sys.argv[2], float(sys.argv[3]), int(sys.argv[4])
    tmp = Path(tempfile.mkdtemp())
    inst = P.mission_instances(P.Spec(25, 17, model, cost, budget, (0,), seed=seed), tmp)[0]
    ours = P.solve_orienteer(inst.gen, inst.ep, timeout=60)
    out = tmp / "static"
    subprocess.run([sys.executable, "-m", "uavmap", "mission", model, "--cost-model", cost, "--budget",
                    str(budget), "--seed", str(seed), "--strategy", "static", "--quiet", "--out", str(out)],
                   check=True, capture_output=True)
    lattice = [e["plot"] for e in map(json.loads, (out / "journal.jsonl").read_text().splitlines())
               if e.get("event") == "observation"]
    _, mrf = load_mission_model(MissionConfig(model=model, cost_model=cost, budget_m=budget, seed=seed))
    e_ours, e_lat = expected_ces_many(mrf, [ours.order, lattice], prior_sample(mrf, 48))
    print(f"{model} {cost} {budget:g} m: metric engine {P.true_value(inst, ours.order):.3f} "
          f"({len(ours.order)} obs) lattice {P.true_value(inst, lattice):.3f} ({len(lattice)} obs); "
          f"expected CES over 48 prior maps "
          f"engine {e_ours:.4f} lattice {e_lat:.4f}")


if __name__ == "__main__":
    main()

"""One model, many loads (issue 12 items 1–2): the cost of the FE stage per load protocol, before and after.

    snakemake -j2                        # once: the phantom's mesh and every fall scenario's GRF
    python benchmarks/bench_fe_grid.py   # every protocol of config/config.yaml
    python benchmarks/bench_fe_grid.py --protocol radial_neck

Per load protocol, on results/phantom and the fall grid of config/config.yaml:

- "one case, per-case": what the workflow ran per (protocol, φ) before: read the mesh, assemble the protocol's
  model, factorise, modes, transient, Table 3 statistics, the case's files (VTU frames, deck);
- "Table 3 cases, one model": :func:`pipeline.fe.case.run_protocol` — every φ_arm case of the config from one
  assembled and solved model, with the same files;
- "risk map": every v0 × φ_arm grid scenario under its own GRF from the solved model
  (:func:`pipeline.fe.risk_map.risk_map`). Goal: at most 2 × one per-case case.

The map's row of the paper's scenario is checked against the per-case Table 3 values of the same load.
Timings taken while other jobs use the two cores are pessimistic; ``uptime`` is printed beside them.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

import yaml

from pipeline.config import validate_config
from pipeline.fe import case, cases, dynamics, loads, protocols, risk_map, superposition
from pipeline.fe.model import read_axes, read_mesh

RESULTS = Path("results")


def per_case(settings: dict, protocol: str, phi: float, grf_csv: Path, out: Path) -> tuple[float, dict]:
    """The former one-job-per-case path, files included; (seconds, summary)."""
    started = time.perf_counter()
    arrays, axes = read_mesh(RESULTS / "phantom/mesh/radius.vtu"), read_axes(RESULTS / "phantom/mesh/bone_axes.json")
    model, _ = protocols.protocol_model(arrays, axes, settings, protocol, phi)
    history = loads.load_history(*loads.read_grf(grf_csv), settings["dt_s"], settings["end_fraction_of_peak"])
    u_unit, response, _ = dynamics.solve(model, history.t_s, history.force_N, settings)
    summary, _, strains = case.evaluate(model, u_unit, response, history, settings)
    files = {key: str(out / key) for key in case.CASE_OUTPUTS}
    case.write_case_files(model, u_unit, response, summary, strains, history, settings, files)
    return time.perf_counter() - started, summary


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--protocol", action="append", help="load protocol(s) (default: those of the config)")
    args = parser.parse_args()
    with open("config/config.yaml") as f:
        config = validate_config(yaml.safe_load(f))
    settings, threshold_N = config["fe"], config["fall"]["fracture_threshold_per_hand_N"]
    all_cases = cases.fe_case_scenarios(settings)
    scenarios = cases.grid_scenarios(config["fall"])
    axes = read_axes(RESULTS / "phantom/mesh/bone_axes.json")
    with_grf = [
        {**s, **dict(zip(("t_s", "force_N"), loads.read_grf(RESULTS / "fall" / s["name"] / "grf.csv"), strict=True))}
        for s in scenarios
    ]
    print(f"load average {os.getloadavg()[0]:.2f}; {len(scenarios)} grid scenarios")
    print(f"{'protocol':18s} {'one case (s)':>13s} {'Table 3 cases, one model (s)':>29s} {'risk map (s)':>13s} ratio")
    for protocol in args.protocol or settings["load_protocols"]:
        chosen = cases.protocol_cases(all_cases, protocol)
        grfs = [str(RESULTS / "fall" / c["scenario"] / "grf.csv") for c in chosen]
        with tempfile.TemporaryDirectory() as tmp:
            tmp = Path(tmp)
            # a case whose load is also a grid scenario's (the paper's v1.5_phi15 at φ 15), else the first
            on_grid = {(s["name"], float(s["phi_arm_deg"])) for s in scenarios}
            index = next((i for i, c in enumerate(chosen) if (c["scenario"], float(c["phi_arm_deg"])) in on_grid), 0)
            paper = chosen[index]
            one_s, reference = per_case(settings, protocol, paper["phi_arm_deg"], Path(grfs[index]), tmp / "old")
            started = time.perf_counter()
            outputs = {key: [str(tmp / c["name"] / key) for c in chosen] for key in case.CASE_OUTPUTS}
            case.run_protocol(
                str(RESULTS / "phantom/mesh/radius.vtu"),
                str(RESULTS / "phantom/mesh/bone_axes.json"),
                settings,
                protocol,
                chosen,
                grfs,
                outputs,
                str(tmp / "solved.npz"),
            )
            table3_s = time.perf_counter() - started
            started = time.perf_counter()
            table = risk_map.risk_map(
                {protocol: superposition.load(tmp / "solved.npz")}, with_grf, axes, settings, threshold_N
            )
            map_s = time.perf_counter() - started
        print(f"{protocol:18s} {one_s:13.1f} {table3_s:29.1f} {map_s:13.1f} {map_s / one_s:5.2f}")
        row = table[(table["scenario"] == paper["scenario"]) & (table["phi_arm_deg"] == paper["phi_arm_deg"])]
        if len(row):
            difference = abs(row["strain_factor_of_risk"].iloc[0] / reference["strain_factor_of_risk"] - 1.0)
            print(f"  map vs per-case strain factor of risk, {paper['name']}: relative difference {difference:.1e}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Variance-based sensitivity analysis of ibis episodes with SALib (run by `ibis sensitivity`).

    ibis sensitivity SPEC.yaml [--out DIR] [--jobs J]

SPEC.yaml (see docs/sensitivity.md):

    name: sobol_sensors
    experiment: sim1.yaml        # the base experiment (or `analytic: ishigami`, a check with known indices)
    method: sobol                # sobol (Saltelli's scheme: S1, ST, S2) or morris (mu*, sigma)
    samples: 512                 # Sobol: N base samples (N (2D + 2) episodes); Morris: trajectories
    sampling_seed: 1             # SALib's sampler
    seed: 1                      # every episode's seed: common random numbers, the noise is the same for all
    fault: {type: comm_error}    # the fault of a failing sensor (radars: off), parameters may be factors
    factors:
      - {sensor: FR}                              # FR's onset, uniform in [0, t_max_s]; after the goal = no effect
      - {sensor: FR, key: bias_m, range: [-1, 0]} # a fault parameter of that sensor
    outputs: [T_s, reached, E_m2s, vmax_mps, vmean_mps, collisions, min_clearance_m]
    bootstrap: 1000              # resamples for the confidence intervals
    confidence: 0.95

Writes DIR/design.csv and DIR/sweep.yaml (the episodes as a design-matrix sweep), runs them with
`ibis sweep` into DIR/episodes (resumable: run the command again after an interruption), then
DIR/indices.csv, DIR/S2.csv (Sobol), DIR/report.md and one bar chart per output, DIR/<output>.png.
T_s of a missed goal counts as the base experiment's t_max_s (`reached` is its own output);
min_clearance_m never within 5 m counts as 5 m. Exit 2 on a bad SPEC (file: key: message).
"""
import argparse
import math
import os
import subprocess
import sys

import numpy as np

OUTPUTS = ["T_s", "reached", "E_m2s", "vmax_mps", "vmean_mps", "collisions", "min_clearance_m"]
SPEC_KEYS = {"name", "description", "experiment", "analytic", "method", "samples", "sampling_seed", "seed",
             "fault", "factors", "outputs", "bootstrap", "confidence", "second_order", "levels"}
ANALYTIC = {"ishigami": [("x1", -math.pi, math.pi), ("x2", -math.pi, math.pi), ("x3", -math.pi, math.pi)]}


class SpecError(Exception):
    pass


def fail_spec(path, key, msg):
    raise SpecError(f"{path}: {key}: {msg}")


def load_spec(path):
    import yaml
    try:
        with open(path, encoding="utf-8") as f:
            spec = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise SpecError(f"{path}: {e}".replace("\n", " "))
    if not isinstance(spec, dict):
        fail_spec(path, "(root)", "a map of keys is expected")
    for k in spec:
        if k not in SPEC_KEYS:
            fail_spec(path, k, f"unknown key; allowed: {', '.join(sorted(SPEC_KEYS))}")
    if ("experiment" in spec) == ("analytic" in spec):
        fail_spec(path, "experiment", "give exactly one of experiment and analytic")
    spec.setdefault("name", os.path.splitext(os.path.basename(path))[0])
    spec.setdefault("method", "sobol")
    if spec["method"] not in ("sobol", "morris"):
        fail_spec(path, "method", f"'{spec['method']}': sobol or morris")
    for key, default, lo in (("samples", 64, 2), ("sampling_seed", 1, 0), ("seed", 1, 0), ("bootstrap", 1000, 10),
                             ("levels", 4, 2)):
        v = spec.setdefault(key, default)
        if not isinstance(v, int) or isinstance(v, bool) or v < lo:
            fail_spec(path, key, f"an integer >= {lo}")
    if spec["method"] == "sobol" and spec["samples"] & (spec["samples"] - 1):
        fail_spec(path, "samples", "a power of two for Sobol sequences (e.g. 512)")
    c = spec.setdefault("confidence", 0.95)
    if not isinstance(c, (int, float)) or not 0.5 <= c < 1.0:
        fail_spec(path, "confidence", "a number in [0.5, 1)")
    spec.setdefault("second_order", True)
    outs = spec.setdefault("outputs", ["y"] if "analytic" in spec else OUTPUTS)
    allowed = ["y"] if "analytic" in spec else OUTPUTS
    if not isinstance(outs, list) or not outs or any(o not in allowed for o in outs):
        fail_spec(path, "outputs", f"a list of: {', '.join(allowed)}")
    return spec


def analytic_factors(spec, path):
    kind = spec["analytic"]
    if kind not in ANALYTIC:
        fail_spec(path, "analytic", f"'{kind}': known: {', '.join(ANALYTIC)}")
    if "factors" in spec:
        fail_spec(path, "factors", "an analytic kind has its own inputs")
    return [{"name": n, "column": n, "range": [lo, hi]} for n, lo, hi in ANALYTIC[kind]]


def robot_factors(spec, path, t_max_s):
    facs = spec.get("factors")
    if not isinstance(facs, list) or not facs:
        fail_spec(path, "factors", "a list of {sensor: NAME} or {sensor: NAME, key: K, range: [lo, hi]}")
    out = []
    for i, f in enumerate(facs):
        where = f"factors[{i}]"
        if not isinstance(f, dict) or "sensor" not in f or set(f) - {"sensor", "key", "range", "name"}:
            fail_spec(path, where, "{sensor: NAME[, key: K, range: [lo, hi]][, name: N]}")
        key = f.get("key", "onset_s")
        lo, hi = f.get("range", [0.0, t_max_s])
        if not all(isinstance(v, (int, float)) and math.isfinite(v) for v in (lo, hi)) or lo >= hi:
            fail_spec(path, where + ".range", "[lo, hi] with lo < hi")
        if key == "onset_s" and (lo < 0 or hi > t_max_s):
            fail_spec(path, where + ".range", f"onsets within [0, t_max_s = {t_max_s:g}]")
        name = f.get("name", f["sensor"] if key == "onset_s" else f"{f['sensor']}.{key}")
        out.append({"name": name, "sensor": f["sensor"], "column": f"{f['sensor']}.{key}", "range": [float(lo), float(hi)]})
    names = [f["name"] for f in out]
    if len(set(names)) != len(names):
        fail_spec(path, "factors", "two factors with one name (give name:)")
    return out


def experiment_tmax(path):
    import yaml
    with open(path, encoding="utf-8") as f:
        e = yaml.safe_load(f)
    return float(e.get("t_max_s", 100.0))


def sample(spec, problem):
    if spec["method"] == "sobol":
        from SALib.sample import sobol
        return sobol.sample(problem, spec["samples"], calc_second_order=spec["second_order"], scramble=True,
                            seed=spec["sampling_seed"])
    from SALib.sample import morris
    return morris.sample(problem, spec["samples"], num_levels=spec["levels"], seed=spec["sampling_seed"])


def write_design(spec, factors, X, out):
    """design.csv for `ibis sweep`: one row per sample. Robot factors: the sensors' onsets and
    fault parameters, the fault template's other keys, one seed for every episode."""
    rows = []
    if "analytic" in spec:
        header = [f["column"] for f in factors]
        rows = [[f"{float(v):.12f}" for v in x] for x in X]
    else:
        sensors = list(dict.fromkeys(f["sensor"] for f in factors))
        template = dict(spec.get("fault", {"type": "comm_error"}))
        header = ["seed"]
        const = {}
        for s in sensors:
            header.append(f"{s}.onset_s")
            for k, v in template.items():
                col = f"{s}.{k}"
                if k == "type" and v == "comm_error":
                    continue  # ibis's default per sensor kind: comm_error, radars off
                if not any(f["column"] == col for f in factors):
                    header.append(col)
                    const[col] = str(v)
            for f in factors:
                if f["sensor"] == s and f["column"] not in header:
                    header.append(f["column"])
        idx = {f["column"]: j for j, f in enumerate(factors)}
        for x in X:
            row = []
            for col in header:
                if col == "seed":
                    row.append(str(spec["seed"]))
                elif col in idx:
                    row.append(f"{float(x[idx[col]]):.9f}")
                elif col.endswith(".onset_s"):
                    row.append("none")  # a sensor whose onset is not a factor does not fail
                else:
                    row.append(const[col])
            rows.append(row)
    with open(os.path.join(out, "design.csv.tmp"), "w", encoding="utf-8") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(r) + "\n")
    os.replace(os.path.join(out, "design.csv.tmp"), os.path.join(out, "design.csv"))


def write_sweep(spec, spec_path, out):
    lines = [f"name: {spec['name']}_episodes", f"description: \"episodes of ibis sensitivity {spec['name']}\""]
    if "analytic" in spec:
        lines.append(f"analytic: {spec['analytic']}")
    else:
        exp = os.path.abspath(os.path.join(os.path.dirname(spec_path), spec["experiment"]))
        lines.append(f"experiment: {exp}")
    lines.append("design: design.csv")
    with open(os.path.join(out, "sweep.yaml"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


def run_episodes(a, out):
    eps = os.path.join(out, "episodes")
    cmd = [a.ibis, "sweep", os.path.join(out, "sweep.yaml"), "--out", eps, "--no-progress"]
    if a.jobs:
        cmd += ["--jobs", str(a.jobs)]
    if os.path.exists(os.path.join(eps, "results.csv")):
        cmd.append("--resume")  # an interrupted analysis continues; another design is refused by the sweep
    r = subprocess.run(cmd, stdout=subprocess.DEVNULL)
    if r.returncode != 0:
        sys.exit(r.returncode)
    return os.path.join(eps, "results.csv")


def outputs_of(results_csv, outs, t_max_s):
    import pandas as pd
    df = pd.read_csv(results_csv, keep_default_na=False, na_values=[""])
    Y = {}
    for o in outs:
        y = pd.to_numeric(df[o], errors="coerce").to_numpy(dtype=float)
        if o == "T_s":
            y = np.where(np.isfinite(y), y, t_max_s)  # a missed goal counts at Tmax
        elif o == "min_clearance_m":
            y = np.where(np.isnan(y), 5.0, y)  # never within the 5 m search radius
        Y[o] = np.nan_to_num(y, nan=0.0)
    return Y


def analyse(spec, problem, X, y, n_rows):
    """Indices from the first n_rows samples (the whole design, or its first half for the
    convergence check: a Sobol sequence's first N/2 points are the design of N/2)."""
    X, y = X[:n_rows], y[:n_rows]
    D = problem["num_vars"]
    if np.ptp(y) == 0.0:  # a constant output: no variance to apportion
        z = np.zeros(D)
        return {"S1": z, "S1_conf": z, "ST": z, "ST_conf": z, "constant": True,
                "mu_star": z, "mu_star_conf": z, "sigma": z}
    if spec["method"] == "sobol":
        from SALib.analyze import sobol
        return dict(sobol.analyze(problem, y, calc_second_order=spec["second_order"], num_resamples=spec["bootstrap"],
                                  conf_level=spec["confidence"], seed=spec["sampling_seed"]))
    from SALib.analyze import morris
    return dict(morris.analyze(problem, X, y, num_resamples=spec["bootstrap"], conf_level=spec["confidence"],
                               num_levels=spec["levels"], seed=spec["sampling_seed"]))


def analyse_all(spec, problem, X, Y, half, jobs):
    """Every output at N and at N/2; with jobs > 1 in that many processes (SALib's bootstrap is
    seeded, so the indices are the same whichever process computes them)."""
    tasks = [(o, n) for o in Y for n in (len(Y[o]), half)]
    if jobs and jobs > 1:
        from concurrent.futures import ProcessPoolExecutor
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            futures = {t: pool.submit(analyse, spec, problem, X, Y[t[0]], t[1]) for t in tasks}
            done = {t: f.result() for t, f in futures.items()}
    else:
        done = {t: analyse(spec, problem, X, Y[t[0]], t[1]) for t in tasks}
    results = {o: done[(o, len(Y[o]))] for o in Y}
    halves = {o: done[(o, half)] for o in Y}
    return results, halves


def f4(v):
    return "" if v is None or not np.isfinite(v) else f"{v:.4f}"


def write_tables(spec, problem, results, halves, out):
    names = problem["names"]
    tmp = os.path.join(out, "indices.csv.tmp")
    with open(tmp, "w", encoding="utf-8") as f:
        if spec["method"] == "sobol":
            f.write("output,factor,S1,S1_conf,ST,ST_conf,S1_half,ST_half\n")
            for o, r in results.items():
                h = halves[o]
                for j, n in enumerate(names):
                    f.write(f"{o},{n},{f4(r['S1'][j])},{f4(r['S1_conf'][j])},{f4(r['ST'][j])},{f4(r['ST_conf'][j])},"
                            f"{f4(h['S1'][j])},{f4(h['ST'][j])}\n")
        else:
            f.write("output,factor,mu_star,mu_star_conf,sigma,mu_star_half\n")
            for o, r in results.items():
                h = halves[o]
                for j, n in enumerate(names):
                    f.write(f"{o},{n},{f4(r['mu_star'][j])},{f4(r['mu_star_conf'][j])},{f4(r['sigma'][j])},"
                            f"{f4(h['mu_star'][j])}\n")
    os.replace(tmp, os.path.join(out, "indices.csv"))
    if spec["method"] == "sobol" and spec["second_order"]:
        with open(os.path.join(out, "S2.csv"), "w", encoding="utf-8") as f:
            f.write("output,factor_i,factor_j,S2,S2_conf\n")
            for o, r in results.items():
                if r.get("constant"):
                    continue
                for i in range(len(names)):
                    for j in range(i + 1, len(names)):
                        f.write(f"{o},{names[i]},{names[j]},{f4(r['S2'][i][j])},{f4(r['S2_conf'][i][j])}\n")


def report(spec, problem, results, halves, n_episodes, out):
    names = problem["names"]
    pct = int(round(100 * spec["confidence"]))
    L = [f"# Sensitivity: {spec['name']}", ""]
    if spec.get("description"):
        L += [spec["description"], ""]
    what = "Sobol indices (Saltelli's scheme)" if spec["method"] == "sobol" else "Morris elementary effects"
    L += [f"{what}, {spec['samples']} {'base samples' if spec['method'] == 'sobol' else 'trajectories'}, "
          f"{n_episodes} episodes, {pct} % bootstrap intervals ({spec['bootstrap']} resamples). "
          f"Convergence: the indices of the first half of the design beside them.", ""]
    for o, r in results.items():
        L += [f"## {o}", ""]
        if r.get("constant"):
            L += ["Constant over every episode: no variance to apportion (every index 0).", ""]
            continue
        if spec["method"] == "sobol":
            order = np.argsort(-np.asarray(r["ST"]))
            L += ["| factor | ST | S1 | ST at N/2 | S1 at N/2 |", "|---|---:|---:|---:|---:|"]
            for j in order:
                L.append(f"| {names[j]} | {r['ST'][j]:.3f} ± {r['ST_conf'][j]:.3f} | {r['S1'][j]:.3f} ± "
                         f"{r['S1_conf'][j]:.3f} | {halves[o]['ST'][j]:.3f} | {halves[o]['S1'][j]:.3f} |")
            drift = float(np.max(np.abs(np.asarray(r["ST"]) - np.asarray(halves[o]["ST"]))))
            L += ["", f"Largest change of ST from N/2 to N: {drift:.3f}" +
                  (" (not converged: more samples)" if drift > 0.05 else " (converged to 0.05)"), ""]
        else:
            order = np.argsort(-np.asarray(r["mu_star"]))
            L += ["| factor | mu* | sigma | mu* at N/2 |", "|---|---:|---:|---:|"]
            for j in order:
                L.append(f"| {names[j]} | {r['mu_star'][j]:.4g} ± {r['mu_star_conf'][j]:.3g} | {r['sigma'][j]:.4g} | "
                         f"{halves[o]['mu_star'][j]:.4g} |")
            L.append("")
        L += [f"![{o}]({o}.png)", ""]
    with open(os.path.join(out, "report.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(L))
    return "\n".join(L)


def charts(spec, problem, results, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = problem["names"]
    x = np.arange(len(names))
    for o, r in results.items():
        fig, ax = plt.subplots(figsize=(max(4.0, 0.55 * len(names) + 1.5), 3.2), layout="constrained")
        if spec["method"] == "sobol":
            ax.bar(x - 0.2, r["S1"], 0.4, yerr=r["S1_conf"], capsize=2, label="S1 (first order)", color="tab:blue")
            ax.bar(x + 0.2, r["ST"], 0.4, yerr=r["ST_conf"], capsize=2, label="ST (total)", color="tab:orange")
            ax.set_ylabel("Sobol index")
        else:
            ax.bar(x, r["mu_star"], 0.6, yerr=r["mu_star_conf"], capsize=2, label="mu*", color="tab:blue")
            ax.set_ylabel("mu* (mean |elementary effect|)")
        ax.set_xticks(x)
        ax.set_xticklabels(names, rotation=45, ha="right", fontsize=7)
        ax.axhline(0, color="k", lw=0.6)
        ax.legend(fontsize=7)
        ax.set_title(f"{spec['name']}: {o} ({int(round(100 * spec['confidence']))} % intervals)", fontsize=8)
        fig.savefig(os.path.join(out, f"{o}.png"), dpi=120, metadata={"Software": None})
        plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("spec")
    ap.add_argument("--out")
    ap.add_argument("--jobs", type=int, default=0)
    ap.add_argument("--ibis", default="ibis")
    a = ap.parse_args(argv)
    try:
        spec = load_spec(a.spec)
        if "analytic" in spec:
            factors, t_max_s = analytic_factors(spec, a.spec), 0.0
        else:
            exp = os.path.join(os.path.dirname(a.spec), spec["experiment"])
            if not os.path.isfile(exp):
                fail_spec(a.spec, "experiment", f"file not found: {exp}")
            t_max_s = experiment_tmax(exp)
            factors = robot_factors(spec, a.spec, t_max_s)
    except SpecError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    out = a.out or os.path.join("results", spec["name"])
    os.makedirs(out, exist_ok=True)
    problem = {"num_vars": len(factors), "names": [f["name"] for f in factors], "bounds": [f["range"] for f in factors]}
    X = sample(spec, problem)
    write_design(spec, factors, X, out)
    write_sweep(spec, a.spec, out)
    Y = outputs_of(run_episodes(a, out), spec["outputs"], t_max_s)
    D = len(factors)
    per_base = (2 * D + 2 if spec["second_order"] else D + 2) if spec["method"] == "sobol" else D + 1
    half = (spec["samples"] // 2) * per_base
    results, halves = analyse_all(spec, problem, X, Y, half, a.jobs or os.cpu_count() or 1)
    write_tables(spec, problem, results, halves, out)
    charts(spec, problem, results, out)
    print(report(spec, problem, results, halves, len(X), out))
    return 0


if __name__ == "__main__":
    sys.exit(main())

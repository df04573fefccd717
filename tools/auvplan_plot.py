#!/usr/bin/env python3
"""Figures for an auvplan result: the map, a 3-D view and the interval Pareto front.

Usage: auvplan_plot.py RESULT.json --out DIR [--monte-carlo ROBUSTNESS.json]

Reads the result.json that `auvplan plan` writes (docs/result.md describes every field) and writes
PNG files into DIR: map.png (seabed shading, current arrows at the preview depth, hazard balls,
every archived route, the chosen one highlighted), route_3d.png, pareto.png (time x danger with
interval bars). Each figure carries the data credit lines listed in the result.
Exit codes: 0 ok, 2 bad arguments, 3 unreadable or malformed result, 5 cannot write a figure.
"""
import argparse
import json
import math
import os
import sys
import tempfile

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle
except ImportError as exc:  # pragma: no cover - depends on the machine
    print(f"auvplan_plot: matplotlib is not available ({exc}); install python3-matplotlib", file=sys.stderr)
    sys.exit(2)

KM_PER_DEG_LAT = 111.2


def fail(code, message):
    print(f"auvplan_plot: {message}", file=sys.stderr)
    sys.exit(code)


def load_result(path):
    try:
        with open(path, "r", encoding="utf-8") as handle:
            result = json.load(handle)
    except OSError as exc:
        fail(3, f"{path}: cannot read: {exc.strerror}")
    except json.JSONDecodeError as exc:
        fail(3, f"{path}: not valid JSON: {exc}")
    if not isinstance(result, dict) or result.get("format") != "auvplan-result":
        fail(3, f"{path}: format: expected \"auvplan-result\"")
    if not isinstance(result.get("routes"), list) or not result["routes"]:
        fail(3, f"{path}: routes: expected a non-empty list")
    return result


def save_atomically(fig, path):
    directory = os.path.dirname(os.path.abspath(path))
    handle, temporary = tempfile.mkstemp(prefix=".plot-", suffix=".png", dir=directory)
    os.close(handle)
    try:
        fig.savefig(temporary, dpi=130, bbox_inches="tight")
        os.replace(temporary, path)
    except OSError as exc:
        if os.path.exists(temporary):
            os.unlink(temporary)
        fail(5, f"{path}: cannot write: {exc.strerror}")
    finally:
        plt.close(fig)


def credit(fig, result):
    lines = result.get("credits") or []
    if lines:
        fig.text(0.01, 0.005, "\n".join(lines), fontsize=6, color="0.35", ha="left", va="bottom")


def route_xy(route):
    lons = [w["lon_deg"] for w in route["waypoints"]]
    lats = [w["lat_deg"] for w in route["waypoints"]]
    depths = [w["depth_m"] for w in route["waypoints"]]
    return lons, lats, depths


def interval_mid(iv):
    lo, hi = iv.get("lo"), iv.get("hi")
    if lo is None or hi is None:
        return float("nan")
    return 0.5 * (lo + hi)


def plot_map(result, out_dir):
    fig, ax = plt.subplots(figsize=(8, 7))
    preview = result.get("map_preview") or {}
    seabed = preview.get("seabed")
    if seabed:
        lon, lat, depth = seabed["lon_deg"], seabed["lat_deg"], seabed["depth_m"]
        grid = [[(d if d is not None else float("nan")) for d in row] for row in depth]
        mesh = ax.pcolormesh(lon, lat, grid, shading="auto", cmap="Blues")
        fig.colorbar(mesh, ax=ax, label="seabed depth (m)")
    currents = preview.get("currents")
    if currents and currents.get("arrows"):
        arrows = currents["arrows"]
        ax.quiver([a["lon_deg"] for a in arrows], [a["lat_deg"] for a in arrows],
                  [a["east_mps"] for a in arrows], [a["north_mps"] for a in arrows],
                  color="0.25", width=0.002, scale=12, label=f"current at {currents.get('depth_m', 0):g} m")
    scenario = result.get("scenario", {})
    for hazard in scenario.get("hazards", []):
        lat0 = hazard["lat_deg"]
        deg_per_m_lat = 1.0 / (KM_PER_DEG_LAT * 1000.0)
        deg_per_m_lon = deg_per_m_lat / max(math.cos(math.radians(lat0)), 1e-6)
        for radius_key, style in (("l_max_m", ":"), ("l_min_m", "--"), ("uncertainty_radius_m", "-")):
            r = hazard.get(radius_key, 0.0)
            if r > 0:
                ax.add_patch(matplotlib.patches.Ellipse((hazard["lon_deg"], lat0), 2 * r * deg_per_m_lon,
                                                        2 * r * deg_per_m_lat, fill=False, color="tab:red",
                                                        linestyle=style, linewidth=1.0))
    for route in result["routes"]:
        lons, lats, _ = route_xy(route)
        if route.get("chosen"):
            continue
        ax.plot(lons, lats, color="tab:orange", linewidth=1.0, alpha=0.8)
    for route in result["routes"]:
        if route.get("chosen"):
            lons, lats, _ = route_xy(route)
            ax.plot(lons, lats, color="tab:green", linewidth=2.5, label=f"chosen ({route['id']})")
    start, end = scenario.get("start"), scenario.get("end")
    if start and end:
        ax.plot(start["lon_deg"], start["lat_deg"], "k^", markersize=9, label="start")
        ax.plot(end["lon_deg"], end["lat_deg"], "k*", markersize=12, label="end")
    ax.set_xlabel("longitude (deg E)")
    ax.set_ylabel("latitude (deg N)")
    ax.set_title(f"auvplan: {scenario.get('name', 'scenario')} ({len(result['routes'])} archived routes)")
    ax.set_aspect(1.0 / max(math.cos(math.radians(start["lat_deg"] if start else 0.0)), 1e-6))
    ax.legend(loc="upper left", fontsize=8)
    credit(fig, result)
    save_atomically(fig, os.path.join(out_dir, "map.png"))


def plot_3d(result, out_dir):
    fig = plt.figure(figsize=(8, 6))
    ax = fig.add_subplot(projection="3d")
    seabed = (result.get("map_preview") or {}).get("seabed")
    if seabed:
        import numpy as np

        lon = np.array(seabed["lon_deg"], dtype=float)
        lat = np.array(seabed["lat_deg"], dtype=float)
        if lon.ndim == 1:
            lon, lat = np.meshgrid(lon, lat)
        depth = np.array([[(d if d is not None else np.nan) for d in row] for row in seabed["depth_m"]])
        ax.plot_surface(lon, lat, -depth, cmap="terrain", alpha=0.5, linewidth=0)
    for route in result["routes"]:
        lons, lats, depths = route_xy(route)
        chosen = route.get("chosen")
        ax.plot(lons, lats, [-d for d in depths], color="tab:green" if chosen else "tab:orange",
                linewidth=2.5 if chosen else 1.0)
    ax.set_xlabel("lon (deg)")
    ax.set_ylabel("lat (deg)")
    ax.set_zlabel("elevation (m)")
    ax.set_title("routes over the seabed (3-D)")
    credit(fig, result)
    save_atomically(fig, os.path.join(out_dir, "route_3d.png"))


def plot_pareto(result, out_dir):
    fig, ax = plt.subplots(figsize=(7, 5))
    for route in result["routes"]:
        t, h = route["time_s"], route["danger"]
        if t.get("hi") is None or h.get("hi") is None:
            continue
        tx = interval_mid(t) / 1e3
        hy = interval_mid(h)
        ax.errorbar(tx, hy, xerr=[[tx - t["lo"] / 1e3], [t["hi"] / 1e3 - tx]], yerr=[[hy - h["lo"]], [h["hi"] - hy]],
                    fmt="o", color="tab:green" if route.get("chosen") else "tab:blue", capsize=3)
        ax.annotate(route["id"], (tx, hy), textcoords="offset points", xytext=(4, 4), fontsize=7)
    ax.set_xlabel("navigation time (10^3 s), interval")
    ax.set_ylabel("danger level, interval")
    ax.set_title("interval Pareto front of the archive")
    ax.grid(True, alpha=0.3)
    credit(fig, result)
    save_atomically(fig, os.path.join(out_dir, "pareto.png"))


def plot_histograms(robustness, out_dir):
    routes = robustness.get("routes", [])
    if not routes:
        return
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for route in routes:
        times = [t / 1e3 for t in route.get("time_samples_s", []) if t is not None]
        dangers = route.get("danger_samples", [])
        axes[0].hist(times, bins=30, alpha=0.5, label=route["id"])
        axes[1].hist(dangers, bins=30, alpha=0.5, label=route["id"])
    axes[0].set_xlabel("realised time (10^3 s)")
    axes[1].set_xlabel("realised danger")
    axes[0].legend(fontsize=7)
    save_atomically(fig, os.path.join(out_dir, "monte_carlo.png"))


def main(argv):
    parser = argparse.ArgumentParser(description="Figures for an auvplan result.json")
    parser.add_argument("result", help="result.json written by auvplan plan")
    parser.add_argument("--out", required=True, help="directory for the PNG files")
    parser.add_argument("--monte-carlo", help="robustness.json for the histograms")
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return 2 if exc.code else 0
    if not os.path.isdir(args.out):
        fail(5, f"{args.out}: not a directory")
    result = load_result(args.result)
    plot_map(result, args.out)
    plot_3d(result, args.out)
    plot_pareto(result, args.out)
    if args.monte_carlo:
        with open(args.monte_carlo, "r", encoding="utf-8") as handle:
            plot_histograms(json.load(handle), args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

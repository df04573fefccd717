#!/usr/bin/env python3
"""Figures for an auvplan result: the map, a 3-D view and the interval Pareto front.

Usage: auvplan_plot.py RESULT.json --out DIR [--monte-carlo ROBUSTNESS.json [--histograms-only]]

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
    import numpy as np
    from matplotlib.colors import ListedColormap, PowerNorm
    from matplotlib.lines import Line2D
    from matplotlib.patches import Ellipse, Patch
    from matplotlib.transforms import offset_copy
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
        os.chmod(temporary, 0o644)  # mkstemp makes it 0600; figures are ordinary files
        os.replace(temporary, path)
    except OSError as exc:
        if os.path.exists(temporary):
            os.unlink(temporary)
        fail(5, f"{path}: cannot write: {exc.strerror}")
    finally:
        plt.close(fig)


def credit(fig, result):
    """The data credit lines, below everything else in the figure (legends included)."""
    lines = result.get("credits") or []
    if lines:
        renderer = fig.canvas.get_renderer()
        box = fig.get_tightbbox(renderer)  # inches
        y = (box.y0 - 0.05) / fig.get_figheight()
        x = box.x0 / fig.get_figwidth()
        fig.text(x, y, "\n".join(lines), fontsize=6, color="0.35", ha="left", va="top")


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


def region_mid_lat(result):
    region = (result.get("scenario") or {}).get("region") or {}
    if "lat_min_deg" in region and "lat_max_deg" in region:
        return 0.5 * (region["lat_min_deg"] + region["lat_max_deg"])
    start = (result.get("scenario") or {}).get("start") or {}
    return start.get("lat_deg", 0.0)


def seabed_arrays(seabed):
    """Node longitudes, latitudes and depths as float arrays (NaN where unknown)."""
    lon = np.array(seabed["lon_deg"], dtype=float)
    lat = np.array(seabed["lat_deg"], dtype=float)
    if lon.ndim == 1:
        lon, lat = np.meshgrid(lon, lat)
    depth = np.array([[(d if d is not None else np.nan) for d in row] for row in seabed["depth_m"]], dtype=float)
    return lon, lat, depth


def node_edges(a):
    """Cell corners around 2-D node coordinates: midpoints between neighbouring nodes, extended by
    half a spacing at the borders. Explicit corners let pcolormesh draw the slightly curved grid
    (a local Cartesian grid seen in longitude/latitude) without guessing edges."""
    a = np.asarray(a, dtype=float)
    if a.shape[1] > 1:
        mid = 0.5 * (a[:, 1:] + a[:, :-1])
        a = np.hstack([2 * a[:, :1] - mid[:, :1], mid, 2 * a[:, -1:] - mid[:, -1:]])
    else:
        a = np.hstack([a, a])
    if a.shape[0] > 1:
        mid = 0.5 * (a[1:, :] + a[:-1, :])
        a = np.vstack([2 * a[:1, :] - mid[:1, :], mid, 2 * a[-1:, :] - mid[-1:, :]])
    else:
        a = np.vstack([a, a])
    return a


def draw_seabed(fig, ax, seabed):
    """Water depth in blues (deeper is darker) with its colour bar; land (depth <= 0) in tan."""
    lon, lat, depth = seabed_arrays(seabed)
    lon_edges, lat_edges = node_edges(lon), node_edges(lat)
    water = np.ma.masked_where(~(depth > 0), depth)
    land = np.ma.masked_where(~(depth <= 0), np.ones_like(depth))
    mesh = None
    if water.count() > 0:
        # Square-root scale: the shelf depths that matter to an AUV stay distinguishable next to
        # deep basins.
        mesh = ax.pcolormesh(lon_edges, lat_edges, water, shading="flat", cmap="Blues",
                             norm=PowerNorm(gamma=0.5, vmin=0.0, vmax=float(np.nanmax(depth))), rasterized=True)
    if land.count() > 0:
        ax.pcolormesh(lon_edges, lat_edges, land, shading="flat", cmap=ListedColormap(["#d8c39a"]), vmin=0, vmax=1,
                      rasterized=True)
    if mesh is not None:
        # A colour bar exactly as tall as the map, whatever the region's aspect.
        bar = fig.colorbar(mesh, cax=ax.inset_axes([1.02, 0.0, 0.035, 1.0]))
        deepest = float(np.nanmax(depth))
        ticks = [t for t in (0, 25, 100, 250, 500, 1000, 2000, 3000, 4000, 5000, 6000, 8000, 10000) if t <= deepest]
        bar.set_ticks(ticks)
        bar.set_label("seabed depth (m, square-root scale)")
        bar.ax.invert_yaxis()  # deeper further down, as in the sea
    return land.count() > 0


def plot_map(result, out_dir):
    fig, ax = plt.subplots(figsize=(9, 7))
    preview = result.get("map_preview") or {}
    scenario = result.get("scenario", {})
    handles = []
    seabed = preview.get("seabed")
    if seabed and seabed.get("depth_m"):
        if draw_seabed(fig, ax, seabed):
            handles.append(Patch(facecolor="#d8c39a", edgecolor="0.5", label="land (depth <= 0)"))
    currents = preview.get("currents")
    if currents and currents.get("arrows"):
        arrows = currents["arrows"]
        east = np.array([a["east_mps"] for a in arrows], dtype=float)
        north = np.array([a["north_mps"] for a in arrows], dtype=float)
        speed = np.hypot(east, north)
        reference = float(np.nanmax(speed)) if speed.size and np.nanmax(speed) > 0 else 1.0
        arrows_artist = ax.quiver([a["lon_deg"] for a in arrows], [a["lat_deg"] for a in arrows], east, north,
                                  color="0.2", width=0.0025, scale=reference * 20, scale_units="width",
                                  zorder=3)
        ax.quiverkey(arrows_artist, 0.03, 1.025, reference, f"{reference:.2f} m/s current at {currents.get('depth_m', 0):.0f} m",
                     labelpos="E", coordinates="axes", fontproperties={"size": 8})
    lat_mid = region_mid_lat(result)
    deg_per_m_lat = 1.0 / (KM_PER_DEG_LAT * 1000.0)
    deg_per_m_lon = deg_per_m_lat / max(math.cos(math.radians(lat_mid)), 1e-6)
    hazard_styles = (("l_max_m", ":", "hazard: danger 0 beyond (l_max)"),
                     ("l_min_m", "--", "hazard: danger 1 within (l_min)"),
                     ("uncertainty_radius_m", "-", "hazard: position uncertainty"))
    used_styles = set()
    for hazard in scenario.get("hazards", []):
        for radius_key, style, _ in hazard_styles:
            r = hazard.get(radius_key, 0.0) or 0.0
            if r > 0:
                used_styles.add(radius_key)
                ax.add_patch(Ellipse((hazard["lon_deg"], hazard["lat_deg"]), 2 * r * deg_per_m_lon,
                                     2 * r * deg_per_m_lat, fill=False, color="tab:red", linestyle=style,
                                     linewidth=1.2, zorder=4))
        ax.plot(hazard["lon_deg"], hazard["lat_deg"], "x", color="tab:red", markersize=6, zorder=4)
    for radius_key, style, label in hazard_styles:
        if radius_key in used_styles:
            handles.append(Line2D([], [], color="tab:red", linestyle=style, label=label))
    others = [route for route in result["routes"] if not route.get("chosen")]
    for route in others:
        lons, lats, _ = route_xy(route)
        ax.plot(lons, lats, color="tab:orange", linewidth=1.0, alpha=0.85, zorder=5)
    if others:
        handles.append(Line2D([], [], color="tab:orange", label=f"other archived routes ({len(others)})"))
    for route in result["routes"]:
        if route.get("chosen"):
            lons, lats, _ = route_xy(route)
            ax.plot(lons, lats, color="tab:green", linewidth=2.8, zorder=6)
            state = "feasible" if route.get("feasible") else "INFEASIBLE"
            handles.append(Line2D([], [], color="tab:green", linewidth=2.8, label=f"chosen route ({route['id']}, {state})"))
    start, end = scenario.get("start"), scenario.get("end")
    if start and end:
        ax.plot(start["lon_deg"], start["lat_deg"], "k^", markersize=9, zorder=7)
        ax.plot(end["lon_deg"], end["lat_deg"], "k*", markersize=13, zorder=7)
        handles.append(Line2D([], [], color="k", marker="^", linestyle="", markersize=8, label="start"))
        handles.append(Line2D([], [], color="k", marker="*", linestyle="", markersize=11, label="end"))
    region = scenario.get("region") or {}
    if region:
        ax.set_xlim(region["lon_min_deg"], region["lon_max_deg"])
        ax.set_ylim(region["lat_min_deg"], region["lat_max_deg"])
    ax.set_xlabel("longitude (deg E)")
    ax.set_ylabel("latitude (deg N)")
    count = len(result["routes"])
    ax.set_title(f"auvplan: {scenario.get('name', 'scenario')} ({count} archived route{'s' if count != 1 else ''})", pad=24)
    # Equal distances in both directions on the map (1 deg of longitude = cos(lat) deg of latitude).
    ax.set_aspect(1.0 / max(math.cos(math.radians(lat_mid)), 1e-6))
    # Below the axis label, a fixed distance under the map whatever its height.
    below = offset_copy(ax.transAxes, fig=fig, y=-36, units="points")
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.0), bbox_transform=below, ncol=2,
              fontsize=8, framealpha=0.9)
    credit(fig, result)
    save_atomically(fig, os.path.join(out_dir, "map.png"))


def plot_3d(result, out_dir):
    fig = plt.figure(figsize=(9, 7))
    ax = fig.add_subplot(projection="3d")
    seabed = (result.get("map_preview") or {}).get("seabed")
    if seabed and seabed.get("depth_m"):
        lon, lat, depth = seabed_arrays(seabed)
        elevation = -depth
        low = float(np.nanmin(elevation))
        # Water in blues (deeper darker), anything above sea level in tan.
        norm = plt.Normalize(vmin=low, vmax=0.0)
        colours = plt.cm.Blues_r(norm(np.minimum(elevation, 0.0)))
        colours[elevation > 0] = matplotlib.colors.to_rgba("#d8c39a")
        ax.plot_surface(lon, lat, elevation, facecolors=colours, alpha=0.55, linewidth=0, antialiased=False,
                        rstride=1, cstride=1, shade=False)
    handles = []
    for route in result["routes"]:
        if route.get("chosen"):
            continue
        lons, lats, depths = route_xy(route)
        ax.plot(lons, lats, [-d for d in depths], color="tab:orange", linewidth=1.0)
    if any(not route.get("chosen") for route in result["routes"]):
        handles.append(Line2D([], [], color="tab:orange", label="other archived routes"))
    for route in result["routes"]:
        if route.get("chosen"):
            lons, lats, depths = route_xy(route)
            ax.plot(lons, lats, [-d for d in depths], color="tab:green", linewidth=2.8)
            handles.append(Line2D([], [], color="tab:green", linewidth=2.8, label=f"chosen route ({route['id']})"))
    scenario = result.get("scenario", {})
    for hazard in scenario.get("hazards", []):
        ax.scatter([hazard["lon_deg"]], [hazard["lat_deg"]], [-hazard["depth_m"]], color="tab:red", marker="o", s=30)
    if scenario.get("hazards"):
        handles.append(Line2D([], [], color="tab:red", marker="o", linestyle="", label="hazard centres"))
    start, end = scenario.get("start"), scenario.get("end")
    if start and end:
        ax.scatter([start["lon_deg"]], [start["lat_deg"]], [-start["depth_m"]], color="k", marker="^", s=50)
        ax.scatter([end["lon_deg"]], [end["lat_deg"]], [-end["depth_m"]], color="k", marker="*", s=90)
        handles.append(Line2D([], [], color="k", marker="^", linestyle="", label="start"))
        handles.append(Line2D([], [], color="k", marker="*", linestyle="", label="end"))
    ax.set_xlabel("longitude (deg E)")
    ax.set_ylabel("latitude (deg N)")
    ax.set_zlabel("elevation (m, sea surface = 0)")
    ax.set_title("routes over the seabed (3-D, vertical exaggerated)")
    ax.view_init(elev=28, azim=-60)
    ax.legend(handles=handles, loc="upper left", fontsize=8)
    credit(fig, result)
    save_atomically(fig, os.path.join(out_dir, "route_3d.png"))


def plot_pareto(result, out_dir):
    fig, ax = plt.subplots(figsize=(8, 5.5))
    drawn = {}
    skipped = 0
    for route in result["routes"]:
        t, h = route["time_s"], route["danger"]
        if None in (t.get("lo"), t.get("hi"), h.get("lo"), h.get("hi")):
            skipped += 1
            continue
        tx = interval_mid(t) / 1e3
        hy = interval_mid(h)
        chosen = bool(route.get("chosen"))
        feasible = bool(route.get("feasible"))
        colour = "tab:green" if chosen else "tab:blue"
        key = ("chosen" if chosen else "archived") + (" (feasible)" if feasible else " (infeasible)")
        container = ax.errorbar(tx, hy, xerr=[[tx - t["lo"] / 1e3], [t["hi"] / 1e3 - tx]],
                                yerr=[[hy - h["lo"]], [h["hi"] - hy]], fmt="o" if feasible else "s",
                                color=colour, markerfacecolor=colour if feasible else "white", capsize=3,
                                markersize=7 if chosen else 5, zorder=3 if chosen else 2)
        drawn.setdefault(key, container)
        ax.annotate(route["id"], (tx, hy), textcoords="offset points", xytext=(5, 4), fontsize=7)
    # Danger lies in [0, 1]: no negative axis, and a visible range even when every bound is 0.
    top = max([r["danger"]["hi"] for r in result["routes"] if r["danger"].get("hi") is not None] + [0.1])
    ax.set_ylim(-0.04 * top, 1.1 * top)
    ax.set_xlabel("navigation time (10^3 s): proven interval")
    ax.set_ylabel("danger level: proven interval")
    title = "interval Pareto front of the archive (bars: enclosures)"
    if skipped:
        title += f"; {skipped} route(s) with unbounded intervals not shown"
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    if drawn:
        ax.legend(list(drawn.values()), list(drawn.keys()), fontsize=8, loc="best")
    credit(fig, result)
    save_atomically(fig, os.path.join(out_dir, "pareto.png"))


def plot_histograms(robustness, out_dir):
    """monte_carlo.png: per route, histograms of the realised time and danger over the Monte Carlo
    realisations (as the paper's robustness figures), with the planned interval shaded, the share of
    realisations inside it and the infeasible count (impassable / danger 1) in the title."""
    routes = robustness.get("routes", [])
    if not routes:
        return
    test = robustness.get("test", robustness.get("options", {}))
    n = len(routes)
    fig, axes = plt.subplots(n, 2, figsize=(10, 1.9 * n + 1.0), squeeze=False)
    for row, route in enumerate(routes):
        ax_t, ax_h = axes[row]
        times = [t / 1e3 for t in route.get("time_samples_s", []) if t is not None]
        dangers = route.get("danger_samples", [])
        colour = "#c0392b" if route.get("chosen") else "#2e6da4"
        label = route["id"] + (" (chosen)" if route.get("chosen") else "")
        planned_t = route.get("planned_time_s", [None, None])
        planned_h = route.get("planned_danger", [None, None])
        if times:
            ax_t.hist(times, bins=40, color=colour, alpha=0.8)
        if None not in planned_t:
            ax_t.axvspan(planned_t[0] / 1e3, planned_t[1] / 1e3, color="#999999", alpha=0.25, label="planned [T-, T+]")
        if dangers:
            ax_h.hist(dangers, bins=40, range=(0.0, 1.0), color=colour, alpha=0.8)
        if None not in planned_h:
            lo, hi = planned_h
            if hi - lo < 1e-3:  # a point interval: draw it as a line
                ax_h.axvline(lo, color="#555555", linestyle="--", label="planned H")
            else:
                ax_h.axvspan(lo, hi, color="#999999", alpha=0.25, label="planned [H-, H+]")
        inside = 100.0 * route.get("inside_planned_share", 0.0)
        ax_t.set_title(f"{label}: {route.get('infeasible', 0)} infeasible "
                       f"({route.get('impassable', 0)} impassable, {route.get('danger_one', 0)} danger 1), "
                       f"{inside:.1f} % inside planned", fontsize=8, loc="left")
        ax_t.tick_params(labelsize=7)
        ax_h.tick_params(labelsize=7)
        if row == 0:
            ax_t.legend(fontsize=7, loc="upper right")
            ax_h.legend(fontsize=7, loc="upper right")
    axes[-1][0].set_xlabel("realised navigation time (10^3 s)")
    axes[-1][1].set_xlabel("realised danger level")
    parts = []
    for key, unit in (("phi_mps", "m/s"), ("theta_deg", "deg"), ("hazard_radius_m", "m")):
        if key in test:
            parts.append(f"{key.split('_')[0]} {test[key]} {unit}")
    samples = test.get("samples")
    heading = "Monte Carlo robustness"
    if samples:
        heading += f", {samples} realisations"
    if parts:
        heading += " at " + ", ".join(parts)
    fig.suptitle(heading, fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    save_atomically(fig, os.path.join(out_dir, "monte_carlo.png"))


def main(argv):
    parser = argparse.ArgumentParser(description="Figures for an auvplan result.json")
    parser.add_argument("result", help="result.json written by auvplan plan")
    parser.add_argument("--out", required=True, help="directory for the PNG files")
    parser.add_argument("--monte-carlo", help="robustness.json for the histograms")
    parser.add_argument("--histograms-only", action="store_true",
                        help="only monte_carlo.png (needs --monte-carlo)")
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return 2 if exc.code else 0
    if not os.path.isdir(args.out):
        fail(5, f"{args.out}: not a directory")
    if args.histograms_only and not args.monte_carlo:
        fail(2, "--histograms-only needs --monte-carlo ROBUSTNESS.json")
    result = load_result(args.result)
    if not args.histograms_only:
        plot_map(result, args.out)
        plot_3d(result, args.out)
        plot_pareto(result, args.out)
    if args.monte_carlo:
        with open(args.monte_carlo, "r", encoding="utf-8") as handle:
            plot_histograms(json.load(handle), args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

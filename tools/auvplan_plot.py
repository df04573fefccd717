#!/usr/bin/env python3
"""Figures for an auvplan result: the map, a 3-D view and the interval Pareto front.

Usage: auvplan_plot.py RESULT.json --out DIR [--monte-carlo ROBUSTNESS.json [--histograms-only]]

Reads the result.json that `auvplan plan` writes (docs/result.md describes every field) and writes
PNG files into DIR (created when absent): map.png (the planner's seabed surface, triangulated as
the planner triangulates it, with land where the model has land; the current boxes at the preview
depth as wedges, speed range by direction range; hazard balls; every archived route, the chosen one
highlighted), route_3d.png, pareto.png (time x danger with interval bars). Each figure carries the
data credit lines listed in the result.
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
    from matplotlib.colors import PowerNorm
    from matplotlib.lines import Line2D
    from matplotlib.patches import Ellipse, Patch, PathPatch
    from matplotlib.path import Path
    from matplotlib.tri import Triangulation
    from matplotlib.transforms import offset_copy
except ImportError as exc:  # pragma: no cover - depends on the machine
    print(f"auvplan_plot: matplotlib is not available ({exc}); install python3-matplotlib", file=sys.stderr)
    sys.exit(2)

KM_PER_DEG_LAT = 111.2



def route_state(route):
    """What a route is: its certificate's verdict over the continuous curve, else its feasibility."""
    status = route.get("certificate_status")
    if status:
        return "certificate " + status
    return "feasible" if route.get("feasible") else "INFEASIBLE"


def handed_out_label(result):
    """The route the route files describe: flyable only when result.json's choice is certified."""
    choice = result.get("choice")
    if choice is None or choice.get("certified", False):
        return "chosen route"
    return "UNCERTIFIED candidate"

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


def seabed_triangulation(lon, lat, seabed):
    """The planner's surface over the preview nodes: each cell (i, j) .. (i+1, j+1) split along the
    diagonal from node (i, j) to node (i+1, j+1) into two planar triangles (docs/result.md,
    map_preview.seabed.triangulation), so that a filled contour of it is the model's seabed and its
    zero contour the model's coastline, not a shape made of whole cells around each node."""
    ny, nx = lon.shape
    triangles = []
    for j in range(ny - 1):
        for i in range(nx - 1):
            a, b, c, d = j * nx + i, j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i
            triangles.append((a, b, c))
            triangles.append((a, c, d))
    if seabed.get("triangulation", "diagonal_i_j_to_i1_j1") != "diagonal_i_j_to_i1_j1":
        print(f"auvplan_plot: unknown seabed triangulation {seabed.get('triangulation')!r}; drawn with the "
              "(i, j)-(i+1, j+1) diagonal", file=sys.stderr)
    return Triangulation(lon.ravel(), lat.ravel(), triangles)


def draw_seabed(fig, ax, seabed):
    """Water depth in blues (deeper is darker) with its colour bar; land (depth <= 0) in tan, both
    as filled contours of the triangulated surface (exact for planar triangles)."""
    lon, lat, depth = seabed_arrays(seabed)
    if lon.shape[0] < 2 or lon.shape[1] < 2 or not np.isfinite(depth).any():
        return False
    # Nodes the model does not have (null in the file) are left out with the triangles that use them.
    depth_filled = np.where(np.isfinite(depth), depth, 0.0)
    tri = seabed_triangulation(lon, lat, seabed)
    missing = ~np.isfinite(depth.ravel())
    if missing.any():
        tri.set_mask(missing[tri.triangles].any(axis=1))
    values = depth_filled.ravel()
    deepest = float(np.nanmax(depth))
    shallowest = float(np.nanmin(depth))
    has_land = shallowest <= 0.0
    contours = None
    if deepest > 0.0:
        # Square-root spaced levels: the shelf depths that matter to an AUV stay distinguishable
        # next to deep basins.
        levels = np.unique(np.concatenate([[0.0], (np.linspace(0.0, 1.0, 25) ** 2) * deepest]))
        contours = ax.tricontourf(tri, values, levels=levels, cmap="Blues",
                                  norm=PowerNorm(gamma=0.5, vmin=0.0, vmax=deepest), zorder=1)
    if has_land:
        ax.tricontourf(tri, values, levels=[shallowest - 1.0, 0.0], colors=["#d8c39a"], zorder=1)
        if deepest > 0.0:
            ax.tricontour(tri, values, levels=[0.0], colors=["0.35"], linewidths=0.6, zorder=2)
    if contours is not None:
        # A colour bar exactly as tall as the map, whatever the region's aspect.
        bar = fig.colorbar(contours, cax=ax.inset_axes([1.02, 0.0, 0.035, 1.0]))
        ticks = [t for t in (0, 25, 100, 250, 500, 1000, 2000, 3000, 4000, 5000, 6000, 8000, 10000) if t <= deepest]
        bar.set_ticks(ticks)
        bar.set_label("seabed depth (m, square-root scale)")
        bar.ax.invert_yaxis()  # deeper further down, as in the sea
    return has_land


def interval_bounds(iv):
    """(lo, hi) of an interval object of result.json, or None when a bound is missing."""
    if not isinstance(iv, dict) or iv.get("lo") is None or iv.get("hi") is None:
        return None
    return float(iv["lo"]), float(iv["hi"])


def box_wedge(lon, lat, speed, direction, metres_per_mps, deg_per_m_lon, deg_per_m_lat):
    """The outline of a current box as drawn on the map, a Path: an annular sector from the lowest
    to the highest speed (radius in proportion to speed) across the direction interval (the
    direction the water flows towards, counter-clockwise from east), about the cell centre. A box
    whose directions cover the whole circle is a ring (a disc when its lowest speed is 0)."""
    (s_lo, s_hi), (d_lo, d_hi) = speed, direction
    outer = s_hi * metres_per_mps
    inner = max(s_lo, 0.0) * metres_per_mps

    def arc(radius, start, stop, steps):
        angles = np.linspace(start, stop, steps)
        return list(zip(lon + radius * np.cos(angles) * deg_per_m_lon, lat + radius * np.sin(angles) * deg_per_m_lat))

    if d_hi - d_lo >= 2.0 * math.pi - 1e-9:
        rings = [arc(outer, 0.0, 2.0 * math.pi, 73)]
        if inner > 0.0:
            rings.append(arc(inner, 2.0 * math.pi, 0.0, 73))  # the other way round: a hole
    else:
        steps = max(2, int(math.ceil((d_hi - d_lo) / math.radians(5.0))) + 1)
        rings = [arc(outer, d_lo, d_hi, steps) + arc(inner, d_hi, d_lo, steps)]
    vertices, codes = [], []
    for ring in rings:
        vertices += ring + [ring[0]]
        codes += [Path.MOVETO] + [Path.LINETO] * (len(ring) - 1) + [Path.CLOSEPOLY]
    return Path(vertices, codes)


def arrow_spacing_m(arrows, deg_per_m_lon, deg_per_m_lat):
    """The typical distance between neighbouring arrow positions (median nearest neighbour), metres."""
    xs = np.array([a["lon_deg"] for a in arrows], dtype=float) / deg_per_m_lon
    ys = np.array([a["lat_deg"] for a in arrows], dtype=float) / deg_per_m_lat
    if xs.size < 2:
        return None
    nearest = []
    for k in range(xs.size):
        d = np.hypot(xs - xs[k], ys - ys[k])
        d[k] = np.inf
        nearest.append(float(np.min(d)))
    return float(np.median(nearest))


def draw_currents(ax, result, currents, deg_per_m_lon, deg_per_m_lat, handles):
    """Each cell's box as a wedge (speed range x direction range); the nominal vector as an arrow
    only where it is a data vector (not in envelope mode, where it is the centre of a box spanning
    several times and may point where the water never flows)."""
    arrows = currents["arrows"]
    mode = ((result.get("scenario") or {}).get("currents") or {}).get("time_mode", "")
    boxes = [(a, interval_bounds(a.get("speed_mps")), interval_bounds(a.get("direction_rad"))) for a in arrows]
    top = [b[1][1] for b in boxes if b[1] is not None]
    if not top:
        top = [math.hypot(a["east_mps"], a["north_mps"]) for a in arrows]
    reference = max([t for t in top if math.isfinite(t)] + [0.0])
    if reference <= 0.0:
        reference = 1.0
    spacing = arrow_spacing_m(arrows, deg_per_m_lon, deg_per_m_lat)
    if spacing is None:
        region = (result.get("scenario") or {}).get("region") or {}
        spacing = ((region["lat_max_deg"] - region["lat_min_deg"]) / deg_per_m_lat / 20.0) if region else 1000.0
    # The fastest box reaches 0.45 of the spacing of the arrows: neighbouring boxes do not overlap.
    metres_per_mps = 0.45 * spacing / reference
    drew_box = False
    for arrow, speed, direction in boxes:
        if speed is None or direction is None or not all(map(math.isfinite, speed + direction)):
            continue
        ax.add_patch(PathPatch(box_wedge(arrow["lon_deg"], arrow["lat_deg"], speed, direction, metres_per_mps,
                                         deg_per_m_lon, deg_per_m_lat),
                               facecolor="#ffb000", edgecolor="#7a4a00", linewidth=0.4, alpha=0.8, zorder=3))
        drew_box = True
    show_nominal = mode != "envelope" or not drew_box
    if show_nominal:
        east = np.array([a["east_mps"] for a in arrows], dtype=float)
        north = np.array([a["north_mps"] for a in arrows], dtype=float)
        ax.quiver([a["lon_deg"] for a in arrows], [a["lat_deg"] for a in arrows], east * metres_per_mps * deg_per_m_lon,
                  north * metres_per_mps * deg_per_m_lat, angles="xy", scale_units="xy", scale=1.0, color="0.15",
                  width=0.0022, zorder=4)
    depth = currents.get("depth_m", 0)
    if drew_box:
        label = f"current box at {depth:.0f} m: speed range x direction range"
        if mode == "envelope":
            label += " over all times"
        handles.append(Patch(facecolor="#ffb000", edgecolor="#7a4a00", alpha=0.75, label=label))
    if show_nominal:
        handles.append(Line2D([], [], color="0.15", marker=r"$\rightarrow$", linestyle="", markersize=10,
                              label="nominal current (the data vector)"))
    # Scale: a bar the length of the reference speed, above the map's top-left corner.
    length_deg = reference * metres_per_mps * deg_per_m_lon
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    ax.plot([x0, x0 + length_deg], [y1 + 0.03 * (y1 - y0)] * 2, color="#7a4a00", linewidth=2.0, clip_on=False,
            zorder=8)
    ax.text(x0 + length_deg + 0.01 * (x1 - x0), y1 + 0.03 * (y1 - y0), f"{reference:.2f} m/s", fontsize=8,
            va="center", ha="left", clip_on=False)


def plot_map(result, out_dir):
    fig, ax = plt.subplots(figsize=(9, 7))
    # Grey where the model has no seabed: the corners of a lon/lat box outside the local rectangle
    # the planner uses (docs/frames.md), which a route cannot reach either.
    ax.set_facecolor("#e4e4e4")
    preview = result.get("map_preview") or {}
    scenario = result.get("scenario", {})
    handles = []
    seabed = preview.get("seabed")
    if seabed and seabed.get("depth_m"):
        if draw_seabed(fig, ax, seabed):
            handles.append(Patch(facecolor="#d8c39a", edgecolor="0.5", label="land in the model (seabed at or above 0 m)"))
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
            handles.append(Line2D([], [], color="tab:green", linewidth=2.8,
                                  label=f"{handed_out_label(result)} ({route['id']}, {route_state(route)})"))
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
    currents = preview.get("currents")
    if currents and currents.get("arrows"):
        draw_currents(ax, result, currents, deg_per_m_lon, deg_per_m_lat, handles)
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
            handles.append(Line2D([], [], color="tab:green", linewidth=2.8,
                                  label=f"{handed_out_label(result)} ({route['id']}, {route_state(route)})"))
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
    try:
        os.makedirs(args.out, exist_ok=True)
    except OSError as exc:
        fail(5, f"{args.out}: cannot create the output directory: {exc.strerror}")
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

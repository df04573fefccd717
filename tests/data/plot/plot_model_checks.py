"""Checks of tools/auvplan_plot.py that its figures draw the model (run by
tests/integration/map_preview_figures_test.cpp with /usr/bin/python3):

- the seabed triangulation is the planner's, each cell split along the (i, j)-(i+1, j+1) diagonal;
- a current box is drawn as a wedge whose every vertex lies within its speed range and direction
  range, and a box over the whole circle as a ring (a hole inside) or a disc;
- in envelope mode no nominal arrow is drawn (the centre of a box over several times may point
  where the water never flows); in index mode the nominal arrow is drawn as well.
Usage: plot_model_checks.py PATH/TO/auvplan_plot.py; exit 0 when every check holds."""
import importlib.util
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.quiver import Quiver  # noqa: E402

spec = importlib.util.spec_from_file_location("auvplan_plot", sys.argv[1])
plot = importlib.util.module_from_spec(spec)
spec.loader.exec_module(plot)

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


# Triangulation of a 2 x 3 grid of nodes (rows south to north).
lon = np.array([[0.0, 1.0, 2.0], [0.0, 1.0, 2.0]])
lat = np.array([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]])
tri = plot.seabed_triangulation(lon, lat, {"triangulation": "diagonal_i_j_to_i1_j1"})
triangles = sorted(tuple(t) for t in tri.triangles.tolist())
check(triangles == sorted([(0, 1, 4), (0, 4, 3), (1, 2, 5), (1, 5, 4)]), f"triangles {triangles}")

# A wedge: speed 0.2 .. 0.5 m/s, directions 30 .. 80 degrees, 1000 m per m/s, 1 degree = 1000 m.
scale, deg = 1000.0, 1.0 / 1000.0
path = plot.box_wedge(10.0, 40.0, (0.2, 0.5), (math.radians(30), math.radians(80)), scale, deg, deg)
vertices = path.vertices[:-1]  # the closing vertex repeats the first
for x, y in vertices:
    r = math.hypot((x - 10.0) / deg, (y - 40.0) / deg) / scale
    a = math.degrees(math.atan2(y - 40.0, x - 10.0))
    check(0.2 - 1e-9 <= r <= 0.5 + 1e-9, f"wedge vertex at speed {r}")
    check(30.0 - 1e-9 <= a <= 80.0 + 1e-9, f"wedge vertex at direction {a}")
# An arc across +-pi (170 .. 200 degrees) stays on the west side.
path = plot.box_wedge(0.0, 0.0, (0.1, 0.3), (math.radians(170), math.radians(200)), scale, deg, deg)
check(all(x < 0.0 for x, _ in path.vertices), "arc across +-pi drawn on the wrong side")
# The whole circle with a lowest speed: two rings (outer, and a hole).
path = plot.box_wedge(0.0, 0.0, (0.1, 0.3), (-math.pi, math.pi + 1e-12), scale, deg, deg)
check(list(path.codes).count(path.MOVETO) == 2, "full-circle box is not a ring")
path = plot.box_wedge(0.0, 0.0, (0.0, 0.3), (-math.pi, math.pi + 1e-12), scale, deg, deg)
check(list(path.codes).count(path.MOVETO) == 1, "full-circle box from speed 0 is not a disc")

# Envelope mode: boxes only; index mode: boxes and the nominal arrows.
arrows = [{"lon_deg": 10.0 + 0.1 * i, "lat_deg": 40.0, "east_mps": 0.1, "north_mps": -0.2,
           "speed_mps": {"lo": 0.2, "hi": 0.8}, "direction_rad": {"lo": -2.5, "hi": 1.0}} for i in range(3)]
for mode, wants_arrows in (("envelope", False), ("index", True)):
    fig, ax = plt.subplots()
    ax.set_xlim(9.9, 10.4)
    ax.set_ylim(39.9, 40.1)
    handles = []
    result = {"scenario": {"currents": {"time_mode": mode}, "region": {"lat_min_deg": 39.9, "lat_max_deg": 40.1}}}
    per_m_lat = 1.0 / 111200.0
    plot.draw_currents(ax, result, {"depth_m": 5, "arrows": arrows}, per_m_lat / math.cos(math.radians(40.0)),
                       per_m_lat, handles)
    quivers = [c for c in ax.get_children() if isinstance(c, Quiver)]
    check(bool(quivers) == wants_arrows, f"{mode}: nominal arrows drawn = {bool(quivers)}")
    check(len(ax.patches) == 3, f"{mode}: {len(ax.patches)} boxes drawn, expected 3")
    plt.close(fig)

for f in failures:
    print("FAILED:", f)
print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)

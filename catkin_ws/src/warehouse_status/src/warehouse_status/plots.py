"""The three pictures of a run: vehicle states over time, trajectories over the floorplan, and each
truck's loading timeline. matplotlib with the Agg backend, so no display is needed."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

from warehouse_status.bag_analysis import DOCK, LOADING, STATE_COLOURS, STATE_NAMES, UNLOADING  # noqa: E402


def _end_time(analysis):
    return max([analysis.now] + [d["time"] for d in analysis.deliveries])


def gantt(analysis, path):
    """Every vehicle's state over time, one row per vehicle."""
    names = analysis.vehicle_order
    fig, ax = plt.subplots(figsize=(10, 0.5 * len(names) + 1.5))
    end = _end_time(analysis)
    for row, name in enumerate(names):
        states = analysis.vehicles[name]["states"]
        spans = {}
        for i, (time, state) in enumerate(states):
            until = states[i + 1][0] if i + 1 < len(states) else end
            if until > time:
                spans.setdefault(state, []).append((time, until - time))
        for state, bars in spans.items():
            colour = STATE_COLOURS[state] if state < len(STATE_COLOURS) else "#ff00ff"
            ax.broken_barh(bars, (row - 0.4, 0.8), facecolors=colour, linewidth=0)
    for d in analysis.deliveries:
        if d["vehicle"] in names:
            ax.plot(d["time"], names.index(d["vehicle"]), marker="v", color="black", markersize=4)
    ax.set_yticks(range(len(names)))
    ax.set_yticklabels(names)
    ax.invert_yaxis()
    ax.set_xlim(0, end)
    ax.set_xlabel("simulated time (s)")
    ax.set_title("Vehicle states (%s, %d pallets; triangles: deliveries)" % (analysis.graph.name,
                                                                           len(analysis.deliveries)))
    ax.legend(handles=[Patch(color=c, label=n) for c, n in zip(STATE_COLOURS, STATE_NAMES)], loc="upper center",
              bbox_to_anchor=(0.5, -0.25), ncol=6, fontsize="small", frameon=False)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def _floorplan(ax, analysis):
    grid = analysis.grid
    if grid is not None:
        import numpy as np

        info = grid.info
        cells = np.array(grid.data, dtype=np.int16).reshape(info.height, info.width)
        image = np.where(cells >= 100, 0.25, np.where(cells > 0, 0.85, 1.0))
        x0, y0 = info.origin.position.x, info.origin.position.y
        ax.imshow(image, cmap="gray", vmin=0, vmax=1, origin="lower", interpolation="nearest",
                  extent=(x0, x0 + info.width * info.resolution, y0, y0 + info.height * info.resolution))
    for arc in analysis.graph.arcs:
        ax.plot([p.x for p in arc.points], [p.y for p in arc.points], color="#bbbbbb", linewidth=0.8, zorder=1)
    marks = {LOADING: ("s", "#3366ff"), UNLOADING: ("D", "#cc3300"), DOCK: ("o", "#555555")}
    for node in analysis.graph.nodes:
        if node.kind in marks:
            shape, colour = marks[node.kind]
            ax.plot(node.x, node.y, marker=shape, color=colour, markersize=5, zorder=3)
            ax.annotate(node.name, (node.x, node.y), fontsize=6, xytext=(3, 3), textcoords="offset points")


def trajectories(analysis, path):
    """Each vehicle's path along the lanes between the nodes it reported, over the floorplan."""
    fig, ax = plt.subplots(figsize=(10, 7))
    _floorplan(ax, analysis)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, name in enumerate(analysis.vehicle_order):
        nodes = [node for _, node in analysis.vehicles[name]["nodes"] if node < len(analysis.graph.nodes)]
        xs, ys = [], []
        for a, b in zip(nodes, nodes[1:]):
            px, py = analysis.graph.path_points(a, b)
            xs += px
            ys += py
        colour = colours[i % len(colours)]
        # Offset each vehicle a little so shared lanes stay readable.
        offset = 0.12 * (i - (len(analysis.vehicle_order) - 1) / 2.0)
        ax.plot([x + offset for x in xs], [y + offset for y in ys], color=colour, linewidth=1.0, alpha=0.7,
                label="%s (%.0f m)" % (name, analysis.vehicles[name]["distance"]), zorder=2)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title("Trajectories (%s)" % analysis.graph.name)
    ax.legend(fontsize="small", loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def truck_timeline(analysis, path):
    """Per truck, each pallet as it was loaded: time on x, position in the truck on y, type and stop."""
    trucks = sorted({d["truck"] for d in analysis.deliveries})
    fig, axes = plt.subplots(len(trucks) or 1, 1, figsize=(10, 2.2 * max(len(trucks), 1) + 0.6), squeeze=False)
    sequences = analysis.loading_sequences()
    stop_colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    end = _end_time(analysis)
    for ax, truck in zip(axes[:, 0], trucks):
        loaded = [d for d in analysis.deliveries if d["truck"] == truck]
        times = [d["time"] for d in loaded]
        ax.step([0.0] + times + [end], [0] + list(range(1, len(loaded) + 1)) + [len(loaded)], where="post",
                color="#888888", linewidth=1)
        for k, d in enumerate(loaded, start=1):
            ax.plot(d["time"], k, marker="o", markersize=9, color=stop_colours[d["stop"] % len(stop_colours)])
            ax.annotate(d["type"], (d["time"], k), ha="center", va="center", fontsize=7, color="white")
            ax.annotate(d["vehicle"], (d["time"], k), fontsize=6, xytext=(6, -8), textcoords="offset points")
        ordered = sum(1 for m in analysis.missions.values() if m.truck == truck)
        ax.set_ylim(0, max(ordered, len(loaded)) + 1)
        ax.set_xlim(0, end * 1.02)
        ax.set_ylabel("pallets")
        ax.set_title("%s: %d/%d loaded, %s (from the door)" % (truck, len(loaded), ordered, sequences.get(truck, "")),
                     fontsize="medium")
    axes[-1, 0].set_xlabel("simulated time (s); colour: truck stop")
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)

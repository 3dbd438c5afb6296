#!/usr/bin/python3
"""Draws the evaluation figures of `scalempa evaluate --out DIR`.

    /usr/bin/python3 scripts/plot.py DIR

Reads DIR/evaluate.json and writes into DIR/figures/, each as NAME.png and NAME.svg:

  latency_per_setting  the accelerator's mean latency per setting, one panel per robot (log y),
                       with the CPU planners' mean wall time beside it when `cpu` has them
  ablation             speedup per ablation config (baseline = 1), grouped per robot
  multires             mean latency with and without the multi-resolution grid, per robot
  dse_parallelism      latency, area and energy per plan against the parallelism factor (one
                       line per robot; a star marks each robot's lowest energy per plan)
  dse_memory           probe depth (mean and p99) and load factor against the grid memory's size
  dse_levels           mean latency against the number of grid levels, per robot
  breakdown            area and power by module
  scaling              per-iteration cost against tree size (log-log), one line per design with
                       its fitted slope and 95% interval in the legend: the accelerators in
                       cycles, the CPU planners in host ns (a panel each)

A figure whose part is absent, empty or all null is skipped with one line on stderr saying why;
null numbers are left out of the plots. One line on stdout per figure written. The files are
the same, byte for byte, on every run with the same evaluate.json and matplotlib (fixed sizes,
dpi and SVG hash salt; no dates or software versions in the PNG and SVG metadata). Each file is
written to a temporary beside it and renamed into place.

Exit status 0 on success (also when every figure was skipped); 2 when DIR/evaluate.json is
missing, unreadable or not an evaluate.json, when DIR/figures cannot be written, or when
matplotlib is not installed (apt-get install python3-matplotlib); 3 on an internal error.
Needs Python 3 and matplotlib only (Debian 12: python3-matplotlib, for /usr/bin/python3).
"""
import json
import math
import os
import sys

PROG = "plot.py"
ROBOT_ORDER = ("drone", "viperx300", "rozum", "baxter")
PLANNER_ORDER = ("tree", "tree-brute", "grid", "ompl")
CONFIG_ORDER = ("baseline", "T1", "T2", "T3", "all")
DPI = 100
SVG_SALT = "scalempa-evaluate"


class Skip(Exception):
    """A figure that has nothing to draw; the message says why."""


class Fatal(Exception):
    """A bad input or environment: one line on stderr, exit status 2."""


# --- reading the numbers -------------------------------------------------------------------


def num(value):
    """A finite number as float, else None (null, strings, booleans, NaN and inf)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    value = float(value)
    return value if math.isfinite(value) else None


def positive(value):
    """num(value) if it is > 0 (a log axis can show it), else None."""
    value = num(value)
    return value if value is not None and value > 0 else None


def label(value):
    """A non-empty string (a number is shown as text), else None."""
    if isinstance(value, str):
        return value or None
    return None if num(value) is None else format_number(num(value))


def format_number(value):
    return str(int(value)) if float(value).is_integer() else f"{value:.3g}"


def rows(data, key):
    """The part's rows (objects with a robot name); [] if the part is absent or not a list."""
    part = data.get(key)
    if not isinstance(part, list):
        return []
    return [r for r in part if isinstance(r, dict) and label(r.get("robot"))]


def ordered(values, preferred=()):
    """The distinct values: those in `preferred` in its order, then the others as they come."""
    seen = []
    for v in values:
        if v is not None and v not in seen:
            seen.append(v)
    first = [p for p in preferred if p in seen]
    return first + [v for v in seen if v not in first]


def setting_sort_key(setting):
    """"40/10" -> (0, (40, 10)), "5" -> (0, (5,)); others after the numeric ones."""
    try:
        return (0, tuple(int(p) for p in setting.split("/")))
    except ValueError:
        return (1, ())


def ordered_settings(settings):
    settings = ordered(settings)
    return sorted(settings, key=setting_sort_key)  # stable: non-numeric keep their order


def robots_of(*parts):
    return ordered([label(r.get("robot")) for part in parts for r in part], ROBOT_ORDER)


def categories(part):
    """(robot, setting) pairs of a part in robot order, settings in numeric order."""
    pairs = []
    for robot in robots_of(part):
        settings = [label(r.get("setting")) for r in part if label(r.get("robot")) == robot]
        pairs += [(robot, s) for s in ordered_settings(settings)]
        if None in settings:
            pairs.append((robot, None))
    return pairs


def category_label(pair):
    robot, setting = pair
    return robot if setting is None else f"{robot}\n{setting}"


def need_rows(data, key):
    part = rows(data, key)
    if not part:
        why = "absent" if key not in data else "empty or without robot rows"
        raise Skip(f'"{key}" is {why}')
    return part


def need_numbers(found, key, what):
    if not found:
        raise Skip(f'"{key}" has no {what} that is not null')


# --- drawing helpers -----------------------------------------------------------------------


def new_figure(nrows, ncols, width, height):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), dpi=DPI)
    axes = fig.subplots(nrows, ncols, squeeze=False)
    return fig, [ax for row in axes for ax in row]


def panel_grid(count):
    """(rows, columns) for `count` panels, two per row."""
    cols = 1 if count == 1 else 2
    return (count + cols - 1) // cols, cols


def grouped_bars(ax, names, series, colors):
    """Bars of series [(label, [value or None per name])] side by side per name; a missing
    value is marked n/a at the foot of its slot."""
    width = 0.8 / max(len(series), 1)
    foot = ax.get_xaxis_transform()  # x in data, y in axes coordinates
    for i, (name, values) in enumerate(series):
        offset = (i - (len(series) - 1) / 2) * width
        xs = [c + offset for c, v in enumerate(values) if v is not None]
        ys = [v for v in values if v is not None]
        if ys:
            ax.bar(xs, ys, width, label=name, color=colors[name])
        for c, v in enumerate(values):
            if v is None:
                ax.text(c + offset, 0.02, "n/a", transform=foot, rotation=90, ha="center",
                        va="bottom", fontsize=7, color=colors[name])
    ax.set_xticks(range(len(names)))
    ax.set_xticklabels(names)
    ax.set_xlim(-0.5, len(names) - 0.5)


def no_data(ax, title):
    ax.set_title(title)
    ax.text(0.5, 0.5, "no data", ha="center", va="center", transform=ax.transAxes)
    ax.set_xticks([])
    ax.set_yticks([])


def log2_ticks(ax, values):
    """A log-2 x axis with a labelled tick at each of the (positive) values."""
    from matplotlib.ticker import NullFormatter, NullLocator

    values = sorted(set(values))
    ax.set_xscale("log", base=2)
    ax.set_xticks(values)
    ax.set_xticklabels([format_number(v) for v in values])
    ax.xaxis.set_minor_locator(NullLocator())
    ax.xaxis.set_minor_formatter(NullFormatter())


def log_y(ax, values=()):
    """A log y axis with plain-number labels; with `values` (bar heights) it reaches well
    below the smallest, so that no bar shrinks to a sliver."""
    from matplotlib.ticker import LogFormatter

    class Plain(LogFormatter):
        """LogFormatter's choice of ticks to label, written 0.05 rather than 5e-02."""

        def __call__(self, x, pos=None):
            return f"{x:g}" if super().__call__(x, pos) else ""

    ax.set_yscale("log")
    ax.yaxis.set_major_formatter(Plain())
    ax.yaxis.set_minor_formatter(Plain(minor_thresholds=(2, 0.4)))
    values = [v for v in values if v is not None and v > 0]
    if values:
        ax.set_ylim(min(values) / 3, max(values) * 2)


def line(ax, points, **style):
    """Plots (x, y) points with y not None, in x order; True if any was drawn."""
    points = sorted((x, y) for x, y in points if x is not None and y is not None)
    if points:
        ax.plot([p[0] for p in points], [p[1] for p in points], **style)
    return bool(points)


def legend(ax, extra=(), **style):
    """A legend of the labelled lines and bars (and `extra` handles), if there are any."""
    handles, _ = ax.get_legend_handles_labels()
    handles += list(extra)
    if handles:
        ax.legend(handles=handles, fontsize="small", **style)


def robot_colors(robots):
    return {r: f"C{i % 10}" for i, r in enumerate(robots)}


# --- the figures ---------------------------------------------------------------------------


def latency_per_setting(data):
    accel = need_rows(data, "accelerator")
    cpu = rows(data, "cpu")
    planners = ordered([label(r.get("planner")) for r in cpu], PLANNER_ORDER)
    names = ["accelerator"] + [f"CPU {p}" for p in planners]
    colors = {n: f"C{i % 10}" for i, n in enumerate(names)}
    listed = {}  # robot -> settings of the `settings` part, for the x order
    for r in rows(data, "settings"):
        listed.setdefault(label(r["robot"]), []).append(label(r.get("setting")))
    robots = robots_of(accel)
    nrows, ncols = panel_grid(len(robots))
    fig, axes = new_figure(nrows, ncols, 6.4 * ncols, 3.6 * nrows + 0.4)
    drawn = False
    for ax, robot in zip(axes, robots):
        mine = [r for r in accel if label(r["robot"]) == robot]
        mine_cpu = [r for r in cpu if label(r["robot"]) == robot]
        settings = ordered_settings(listed.get(robot, []) +
                                    [label(r.get("setting")) for r in mine + mine_cpu])
        accel_ms = {label(r.get("setting")): positive(r.get("latency_ms_mean")) for r in mine}
        series = [("accelerator", [accel_ms.get(s) for s in settings])]
        for p in planners:
            ms = {label(r.get("setting")): positive(r.get("wall_ms_mean"))
                  for r in mine_cpu if label(r.get("planner")) == p}
            series.append((f"CPU {p}", [ms.get(s) for s in settings]))
        drawn |= any(x is not None for x in series[0][1])
        series = [(n, v) for n, v in series if any(x is not None for x in v)]
        if not series:
            no_data(ax, robot)
            continue
        grouped_bars(ax, settings, series, colors)
        log_y(ax, [x for _, v in series for x in v])
        ax.set_title(robot)
        ax.set_xlabel("setting (workspace/obstacles)" if "/" in "".join(settings)
                      else "setting (obstacles)")
        ax.set_ylabel("mean latency (ms)")
    for ax in axes[len(robots):]:
        ax.set_visible(False)
    need_numbers(drawn, "accelerator", "latency_ms_mean")
    fig.suptitle("Latency per setting: accelerator (simulated) and CPU planners (host wall time)")
    shown = {}
    for ax in axes:
        for handle, name in zip(*ax.get_legend_handles_labels()):
            shown.setdefault(name, handle)
    fig.legend([shown[n] for n in names if n in shown], [n for n in names if n in shown],
               loc="lower center", ncol=len(shown), fontsize="small", frameon=False)
    fig.tight_layout(rect=(0, 0.05 / nrows, 1, 1))
    return fig


def ablation(data):
    part = need_rows(data, "ablation")
    pairs = categories(part)
    configs = ordered([label(r.get("config")) for r in part], CONFIG_ORDER)
    speedup = {}
    for pair in pairs:
        mine = {label(r.get("config")): r for r in part
                if (label(r["robot"]), label(r.get("setting"))) == pair}
        base = positive((mine.get("baseline") or {}).get("latency_ms_mean"))
        for config, r in mine.items():
            value = positive(r.get("speedup"))
            if value is None and base is not None and positive(r.get("latency_ms_mean")):
                value = base / positive(r.get("latency_ms_mean"))
            speedup[(pair, config)] = value
    series = [(c, [speedup.get((p, c)) for p in pairs]) for c in configs]
    series = [(c, v) for c, v in series if any(x is not None for x in v)]
    need_numbers(series, "ablation", "speedup (or latency_ms_mean against the baseline)")
    fig, (ax,) = new_figure(1, 1, max(6.4, 1.6 * len(pairs) + 2), 4.2)
    grouped_bars(ax, [category_label(p) for p in pairs], series,
                 {c: f"C{i % 10}" for i, c in enumerate(configs)})
    ax.axhline(1.0, color="black", linewidth=0.8, linestyle="--")
    ax.set_ylabel("speedup over baseline")
    ax.set_title("Ablation: speedup per technique (baseline = 1)")
    legend(ax, title="config")
    fig.tight_layout()
    return fig


def multires(data):
    part = need_rows(data, "multires")
    pairs = categories(part)
    names = {True: "multi-resolution", False: "single resolution"}
    latency = {}
    for r in part:
        on = r.get("multi_resolution")
        if isinstance(on, bool):
            pair = (label(r["robot"]), label(r.get("setting")))
            latency[(pair, on)] = positive(r.get("latency_ms_mean"))
    series = [(names[on], [latency.get((p, on)) for p in pairs]) for on in (False, True)]
    series = [(n, v) for n, v in series if any(x is not None for x in v)]
    need_numbers(series, "multires", "latency_ms_mean with multi_resolution true or false")
    fig, (ax,) = new_figure(1, 1, max(6.4, 1.4 * len(pairs) + 2), 4.2)
    grouped_bars(ax, [category_label(p) for p in pairs], series,
                 {names[False]: "C0", names[True]: "C1"})
    log_y(ax, [x for _, v in series for x in v])
    ax.set_ylabel("mean latency (ms)")
    ax.set_title("Latency with and without the multi-resolution grid")
    legend(ax)
    fig.tight_layout()
    return fig


def dse_parallelism(data):
    part = need_rows(data, "dse_parallelism")
    robots = robots_of(part)
    colors = robot_colors(robots)
    metrics = (("latency_ms_mean", "mean latency (ms)", True),
               ("area_mm2", "area (mm²)", False),
               ("energy_per_plan_uj", "energy per plan (µJ)", False))
    fig, axes = new_figure(1, 3, 15, 4.4)
    xs, drawn = [], False
    for robot in robots:
        mine = [r for r in part if label(r["robot"]) == robot and positive(r.get("parallelism"))]
        energies = [(num(r.get("energy_per_plan_uj")), positive(r["parallelism"]), r)
                    for r in mine if num(r.get("energy_per_plan_uj")) is not None]
        best = min(energies, key=lambda e: (e[0], e[1]))[2] if energies else None
        for ax, (key, _, log) in zip(axes, metrics):
            value = positive if log else num
            points = [(positive(r["parallelism"]), value(r.get(key))) for r in mine]
            if line(ax, points, marker="o", color=colors[robot], label=robot):
                drawn = True
                xs += [x for x, y in points if y is not None]
            if best is not None and value(best.get(key)) is not None:
                ax.plot([positive(best["parallelism"])], [value(best.get(key))], marker="*",
                        markersize=16, color=colors[robot], markeredgecolor="black",
                        linestyle="none")
    need_numbers(drawn, "dse_parallelism", "latency, area or energy with a parallelism")
    from matplotlib.lines import Line2D

    star = Line2D([], [], marker="*", markersize=12, color="white", markeredgecolor="black",
                  linestyle="none", label="lowest energy per plan")
    for ax, (key, name, log) in zip(axes, metrics):
        if log:
            log_y(ax)
        log2_ticks(ax, xs)
        ax.set_xlabel("parallelism factor")
        ax.set_ylabel(name)
        ax.set_title(name.split(" (")[0])
        legend(ax, extra=[star])
    fig.suptitle("Design space: parallelism factor (star: the most power-efficient factor)")
    fig.tight_layout()
    return fig


def memory_axis(part):
    """The x key of dse_memory: memory_kb when every row has it, else entries when every row
    has that, else memory_kb (rows without it left out)."""
    for key in ("memory_kb", "entries"):
        if all(positive(r.get(key)) is not None for r in part):
            return key
    return "memory_kb"


def dse_memory(data):
    part = need_rows(data, "dse_memory")
    key = memory_axis(part)
    robots = robots_of(part)
    colors = robot_colors(robots)
    fig, axes = new_figure(1, 2, 12, 4.4)
    xs, drawn = [], False
    for robot in robots:
        mine = [r for r in part if label(r["robot"]) == robot]
        at = [positive(r.get(key)) for r in mine]
        for ax, field, style, suffix in (
                (axes[0], "probe_depth_mean", "-", " mean"),
                (axes[0], "probe_depth_p99", "--", " p99"),
                (axes[1], "load_factor", "-", "")):
            points = list(zip(at, [num(r.get(field)) for r in mine]))
            if line(ax, points, marker="o", linestyle=style, color=colors[robot],
                    label=robot + suffix):
                drawn = True
                xs += [x for x, y in points if x is not None and y is not None]
    need_numbers(drawn, "dse_memory", "probe depth or load factor with a memory size")
    xlabel = "grid memory (KB)" if key == "memory_kb" else "grid memory entries"
    for ax, name in zip(axes, ("probe depth (probes per lookup)", "load factor")):
        log2_ticks(ax, xs)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(name)
        ax.set_title(name.split(" (")[0])
        legend(ax)
    fig.suptitle("Design space: hash-grid memory size")
    fig.tight_layout()
    return fig


def dse_levels(data):
    part = need_rows(data, "dse_levels")
    robots = robots_of(part)
    colors = robot_colors(robots)
    fig, (ax,) = new_figure(1, 1, 6.4, 4.2)
    xs, drawn = [], False
    for robot in robots:
        points = [(num(r.get("levels")), positive(r.get("latency_ms_mean")))
                  for r in part if label(r["robot"]) == robot]
        if line(ax, points, marker="o", color=colors[robot], label=robot):
            drawn = True
            xs += [x for x, y in points if x is not None and y is not None]
    need_numbers(drawn, "dse_levels", "latency_ms_mean with levels")
    log_y(ax)
    ax.set_xticks(sorted(set(xs)))
    ax.set_xticklabels([format_number(x) for x in sorted(set(xs))])
    ax.set_xlabel("grid levels")
    ax.set_ylabel("mean latency (ms)")
    ax.set_title("Design space: number of grid levels")
    legend(ax)
    fig.tight_layout()
    return fig


def breakdown_panel(ax, values, title, unit):
    """Horizontal bars of {module: value}; a "total" entry goes into the title."""
    if not isinstance(values, dict):
        values = {}
    total = num(values.get("total"))
    items = [(str(k), num(v)) for k, v in values.items() if k != "total" and num(v) is not None]
    if not items:
        no_data(ax, title)
        return False
    if total is None:
        total = sum(v for _, v in items)
    ys = list(range(len(items)))
    ax.barh(ys, [v for _, v in items], color="C0")
    ax.set_yticks(ys)
    ax.set_yticklabels([k for k, _ in items])
    ax.invert_yaxis()
    for y, (_, v) in zip(ys, items):
        ax.text(v, y, f" {v:.3g}", va="center", fontsize="small")
    ax.set_xlim(0, max(max(v for _, v in items), 1e-12) * 1.25)
    ax.set_xlabel(unit)
    ax.set_title(f"{title} (total {total:.3g} {unit})")
    return True


def breakdown(data):
    part = data.get("breakdown")
    if not isinstance(part, dict) or not part:
        raise Skip('"breakdown" is ' + ("absent" if "breakdown" not in data else "empty"))
    fig, axes = new_figure(1, 2, 12, 4.4)
    drawn = breakdown_panel(axes[0], part.get("area_mm2"), "area", "mm²")
    drawn |= breakdown_panel(axes[1], part.get("power_mw"), "power", "mW")
    need_numbers(drawn, "breakdown", "area_mm2 or power_mw per module")
    fig.suptitle("Area and power by module")
    fig.tight_layout()
    return fig


SCALING_ORDER = ("scalempa", "moped", "racod", "tree", "tree-brute")
SCALING_NAMES = {"scalempa": "ScaleMPA", "moped": "MOPED-like", "racod": "RACOD-like",
                 "tree": "CPU tree", "tree-brute": "CPU tree-brute"}


def slope_text(row, key):
    """"0.35 [0.27, 0.42]" from row[key] and row[key_ci95], or None without a slope."""
    slope = num(row.get(key))
    if slope is None:
        return None
    text = f"{slope:.2f}"
    ci = row.get(key + "_ci95")
    if isinstance(ci, list) and len(ci) == 2 and None not in map(num, ci):
        text += f" [{num(ci[0]):.2f}, {num(ci[1]):.2f}]"
    return text


def slope_label(design, slopes, cpu):
    """"MOPED-like, slope 0.35 [0.27, 0.42]" from the design's row of scaling.slopes; a CPU
    planner's also gives the slope of its work counts (its host times are noisy)."""
    name = SCALING_NAMES.get(design, design)
    for s in slopes:
        if isinstance(s, dict) and s.get("design") == design and slope_text(s, "slope"):
            text = f"{name}, slope {slope_text(s, 'slope')}"
            if cpu and slope_text(s, "work_slope"):
                text += f"; work {slope_text(s, 'work_slope')}"
            return text
    return name


def scaling(data):
    part = data.get("scaling")
    if not isinstance(part, dict) or not isinstance(part.get("tree"), list):
        raise Skip('"scaling" is ' + ("absent" if "scaling" not in data else "without tree rows"))
    tree = [r for r in part["tree"] if isinstance(r, dict) and r.get("complete") is True]
    slopes = part.get("slopes") if isinstance(part.get("slopes"), list) else []
    designs = ordered([label(r.get("design")) for r in tree], SCALING_ORDER)
    fig, axes = new_figure(1, 2, 12, 4.6)
    drawn = False
    for ax, unit, title in ((axes[0], "cycles", "accelerators"),
                            (axes[1], "host ns", "CPU planners")):
        mine = [d for d in designs if any(label(r.get("design")) == d and r.get("unit") == unit
                                          for r in tree)]
        here = False
        for i, design in enumerate(mine):
            points = [(positive(r.get("nodes_mean")), positive(r.get("cost_per_iteration")))
                      for r in tree if label(r.get("design")) == design]
            color = f"C{SCALING_ORDER.index(design) if design in SCALING_ORDER else 5 + i}"
            here |= line(ax, points, marker="o", color=color, label=slope_label(design, slopes, unit != "cycles"))
        if not here:
            no_data(ax, title)
            continue
        drawn = True
        ax.set_xscale("log")
        log_y(ax)
        ax.set_xlabel("tree nodes")
        ax.set_ylabel(f"{unit} per iteration")
        ax.set_title(title)
        legend(ax)
    need_numbers(drawn, "scaling", "tree row with nodes_mean and cost_per_iteration")
    fig.suptitle("Per-iteration cost as the tree grows (drone "
                 + (label(part.get("tree_setting")) or "") + ")")
    fig.tight_layout()
    return fig


FIGURES = (
    ("latency_per_setting", latency_per_setting),
    ("ablation", ablation),
    ("multires", multires),
    ("dse_parallelism", dse_parallelism),
    ("dse_memory", dse_memory),
    ("dse_levels", dse_levels),
    ("breakdown", breakdown),
    ("scaling", scaling),
)


# --- input, output, main -------------------------------------------------------------------


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except FileNotFoundError:
        raise Fatal(f"{path}: no such file (run `scalempa evaluate --out DIR` first)")
    except (OSError, UnicodeDecodeError) as e:
        raise Fatal(f"{path}: cannot read: {getattr(e, 'strerror', None) or e}")
    except json.JSONDecodeError as e:
        raise Fatal(f"{path}:{e.lineno}: not valid JSON: {e.msg}")
    if not isinstance(data, dict):
        raise Fatal(f"{path}: not an evaluate.json (the top level is not an object)")
    if data.get("format", "scalempa-evaluate") != "scalempa-evaluate":
        raise Fatal(f'{path}: not an evaluate.json (format is not "scalempa-evaluate")')
    return data


def import_matplotlib():
    try:
        import matplotlib
    except ImportError:
        raise Fatal("matplotlib is not installed (apt-get install python3-matplotlib)")
    matplotlib.use("Agg")
    matplotlib.rcdefaults()  # the same figures whatever a matplotlibrc says
    matplotlib.rcParams["svg.hashsalt"] = SVG_SALT
    matplotlib.rcParams["svg.fonttype"] = "path"


def save(fig, out_dir, name):
    """NAME.png and NAME.svg, each written to a temporary and renamed into place."""
    written = []
    for ext, meta in (("png", {"Software": None}), ("svg", {"Date": None, "Creator": None})):
        target = os.path.join(out_dir, f"{name}.{ext}")
        if os.path.lexists(target) and not os.path.isfile(target):
            raise Fatal(f"{target}: exists and is not a regular file")
        tmp = os.path.join(out_dir, f".{name}.tmp.{os.getpid()}.{ext}")
        try:
            fig.savefig(tmp, format=ext, dpi=DPI, metadata=meta)
            os.replace(tmp, target)
        except OSError as e:
            raise Fatal(f"{target}: cannot write: {e.strerror or e}")
        finally:
            if os.path.lexists(tmp):
                os.remove(tmp)
        written.append(target)
    return written


def make_out_dir(path):
    if os.path.lexists(path) and not os.path.isdir(path):
        raise Fatal(f"{path}: exists and is not a folder")
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as e:
        raise Fatal(f"{path}: cannot create the folder: {e.strerror or e}")
    if not os.path.isdir(path):
        raise Fatal(f"{path}: not a folder")


def run(argv):
    if len(argv) == 2 and argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0
    if len(argv) != 2:
        print(f"usage: {PROG} DIR   (draws DIR/evaluate.json into DIR/figures/)", file=sys.stderr)
        return 2
    data = load(os.path.join(argv[1], "evaluate.json"))
    import_matplotlib()
    out_dir = os.path.join(argv[1], "figures")
    make_out_dir(out_dir)
    for name, draw in FIGURES:
        try:
            fig = draw(data)
        except Skip as why:
            print(f"{PROG}: skipped {name}: {why}", file=sys.stderr)
            continue
        print(f"{PROG}: wrote " + " ".join(save(fig, out_dir, name)))
    return 0


def main():
    try:
        return run(sys.argv)
    except Fatal as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except Exception as e:  # a bug: say so on one line
        print(f"{PROG}: internal error: {type(e).__name__}: {e}", file=sys.stderr)
        return 3


if __name__ == "__main__":
    sys.exit(main())

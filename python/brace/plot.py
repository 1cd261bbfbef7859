#!/usr/bin/python3
"""Plots of brace results (matplotlib; no pyplot state, safe without a display).

Every function takes results of the brace module (dataclasses of brace.results, or anything
with the same attributes), draws into `ax` when given (a new Figure otherwise), writes `path`
when given, and returns the matplotlib Figure:

- ``vg(result)``: V-g and V-f of a flutter solution, one line per tracked branch, the crossings
  marked (flutter: red dot, restabilises: open circle, divergence: black square);
- ``mode_shape(structure, modes)``: beam deflection along the span (any DOF component along any
  coordinate);
- ``spanload(vlm_result)``: cl c (or cl, or cl c / (CL c_avg)) along the span;
- ``pressure(mesh, vlm_result)``: the planform with each panel coloured by delta Cp;
- ``flutter_boundary(cases)``: flutter speed against altitude (TAS or EAS), also of a
  brace.study FlutterEnvelope with its 25.629 required speeds.

And the plots of the CLI's results files, written into a folder (each returns the PNG names):
``flutter_json(flutter.json, outdir)`` (V-g/V-f of `brace flutter`, `brace sbw`, `brace run`,
`brace nastran`), ``study_json(table.json, outdir)`` (`brace study`: flutter speed ratio against
each parameter) and ``envelope_json(envelope.json, outdir)`` (`brace envelope`: the flutter
boundary against the 14 CFR 25.629 envelope). A file of another layout raises ValueError
naming the file.

The same file is the CLI's plot script: ``python3 brace/plot.py [flutter|study|envelope]
FILE.json OUTDIR`` (or ``python3 -m brace.plot ...``; the kind defaults to flutter) writes those
plots, prints the names it wrote, and exits 0 (done), 2 (bad arguments or file) or 3
(matplotlib missing), as scripts/plot_flutter.py, plot_study.py and plot_envelope.py do (they
load this file). It needs only matplotlib, not the compiled module.
"""
import contextlib
import json
import math
import os
import sys

__all__ = ["vg", "mode_shape", "spanload", "pressure", "flutter_boundary", "flutter_json", "study_json",
           "envelope_json", "trim_spanload", "main"]

_MARKERS = {"flutter": ("o", "red", "red"), "restabilises": ("o", "none", "red"), "divergence": ("s", "black", "black")}
_COMPONENTS = {"x": 0, "y": 1, "z": 2, "rx": 3, "ry": 4, "rz": 5}


def _figure(ax, nrows=1, figsize=(7.0, 4.5), sharex=False):
    """(figure, axes): the figure of `ax`, or a new one (matplotlib.figure.Figure, no pyplot)."""
    if ax is not None:
        return ax.figure, ax
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize)
    FigureCanvasAgg(fig)  # a canvas that renders without a display
    axes = fig.subplots(nrows, 1, sharex=sharex)
    return fig, axes


def _finish(fig, path, dpi=110):
    if path is not None:
        d = os.path.dirname(os.fspath(path))
        if d:
            os.makedirs(d, exist_ok=True)
        fig.savefig(path, dpi=dpi)
    return fig


def _nan_unconverged(values, converged):
    out = []
    for x, c in zip(values, converged):
        out.append(float(x) if (c and x is not None and math.isfinite(float(x))) else math.nan)
    return out


# --- V-g / V-f ---------------------------------------------------------------------------
def _case_from_result(obj, title=None, mode_numbers=None, velocity="tas", velocity_scale=1.0):
    """The plotted content of a flutter result as the flutter.json case layout (a dict)."""
    condition, mach = None, None
    if isinstance(obj, dict):
        return obj
    if hasattr(obj, "result") and hasattr(obj, "vref"):  # DeckFlutterCase: deck units, V / VREF
        velocity_scale = 1.0 / obj.vref
        condition = f"subcase {obj.subcase}, FLUTTER {obj.flutter_id}"
        mach = obj.mach
        obj = obj.result
    elif hasattr(obj, "result") and hasattr(obj, "condition"):  # FlutterCase of a model file
        condition, mach = obj.condition, obj.mach
        mode_numbers = mode_numbers or list(obj.mode_numbers)
        obj = obj.result
    elif hasattr(obj, "pk") and hasattr(obj, "label"):  # SbwFlutterCase
        condition, mach = obj.label, obj.mach
        obj = obj.pk
    branches = []
    for i, br in enumerate(obj.branches):
        v = br.eas if velocity == "eas" else br.velocity
        mode = mode_numbers[br.mode] if mode_numbers and br.mode < len(mode_numbers) else br.mode + 1
        branches.append({
            "branch": i + 1,
            "mode": mode,
            "velocity_m_s": [float(x) * velocity_scale for x in v],
            "damping_g": _nan_unconverged(br.damping_g, br.converged),
            "frequency_hz": _nan_unconverged(br.frequency_hz, br.converged),
        })
    crossings = [{"kind": x.kind, "velocity_m_s": (x.eas if velocity == "eas" else x.velocity) * velocity_scale,
                  "frequency_hz": x.frequency_hz} for x in obj.crossings]
    if title is None:
        title = obj.method.upper()
        if condition:
            title = f"{condition}: {title}"
        if mach is not None:
            title += f", M {mach:g}"
    return {"condition": condition or "", "method": obj.method, "branches": branches, "crossings": crossings,
            "title": title}


def _case_title(case):
    if case.get("title"):
        return case["title"]
    title = f"{case.get('condition', '')}: {case['method'].upper()}, M {case.get('mach', 0):g}"
    if case.get("density_ratio") is not None:
        title += f", density ratio {case['density_ratio']:.4g}"
    if case.get("matched"):
        title += ", matched point"
    elif case.get("altitudes_m"):
        title += f", ISA {case['altitudes_m'][0]:g} m"
    elif case.get("densities_kg_m3"):
        title += f", rho {case['densities_kg_m3'][0]:.4g} kg/m^3"
    return title


def _draw_vg(case, ax_g, ax_f, velocity_label, velocity_unit):
    for br in case["branches"]:
        v = br["velocity_m_s"]
        g = [math.nan if x is None else x for x in br["damping_g"]]
        f = [math.nan if x is None else x for x in br["frequency_hz"]]
        if case["method"] in ("k", "ke"):  # a K branch may turn back in V: points in k order
            style = dict(marker=".", markersize=3, linewidth=0.8)
        else:
            style = dict(linewidth=1.2)
        (line,) = ax_g.plot(v, g, label=f"branch {br['branch']} (mode {br['mode']})", **style)
        ax_f.plot(v, f, color=line.get_color(), **style)
    for x in case["crossings"]:
        m, face, edge = _MARKERS.get(x["kind"], ("x", "k", "k"))
        kw = dict(marker=m, markerfacecolor=face, markeredgecolor=edge, markersize=8, linestyle="none")
        ax_g.plot([x["velocity_m_s"]], [0.0], **kw)
        ax_f.plot([x["velocity_m_s"]], [x["frequency_hz"]], **kw)
        if x["kind"] == "flutter":
            ax_g.annotate(f"V = {x['velocity_m_s']:.5g} {velocity_unit}\nf = {x['frequency_hz']:.4g} Hz",
                          (x["velocity_m_s"], 0.0), textcoords="offset points", xytext=(6, 10), fontsize=8)
    ax_g.axhline(0.0, color="0.4", linewidth=0.8)
    ax_g.set_ylabel("damping g")
    ax_f.set_ylabel("frequency f [Hz]")
    ax_f.set_xlabel(velocity_label)
    ax_g.set_title(_case_title(case))
    g_all = [y for br in case["branches"] for y in br["damping_g"] if y is not None and math.isfinite(y)]
    if g_all:  # keep the region around g = 0 readable when some roots are very damped
        lo, hi = max(min(g_all), -1.0), min(max(g_all), 1.0)
        pad = 0.05 * max(hi - lo, 0.02)
        ax_g.set_ylim(lo - pad, hi + pad)
    ax_g.grid(True, linewidth=0.3)
    ax_f.grid(True, linewidth=0.3)
    if case["branches"]:
        ax_g.legend(fontsize=7, loc="best")


def vg(result, path=None, axes=None, title=None, velocity="tas", mode_numbers=None):
    """V-g (top) and V-f (bottom) of a flutter solution.

    result: a FlutterResult, a FlutterCase (model file), a DeckFlutterCase (deck units, V/VREF),
    an SbwFlutterCase (its PK solution) or a case dict of a flutter.json file.
    velocity: "tas" (true airspeed) or "eas". axes: a pair (ax_g, ax_f) to draw into.
    """
    if velocity not in ("tas", "eas"):
        raise ValueError(f"vg: velocity '{velocity}' is not 'tas' or 'eas'")
    case = _case_from_result(result, title=title, mode_numbers=mode_numbers, velocity=velocity)
    if axes is None:
        fig, (ax_g, ax_f) = _figure(None, nrows=2, figsize=(7.5, 8.0), sharex=True)
    else:
        ax_g, ax_f = axes
        fig = ax_g.figure
    deck = hasattr(result, "vref")
    label = ("velocity V (deck units, V / VREF)" if deck else
             "equivalent airspeed V_E [m/s]" if velocity == "eas" else "true airspeed V [m/s]")
    _draw_vg(case, ax_g, ax_f, label, "" if deck else "m/s")
    if axes is None:
        fig.tight_layout()
    return _finish(fig, path)


# --- structure ---------------------------------------------------------------------------
def mode_shape(structure, modes, which=(0, 1, 2), component="z", along="y", nodes=None, path=None, ax=None,
               normalise=True):
    """Beam deflection along the span: DOF `component` ("x", "y", "z", "rx", "ry", "rz") of the
    nodes (all, or the node ids in `nodes`, e.g. an SBW result's wing_nodes) against their
    coordinate `along` ("x", "y" or "z"), for the modes in `which` (0-based). `modes`: a
    ModesResult (shapes n_dof x n_mode) or an array of shapes. normalise: largest |value| = 1.
    """
    import numpy as np

    comp = _COMPONENTS[component] if isinstance(component, str) else int(component)
    axis = _COMPONENTS[along] if isinstance(along, str) else int(along)
    shapes = np.asarray(getattr(modes, "shapes", modes))
    freqs = getattr(modes, "frequency_hz", None)
    ids = list(np.asarray(structure.node_ids))
    pos = np.asarray(structure.node_positions)
    index = list(range(len(ids))) if nodes is None else [ids.index(int(n)) for n in nodes]
    s = pos[index, axis]
    order = np.argsort(s, kind="stable")
    fig, ax = _figure(ax)
    if isinstance(which, int):
        which = (which,)
    for i in which:
        if i >= shapes.shape[1]:
            continue
        u = shapes[:, i].reshape(-1, 6)[index, comp]
        if normalise and np.max(np.abs(u)) > 0:
            u = u / u[np.argmax(np.abs(u))]
        label = f"mode {i + 1}" + (f": {freqs[i]:.4g} Hz" if freqs is not None and i < len(freqs) else "")
        ax.plot(s[order], u[order], marker=".", markersize=4, label=label)
    ax.axhline(0.0, color="0.4", linewidth=0.8)
    ax.set_xlabel(f"{'xyz'[axis]} [m]")
    ax.set_ylabel(f"{component} displacement" + (" (normalised)" if normalise else ""))
    ax.set_title("mode shapes")
    ax.grid(True, linewidth=0.3)
    ax.legend(fontsize=8)
    return _finish(fig, path)


# --- aerodynamics ------------------------------------------------------------------------
def spanload(results, quantity="cl_c", surface=None, reference=None, path=None, ax=None):
    """Spanwise loading of VLM results (one VlmResult or a list): quantity "cl_c" (cl c [m]),
    "cl", or "normalised" (cl c / (CL c_avg), c_avg = S / b of `reference`, a ReferenceValues);
    `surface`: only the strips of that surface index."""
    import numpy as np

    if not isinstance(results, (list, tuple)):
        results = [results]
    fig, ax = _figure(ax)
    for r in results:
        st = r.strips
        keep = np.ones(len(st.y), dtype=bool) if surface is None else (np.asarray(st.surface) == surface)
        y = np.asarray(st.y)[keep]
        if quantity == "cl":
            q, label = np.asarray(st.cl)[keep], "section lift coefficient cl"
        elif quantity == "cl_c":
            q, label = np.asarray(st.cl_c)[keep], "cl c [m]"
        elif quantity == "normalised":
            if reference is None:
                raise ValueError("spanload: quantity 'normalised' needs reference= (ReferenceValues)")
            q, label = np.asarray(st.cl_c)[keep] / (r.CL * reference.area / reference.span), "cl c / (CL c_avg)"
        else:
            raise ValueError(f"spanload: quantity '{quantity}' is not 'cl_c', 'cl' or 'normalised'")
        order = np.argsort(y, kind="stable")
        name = getattr(r, "name", "") or f"alpha {math.degrees(r.alpha):.3g} deg"
        ax.plot(y[order], q[order], marker=".", label=f"{name} (CL {r.CL:.4g})")
    ax.set_xlabel("y [m]")
    ax.set_ylabel(label)
    ax.set_title("spanload")
    ax.grid(True, linewidth=0.3)
    ax.legend(fontsize=8)
    return _finish(fig, path)


def pressure(mesh, result, path=None, ax=None, mirror=False, cmap="coolwarm", label="delta Cp (lower - upper)"):
    """The planform (y across, x downstream down the page) with every panel coloured by delta Cp
    of `result` (a VlmResult, or any per-panel array). mirror: also draw the y < 0 image."""
    import numpy as np
    from matplotlib.collections import PolyCollection

    values = np.asarray(getattr(result, "delta_cp", result), dtype=float)
    corners = np.asarray(mesh.corners)
    if values.shape[0] != corners.shape[0]:
        raise ValueError(f"pressure: {values.shape[0]} values for {corners.shape[0]} panels")
    polys = [c[:, [1, 0]] for c in corners]  # (y, x)
    vals = list(values)
    if mirror:
        polys += [np.column_stack([-c[:, 1], c[:, 0]]) for c in corners]
        vals += list(values)
    fig, ax = _figure(ax, figsize=(7.0, 5.0))
    pc = PolyCollection(polys, array=np.asarray(vals), cmap=cmap, edgecolors="0.3", linewidths=0.3)
    ax.add_collection(pc)
    ax.autoscale_view()
    ax.set_aspect("equal")
    if not ax.yaxis_inverted():
        ax.invert_yaxis()
    ax.set_xlabel("y [m]")
    ax.set_ylabel("x [m] (downstream)")
    ax.set_title("pressure over the planform")
    fig.colorbar(pc, ax=ax, label=label)
    return _finish(fig, path)


# --- flutter boundary --------------------------------------------------------------------
def _boundary_points(cases, velocity, method):
    import numpy as np

    if hasattr(cases, "cases"):  # a FlutterAnalysis
        cases = cases.cases
    pts = []
    for c in cases:
        if isinstance(c, (tuple, list)):
            pts.append((float(c[0]), float(c[1])))
            continue
        if method is not None and getattr(c, "method", method) != method:
            continue
        alts = np.asarray(getattr(c, "altitudes", []), dtype=float)
        x = c.result.first_flutter
        if x is None or len(alts) == 0:
            continue
        if len(alts) == 1:
            h = float(alts[0])
        else:  # a matched or path sweep: the altitude of the crossing's density
            rho = np.asarray(c.densities, dtype=float)
            order = np.argsort(rho)
            h = float(np.interp(x.density, rho[order], alts[order]))
        pts.append((h, x.eas if velocity == "eas" else x.velocity))
    return sorted(pts)


def flutter_boundary(cases, velocity="tas", path=None, ax=None, label="flutter", envelope=None, method="pk"):
    """Flutter speed against altitude: `cases` is a FlutterAnalysis (its solves with altitudes),
    a list of FlutterCase, (altitude [m], speed [m/s]) pairs, or a brace.study FlutterEnvelope /
    EnvelopeCurve (matched-point boundaries; with "eas" the 25.629 required speed too).
    velocity "tas" or "eas"; method: the solves used ("pk"; None = all).
    envelope: optional (altitudes, speeds) of a flight envelope to draw for comparison."""
    if velocity not in ("tas", "eas"):
        raise ValueError(f"flutter_boundary: velocity '{velocity}' is not 'tas' or 'eas'")
    if hasattr(cases, "curves") or hasattr(cases, "flutter_tas"):  # brace.study envelope results
        return _envelope_boundary(cases, velocity, path, ax)
    pts = _boundary_points(cases, velocity, method)
    fig, ax = _figure(ax)
    if pts:
        h, v = zip(*pts)
        ax.plot(v, h, marker="o", color="red", label=label)
    if envelope is not None:
        ax.plot(envelope[1], envelope[0], color="0.3", linestyle="--", label="envelope")
    ax.set_xlabel("equivalent airspeed V_E [m/s]" if velocity == "eas" else "true airspeed V [m/s]")
    ax.set_ylabel("altitude [m]")
    ax.set_title("flutter boundary" if pts else "flutter boundary (no flutter crossing with an altitude)")
    ax.grid(True, linewidth=0.3)
    if pts or envelope is not None:
        ax.legend(fontsize=8)
    return _finish(fig, path)


# --- the 14 CFR 25.629 envelope (brace.study FlutterEnvelope, `brace envelope`) ----------
_FOOT = 0.3048  # [m]
_KNOT = 1852.0 / 3600.0  # [m/s]
_ALT_M = ("altitude_m", 1.0)  # (key of envelope.json, scale): altitude [m]
_ALT_KFT = ("altitude_ft", 1e-3)  # altitude [kft]
_CURVE_STYLES = {"with P Kg": ("tab:red", "o", "-"), "without P Kg": ("tab:blue", "s", "--"),
                 "cantilever": ("tab:green", "^", "-.")}  # (colour, marker, line) by curve case


def _envelope_layout(env):
    """A FlutterEnvelope (or one EnvelopeCurve) as the envelope.json layout (the keys the plots read)."""
    def value(a, i):
        x = float(a[i]) if i < len(a) else math.nan
        return x if math.isfinite(x) else None

    data = {"curves": [], "boundary": []}
    for c in env.curves if hasattr(env, "curves") else [env]:
        valid, mach = list(getattr(c, "aero_valid", [])), getattr(c, "flutter_mach", [])
        pts = []
        for i, h in enumerate(c.altitude):
            pts.append({"altitude_m": float(h), "altitude_ft": float(h) / _FOOT,
                        "flutter_tas_m_s": value(c.flutter_tas, i), "flutter_eas_m_s": value(c.flutter_eas, i),
                        "flutter_mach": value(mach, i), "aero_valid": bool(valid[i]) if i < len(valid) else True})
        data["curves"].append({"label": c.label or c.kind, "case": c.kind,
                               "fuel_mass_kg": float(getattr(c, "fuel_mass", 0.0)), "points": pts})
    if hasattr(env, "nominal_eas"):  # the required speeds (EAS only)
        for i, h in enumerate(env.altitude):
            row = {"altitude_m": float(h), "altitude_ft": float(h) / _FOOT}
            for k in ("cruise", "dive", "nominal", "failure"):
                row[k] = {"eas_m_s": float(getattr(env, k + "_eas")[i])}
            data["boundary"].append(row)
    return data


def _draw_required(ax, data, key, scale=1.0, altitude=_ALT_KFT, lines=None):
    """The required speeds of envelope.json's "boundary" rows (speed `key` x `scale` against altitude):
    V_C, V_D (25.335(b)), the enlarged 25.629(b)(1) and the failure 25.629(b)(2) envelopes, or the
    ones named in `lines` ({name: label or None})."""
    enl = data.get("rules", {}).get("enlargement")
    styles = {"cruise": (dict(color="0.6", lw=1.0), "V_C / M_C"),
              "dive": (dict(color="0.3", lw=1.2), "V_D / M_D (25.335(b); failure (b)(2))"),
              "nominal": (dict(color="k", lw=2.0),
                          f"{enl:.2f} V_D enlarged (25.629(b)(1))" if enl else "required (25.629(b)(1))"),
              "failure": (dict(color="k", lw=1.0, ls=(0, (1, 1))), "failure envelope (25.629(b)(2))")}
    rows = data["boundary"]
    h = [r[altitude[0]] * altitude[1] for r in rows]
    for name, label in (lines or dict.fromkeys(styles)).items():
        style, default = styles[name]
        if rows and key in rows[0][name]:
            ax.plot([r[name][key] * scale for r in rows], h, label=label or default, **style)


def _draw_envelope_curves(ax, data, key, scale=1.0, altitude=_ALT_KFT):
    """The flutter curves of envelope.json (speed `key` x `scale` against altitude): colour and
    marker by case, fuelled curves dotted, hollow markers where the flutter point is above the
    Mach limit of the linear DLM (aero_valid false); points without flutter are left out."""
    for c in data["curves"]:
        colour, marker, line = _CURVE_STYLES.get(c["case"], ("k", "x", ":"))
        fuelled = c["fuel_mass_kg"] > 0.0
        pts = [p for p in c["points"] if p.get(key) is not None]
        if not pts:
            continue
        x = [p[key] * scale for p in pts]
        y = [p[altitude[0]] * altitude[1] for p in pts]
        ax.plot(x, y, ":" if fuelled else line, color=colour, lw=1.0 if fuelled else 1.2, label=c["label"])
        for xi, yi, p in zip(x, y, pts):
            ax.plot([xi], [yi], marker, color=colour, mfc=colour if p["aero_valid"] else "none", ms=4 if fuelled else 5)


def _envelope_boundary(env, velocity, path, ax):
    """FlutterEnvelope (all curves and, with "eas", the required speeds) or one EnvelopeCurve."""
    data = _envelope_layout(env)
    key = "eas_m_s" if velocity == "eas" else "tas_m_s"
    fig, ax = _figure(ax)
    _draw_required(ax, data, key, altitude=_ALT_M)
    _draw_envelope_curves(ax, data, "flutter_" + key, altitude=_ALT_M)
    ax.set_xlabel("equivalent airspeed V_E [m/s]" if velocity == "eas" else "true airspeed V [m/s]")
    ax.set_ylabel("altitude [m]")
    ax.set_title("flutter boundary (hollow: above the DLM Mach limit)")
    ax.grid(True, linewidth=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7)
    return _finish(fig, path)


# --- results files (the CLI's plots) -------------------------------------------------------
def _read_results(json_path, what, keys=()):
    """The JSON object of results file `json_path` (a `what`, e.g. "`brace study` table.json"),
    its top-level `keys` checked; ValueError naming the file otherwise."""
    with open(json_path, encoding="utf-8") as f:
        try:
            data = json.load(f)
        except ValueError as e:
            raise ValueError(f"{json_path}: not a JSON file ({e})") from e
    if not isinstance(data, dict):
        raise ValueError(f"{json_path}: not a {what} (a JSON object expected, found {type(data).__name__})")
    missing = [k for k in keys if k not in data]
    if missing:
        raise ValueError(f"{json_path}: not a {what}: no key {', '.join(repr(k) for k in missing)}")
    return data


@contextlib.contextmanager
def _layout_errors(json_path, what):
    """A key or value of the wrong layout met while plotting: ValueError naming the file."""
    try:
        yield
    except KeyError as e:
        raise ValueError(f"{json_path}: not the layout of a {what}: key {e} missing") from e
    except (TypeError, IndexError) as e:
        raise ValueError(f"{json_path}: not the layout of a {what}: {e}") from e


def _save(fig, outdir, name, dpi):
    """Lays out `fig`, writes outdir/name; returns name."""
    fig.tight_layout()
    _finish(fig, os.path.join(outdir, name), dpi=dpi)
    return name


def _nastran_cases(results):
    """The `brace nastran` layout as the `brace flutter` one (same keys the plots read)."""
    cases = []
    for i, f in enumerate(results.get("flutter", [])):
        branches = []
        for j, br in enumerate(f["branches"]):
            pts = br["points"]
            branches.append({
                "branch": j + 1,
                "mode": br["mode"],
                "velocity_m_s": [p["velocity"] for p in pts],
                "damping_g": [p["damping"] if p.get("converged", True) else None for p in pts],
                "frequency_hz": [p["frequency_hz"] if p.get("converged", True) else None for p in pts],
            })
        crossings = [{"kind": x["kind"], "velocity_m_s": x["velocity"], "frequency_hz": x["frequency_hz"]}
                     for x in f.get("crossings", [])]
        method = f["method"].split(" ")[0].lower()
        tag = f"sc{f['subcase']}_fl{f['flutter_id']}_{method}_M{f['mach']:g}"
        if f.get("density_ratio") is not None:
            tag += f"_r{f['density_ratio']:g}"
        tag += f"_{i + 1}"
        cases.append({"condition": f"subcase {f['subcase']}, FLUTTER {f['flutter_id']}", "tag": tag,
                      "method": method, "mach": f["mach"], "density_ratio": f.get("density_ratio"),
                      "branches": branches, "crossings": crossings})
    return cases


def flutter_json(json_path, outdir, dpi=110):
    """V-g/V-f PNGs (outdir/vg_<tag>.png) of every solve of a results file of `brace flutter`,
    `brace sbw` ("cases") or `brace nastran` ("flutter"); returns the names written."""
    what = "`brace flutter` / `brace sbw` / `brace nastran` flutter.json"
    results = _read_results(json_path, what)
    os.makedirs(outdir, exist_ok=True)
    written = []
    with _layout_errors(json_path, what):
        label, unit = "true airspeed V [m/s]", "m/s"
        cases = results.get("cases", [])
        if "cases" not in results and "flutter" in results:
            cases = _nastran_cases(results)
            label, unit = "velocity V (deck units, V / VREF)", ""
        for case in cases:
            fig, (ax_g, ax_f) = _figure(None, nrows=2, figsize=(7.5, 8.0), sharex=True)
            _draw_vg(case, ax_g, ax_f, label, unit)
            written.append(_save(fig, outdir, f"vg_{case['tag']}.png", dpi))
        if "spanload" in results:  # brace run / brace sbw: the trimmed spanload and internal forces
            written.append(trim_spanload(results["spanload"], os.path.join(outdir, "spanload.png"), dpi=dpi))
    return written


def trim_spanload(sl, path=None, dpi=110):
    """The "spanload" block of `brace run`'s flutter.json: normal force per unit span of each
    surface, the wing's axial force and flap bending moment along y, the junction marked.
    Writes `path` (returns its file name) or returns the Figure."""
    fig, (ax_l, ax_n, ax_m) = _figure(None, nrows=3, figsize=(7.5, 9.0), sharex=True)
    for surf in sl.get("surfaces", []):
        ax_l.plot(surf["y_m"], [x / 1e3 for x in surf["normal_force_per_span_n_m"]], marker=".", label=surf["name"])
    ax_l.set_ylabel("normal force per span [kN/m]")
    ax_l.legend(fontsize=8)
    ax_l.set_title(sl.get("title", "trimmed spanload"))
    w = sl.get("wing", {})
    if w:
        ax_n.plot(w["y_m"], [x / 1e3 for x in w["axial_force_n"]], color="C2")
        ax_n.axhline(0.0, color="0.4", linewidth=0.8)
        ax_n.set_ylabel("wing axial force [kN]\n(tension +)")
        ax_m.plot(w["y_m"], [x / 1e3 for x in w["bending_moment_n_m"]], color="C3")
        ax_m.axhline(0.0, color="0.4", linewidth=0.8)
        ax_m.set_ylabel("wing bending moment [kN m]")
    if sl.get("junction_y_m") is not None:
        for ax in (ax_l, ax_n, ax_m):
            ax.axvline(sl["junction_y_m"], color="0.5", linestyle="--", linewidth=0.8)
    ax_m.set_xlabel("spanwise station y [m]")
    for ax in (ax_l, ax_n, ax_m):
        ax.grid(True, linewidth=0.3)
    fig.tight_layout()
    if path is None:
        return fig
    fig.savefig(path, dpi=dpi)
    return os.path.basename(path)


# (output key prefix, label, colour, line style) of the cases of a study (docs/studies.md)
_STUDY_CASES = (("with_pkg", "with P Kg", "C0", "o-"), ("without_pkg", "without P Kg", "C1", "s--"),
                ("cantilever", "cantilever (no strut)", "C2", "^:"))


def _draw_study_case(ax, rows, parameter, y_key, mode_key, label, colour, style):
    """Output `y_key` of the rows against `parameter`, the flutter mode written beside each point,
    a change of mode between neighbours marked by a dotted vertical line, the points without the
    output (no flutter in range) marked at the bottom; False when no row has the output."""
    pts = sorted(((r["parameters"][parameter], r["outputs"].get(y_key), r["outputs"].get(mode_key)) for r in rows),
                 key=lambda t: (t[0], t[1] is None, t[1] or 0.0))
    xs = [a for a, b, _ in pts if b is not None]
    ys = [b for _, b, _ in pts if b is not None]
    ms = [m for _, b, m in pts if b is not None]
    if not xs:
        return False
    ax.plot(xs, ys, style, color=colour, label=label, markersize=4)
    for x, y, m in zip(xs, ys, ms):
        if m is not None:
            ax.annotate("%d" % m, (x, y), textcoords="offset points", xytext=(3, 4), fontsize=7, color=colour)
    for i in range(1, len(xs)):
        if ms[i] is not None and ms[i - 1] is not None and ms[i] != ms[i - 1]:
            xm = 0.5 * (xs[i] + xs[i - 1])
            ax.axvline(xm, color=colour, linestyle=":", linewidth=0.8)
            ax.annotate("mode %d -> %d" % (ms[i - 1], ms[i]), (xm, ys[i]), fontsize=7, color=colour, rotation=90,
                        va="bottom")
    missing = [a for a, b, _ in pts if b is None]
    if missing:
        ax.plot(missing, [min(ys)] * len(missing), "x", color=colour, label=label + ": no flutter in range")
    return True


def study_json(json_path, outdir, dpi=110):
    """The seed-style plots of a `brace study` table.json (docs/studies.md; Sulaeman 2001, Figs
    2.12-2.15, 5.9-5.10): for each study parameter, outdir/flutter_vs_<parameter>.png with the
    flutter speed ratio V_f / V_ref (the flutter speed [m/s TAS] when the study has no ratio)
    with and without P Kg and of the cantilever wing, as recorded, against the parameter. Failed
    points are left out. Returns the names written (none for a parameter without such output)."""
    what = "`brace study` table.json"
    t = _read_results(json_path, what, ("parameters", "outputs", "rows"))
    os.makedirs(outdir, exist_ok=True)
    written = []
    with _layout_errors(json_path, what):
        rows = [r for r in t["rows"] if r["status"] != "failed"]
        outputs = t["outputs"]
        # ratios when the table has any (none when the base point has no flutter speed: V_ref
        # is then missing, and the speeds are drawn instead)
        ratio = any(r["outputs"].get(k + ".flutter_ratio") is not None for r in rows for k, *_ in _STUDY_CASES)
        vref = t.get("reference_speed_m_s")
        for p in t["parameters"]:
            fig, ax = _figure(None, figsize=(6.4, 4.4))
            plotted = False
            # A two-parameter grid (the seed's Figs 2.14 and 5.10): one curve per value of the
            # other parameter, in its own colour (with P Kg solid, without dashed).
            others = [q for q in t["parameters"] if q != p]
            groups = [(None, rows)]
            if len(others) == 1:
                values = sorted({r["parameters"][others[0]] for r in rows})
                if 1 < len(values) <= 6:
                    groups = [(v, [r for r in rows if r["parameters"][others[0]] == v]) for v in values]
            for gi, (value, group) in enumerate(groups):
                for key, label, colour, style in _STUDY_CASES:
                    keys = (key + ".flutter_ratio", key + ".flutter_speed") if ratio else (key + ".flutter_speed",)
                    y_key = next((k for k in keys if k in outputs), None)
                    if y_key is None:
                        continue
                    if value is not None:
                        label = f"{label}, {others[0]} = {value:.4g}"
                        colour = f"C{gi}"
                    plotted |= _draw_study_case(ax, group, p, y_key, key + ".flutter_mode", label, colour, style)
                for key, label, colour, style in _STUDY_CASES:
                    c_key = key + ".criterion_speed"
                    if ratio or c_key not in outputs or value is not None:
                        continue
                    plotted |= _draw_study_case(ax, group, p, c_key, None,
                                                label + ": g = -0.03 (MIL-A-8870C)", colour, ":")
            if not plotted:
                continue
            ax.set_xlabel(p + " [SI]")
            ax.set_ylabel("V_flutter / V_ref" if ratio else "flutter speed [m/s TAS]")
            title = t.get("study", "study")
            if vref:
                title += f"  (V_ref = {vref:.1f} m/s = {vref / _FOOT:.0f} ft/s)"
            ax.set_title(title, fontsize=9)
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=8)
            name = "flutter_vs_" + "".join(c if c.isalnum() else "_" for c in p) + ".png"
            written.append(_save(fig, outdir, name, dpi))
    return written


def envelope_json(json_path, outdir, dpi=110):
    """The plots of a `brace envelope` envelope.json (docs/envelope.md; the seed's Figs 2.16 and
    5.11, Sulaeman 2001): altitude against EAS (envelope_eas.png) and against Mach
    (envelope_mach.png) with the required boundaries of 14 CFR 25.335 / 25.629 and the flutter
    curves (hollow markers: the flutter point is above the Mach limit of the linear DLM, not
    valid), and altitude against V / V_ref (envelope_vref.png, V_ref = the sea-level flutter speed
    with P Kg at zero fuel, TAS, when the file has that point). Returns the names written."""
    what = "`brace envelope` envelope.json"
    data = _read_results(json_path, what, ("curves", "boundary"))
    os.makedirs(outdir, exist_ok=True)
    written = []
    with _layout_errors(json_path, what):
        lim = data.get("mach_limit", 0.95)

        fig, ax = _figure(None, figsize=(7.5, 6.0))
        _draw_required(ax, data, "eas_m_s", 1.0 / _KNOT)
        _draw_envelope_curves(ax, data, "flutter_eas_m_s", 1.0 / _KNOT)
        ax.set_xlabel("equivalent airspeed [kt EAS]")
        ax.set_ylabel("altitude [kft]")
        ax.set_title(f"Flutter boundary vs the 14 CFR 25.629 envelope (hollow: M > {lim:.2f}, DLM not valid)",
                     fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
        written.append(_save(fig, outdir, "envelope_eas.png", dpi))

        fig, ax = _figure(None, figsize=(7.5, 6.0))
        _draw_required(ax, data, "mach")
        _draw_envelope_curves(ax, data, "flutter_mach")
        ax.axvline(lim, color="tab:orange", lw=1.0, ls="--", label=f"DLM Mach limit {lim:.2f}")
        ax.set_xlabel("Mach number")
        ax.set_ylabel("altitude [kft]")
        ax.set_title("Flutter Mach V_f / a at matched points vs the required envelope", fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
        written.append(_save(fig, outdir, "envelope_mach.png", dpi))

        vref = None  # the seed's axes: V / V_ref (TAS), V_ref = sea-level flutter speed with P Kg, zero fuel
        for c in data["curves"]:
            if c["case"] == "with P Kg" and c["fuel_mass_kg"] == 0.0:
                for pt in c["points"]:
                    if abs(pt["altitude_m"]) < 1e-6 and pt.get("flutter_tas_m_s"):
                        vref = pt["flutter_tas_m_s"]
        if vref:
            fig, ax = _figure(None, figsize=(7.5, 6.0))
            _draw_required(ax, data, "tas_m_s", 1.0 / vref,
                           lines={"nominal": "required (25.629(b)(1))", "failure": "failure (25.629(b)(2))"})
            _draw_envelope_curves(ax, data, "flutter_tas_m_s", 1.0 / vref)
            ax.set_xlabel(f"V / V_ref (TAS; V_ref = {vref:.1f} m/s = {vref / _FOOT:.0f} ft/s)")
            ax.set_ylabel("altitude [kft]")
            ax.set_xlim(0.0, 2.5)
            ax.set_title("As the seed's Figs 2.16 / 5.11 (seed: V_ref 902 / 834.6 ft/s)", fontsize=9)
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=7, loc="upper left")
            written.append(_save(fig, outdir, "envelope_vref.png", dpi))
    return written


# kind -> (function, the results file it reads)
_PLOTS = {"flutter": (flutter_json, "flutter.json"), "study": (study_json, "table.json"),
          "envelope": (envelope_json, "envelope.json")}


def main(argv=None, kind=None):
    """python3 plot.py [flutter|study|envelope] FILE.json OUTDIR (default flutter): writes the
    plots of that results file into OUTDIR, prints the name of each PNG written, returns the exit
    code: 0, 2 (arguments or file), 3 (matplotlib missing). kind= fixes the kind (then argv is
    [program, FILE.json, OUTDIR]: the scripts/plot_<kind>.py wrappers)."""
    argv = list(sys.argv if argv is None else argv)
    prog = os.path.basename(argv[0]) if argv else "plot.py"
    args = argv[1:]
    fixed = kind is not None
    if not fixed:
        kind = args.pop(0) if args and args[0] in _PLOTS else "flutter"
    if kind not in _PLOTS:
        print(f"{prog}: unknown plot kind '{kind}' (one of {', '.join(_PLOTS)})", file=sys.stderr)
        return 2
    plot, file_name = _PLOTS[kind]
    if len(args) != 2:
        usage = f"{prog} {file_name} OUTDIR" if fixed else f"{prog} [{'|'.join(_PLOTS)}] FILE.json OUTDIR"
        print(f"usage: {usage}", file=sys.stderr)
        return 2
    try:
        import matplotlib  # noqa: F401
    except ImportError as e:
        print(f"{prog}: matplotlib is not available ({e}; apt-get install python3-matplotlib)", file=sys.stderr)
        return 3
    try:
        names = plot(args[0], args[1])
    except (OSError, ValueError, KeyError) as e:
        print(f"{prog}: cannot plot {args[0]}: {e}", file=sys.stderr)
        return 2
    for n in names:
        print(n)
    return 0


if __name__ == "__main__":
    sys.exit(main())

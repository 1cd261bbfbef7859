#!/usr/bin/python3
"""Where the seed's flutter point falls in an uncertainty study (examples/studies/seed_uncertainty.yaml).

Usage: plot_uncertainty.py STUDY_DIR [--seed-speed M_S] [--seed-frequency HZ]

Reads STUDY_DIR/table.csv (brace study) and writes STUDY_DIR/uncertainty.png: histograms of the
flutter speed and frequency with and without P Kg, the flutter speed against its frequency, and
the P Kg effect V_with / V_without - 1, with the seed's point (Sulaeman 2001 Sec. 5.6: 834.6
ft/s = 254.39 m/s at 3.859 Hz, with P Kg) marked; and STUDY_DIR/uncertainty.json with the
percentiles and the empirical fraction of points below the seed's values. Points without a hard
flutter crossing in the sweep are counted, not drawn. Prints a short summary. Exits 0 (done), 2
(bad arguments or file), 3 (matplotlib missing).
"""
import csv
import json
import math
import os
import sys


def percentile(values, q):
    """Linear-interpolated percentile q in [0, 100] of a non-empty list."""
    s = sorted(values)
    if len(s) == 1:
        return s[0]
    x = q / 100.0 * (len(s) - 1)
    i = int(math.floor(x))
    j = min(i + 1, len(s) - 1)
    return s[i] + (x - i) * (s[j] - s[i])


def column(rows, name):
    out = []
    for r in rows:
        v = r.get(name, "")
        out.append(float(v) if v not in ("", None) else None)
    return out


def summary(values, seed):
    present = [v for v in values if v is not None]
    if not present:
        return {"n": 0}
    return {"n": len(present), "missing": len(values) - len(present),
            "p5": percentile(present, 5), "p50": percentile(present, 50), "p95": percentile(present, 95),
            "min": min(present), "max": max(present),
            "seed": seed, "fraction_below_seed": None if seed is None else
            sum(1 for v in present if v < seed) / len(present)}


def main(argv):
    args = argv[1:]
    if not args or args[0] in ("-h", "--help"):
        print(__doc__)
        return 2 if not args else 0
    folder = args[0]
    seed_v, seed_f = 834.6 * 0.3048, 3.859
    i = 1
    try:
        while i < len(args):
            if args[i] == "--seed-speed":
                seed_v = float(args[i + 1])
            elif args[i] == "--seed-frequency":
                seed_f = float(args[i + 1])
            else:
                raise ValueError("unknown argument '%s'" % args[i])
            i += 2
    except (IndexError, ValueError) as e:
        print("plot_uncertainty.py: %s" % e, file=sys.stderr)
        return 2
    path = os.path.join(folder, "table.csv")
    try:
        with open(path, newline="") as f:
            rows = [r for r in csv.DictReader(f) if r.get("status") != "failed"]
    except OSError as e:
        print("plot_uncertainty.py: %s: %s" % (path, e.strerror), file=sys.stderr)
        return 2
    need = ["with_pkg.flutter_speed", "without_pkg.flutter_speed", "with_pkg.flutter_frequency"]
    if not rows or any(n not in rows[0] for n in need):
        print("plot_uncertainty.py: %s: needs the columns %s" % (path, ", ".join(need)), file=sys.stderr)
        return 2
    vw, vo = column(rows, "with_pkg.flutter_speed"), column(rows, "without_pkg.flutter_speed")
    fw = column(rows, "with_pkg.flutter_frequency")
    fo = column(rows, "without_pkg.flutter_frequency") if "without_pkg.flutter_frequency" in rows[0] else [None] * len(rows)
    effect = [w / o - 1.0 if w is not None and o is not None else None for w, o in zip(vw, vo)]
    report = {"points": len(rows), "seed": {"flutter_speed_m_s": seed_v, "flutter_frequency_hz": seed_f},
              "with_pkg.flutter_speed": summary(vw, seed_v), "without_pkg.flutter_speed": summary(vo, None),
              "with_pkg.flutter_frequency": summary(fw, seed_f), "without_pkg.flutter_frequency": summary(fo, None),
              "pkg_effect": summary(effect, None)}
    tmp = os.path.join(folder, "uncertainty.json.tmp")
    with open(tmp, "w") as f:
        json.dump(report, f, indent=1, sort_keys=True)
    os.replace(tmp, os.path.join(folder, "uncertainty.json"))
    for k in ("with_pkg.flutter_speed", "with_pkg.flutter_frequency", "pkg_effect"):
        s = report[k]
        if s["n"]:
            print("%s: n %d, 5/50/95 %% %.4g / %.4g / %.4g, range %.4g .. %.4g%s" % (
                k, s["n"], s["p5"], s["p50"], s["p95"], s["min"], s["max"],
                "" if s.get("seed") is None else ", seed %.4g (%.0f %% of the points below it)" % (
                    s["seed"], 100.0 * s["fraction_below_seed"])))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_uncertainty.py: matplotlib is missing (apt-get install python3-matplotlib)", file=sys.stderr)
        return 3
    fig, ax = plt.subplots(2, 2, figsize=(11, 8.5))
    pw = [v for v in vw if v is not None]
    po = [v for v in vo if v is not None]
    ax[0][0].hist([pw, po], bins=20, label=["with P Kg", "without P Kg"])
    ax[0][0].axvline(seed_v, color="k", ls="--", label="seed (with P Kg)")
    ax[0][0].set_xlabel("flutter speed [m/s TAS]")
    ax[0][0].set_ylabel("points")
    ax[0][0].legend()
    qw = [v for v in fw if v is not None]
    ax[0][1].hist(qw, bins=20, label="with P Kg")
    ax[0][1].axvline(seed_f, color="k", ls="--", label="seed")
    ax[0][1].set_xlabel("flutter frequency [Hz]")
    ax[0][1].legend()
    pairs = [(f, v) for f, v in zip(fw, vw) if f is not None and v is not None]
    ax[1][0].scatter([p[0] for p in pairs], [p[1] for p in pairs], s=10, label="brace, with P Kg")
    ax[1][0].scatter([seed_f], [seed_v], marker="*", s=200, color="k", label="seed")
    ax[1][0].set_xlabel("flutter frequency [Hz]")
    ax[1][0].set_ylabel("flutter speed [m/s TAS]")
    ax[1][0].legend()
    pe = [100.0 * e for e in effect if e is not None]
    inside = [e for e in pe if abs(e) <= 10.0]  # beyond: the critical mode switches with P Kg
    ax[1][1].hist(inside, bins=30)
    ax[1][1].axvline(0.0, color="k", lw=0.8)
    ax[1][1].set_xlabel("P Kg effect V_with / V_without - 1 [%%] (%d beyond +-10 %%: mode switches)"
                        % (len(pe) - len(inside)))
    missing = sum(1 for v in vw if v is None)
    fig.suptitle("%d points (%d without a hard flutter crossing with P Kg)" % (len(rows), missing))
    fig.tight_layout()
    out = os.path.join(folder, "uncertainty.png")
    fig.savefig(out + ".tmp.png", dpi=110)
    os.replace(out + ".tmp.png", out)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

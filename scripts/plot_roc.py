#!/usr/bin/python3
"""Draws the held-out ROC curves of the alignment classifiers (the paper's Fig. 3, left): one panel
per world, one curve per classifier (roc_<set>.json written by `rslam train alignment --evaluate`,
e.g. from scripts/alignment-roc.sh), AUROC in the legend. A world whose folder has no roc_*.json
is reported and left out. When every curve hugs the top-left corner, an inset magnifies it.
Writes OUT.png and OUT.pdf (default: ROOT/alignment_roc).

Usage: plot_roc.py [--root runs/roc] [--out PREFIX] WORLD_OR_DIR...
  WORLD_OR_DIR: a folder holding roc_*.json, or a world name meaning ROOT/WORLD.
"""
import argparse
import glob
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SETS = {  # display name and colour of the feature sets scripts/alignment-roc.sh trains
    "coral": ("CorAl only", "tab:orange"),
    "cfear": ("CFEAR only", "tab:blue"),
    "combined": ("combined", "tab:green"),
}


def corners(roc):
    """The staircase's corner points (fpr, tpr): the same curve with the collinear points dropped."""
    pts = [(float(p["fpr"]), float(p["tpr"])) for p in roc]
    keep = [pts[0]] if pts else []
    for i in range(1, len(pts) - 1):
        a, b, c = pts[i - 1], pts[i], pts[i + 1]
        if not ((a[0] == b[0] == c[0]) or (a[1] == b[1] == c[1])):
            keep.append(b)
    if len(pts) > 1:
        keep.append(pts[-1])
    return [p[0] for p in keep], [p[1] for p in keep]


def load_world(folder):
    """[(set name, roc json)] of FOLDER, the known sets first."""
    found = {os.path.basename(p)[4:-5]: p for p in glob.glob(os.path.join(folder, "roc_*.json"))}
    order = [s for s in SETS if s in found] + sorted(s for s in found if s not in SETS)
    out = []
    for name in order:
        try:
            with open(found[name]) as f:
                out.append((name, json.load(f)))
        except (OSError, ValueError) as e:
            print(f"plot_roc.py: {found[name]}: {e}", file=sys.stderr)
    return out


def tpr_at(fpr, tpr, x):
    """Highest TPR reached at a false-positive rate <= x."""
    return max((t for f, t in zip(fpr, tpr) if f <= x), default=0.0)


def zoom_box(curves):
    """(fpr_max, tpr_min) of an inset around the top-left corner, or None when the curves are not
    close enough to the corner for the full plot to hide their differences."""
    for x in (0.01, 0.02, 0.05, 0.1):
        if all(tpr_at(f, t, x) >= 0.97 for f, t in curves):
            lo = min(tpr_at(f, t, x / 20) for f, t in curves)
            return x, max(0.0, min(0.9, (int(lo * 20) / 20.0)))
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("worlds", nargs="+", metavar="WORLD_OR_DIR")
    ap.add_argument("--root", default="runs/roc", help="folder of the per-world folders (runs/roc)")
    ap.add_argument("--out", help="output path without extension (ROOT/alignment_roc)")
    args = ap.parse_args()
    panels = []
    for w in args.worlds:
        folder = w if glob.glob(os.path.join(w, "roc_*.json")) else os.path.join(args.root, w)
        sets = load_world(folder)
        if not sets:
            print(f"plot_roc.py: no roc_*.json in {folder}; {w} left out", file=sys.stderr)
            continue
        panels.append((os.path.basename(os.path.normpath(folder)), sets))
    if not panels:
        print("plot_roc.py: nothing to plot", file=sys.stderr)
        return 1
    fig, axes = plt.subplots(1, len(panels), figsize=(5.6 * len(panels), 5.4), squeeze=False)
    for ax, (world, sets) in zip(axes[0], panels):
        curves = []
        for name, d in sets:
            label, color = SETS.get(name, (name, None))
            fpr, tpr = corners(d.get("roc", []))
            curves.append((fpr, tpr))
            feats = ", ".join(d.get("features", []))
            ax.plot(fpr, tpr, color=color, lw=1.5,
                    label=f"{label} ({feats}): AUROC {d.get('auroc', float('nan')):.4f}")
        ax.plot([0, 1], [0, 1], color="0.6", ls=":", lw=0.8, label="chance")
        ax.set_xlim(-0.01, 1.01)
        ax.set_ylim(-0.01, 1.01)
        ax.set_aspect("equal")
        ax.set_xlabel("false-positive rate (disturbed pairs classified aligned)")
        ax.set_ylabel("true-positive rate (aligned pairs classified aligned)")
        n = sets[0][1]
        count = lambda k: f"{n.get(k, 0):,}".replace(",", " ")  # noqa: E731
        ax.set_title(f"{world}: {count('samples')} held-out samples, {count('positives')} aligned", fontsize=10)
        ax.grid(True, lw=0.3)
        ax.legend(loc="lower right", fontsize=7.5)
        box = zoom_box(curves)
        if box:
            x, y = box
            ins = ax.inset_axes([0.30, 0.30, 0.45, 0.42])
            for (name, _), (fpr, tpr) in zip(sets, curves):
                ins.plot(fpr, tpr, color=SETS.get(name, (name, None))[1], lw=1.3)
            ins.set_xlim(0, x)
            ins.set_ylim(y, 1.002)
            ins.set_title(f"zoom: FPR ≤ {x:g}, TPR ≥ {y:g}", fontsize=7.5)
            ins.tick_params(labelsize=7)
            ins.grid(True, lw=0.3)
    fig.suptitle("Alignment classifiers: ROC on held-out data", fontsize=11)
    fig.tight_layout()
    base = args.out or os.path.join(args.root, "alignment_roc")
    if os.path.dirname(base):
        os.makedirs(os.path.dirname(base), exist_ok=True)
    for ext in ("png", "pdf"):
        fig.savefig(f"{base}.{ext}", dpi=110 if ext == "png" else None, bbox_inches="tight")
        print(f"{base}.{ext}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

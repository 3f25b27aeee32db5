#!/usr/bin/python3
"""Precision-recall of loop verification from a run folder whose loop node had a verifier: every
candidate's verifier probability (loops.csv) against its ground-truth label (6 m rule, or the
overlap rule with --overlap). Prints average precision and precision / recall at the operating
threshold (default 0.9), one Markdown row per run. Recall here is over labelled true candidates;
metrics.json's recall is over loop opportunities.

With --plot OUT it also draws the precision-recall curves of all the runs (one curve per run, one
panel per truth rule: distance and overlap; the operating threshold marked) into OUT.png and
OUT.pdf. Runs without a verifier (all probabilities equal) or without a rule's labels are left out
of that panel.

Usage: verification_pr.py RUN_DIR... [--threshold 0.9] [--overlap] [--plot OUT]
"""
import argparse
import csv
import os
import sys

RULES = {
    "label_distance": "distance rule (true: < 6 m in ground truth)",
    "label_overlap": "overlap rule (true: ≥ 30 % point overlap)",
}


def read_candidates(run, column):
    """(probability, is_true) of every candidate in RUN/loops.csv with a label in COLUMN; None when
    loops.csv is missing or has no such column or no probability."""
    path = os.path.join(run, "loops.csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        reader = csv.DictReader(f)
        if column not in (reader.fieldnames or []) or "probability" not in reader.fieldnames:
            return None
        return [(float(r["probability"]), r[column] == "1") for r in reader
                if r[column] != "" and r["probability"] != ""]


def average_precision(scores_labels, positives):
    """Step-wise AP (sum of precision × recall increments), higher score = more confident."""
    if positives == 0:
        return float("nan")
    ranked = sorted(scores_labels, key=lambda x: -x[0])
    tp = fp = 0
    ap = 0.0
    for _, label in ranked:
        if label:
            tp += 1
            ap += tp / (tp + fp) / positives
        else:
            fp += 1
    return ap


def operating_point(rows, threshold):
    """(accepted, false accepted, precision, recall) when candidates with probability > threshold
    are accepted; precision is nan when none is."""
    positives = sum(1 for _, t in rows if t)
    acc = [t for p, t in rows if p > threshold]
    atp = sum(acc)
    precision = atp / len(acc) if acc else float("nan")
    recall = atp / positives if positives else float("nan")
    return len(acc), len(acc) - atp, precision, recall


def pr_curve(rows):
    """Recall and precision lists, one point per distinct probability (accepting every candidate at
    or above it), from the most confident down; starts at recall 0."""
    positives = sum(1 for _, t in rows if t)
    ranked = sorted(rows, key=lambda x: -x[0])
    recall, precision = [], []
    tp = fp = 0
    for i, (p, truth) in enumerate(ranked):
        tp += truth
        fp += not truth
        if i + 1 == len(ranked) or ranked[i + 1][0] != p:
            recall.append(tp / positives if positives else 0.0)
            precision.append(tp / (tp + fp))
    if recall:
        recall.insert(0, 0.0)
        precision.insert(0, precision[0])
    return recall, precision


def has_verifier(rows):
    return rows is not None and len({p for p, _ in rows}) > 1


def run_label(run, runs=()):
    """The run folder's name; parent/name when another of RUNS has the same name (e.g.
    profile_models/seed-201 and shipped_models/seed-201 from scripts/profile-roc.sh)."""
    path = os.path.normpath(run)
    name = os.path.basename(path)
    if sum(1 for r in runs if os.path.basename(os.path.normpath(r)) == name) > 1:
        name = os.path.join(os.path.basename(os.path.dirname(path)), name)
    return name.replace("__", " · ")


def plot_pr(runs, out, threshold=0.9, title=None):
    """Draws the PR curves of RUNS (one panel per truth rule) into OUT.png and OUT.pdf; returns the
    files written, or [] when no run has a verifier."""
    data = {c: [(run, read_candidates(run, c)) for run in runs] for c in RULES}
    data = {c: [(run, rows) for run, rows in v if has_verifier(rows)] for c, v in data.items()}
    columns = [c for c in RULES if data[c]]
    if not columns:
        return []
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(columns), figsize=(6.6 * len(columns), 5.4), squeeze=False)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    styles = ["-", "--", "-.", ":"]
    for ax, column in zip(axes[0], columns):
        for i, (run, rows) in enumerate(data[column]):
            color, ls = colors[i % len(colors)], styles[(i // len(colors)) % len(styles)]
            positives = sum(1 for _, t in rows if t)
            recall, precision = pr_curve(rows)
            ap = average_precision(rows, positives)
            accepted, false_acc, p_op, r_op = operating_point(rows, threshold)
            op = (f"P {p_op:.3f} / R {r_op:.3f} at y_th" if accepted
                  else f"none accepted (highest probability {max(p for p, _ in rows):.3f})")
            ax.step(recall, precision, where="post", color=color, ls=ls, lw=1.4,
                    label=f"{run_label(run, runs)}: AP {ap:.3f}, {op}")
            if positives and rows:
                ax.axhline(positives / len(rows), color=color, ls=":", lw=0.7)
            if accepted:
                ax.plot([r_op], [p_op], marker="o", ms=8, mfc="none", mew=1.6, color=color)
        ax.plot([], [], ls=":", color="0.4", lw=0.7, label="dotted: base rate (true / all candidates)")
        ax.plot([], [], marker="o", ms=8, mfc="none", mew=1.6, ls="none", color="0.4",
                label=f"circle: operating point, accept if probability > y_th = {threshold:g}")
        ax.set_xlim(-0.02, 1.02)
        ax.set_ylim(-0.02, 1.05)
        ax.set_xlabel("recall (accepted true / labelled true candidates)")
        ax.set_ylabel("precision (accepted true / accepted)")
        ax.set_title(RULES[column], fontsize=10)
        ax.grid(True, lw=0.3)
        ax.legend(loc="lower left", fontsize=7)
    fig.suptitle(title or "Loop verification: precision-recall of the verifier probability", fontsize=11)
    fig.tight_layout()
    base = os.path.splitext(out)[0] if out.endswith((".png", ".pdf")) else out
    if os.path.dirname(base):
        os.makedirs(os.path.dirname(base), exist_ok=True)
    written = []
    for ext in ("png", "pdf"):
        fig.savefig(base + "." + ext, dpi=110 if ext == "png" else None, bbox_inches="tight")
        written.append(base + "." + ext)
    plt.close(fig)
    return written


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", metavar="RUN_DIR")
    ap.add_argument("--threshold", type=float, default=0.9, help="operating threshold y_th (0.9)")
    ap.add_argument("--overlap", action="store_true", help="the table row under the overlap rule")
    ap.add_argument("--plot", metavar="OUT", help="also draw the PR curves into OUT.png / OUT.pdf")
    args = ap.parse_args()
    column = "label_overlap" if args.overlap else "label_distance"
    failed = 0
    for run in args.runs:
        rows = read_candidates(run, column)
        if rows is None:
            print(f"verification_pr.py: {run}: no loops.csv with probability and {column}", file=sys.stderr)
            failed += 1
            continue
        positives = sum(1 for _, t in rows if t)
        accepted, false_acc, precision, recall = operating_point(rows, args.threshold)
        print(f"| {run_label(run, args.runs)} | {column} | {len(rows)} | {positives} | "
              f"{average_precision(rows, positives):.3f} | {precision:.3f} | {recall:.3f} | {false_acc} |")
    if args.plot:
        written = plot_pr(args.runs, args.plot, args.threshold)
        if not written:
            print("verification_pr.py: no run with verifier probabilities to plot", file=sys.stderr)
            return 1
        for path in written:
            print(path)
    return 1 if failed == len(args.runs) else 0


if __name__ == "__main__":
    sys.exit(main())

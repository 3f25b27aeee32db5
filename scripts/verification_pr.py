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

With --node NAME only that loop node's candidates count (a mine run has two verifiers:
loops, same direction, and loops_opposite). With --over-seeds the runs are grouped by their
bench job name without its seed (rslam bench names jobs PIPELINE__SEQUENCE__seedS) and each group
gets one row: mean ± standard deviation over its seeds of AP, precision and recall at the
threshold, and the false accepted summed (a seed with nothing accepted has no precision and is
left out of that mean; the row says over how many); its last column is what the node itself
accepted after the gates that follow the verifier (odometry yaw, anchored prior, facing search),
accepted / false, summed.

Usage: verification_pr.py RUN_DIR... [--threshold 0.9] [--overlap] [--node NAME] [--over-seeds] [--plot OUT]
  e.g. verification_pr.py runs/bench-table1_seeds/jobs/* --over-seeds --node loops
"""
import argparse
import collections
import csv
import math
import os
import re
import statistics
import sys

RULES = {
    "label_distance": "distance rule (true: < 6 m in ground truth)",
    "label_overlap": "overlap rule (true: ≥ 30 % point overlap)",
}


def read_candidates(run, column, node=None):
    """(probability, is_true) of every candidate in RUN/loops.csv with a label in COLUMN (of loop
    node NODE if given); None when loops.csv is missing or has no such column or no probability."""
    path = os.path.join(run, "loops.csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        reader = csv.DictReader(f)
        if column not in (reader.fieldnames or []) or "probability" not in reader.fieldnames:
            return None
        return [(float(r["probability"]), r[column] == "1") for r in reader
                if r[column] != "" and r["probability"] != "" and (node is None or r.get("node") == node)]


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


def plot_pr(runs, out, threshold=0.9, title=None, node=None):
    """Draws the PR curves of RUNS (one panel per truth rule; NODE's candidates only if given) into
    OUT.png and OUT.pdf; returns the files written, or [] when no run has a verifier."""
    data = {c: [(run, read_candidates(run, c, node)) for run in runs] for c in RULES}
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


def node_decisions(run, column, node=None):
    """(accepted, false accepted) by the node's own decision (loops.csv 'accepted', after every gate
    that follows the verifier) among the candidates labelled in COLUMN."""
    with open(os.path.join(run, "loops.csv")) as f:
        rows = [r for r in csv.DictReader(f)
                if r.get(column, "") != "" and r.get("accepted") == "1" and (node is None or r.get("node") == node)]
    return len(rows), sum(1 for r in rows if r[column] != "1")


def mean_sd(values):
    """'mean ± sd' of the finite VALUES ('—' when none; sd 0 for one)."""
    v = [x for x in values if not math.isnan(x)]
    if not v:
        return "—"
    return f"{statistics.mean(v):.3f} ± {statistics.stdev(v) if len(v) > 1 else 0.0:.3f}"


def over_seeds(runs, column, threshold, node):
    """One Markdown row per group of RUNS that differ only in their seed suffix."""
    groups = collections.OrderedDict()
    for run in runs:
        name = os.path.basename(os.path.normpath(run))
        groups.setdefault(re.sub(r"__seed\d+$", "", name), []).append(run)
    failed = 0
    for group, members in groups.items():
        aps, precisions, recalls = [], [], []
        candidates = positives_total = false_total = node_accepted = node_false = 0
        for run in members:
            rows = read_candidates(run, column, node)
            if rows is None or not rows:
                print(f"verification_pr.py: {run}: no loops.csv candidates with probability and {column}"
                      + (f" of node {node}" if node else ""), file=sys.stderr)
                failed += 1
                continue
            positives = sum(1 for _, t in rows if t)
            accepted, false_acc, precision, recall = operating_point(rows, threshold)
            aps.append(average_precision(rows, positives))
            precisions.append(precision)
            recalls.append(recall)
            candidates += len(rows)
            positives_total += positives
            false_total += false_acc
            a, fa = node_decisions(run, column, node)
            node_accepted += a
            node_false += fa
        if not aps:
            continue
        with_precision = sum(1 for x in precisions if not math.isnan(x))
        print(f"| {group.replace('__', ' · ')} | {column} | {len(aps)} | {candidates} | {positives_total} | "
              f"{mean_sd(aps)} | {mean_sd(precisions)} ({with_precision} seeds) | {mean_sd(recalls)} | {false_total} | "
              f"{node_accepted} / {node_false} |")
    return 1 if failed == len(runs) else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", metavar="RUN_DIR")
    ap.add_argument("--threshold", type=float, default=0.9, help="operating threshold y_th (0.9)")
    ap.add_argument("--overlap", action="store_true", help="the table row under the overlap rule")
    ap.add_argument("--plot", metavar="OUT", help="also draw the PR curves into OUT.png / OUT.pdf")
    ap.add_argument("--node", help="only this loop node's candidates (column 'node' of loops.csv)")
    ap.add_argument("--over-seeds", action="store_true",
                    help="one row per bench job name without its seed: mean ± sd over the seeds")
    args = ap.parse_args()
    column = "label_overlap" if args.overlap else "label_distance"
    if args.over_seeds:
        return over_seeds(args.runs, column, args.threshold, args.node)
    failed = 0
    for run in args.runs:
        rows = read_candidates(run, column, args.node)
        if rows is None:
            print(f"verification_pr.py: {run}: no loops.csv with probability and {column}", file=sys.stderr)
            failed += 1
            continue
        positives = sum(1 for _, t in rows if t)
        accepted, false_acc, precision, recall = operating_point(rows, args.threshold)
        print(f"| {run_label(run, args.runs)} | {column} | {len(rows)} | {positives} | "
              f"{average_precision(rows, positives):.3f} | {precision:.3f} | {recall:.3f} | {false_acc} |")
    if args.plot:
        written = plot_pr(args.runs, args.plot, args.threshold, node=args.node)
        if not written:
            print("verification_pr.py: no run with verifier probabilities to plot", file=sys.stderr)
            return 1
        for path in written:
            print(path)
    return 1 if failed == len(args.runs) else 0


if __name__ == "__main__":
    sys.exit(main())

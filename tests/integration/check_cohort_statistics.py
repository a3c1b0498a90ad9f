#!/usr/bin/python3
"""Recomputes a cohort's comparison.csv from its cases.csv with SciPy (a peer, not our code):
Welch's t-test (ttest_ind, equal_var=False) and the Mann-Whitney U test (mannwhitneyu, exact or
asymptotic with continuity correction, as the row says), and Holm's adjustment by hand.
Usage: check_cohort_statistics.py COHORT_DIR. Exit 0 when every figure agrees, 1 otherwise."""
import csv
import math
import sys

from scipy import stats


def holm(ps):
    order = sorted((p, i) for i, p in enumerate(ps) if not math.isnan(p))
    out, running = [math.nan] * len(ps), 0.0
    for k, (p, i) in enumerate(order):
        running = max(running, min(1.0, (len(order) - k) * p))
        out[i] = running
    return out


def number(text):
    return float(text) if text != "" else math.nan


def close(ours, theirs):
    if math.isnan(ours) or math.isnan(theirs):
        return math.isnan(ours) and math.isnan(theirs)
    return abs(ours - theirs) <= 1e-9 * max(1.0, abs(theirs))


def main(folder):
    cases = list(csv.DictReader(open(f"{folder}/cases.csv")))
    rows = list(csv.DictReader(open(f"{folder}/comparison.csv")))
    bad, welch_p, mw_p = [], [], []
    for r in rows:
        values = {g: [number(c[r["metric"]]) for c in cases if c["group"] == g]
                  for g in (r["group_a"], r["group_b"])}
        a = [v for v in values[r["group_a"]] if not math.isnan(v)]
        b = [v for v in values[r["group_b"]] if not math.isnan(v)]
        t = stats.ttest_ind(a, b, equal_var=False) if len(a) > 1 and len(b) > 1 else None
        tp = float(t.pvalue) if t is not None else math.nan
        exact = r["mann_whitney_method"] == "exact distribution of U"
        u = stats.mannwhitneyu(a, b, method="exact" if exact else "asymptotic",
                               use_continuity=True)
        up = float(u.pvalue) if not r["mann_whitney_method"].startswith("not computed") \
            else math.nan
        welch_p.append(tp)
        mw_p.append(up)
        for name, ours, theirs in (("welch_p", number(r["welch_p"]), tp),
                                   ("mann_whitney_p", number(r["mann_whitney_p"]), up),
                                   ("mann_whitney_u", number(r["mann_whitney_u"]),
                                    float(u.statistic)),
                                   ("n_a", number(r["n_a"]), len(a)),
                                   ("n_b", number(r["n_b"]), len(b))):
            if not close(ours, theirs):
                bad.append(f"{r['metric']} {name}: ours {ours}, SciPy {theirs}")
    for name, ps in (("welch_p_holm", holm(welch_p)), ("mann_whitney_p_holm", holm(mw_p))):
        for r, theirs in zip(rows, ps):
            if not close(number(r[name]), theirs):
                bad.append(f"{r['metric']} {name}: ours {r[name]}, by hand {theirs}")
    print(f"{len(rows)} comparisons checked against SciPy {stats.__name__}; {len(bad)} differ")
    for line in bad:
        print(line)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))

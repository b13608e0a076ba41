#!/usr/bin/env python3
"""What an automatic k can reach on the benchmark, from a BenchSegmentationCuts grid.

Reads the CSV of a run with one variant per fixed k (`kN=hier,k:N`, N = 2..16) and one
automatic variant with `scores:1` (its RESULTS.scores file: the worst boundary score at every
count of the over-segmentation's merges), and prints, per set of positions (PsbSplitSets:
1-6 / 7-12 of every category):
  - the RI at the benchmark's k and at k + d for d = -3..3 (how sharp the optimum is);
  - the threshold rule of the library (merge while the worst boundary scores above tau, at most
    maxParts parts), scored at the fixed-k RI of the k it picks, for a grid of tau, and each
    half's choice of tau scored on the other half;
  - for how many meshes some threshold picks the benchmark's k exactly, and the spread of those
    thresholds.

  - with --walls (RESULTS.walls of the automatic variant run with wall:-1e9, so that the
    weakest wall of every count up to maxParts is recorded): the library's rule, the larger of
    the threshold rule's count and the wall count (the last c before the first count whose
    weakest wall is below theta), for a grid of (tau, theta), each half's choice scored on the
    other half.

  automatic_k.py GRID.csv GRID.csv.scores [--walls GRID.csv.walls] [--auto NAME] [--max-parts 10]

The grid (CACHE as for BenchSegmentationCuts; the command of docs/results-segmentation.md):
  BenchSegmentationCuts run ../shared/psb CACHE grid.csv --variants "a=hier,auto:1,scores:1;k2=hier,k:2;...;k16=hier,k:16"
"""
import argparse
import csv
import statistics
import sys


def position(model):
    return (model - 1) % 20 + 1


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("grid")
    ap.add_argument("scores")
    ap.add_argument("--auto", default="a", help="name of the automatic variant")
    ap.add_argument("--max-parts", type=int, default=10)
    ap.add_argument("--walls", help="RESULTS.walls: the weakest part wall of every count")
    args = ap.parse_args()

    ri = {}  # model -> {k: RI}
    bench_k = {}
    auto = {}
    for row in csv.reader(open(args.grid)):
        if row[0] == "config":
            continue
        variant = row[0].split("/")[-1]
        model = int(row[1])
        bench_k[model] = int(row[2])
        if variant == args.auto:
            auto[model] = (int(row[3]), float(row[4]))
        elif variant.startswith("k") and variant[1:].isdigit():
            ri.setdefault(model, {})[int(variant[1:])] = float(row[4])
    def pairs(path):
        out = {}
        for line in open(path):
            fields = line.strip().split(",")
            if fields[0].split("/")[-1] == args.auto:
                out[int(fields[1])] = [(int(c), float(s))
                                       for c, s in (f.split(":") for f in fields[2:])]
        return out

    merges = pairs(args.scores)

    models = sorted(m for m in ri if m in merges)
    if not models:
        sys.exit("automatic_k.py: no model has both the fixed-k rows and the merge scores")
    ks = sorted({k for m in models for k in ri[m]})
    lo, hi = ks[0], ks[-1]
    halves = {
        "1-6": [m for m in models if position(m) <= 6],
        "7-12": [m for m in models if position(m) > 6],
    }

    def fixed(m, k):
        return ri[m][max(lo, min(hi, k))]

    def threshold_k(m, tau):
        for count, worst in merges[m]:
            if count <= 2:
                return 2
            if count <= args.max_parts and worst <= tau:
                return count
        return 2

    def mean(values):
        return statistics.fmean(values) if values else float("nan")

    print(f"{len(models)} models; fixed k {lo}..{hi}; maxParts {args.max_parts}\n")
    print("| positions | models | RI at the benchmark's k | automatic (as run) | exactly k (as run) |"
          + "".join(f" k {d:+d} |" for d in range(-3, 4) if d))
    print("|---|---|---|---|---|" + "---|" * 6)
    for name, ms in halves.items():
        at_k = [ri[m][bench_k[m]] for m in ms if bench_k[m] in ri[m]]
        cells = []
        for d in range(-3, 4):
            if d:
                v = [ri[m][bench_k[m] + d] for m in ms if bench_k[m] + d in ri[m]]
                cells.append(f" {mean(v):.4f} ({len(v)}) |")
        exact = sum(1 for m in ms if m in auto and auto[m][0] == bench_k[m])
        print(f"| {name} | {len(ms)} | {mean(at_k):.4f} ({len(at_k)}) | "
              f"{mean([auto[m][1] for m in ms if m in auto]):.4f} | {exact} |" + "".join(cells))

    taus = [round(0.02 * 1.1 ** i, 4) for i in range(30)]
    table = {name: [mean([fixed(m, threshold_k(m, t)) for m in ms]) for t in taus]
             for name, ms in halves.items()}
    print("\nThreshold rule, each mesh scored at the fixed-k RI of the k the rule picks:\n")
    print("| tau | " + " | ".join(halves) + " |")
    print("|---|" + "---|" * len(halves))
    for i, t in enumerate(taus):
        print(f"| {t:g} | " + " | ".join(f"{table[n][i]:.4f}" for n in halves) + " |")
    names = list(halves)
    for a, b in ((names[0], names[1]), (names[1], names[0])):
        i = min(range(len(taus)), key=lambda j: table[a][j])
        print(f"\nchosen on {a}: tau {taus[i]:g} ({table[a][i]:.4f}); on {b}: {table[b][i]:.4f}")

    if args.walls:
        walls = pairs(args.walls)

        def wall_k(m, theta):
            k = 2
            for count, weakest in walls.get(m, []):
                if count > args.max_parts or weakest < theta:
                    break
                k = count
            return k

        combos = [(t, th) for t in (0.04, 0.05, 0.06, 0.07, 0.08)
                  for th in (0.15, 0.2, 0.25, 0.3, 0.35, 0.4)]
        both = {name: [mean([fixed(m, max(threshold_k(m, t), wall_k(m, th))) for m in ms])
                       for t, th in combos] for name, ms in halves.items()}
        print("\nThe larger of the threshold rule's count and the wall count:\n")
        print("| tau | wall | " + " | ".join(halves) + " |")
        print("|---|---|" + "---|" * len(halves))
        for i, (t, th) in enumerate(combos):
            print(f"| {t:g} | {th:g} | " + " | ".join(f"{both[n][i]:.4f}" for n in halves) + " |")
        for a, b in ((names[0], names[1]), (names[1], names[0])):
            i = min(range(len(combos)), key=lambda j: both[a][j])
            t, th = combos[i]
            print(f"chosen on {a}: tau {t:g}, wall {th:g} ({both[a][i]:.4f}); on {b}: {both[b][i]:.4f}")

    reachable, spans = 0, []
    for m in models:
        k = bench_k[m]
        scores = dict(merges[m])
        if k > args.max_parts or k not in scores:
            continue
        low = scores[k]
        high = min([scores[c] for c in range(k + 1, args.max_parts + 1) if c in scores] or [float("inf")])
        if low < high:
            reachable += 1
            spans.append(low)
    eligible = sum(1 for m in models if bench_k[m] <= args.max_parts)
    spans.sort()
    if spans:
        q = lambda f: spans[min(len(spans) - 1, int(f * len(spans)))]
        print(f"\nA threshold gives exactly the benchmark's k on {reachable} of the {eligible} meshes "
              f"with k <= {args.max_parts}; the lowest such threshold is {q(0.1):.3f} / {q(0.5):.3f} / "
              f"{q(0.9):.3f} at the 10th / 50th / 90th percentile of those meshes.")


if __name__ == "__main__":
    main()

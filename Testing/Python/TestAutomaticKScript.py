"""Testing/Benchmark/automatic_k.py on a hand-made grid of two meshes, where every number it
prints follows from the rule by hand: the RI at the benchmark's k, the threshold rule's choice
on each half and its score on the other, the meshes a threshold can give k exactly, and the
choice of the larger of the threshold's and the part walls' counts."""
import os
import subprocess
import sys
import tempfile

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Benchmark", "automatic_k.py")

# model 1 (position 1, k 3) and model 7 (position 7, k 4): RI of every fixed k, and the worst
# boundary score at every count of the merges (count: score)
RI = {1: {2: 0.3, 3: 0.1, 4: 0.2, 5: 0.25, 6: 0.3}, 7: {2: 0.4, 3: 0.25, 4: 0.12, 5: 0.2, 6: 0.3}}
K = {1: 3, 7: 4}
SCORES = {1: [(6, 0.2), (5, 0.15), (4, 0.09), (3, 0.05), (2, 0.01)],
          7: [(6, 0.3), (5, 0.2), (4, 0.1), (3, 0.08), (2, 0.02)]}
# the weakest part wall of the segmentation into every count (count: strength)
WALLS = {1: [(3, 0.38), (4, 0.32), (5, 0.1), (6, 0.7)], 7: [(3, 0.4), (4, 0.3), (5, 0.05), (6, 0.5)]}

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def expect(output, lines):
    """Each (line, message): the line is in the output, or the message is a failure."""
    for line, message in lines:
        check(line in output, message)


with tempfile.TemporaryDirectory() as tmp:
    grid = os.path.join(tmp, "grid.csv")
    with open(grid, "w") as f:
        f.write("config,model,k,parts,ri,cd,hd,gce,lce,seconds,cpu\n")
        for m, row in RI.items():
            for k, ri in row.items():
                f.write(f"part-aware/s0.3/k{k},{m},{K[m]},{k},{ri},0,0,0,0,0,0\n")
            f.write(f"part-aware/s0.3/a,{m},{K[m]},5,0.5,0,0,0,0,0,0\n")

    def write_pairs(path, table):
        with open(path, "w") as f:
            for m, seq in table.items():
                f.write(f"part-aware/s0.3/a,{m}," + ",".join(f"{c}:{s}" for c, s in seq) + "\n")

    def run(*options):
        return subprocess.run([sys.executable, SCRIPT, grid, grid + ".scores", *options],
                              capture_output=True, text=True)

    write_pairs(grid + ".scores", SCORES)
    write_pairs(grid + ".walls", WALLS)
    out = run()
    check(out.returncode == 0, f"exit {out.returncode}: {out.stderr}")
    text = out.stdout
    print(text)
    expect(text, [
        # the RI at the benchmark's k, and at k - 1 / k + 1
        ("| 1-6 | 1 | 0.1000 (1) | 0.5000 | 0 |", "model 1 at its k 3: RI 0.1"),
        ("| 7-12 | 1 | 0.1200 (1) | 0.5000 | 0 |", "model 7 at its k 4: RI 0.12"),
        (" 0.3000 (1) | 0.2000 (1) |", "model 1 at k - 1 and k + 1: 0.3 and 0.2"),
        # positions 1-6: the first threshold of the grid (0.02 * 1.1^i) at or above 0.05 and
        # below 0.09 picks k 3 (RI 0.1); on model 7 that threshold stops nowhere above 2 parts
        # (RI 0.4)
        ("chosen on 1-6: tau 0.0519 (0.1000); on 7-12: 0.4000",
         "the choice of 1-6 and its score on 7-12"),
        # positions 7-12: thresholds in [0.1, 0.2) pick k 4 (RI 0.12); model 1 then stops at 4
        # too (its scores 0.09 <= tau), RI 0.2
        ("chosen on 7-12: tau 0.1011 (0.1200); on 1-6: 0.2000",
         "the choice of 7-12 and its score on 1-6"),
        ("exactly the benchmark's k on 2 of the 2 meshes",
         "both meshes have a threshold that gives their k"),
        # the largest threshold of the grid stops at the first count: 6 parts, or 4 with
        # maxParts 4 (model 1: RI 0.2; model 7: 0.12)
        ("| 0.3173 | 0.3000 | 0.3000 |", "tau 0.3173: 6 parts on both meshes"),
    ])
    walled = run("--walls", grid + ".walls").stdout
    print(walled)
    expect(walled, [
        # the threshold counts are at most 3 (model 1: 2 at tau 0.04, 3 above; model 7: 3 at
        # tau 0.08, 2 below), so the wall count decides where it is 4: walls up to 0.3 stop both
        # meshes before 5 (k 4: RI 0.2 and 0.12; model 7's wall of 0.3 itself passes), walls
        # from 0.35 before 4 (k 3: RI 0.1 and 0.25)
        ("| 0.04 | 0.3 | 0.2000 | 0.1200 |", "tau 0.04, wall 0.3: k 4 on both"),
        ("| 0.08 | 0.35 | 0.1000 | 0.2500 |", "tau 0.08, wall 0.35: k 3 on both"),
        # wall 0.4 stops model 1 before 3 parts, where the threshold count 3 (tau 0.05) wins
        ("| 0.05 | 0.4 | 0.1000 | 0.2500 |", "tau 0.05, wall 0.4: the larger count"),
        ("chosen on 1-6: tau 0.04, wall 0.35 (0.1000); on 7-12: 0.2500",
         "the walls' choice of 1-6 and its score on 7-12"),
        ("chosen on 7-12: tau 0.04, wall 0.15 (0.1200); on 1-6: 0.2000",
         "the walls' choice of 7-12 and its score on 1-6"),
    ])
    capped = run("--max-parts", "4").stdout
    check("| 0.3173 | 0.2000 | 0.1200 |" in capped, "tau 0.3173, maxParts 4: 4 parts on both")

if failures:
    for f in failures:
        print("FAIL:", f)
    sys.exit(1)
print("all checks passed")

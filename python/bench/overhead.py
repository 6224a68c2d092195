"""Per-call overhead of the bindings against the C++ call (docs/python.md).

Writes the inputs to a JSON file, runs the C++ loop on them
(nvis_py_overhead, built with `cmake --build BUILD --target
nvis_py_overhead`), checks that both give the same answers, then times the
C++ loops and the same calls from Python back to back, ROUNDS times, and
prints a Markdown table of medians over the rounds with the range of the
rounds' ratios:

    python3 python/bench/overhead.py BUILD/python/nvis_py_overhead [ROUNDS [CASES]]

CASES (default 500) is the batch size; each run times 10,000 cases.
"""
import json
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import nvis

RUNS = 21
CASES = 500
REPEAT = 20  # batches a run: 10,000 cases a run (set again by main)
# The machine is shared: C++ and Python are timed back to back in each
# round, and the rounds' ratios are reported, not one pair of medians.
ROUNDS = 7


def side_inputs(rng, m=500):
    lines = rng.uniform(-4, 4, size=(m, 2, 3))
    flats = rng.uniform(-4, 4, size=(m, 2, 3))
    return lines, flats


def stabs_inputs(rng, m=500):
    """Lines across z = 0 against one square of z = 0 (shared) and against m
    random triangles (one each), so the answers mix interior and miss."""
    ends = rng.uniform(-2, 2, size=(m, 2, 2))
    lines = np.concatenate([ends, np.array([-4.0, 4.0]).reshape(1, 2, 1).repeat(m, 0)], axis=2)
    square = np.array([[-1.0, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]])
    triangles = rng.uniform(-1.5, 1.5, size=(m, 3, 3))
    return lines, square, triangles


def visible_scene(rng):
    """A and B facing squares, 10 small triangles between them (partial)."""
    a = [[0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 0]]
    b = [[0, 0, 4], [4, 0, 4], [4, 4, 4], [0, 4, 4]]
    occ = []
    for _ in range(10):
        x, y, z = rng.uniform(0, 3.5), rng.uniform(0, 3.5), rng.uniform(1, 3)
        occ.append([[x, y, z], [x + 0.5, y, z], [x, y + 0.5, z]])
    return a, b, occ


def median_ns(f, calls, runs=RUNS):
    per_call = []
    for _ in range(runs):
        t0 = time.perf_counter_ns()
        f()
        per_call.append((time.perf_counter_ns() - t0) / calls)
    return statistics.median(per_call)


def python_times(lines, flats, stabs, scene):
    cases = [(l.tolist(), f.tolist()) for l, f in zip(lines, flats)]
    arrays = list(zip(lines, flats))
    side = nvis.side

    def lists():
        for _ in range(REPEAT):
            for l, f in cases:
                side(l, f)

    def numpy_rows():
        for _ in range(REPEAT):
            for l, f in arrays:
                side(l, f)

    def keywords():
        for _ in range(REPEAT):
            for l, f in cases:
                side(line=l, flat=f, kernel="filtered")

    def batch():
        for _ in range(REPEAT):
            nvis.side_many(lines, flats)

    st_lines, square, triangles = stabs

    def stabs_shared():
        for _ in range(REPEAT):
            nvis.stabs_many(st_lines, square)

    def stabs_each():
        for _ in range(REPEAT):
            nvis.stabs_many(st_lines, triangles)

    def empty_loop():
        for _ in range(REPEAT):
            for l, f in cases:
                pass

    calls = REPEAT * len(cases)
    a, b, occ = scene
    return {
        "side_lists": median_ns(lists, calls),
        "side_numpy": median_ns(numpy_rows, calls),
        "side_keywords": median_ns(keywords, calls),
        "side_many": median_ns(batch, calls),
        "stabs_shared": median_ns(stabs_shared, REPEAT * len(st_lines)),
        "stabs_each": median_ns(stabs_each, REPEAT * len(st_lines)),
        "loop": median_ns(empty_loop, calls),
        "visible": median_ns(lambda: nvis.visible(a=a, b=b, occluders=occ), 1),
    }


def cpp_times(program, inputs_path):
    return json.loads(subprocess.run([program, inputs_path], check=True, capture_output=True, text=True).stdout)


ROWS = [("side n=3, lists", "side", "side_lists"), ("side n=3, NumPy rows", "side", "side_numpy"),
        ("side n=3, keywords", "side", "side_keywords"), ("side_many n=3, per case", "side", "side_many"),
        ("stabs_many n=3, one square for all, per case", "stabs_shared", "stabs_shared"),
        ("stabs_many n=3, a triangle each, per case", "stabs_each", "stabs_each")]
VISIBLE_ROWS = [("visible, 10 occluders (visibility<Filtered,3>)", "visible_ns"),
                ("visible, 10 occluders (the op, JSON in C++)", "visible_op_ns")]


def print_table(rounds):
    """Medians over the rounds; each ratio is one round's, C++ and Python
    timed back to back, and the table gives their median and range."""
    med = statistics.median
    print("| call | C++ (median) | Python (median) | Python - C++ | ratio (median) | ratio (range) |")
    print("| --- | ---: | ---: | ---: | ---: | ---: |")
    for name, c_key, key in ROWS:
        c, p = [r[0][c_key]["ns"] for r in rounds], [r[1][key] for r in rounds]
        ratios = [y / x for x, y in zip(c, p)]
        print(f"| {name} | {med(c):.0f} ns | {med(p):.0f} ns | {med(p) - med(c):.0f} ns | {med(ratios):.2f} "
              f"| {min(ratios):.2f}-{max(ratios):.2f} |")
    print(f"| (empty Python loop, per case) | | {med(r[1]['loop'] for r in rounds):.0f} ns | | | |")
    for name, key in VISIBLE_ROWS:
        c, p = [r[0][key] for r in rounds], [r[1]["visible"] for r in rounds]
        ratios = [y / x for x, y in zip(c, p)]
        print(f"| {name} | {med(c) / 1e3:.1f} µs | {med(p) / 1e3:.1f} µs | {(med(p) - med(c)) / 1e3:.1f} µs "
              f"| {med(ratios):.2f} | {min(ratios):.2f}-{max(ratios):.2f} |")


def main():
    global REPEAT
    if len(sys.argv) not in (2, 3, 4):
        raise SystemExit(__doc__)
    count = int(sys.argv[2]) if len(sys.argv) >= 3 else ROUNDS
    cases = int(sys.argv[3]) if len(sys.argv) == 4 else CASES
    REPEAT = max(1, 10000 // cases)
    rng = np.random.default_rng(7)
    lines, flats = side_inputs(rng, cases)
    scene = visible_scene(rng)
    stabs = stabs_inputs(rng, cases)
    with tempfile.NamedTemporaryFile("w", suffix=".json") as f:
        json.dump({"runs": RUNS, "repeat": REPEAT,
                   "side": [{"line": l.tolist(), "flat": fl.tolist()} for l, fl in zip(lines, flats)],
                   "stabs": {"lines": stabs[0].tolist(), "face": stabs[1].tolist(), "faces": stabs[2].tolist()},
                   "visible": {"a": scene[0], "b": scene[1], "occluders": scene[2]}}, f)
        f.flush()
        # The same inputs and kernel on both sides: the answers must agree.
        cpp = cpp_times(sys.argv[1], f.name)
        answers = {"side": nvis.side_many(lines, flats), "stabs_shared": nvis.stabs_many(stabs[0], stabs[1]),
                   "stabs_each": nvis.stabs_many(stabs[0], stabs[2])}
        for key, got in answers.items():
            assert cpp[key]["answers"] == got.tolist(), key
        rounds = [(cpp_times(sys.argv[1], f.name), python_times(lines, flats, stabs, scene)) for _ in range(count)]
    print(f"visibility of the scene: {nvis.visible(a=scene[0], b=scene[1], occluders=scene[2]).visibility}")
    print(f"{count} rounds of {RUNS} runs each, {cases} cases a batch, {REPEAT} batches a run")
    print_table(rounds)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Writes gyro's measured tables into the docs from the tests' own output (standard-library Python).

    gen_tables.py accuracy LOG... --doc docs/accuracy.md [--check]
    gen_tables.py accuracy-readme LOG... --doc README.md [--check]   (the README's rows, README_ROWS)
    gen_tables.py speed RESULTS_DIR --doc README.md [--check]

LOG: CTest logs (<build>/Testing/Temporary/LastTest.log) or plain test output. Every accuracy
measurement a test makes prints one line (tests/support/reference.hpp, error_stats::summary):

    [gyro-accuracy] <name> <type>: n=<count> max=<worst> mean=<mean> rms=<rms> <unit> worst at ...

The tool collects them (the worst over repeated lines of one name and type, the counts added),
groups them by the test executable that printed them, and replaces the text between the markers

    <!-- BEGIN generated: accuracy -->  ...  <!-- END generated: accuracy -->

in the document. `speed` reads the Google Benchmark JSON that `run_benchmarks` writes (both builds,
-O2 and -O3 -march=native; tools/bench_summary.py takes the minimum over repetitions) and replaces
the `speed` block of each document with the table of gyro time / GLM time per operation. Nothing
outside the markers is touched. With --check it only reports whether the
document already says what the logs say (exit 1 if not). `cmake --workflow --preset docs` runs the
tests and then this (docs/building.md).
"""

import argparse
import collections
import re
import sys

LINE = re.compile(r"\[gyro-accuracy\] (.+?) (float|long double|double): n=(\d+) max=(\S+) "
                  r"mean=(\S+) rms=(\S+) (\S+)")
# CTest's LastTest.log names each test before its output.
CTEST_TEST = re.compile(r'^\d+/\d+ Test(?:ing)?: (\S+)|^\d+/\d+ Test: (\S+)')
CTEST_CMD = re.compile(r'^Command: "[^"]*/([A-Za-z0-9_]+)" "--gtest_filter')
TYPES = ["float", "double", "long double"]


def parse(paths):
    # (group, name) -> type -> [max, n, mean, rms, unit]
    stats = collections.OrderedDict()
    for path in paths:
        group = "tests"
        with open(path, encoding="utf-8", errors="replace") as f:
            for raw in f:
                line = raw.rstrip("\n")
                m = CTEST_CMD.match(line)
                if m:
                    group = m.group(1)
                    continue
                m = LINE.search(line)
                if not m:
                    continue
                name, typ, n, worst, mean, rms, unit = m.groups()
                key = (group, name)
                row = stats.setdefault(key, {})
                value = float(worst)
                old = row.get(typ)
                if old is None:
                    row[typ] = [value, int(n), float(mean), float(rms), unit]
                else:
                    if value > old[0] or value != value:
                        old[0] = value
                    old[1] += int(n)
    return stats


# The README's accuracy table: (row label, (executable, gyro measurement), (executable, GLM
# measurement)), each a maximum over one or more measurements (names separated by " | ").
README_ROWS = [
    ("rotate a vector (error / ‖v‖)", ("glm_quat_glm_test", "gyro rotate vs q(0,v)q̄ /‖v‖"),
     ("glm_quat_glm_test", "GLM q*v vs q(0,v)q̄ /‖v‖")),
    ("quaternion → matrix, max\\|RᵀR − I\\|", ("glm_quat_glm_test", "gyro to_matrix max|RᵀR−I|"),
     ("glm_quat_glm_test", "GLM mat3_cast max|RᵀR−I|")),
    ("matrix → quaternion", ("glm_quat_glm_test", "gyro to_quat vs polar(R)"),
     ("glm_quat_glm_test", "GLM quat_cast vs polar(R)")),
    ("angle of a quaternion", ("glm_quat_glm_test", "gyro angle(q)"),
     ("glm_quat_glm_test", "GLM angle(q)")),
    ("exp / log of rotations", ("glm_quat_glm_test", "gyro exp((0,u)) | gyro log(q) vector part"),
     ("glm_quat_glm_test", "GLM exp((0,u)) | GLM log(q) vector part")),
    ("quaternion → Euler (GLM `eulerAngles`), random",
     ("glm_euler_glm_test", "gyro to_euler<extrinsic_xyz>(quat) reconstruction random"),
     ("glm_euler_glm_test", "GLM eulerAngles(quat) reconstruction random")),
    ("the same next to gimbal lock",
     ("glm_euler_glm_test", "gyro to_euler<extrinsic_xyz>(quat) reconstruction near gimbal lock"),
     ("glm_euler_glm_test", "GLM eulerAngles(quat) reconstruction near gimbal lock")),
    ("rotation between two nearly opposite vectors (π − 1e-8)",
     ("glm_construct_glm_test", "rotation_between at pi - 1e-08"),
     ("glm_construct_glm_test", "glm rotation at pi - 1e-08")),
    ("slerp, \\|‖q‖ − 1\\|", ("glm_interpolate_glm_test", "slerp |norm - 1|"),
     ("glm_interpolate_glm_test", "glm slerp |norm - 1|")),
]


def render_readme(stats):
    def worst(ref, typ):
        group, names = ref
        best = None
        for name in names.split(" | "):
            row = stats.get((group, name))
            if row is None:
                raise SystemExit(f"gen_tables: README row needs '{name}' of {group}: not in the logs")
            v = row.get(typ)
            if v and (best is None or v[0] > best[0]):
                best = v
        return fmt(best[0], best[4]) if best else "–"

    out = ["| operation | gyro float | gyro double | GLM float | GLM double |",
           "|---|---:|---:|---:|---:|"]
    for label, mine, glm in README_ROWS:
        out.append(f"| {label} | {worst(mine, 'float')} | {worst(mine, 'double')} | "
                   f"{worst(glm, 'float')} | {worst(glm, 'double')} |")
    return "\n".join(out) + "\n"


def fmt(x, unit):
    if x != x:
        return "NaN"
    if x == 0:
        text = "0"
    elif x >= 1e4 or x < 1e-3:
        text = f"{x:.2g}"
    elif x >= 100:
        text = f"{x:.0f}"
    else:
        text = f"{x:.3g}"
    return text + ("ε" if unit == "eps" else " " + unit)


def render(stats):
    out = []
    groups = collections.OrderedDict()
    for (group, name), row in stats.items():
        groups.setdefault(group, []).append((name, row))
    total = sum(len(v) for v in groups.values())
    out.append(f"{total} measurements from {len(groups)} test executables: the worst case of each "
               "(maximum over its random and hard inputs), with the number of inputs.")
    out.append("")
    for group in sorted(groups):
        out.append(f"### {group}")
        out.append("")
        out.append("| measurement | float | double | long double | inputs |")
        out.append("|---|---:|---:|---:|---:|")
        for name, row in groups[group]:
            cells = []
            n = 0
            for t in TYPES:
                if t in row:
                    cells.append(fmt(row[t][0], row[t][4]))
                    n += row[t][1]
                else:
                    cells.append("")
            safe = name.replace("|", "\\|")
            out.append(f"| {safe} | " + " | ".join(cells) + f" | {n} |")
        out.append("")
    return "\n".join(out).rstrip() + "\n"


# The per-call rows of the speed table (bench/percall_bench.cpp): label, benchmark operation.
SPEED_ROWS = [
    ("`normalize(q)`", "normalize"),
    ("`nlerp`", "nlerp"),
    ("`angle(q)`", "angle"),
    ("`angle(a, b)` (vs 2·acos\\|a·b\\|)", "angle2"),
    ("exact `slerp`", "slerp"),
    ("`quat::from_axis_angle`", "from_axis_angle"),
    ("matrix → quaternion", "mat3_to_quat"),
    ("Euler → quaternion (`quat(vec3)`)", "euler_to_quat"),
    ("quaternion → Euler (`eulerAngles`)", "quat_to_euler"),
    ("quaternion → matrix", "quat_to_mat3"),
    ("`rotate(q[i], v[i])`", "rotate_pair"),
    ("`a * b`", "multiply"),
]


def render_speed(results):
    sys.path.insert(0, __import__("os").path.dirname(__file__))
    import bench_summary  # the one reader of the bench JSON

    best = bench_summary.load(results)

    def ratio(build, op):
        d = best.get((build, op), {})
        g, l = d.get("gyro"), d.get("glm")
        if not (g and l):
            return "–"
        r = g / l
        return f"**{r:.2f}**" if r <= 1.0 else f"{r:.2f}"

    def cell(build, op, chain):
        names = [f"{op}_chain/{t}" if chain else f"{op}/{t}/1024" for t in ("f32", "f64")]
        return " / ".join(ratio(build, n) for n in names)

    out = ["| operation (float / double) | -O2 loop | -O2 chain | -O3 native loop | "
           "-O3 native chain |", "|---|---:|---:|---:|---:|"]
    for label, op in SPEED_ROWS:
        if not any((build, f"{op}/f32/1024") in best for build in ("O2", "O3")):
            raise SystemExit(f"gen_tables: no percall results for '{op}' in the bench JSON")
        out.append(f"| {label} | {cell('O2', op, False)} | {cell('O2', op, True)} | "
                   f"{cell('O3', op, False)} | {cell('O3', op, True)} |")
    return "\n".join(out) + "\n"


def replace_block(text, key, body):
    begin = f"<!-- BEGIN generated: {key} -->"
    end = f"<!-- END generated: {key} -->"
    a = text.find(begin)
    b = text.find(end)
    if a < 0 or b < a:
        raise SystemExit(f"gen_tables: the document has no '{begin}' ... '{end}' block")
    return text[: a + len(begin)] + "\n" + body + text[b:]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("what", choices=["accuracy", "accuracy-readme", "speed"])
    ap.add_argument("inputs", nargs="+")
    ap.add_argument("--doc", required=True, action="append")
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args()
    if args.what.startswith("accuracy"):
        stats = parse(args.inputs)
        if not stats:
            print("gen_tables: no [gyro-accuracy] lines in the logs", file=sys.stderr)
            return 1
        body = render(stats) if args.what == "accuracy" else render_readme(stats)
    else:
        body = render_speed(args.inputs)
    status = 0
    for doc in args.doc:
        with open(doc, encoding="utf-8") as f:
            text = f.read()
        new = replace_block(text, "accuracy" if args.what == "accuracy-readme" else args.what, body)
        if args.check:
            same = new == text
            print(f"gen_tables: {doc} {'agrees with' if same else 'differs from'} the inputs")
            status |= 0 if same else 1
            continue
        with open(doc, "w", encoding="utf-8") as f:
            f.write(new)
        print(f"gen_tables: {args.what} table written to {doc}")
    return status


if __name__ == "__main__":
    sys.exit(main())

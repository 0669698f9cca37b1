#!/usr/bin/env python3
"""Include cost of gyro's headers against GLM's, measured in one run.

Times `<cxx> -std=<std> -fsyntax-only` on small translation units that include only:

    gyro_umbrella   <gyro/gyro.hpp>
    gyro_quat       <gyro/quat.hpp>
    cmath           <cmath>
    glm             <glm/glm.hpp> + <glm/gtc/quaternion.hpp>
    empty           nothing (the compiler's start-up cost)

The files are compiled round-robin, --repeat times each, so that a slow patch of the machine
touches all of them alike; the median wall time of each is reported, and the ratios
gyro_umbrella / glm and gyro_quat / cmath, both raw and with the empty file's time subtracted.
Python 3 standard library only.

    tools/compile_cost.py [--cxx g++] [--std c++17] [--repeat 15] [--json out.json]
                          [--flags=-march=native]   (with '=': the value starts with '-')
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

CASES = [
    ("gyro_umbrella", "#include <gyro/gyro.hpp>\n"),
    ("gyro_quat", "#include <gyro/quat.hpp>\n"),
    ("cmath", "#include <cmath>\n"),
    ("glm", "#include <glm/glm.hpp>\n#include <glm/gtc/quaternion.hpp>\n"),
    ("empty", "int gyro_compile_cost_empty;\n"),
]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cxx", default=os.environ.get("CXX", "c++"))
    ap.add_argument("--std", default="c++17")
    ap.add_argument("--repeat", type=int, default=15)
    ap.add_argument("--include", default=os.path.join(here, "..", "include"), help="gyro's include directory")
    ap.add_argument("--glm-include", default="", help="GLM's include directories, ';'-separated (default: the compiler's)")
    ap.add_argument("--flags", default="", help="extra compiler flags, space-separated")
    ap.add_argument("--json", help="write the medians and ratios here")
    args = ap.parse_args()

    includes = ["-I" + os.path.abspath(args.include)]
    includes += ["-I" + d for d in args.glm_include.split(";") if d]
    flags = [f for f in args.flags.split(" ") if f]

    with tempfile.TemporaryDirectory() as tmp:
        files = {}
        for name, text in CASES:
            path = os.path.join(tmp, name + ".cpp")
            with open(path, "w") as f:
                f.write(text)
            files[name] = path
        times = {name: [] for name, _ in CASES}
        for _ in range(max(1, args.repeat)):
            for name, _ in CASES:
                cmd = [args.cxx, "-std=" + args.std, "-fsyntax-only"] + includes + flags + [files[name]]
                start = time.perf_counter()
                r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
                elapsed = time.perf_counter() - start
                if r.returncode != 0:
                    sys.stderr.write(r.stderr.decode(errors="replace"))
                    sys.exit("compile_cost: %s failed: %s" % (name, " ".join(cmd)))
                times[name].append(elapsed)

    med = {name: statistics.median(v) for name, v in times.items()}
    base = med["empty"]

    def ratio(a, b, minus=0.0):
        d = med[b] - minus
        return (med[a] - minus) / d if d > 0 else float("nan")

    ratios = {
        "gyro_umbrella/glm": ratio("gyro_umbrella", "glm"),
        "gyro_umbrella/glm (minus empty)": ratio("gyro_umbrella", "glm", base),
        "gyro_quat/cmath": ratio("gyro_quat", "cmath"),
        "gyro_quat/cmath (minus empty)": ratio("gyro_quat", "cmath", base),
        "gyro_quat/glm": ratio("gyro_quat", "glm"),
    }
    print("compile cost: %s -std=%s -fsyntax-only %s, median of %d runs each" % (args.cxx, args.std, " ".join(flags), args.repeat))
    print("%-16s %10s %16s" % ("translation unit", "median ms", "minus empty ms"))
    for name, _ in CASES:
        print("%-16s %10.1f %16.1f" % (name, 1e3 * med[name], 1e3 * (med[name] - base)))
    print("ratios:")
    for k, v in ratios.items():
        print("  %-34s %.2f" % (k, v))
    if args.json:
        os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
        with open(args.json, "w") as f:
            json.dump({"compiler": args.cxx, "std": args.std, "repeat": args.repeat,
                       "median_seconds": med, "ratios": ratios}, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())

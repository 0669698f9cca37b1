#!/usr/bin/env python3
"""Checks that keep gyro's numbers in one place (standard-library Python, run by CTest).

    docs_check.py targets  ROOT   docs/targets.md agrees with tests/support/tolerance.hpp
    docs_check.py links    ROOT   every *.md a repository file names exists in the repository
    docs_check.py headers  ROOT   no public header states a measured figure
    docs_check.py selftest ROOT   each check fails on a planted violation

Each prints what it found and exits 1 on a violation.
"""

import os
import re
import sys
import tempfile

SKIP_DIRS = {".git", "build", "out", ".cache", "corpus", "__pycache__"}
TEXT_EXT = {".md", ".hpp", ".cpp", ".cu", ".h", ".txt", ".cmake", ".in", ".json", ".py", ".yml",
            ".yaml", ".sh", ""}


def read(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        return f.read()


# ---- targets ---------------------------------------------------------------------------------
NUM = r"(\d+(?:\.\d+)?)"


def tolerance_targets(root):
    text = read(os.path.join(root, "tests", "support", "tolerance.hpp"))
    out = {}
    for m in re.finditer(r"static constexpr double (\w+) = ([^;]+);", text):
        name, expr = m.group(1), m.group(2).strip()
        both = re.fullmatch(r"single \? " + NUM + " : " + NUM, expr)
        one = re.fullmatch(NUM, expr)
        if both:
            out[name] = (float(both.group(1)), float(both.group(2)))
        elif one:
            out[name] = (float(one.group(1)), float(one.group(1)))
        else:
            out[name] = None  # an expression this check cannot read: reported
    return out


def doc_targets(root):
    out = {}
    for line in read(os.path.join(root, "docs", "targets.md")).splitlines():
        m = re.match(r"\|\s*`(\w+)`\s*\|[^|]*(?:\\\|[^|]*)*\|\s*" + NUM + r"\s*\|\s*" + NUM + r"\s*\|",
                     line)
        if m:
            out[m.group(1)] = (float(m.group(2)), float(m.group(3)))
    return out


def check_targets(root):
    code, doc = tolerance_targets(root), doc_targets(root)
    bad = []
    for name, values in sorted(code.items()):
        if values is None:
            bad.append(f"tolerance.hpp: targets::{name} is not 'A' or 'single ? A : B'")
        elif name not in doc:
            bad.append(f"docs/targets.md has no row for `{name}` (tolerance.hpp: {values})")
        elif doc[name] != values:
            bad.append(f"`{name}`: docs/targets.md says {doc[name]}, tolerance.hpp says {values}")
    for name in sorted(set(doc) - set(code)):
        bad.append(f"docs/targets.md row `{name}` is not in tolerance.hpp")
    return bad, f"{len(code)} targets compared"


# ---- links -----------------------------------------------------------------------------------
MD_NAME = re.compile(r"(?<![\w/.-])((?:\.{1,2}/)*[\w./-]*[A-Za-z0-9_-]\.md)\b")


def repo_files(root):
    for d, dirs, files in os.walk(root):
        dirs[:] = [x for x in dirs if x not in SKIP_DIRS and not x.startswith("build")]
        for f in files:
            yield os.path.join(d, f)


def check_links(root):
    bad = []
    count = 0
    all_md = {os.path.relpath(p, root) for p in repo_files(root) if p.endswith(".md")}
    basenames = {os.path.basename(p) for p in all_md}
    for path in repo_files(root):
        if os.path.splitext(path)[1] not in TEXT_EXT:
            continue
        rel = os.path.relpath(path, root)
        if rel == os.path.join("tools", "docs_check.py"):
            continue  # its self-test plants a missing name on purpose
        for lineno, line in enumerate(read(path).splitlines(), 1):
            for m in MD_NAME.finditer(line):
                name = m.group(1).lstrip("/")  # "${PROJECT_SOURCE_DIR}/docs/x.md" -> "docs/x.md"
                count += 1
                here = os.path.normpath(os.path.join(os.path.dirname(path), name))
                top = os.path.normpath(os.path.join(root, name))
                if os.path.exists(here) or os.path.exists(top):
                    continue
                if "/" not in name and name in basenames:
                    continue  # a bare name of a file the repository has (e.g. "edge_cases.md")
                bad.append(f"{rel}:{lineno}: names '{name}', which is not in the repository")
    return bad, f"{count} document names checked"


# ---- headers ---------------------------------------------------------------------------------
# A header states contracts: bounds as the tests assert them ("<= 3 eps"), never a measured figure.
MEASURED = [
    (re.compile(r"\bmeasured\b", re.I), "the word 'measured'"),
    (re.compile(r"(?<!≤ )(?<!<= )(?<!within )(?<!at most )\b\d+\.\d+\s*(?:ε|eps\b|ulp\b)"),
     "an error to decimals that is not a stated bound (write '≤ 3.5ε')"),
    (re.compile(r"\d(?:\.\d+)?\s*(?:×|x\b)\s*(?:GLM|faster|slower)", re.I), "a speed ratio"),
    (re.compile(r"\b\d+(?:\.\d+)?\s*(?:ns|cycles?)\b"), "a time"),
    (re.compile(r"\b(?:g\+\+|gcc|clang\+?\+?)\s*1\d\b", re.I), "a compiler version"),
    (re.compile(r"\b(?:EPYC|Zen ?\d|Xeon|Ryzen|vCPU)\b"), "a machine"),
]


def header_comment_lines(text):
    for lineno, line in enumerate(text.splitlines(), 1):
        idx = line.find("//")
        if idx >= 0:
            yield lineno, line[idx:]


def check_headers(root):
    bad = []
    n = 0
    for path in repo_files(os.path.join(root, "include")):
        if not path.endswith(".hpp"):
            continue
        n += 1
        rel = os.path.relpath(path, root)
        prev_no, prev = -1, ""
        for lineno, comment in header_comment_lines(read(path)):
            body = comment.lstrip("/").strip()
            # A figure broken over two comment lines ("reach 3.4" / "ulp") is one figure.
            joined = prev + " " + body if prev_no == lineno - 1 else None
            for rx, what in MEASURED:
                if rx.search(comment):
                    bad.append(f"{rel}:{lineno}: {what}: {comment.strip()}")
                elif joined and rx.search(joined) and not rx.search(prev):
                    bad.append(f"{rel}:{prev_no}-{lineno}: {what}: {joined}")
            prev_no, prev = lineno, body
    return bad, f"{n} headers checked"


CHECKS = {"targets": check_targets, "links": check_links, "headers": check_headers}


def selftest(root):
    """Each check must fail on a planted violation in a copy of the files it reads."""
    bad = []
    with tempfile.TemporaryDirectory() as tmp:
        os.makedirs(os.path.join(tmp, "tests", "support"))
        os.makedirs(os.path.join(tmp, "docs"))
        os.makedirs(os.path.join(tmp, "include", "gyro"))
        with open(os.path.join(tmp, "tests", "support", "tolerance.hpp"), "w") as f:
            f.write("static constexpr double rotate = single ? 3 : 4;\n")
        with open(os.path.join(tmp, "docs", "targets.md"), "w") as f:
            f.write("| `rotate` | rotate | 3 | 5 | ε |\nSee NOT_HERE.md.\n")
        with open(os.path.join(tmp, "include", "gyro", "x.hpp"), "w") as f:
            f.write("/// Accurate to 1.73ε (measured on a Zen 5, g++ 12): 0.8x GLM.\n")
        for name, check in CHECKS.items():
            found, _ = check(tmp)
            if not found:
                bad.append(f"selftest: '{name}' did not flag its planted violation")
    return bad, "3 planted violations"


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in list(CHECKS) + ["selftest"]:
        print(__doc__)
        return 2
    root = os.path.abspath(sys.argv[2])
    check = CHECKS.get(sys.argv[1], selftest)
    bad, summary = check(root)
    for line in bad:
        print(line)
    print(f"docs_check {sys.argv[1]}: {summary}, {len(bad)} violation(s)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""include_graph.py: the include structure of the tree's own C headers and
sources, checked.  Run by tests/tree/t02-includes with the source folder.

Each `#include "name"` is resolved as the compiler would with this tree's
flags: against the including file's folder, then the module include paths
(common/ uel/ driver/ preprocessor/ postprocessor/ tests/).  An include found
in neither but naming exactly one file of the tree (a module subfolder on its
own -I path) is resolved to that file and listed as a note; one naming no file
of the tree is a system or generated header and ignored.

Checks, each counted, each printing what it found when it fails:
  - no include cycle: no path of inclusions leads from a file back to itself;
  - a private header (named *_private.h or *_internal.h, or holding the
    marker comment `ppcz:private`) is included only by files in its own
    folder, or by files under tests/ that define PPCZ_TESTING before the
    include line.
Before the tree, the same analysis runs on a small planted tree with one
cycle and one forbidden include, so a detector that finds nothing fails.
Ends with the "N passed, N failed" line of scripts/run-tests."""
import os
import re
import sys
import tempfile

INCLUDE_PATHS = ["common", "uel", "driver", "preprocessor", "postprocessor", "tests"]
SKIP_DIRS = {"build", ".git", "__pycache__"}
INCLUDE_RE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
TESTING_RE = re.compile(r"^\s*#\s*define\s+PPCZ_TESTING\b")
PRIVATE_NAME_RE = re.compile(r".*_(private|internal)\.h$")
PRIVATE_MARKER = "ppcz:private"
SHOWN = 40  # items printed a failing check; the rest are counted


class Report:
    def __init__(self):
        self.passed = 0
        self.failed = 0

    def check(self, ok, name, found=()):
        found = list(found)
        if ok:
            self.passed += 1
            print(f"ok   {name}")
            return
        self.failed += 1
        print(f"FAIL {name}: {len(found)} found")
        for item in found[:SHOWN]:
            print(f"       {item}")
        if len(found) > SHOWN:
            print(f"       ... and {len(found) - SHOWN} more")


def without_block_comments(text):
    """The text with /* */ comments blanked, line breaks kept."""
    return re.sub(r"/\*.*?\*/", lambda m: re.sub(r"[^\n]", " ", m.group(0)), text, flags=re.S)


class Tree:
    """The C files of a source tree and their resolved quoted includes."""

    def __init__(self, root):
        self.root = root
        self.files = []          # paths relative to root, '/'-separated
        self.text = {}
        for folder, dirs, names in os.walk(root):
            dirs[:] = sorted(d for d in dirs if d not in SKIP_DIRS and not d.startswith("."))
            for name in sorted(names):
                if name.endswith((".c", ".h")):
                    path = os.path.relpath(os.path.join(folder, name), root).replace(os.sep, "/")
                    self.files.append(path)
                    with open(os.path.join(folder, name), encoding="utf-8", errors="replace") as f:
                        self.text[path] = f.read()
        self.known = set(self.files)
        self.edges = {path: [] for path in self.files}   # path -> [(included, line)]
        self.notes = []
        self.resolved = 0
        for path in self.files:
            self._read_includes(path)

    def _resolve(self, includer, name):
        folder = os.path.dirname(includer)
        for base in [folder] + INCLUDE_PATHS:
            candidate = os.path.normpath(os.path.join(base, name)).replace(os.sep, "/")
            if candidate in self.known:
                return candidate
        matches = [p for p in self.files if p == name or p.endswith("/" + name)]
        if len(matches) == 1:
            self.notes.append(f'{includer}: "{name}" found only as {matches[0]}')
            return matches[0]
        if len(matches) > 1:
            self.notes.append(f'{includer}: "{name}" is ambiguous ({", ".join(matches)}); not followed')
        return None

    def _read_includes(self, path):
        for number, line in enumerate(without_block_comments(self.text[path]).splitlines(), 1):
            m = INCLUDE_RE.match(line)
            if not m:
                continue
            target = self._resolve(path, m.group(1))
            if target:
                self.edges[path].append((target, number))
                self.resolved += 1

    def is_private(self, path):
        return path.endswith(".h") and (PRIVATE_NAME_RE.match(os.path.basename(path))
                                        or PRIVATE_MARKER in self.text[path])

    def testing_defined_before(self, path, line_number):
        lines = without_block_comments(self.text[path]).splitlines()
        return any(TESTING_RE.match(line) for line in lines[:line_number - 1])


def shortest_cycle(tree, start, members):
    """start -> ... -> start within members, breadth first."""
    previous, frontier = {}, [start]
    while frontier:
        following = []
        for node in frontier:
            for target, _ in tree.edges[node]:
                if target == start:
                    path = [node]
                    while path[-1] != start:
                        path.append(previous[path[-1]])
                    return list(reversed(path)) + [start]
                if target in members and target not in previous:
                    previous[target] = node
                    following.append(target)
        frontier = following
    return [start]


def include_cycles(tree):
    """Cycles of the include graph: within each strongly connected part
    (Tarjan), a shortest cycle through every file not yet on one reported;
    a file that includes itself is a cycle."""
    index, low, on_stack, stack, parts = {}, {}, set(), [], []
    counter = [0]

    def visit(start):
        # Iterative Tarjan: (node, iterator over its successors)
        work = [(start, iter(tree.edges[start]))]
        index[start] = low[start] = counter[0]; counter[0] += 1
        stack.append(start); on_stack.add(start)
        while work:
            node, successors = work[-1]
            advanced = False
            for target, _ in successors:
                if target not in index:
                    index[target] = low[target] = counter[0]; counter[0] += 1
                    stack.append(target); on_stack.add(target)
                    work.append((target, iter(tree.edges[target])))
                    advanced = True
                    break
                if target in on_stack:
                    low[node] = min(low[node], index[target])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                part = []
                while True:
                    member = stack.pop(); on_stack.discard(member); part.append(member)
                    if member == node:
                        break
                parts.append(part)

    for path in tree.files:
        if path not in index:
            visit(path)

    cycles = []
    for part in parts:
        members = set(part)
        if len(part) == 1 and all(t != part[0] for t, _ in tree.edges[part[0]]):
            continue
        # A shortest cycle through each member not yet on a reported one.
        covered = set()
        for start in sorted(part):
            if start in covered:
                continue
            cycle = shortest_cycle(tree, start, members)
            covered.update(cycle)
            cycles.append(" -> ".join(cycle))
    return sorted(cycles)


def private_violations(tree):
    """For each private header, the includes of it from where it may not be."""
    result = {}
    for header in tree.files:
        if not tree.is_private(header):
            continue
        own = os.path.dirname(header)
        bad = []
        for includer in tree.files:
            for target, line in tree.edges[includer]:
                if target != header:
                    continue
                if os.path.dirname(includer) == own:
                    continue
                if includer.startswith("tests/") and tree.testing_defined_before(includer, line):
                    continue
                why = ("under tests/ without #define PPCZ_TESTING before it"
                       if includer.startswith("tests/") else "outside " + (own or "the top folder"))
                bad.append(f"{includer}:{line} includes {header} ({why})")
        result[header] = bad
    return result


def self_test(report):
    """The detectors on a planted tree: a.h -> b.h -> a.h, and mod/x_private.h
    included from other/ and from tests/ with and without PPCZ_TESTING."""
    planted = {
        "mod/a.h": '#include "b.h"\n',
        "mod/b.h": '/* #include "c.h" in a comment is not an include */\n#include "a.h"\n',
        "mod/c.h": "",
        "mod/x_private.h": "",
        "mod/y.h": "/* ppcz:private */\n",
        "mod/x.c": '#include "x_private.h"\n#include "y.h"\n',
        "other/z.c": '#include "../mod/x_private.h"\n',
        "tests/ok.c": '#define PPCZ_TESTING\n#include "../mod/x_private.h"\n',
        "tests/late.c": '#include "../mod/y.h"\n#define PPCZ_TESTING\n',
    }
    with tempfile.TemporaryDirectory() as root:
        for path, text in planted.items():
            os.makedirs(os.path.join(root, os.path.dirname(path)), exist_ok=True)
            with open(os.path.join(root, path), "w") as f:
                f.write(text)
        tree = Tree(root)
        cycles = include_cycles(tree)
        report.check(cycles == ["mod/a.h -> mod/b.h -> mod/a.h"],
                     "self-test: the planted cycle a.h -> b.h -> a.h is found, nothing else",
                     cycles or ["no cycle found"])
        bad = private_violations(tree)
        found = sorted(item.split(" (")[0] for items in bad.values() for item in items)
        wanted = ["other/z.c:1 includes mod/x_private.h", "tests/late.c:1 includes mod/y.h"]
        report.check(sorted(bad) == ["mod/x_private.h", "mod/y.h"] and found == wanted,
                     "self-test: the planted private includes from other/ and from tests/ "
                     "without PPCZ_TESTING are found, the allowed ones pass",
                     [f"private headers {sorted(bad)}"] + (found or ["no violation found"]))


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    report = Report()
    self_test(report)

    tree = Tree(root)
    report.check(len(tree.files) > 0 and tree.resolved > 0,
                 f"the tree's sources are read: {len(tree.files)} files, "
                 f"{tree.resolved} quoted includes resolved",
                 [f"{root}: {len(tree.files)} files, {tree.resolved} includes resolved"])
    for note in tree.notes:
        print(f"note {note}")

    cycles = include_cycles(tree)
    report.check(not cycles, "no include cycle among the tree's headers and sources", cycles)

    violations = private_violations(tree)
    report.check(bool(violations), "the tree has private headers to check",
                 ["no *_private.h, *_internal.h or ppcz:private header found"])
    for header, bad in sorted(violations.items()):
        report.check(not bad, f"private {header}: included only from {os.path.dirname(header)}/ "
                              f"or from tests/ with PPCZ_TESTING", bad)

    print(f"{report.passed} passed, {report.failed} failed")
    return 1 if report.failed else 0


if __name__ == "__main__":
    sys.exit(main())

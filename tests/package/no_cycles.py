#!/usr/bin/env python3
"""No call cycle between source files (STYLE.md section 1, issue 22).

Reads the object files of a build (every library's objects and the
lockplan program's), maps each undefined symbol to the file that defines
it, and fails when the file graph has a strongly connected component of
more than one file, printing each cycle with the edges inside it.

usage: no_cycles.py BUILD_DIR
"""
import collections
import glob
import subprocess
import sys


def objects(build):
    return [o for o in glob.glob(build + "/CMakeFiles/**/*.o", recursive=True)
            if "_obj.dir/" in o or "/lockplan.dir/" in o]


def source_of(obj):
    return obj.split(".dir/", 1)[1][:-2]  # ...dir/planner/search/plan.c.o -> planner/search/plan.c


def graph(objs):
    defs, uses = {}, collections.defaultdict(set)
    for o in objs:
        f = source_of(o)
        out = subprocess.run(["nm", o], capture_output=True, text=True, check=True).stdout
        for line in out.splitlines():
            p = line.split()
            if len(p) == 3 and p[1] in "TDBRC":
                defs.setdefault(p[2], f)
            elif len(p) == 2 and p[0] == "U":
                uses[f].add(p[1])
    edges = collections.defaultdict(set)
    for f, syms in uses.items():
        for s in syms:
            g = defs.get(s)
            if g and g != f:
                edges[f].add(g)
    return set(defs.values()) | set(uses), edges


def cycles(nodes, edges):
    """Tarjan's strongly connected components, iteratively."""
    index, low, on, stack, out, counter = {}, {}, set(), [], [], [0]
    for root in sorted(nodes):
        if root in index:
            continue
        work = [(root, iter(sorted(edges[root])))]
        index[root] = low[root] = counter[0]; counter[0] += 1
        stack.append(root); on.add(root)
        while work:
            v, it = work[-1]
            w = next(it, None)
            if w is not None:
                if w not in index:
                    index[w] = low[w] = counter[0]; counter[0] += 1
                    stack.append(w); on.add(w)
                    work.append((w, iter(sorted(edges[w]))))
                elif w in on:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop(); on.discard(w); comp.append(w)
                    if w == v:
                        break
                if len(comp) > 1:
                    out.append(sorted(comp))
    return out


def main():
    objs = objects(sys.argv[1])
    if len(objs) < 50:
        print("no_cycles: only %d object files under %s" % (len(objs), sys.argv[1]))
        return 1
    nodes, edges = graph(objs)
    found = cycles(nodes, edges)
    for comp in found:
        print("cycle: " + " ".join(comp))
        for f in comp:
            print("    %s -> %s" % (f, " ".join(sorted(g for g in edges[f] if g in comp))))
    print("no_cycles: %d files, %d cycles" % (len(nodes), len(found)))
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())

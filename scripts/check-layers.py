#!/usr/bin/env python3
"""The layers facet's folders stand in, and a check that every include keeps to them.

Every `#include "runtime/..."`, `"backends/..."` or `"apps/..."` line of a C++
file under runtime/, backends/ or apps/ is checked against LAYERS below, the one
place the order is written: a folder may include its own files and those of
any folder in a lower layer; folders that share a layer may not include each
other. Any cycle between two directories is refused as well, also between the
sub-folders of one folder (runtime/assets and runtime/assets/procedural, say),
which the order alone does not see, and an include of a file that is not there
(a path that a move left behind).

    scripts/check-layers.py [--root DIR] [--stamp FILE]   check; exit 1 naming each bad include
    scripts/check-layers.py --graph [--root DIR]          the include graph of runtime/<folder>, backends/<folder>
                                                          and apps/<folder>, and the directories' cycles
    scripts/check-layers.py --order                       the layers, lowest first

The build runs the check before it compiles the runtime (runtime/CMakeLists.txt,
which gives --stamp), and ctest runs it under the label `layers`. Python 3
standard library only.
"""

import argparse
import os
import re
import sys
from collections import defaultdict

# Lowest first. Each entry is one layer: the folders in it, each named by its
# path from the repository root; a file belongs to the longest folder that is
# a prefix of its path. Folders listed before they exist (the frame loop; the
# input, GPIO and camera drivers) keep the place they will take. The frame
# loop is runtime/loop, platform-free: it drives the device layers through
# interfaces of its own, which backends/display, input, gpio and camera
# implement, as the renderers implement runtime/backend's.
LAYERS = [
    # The platform-free runtime, facet::runtime: one CMake target a folder.
    ["runtime/core"],        # errors, checks, handle pools, random numbers
    ["runtime/math"],        # real, fixed point, trig, transforms, noise
    ["runtime/backend"],     # the backend contract: what a renderer implements
    ["runtime/config"],      # the device configuration, facet::config (not in facet::runtime)
    ["runtime/scene"],       # the scene model, with its clips' and emitters' data
    ["runtime/animation"],   # sampling, poses, the player, joint matrices
    ["runtime/particles"],   # emitters, affectors, the fixed-step simulation
    ["runtime/assets"],      # procedural meshes and textures, the whole-scene check
    ["runtime/assets/gltf"], # the glTF 2.0 loader, facet::gltf
    ["runtime/render"],      # the render front end: a scene's draws to a backend
    ["runtime/picking"],     # picking: what a pixel shows, by ray through the posed scene
    ["runtime/input"],       # input events from every source, and their queue
    ["runtime/loop"],        # the frame loop, platform-free: time, input, draw, present
    # Platform code behind the runtime's interfaces: renderers and device
    # drivers, each using runtime/ only, none another.
    ["backends/null", "backends/soft", "backends/gles2",
     "backends/display", "backends/input", "backends/gpio", "backends/camera"],
    # The device probe: what a machine has, for facet-probe; it classifies
    # input devices with backends/input's rules.
    ["backends/probe"],
    # The frame loop on Linux: the poll() set and the loop that drives a
    # display, over the drivers' interfaces.
    ["backends/loop"],
    # Programs.
    ["apps/common"],
    ["apps/facet-render", "apps/facet-bench", "apps/facet-info", "apps/facet-probe", "apps/examples"],
]

CHECKED_TOPS = ("runtime", "backends", "apps")
SOURCE_SUFFIXES = (".h", ".hpp", ".inl", ".c", ".cc", ".cpp")
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]((?:runtime|backends|apps)/[^">]+)[">]')


def layer_of_folder():
    return {folder: index for index, layer in enumerate(LAYERS) for folder in layer}


def folder_of(path, layers):
    """The folder of LAYERS a path belongs to (its longest prefix), or None."""
    best = None
    for folder in layers:
        if path == folder or path.startswith(folder + "/"):
            if best is None or len(folder) > len(best):
                best = folder
    return best


def sources(root):
    for top in CHECKED_TOPS:
        for directory, subdirectories, files in os.walk(os.path.join(root, top)):
            subdirectories.sort()
            for name in sorted(files):
                if name.endswith(SOURCE_SUFFIXES):
                    yield os.path.relpath(os.path.join(directory, name), root).replace(os.sep, "/")


def includes(root):
    """(file, line number, included path) for every checked include line."""
    for path in sources(root):
        with open(os.path.join(root, path), encoding="utf-8", errors="replace") as text:
            for number, line in enumerate(text, 1):
                match = INCLUDE.match(line)
                if match:
                    yield path, number, match.group(1)


def layer_name(index):
    return "layer %d (%s)" % (index + 1, ", ".join(LAYERS[index]))


def graph_folder(directory):
    """The folder a directory is counted in by --graph: its first two path components."""
    return "/".join(directory.split("/")[:2])


def order_problems(root, found, layers):
    problems = []
    unplaced = set()
    for path, number, included in found:
        source_folder, target_folder = folder_of(path, layers), folder_of(included, layers)
        where = "%s:%d: #include \"%s\"" % (path, number, included)
        if not os.path.isfile(os.path.join(root, included)):
            # A path a move left behind (a branch merged after it) says so
            # here, before the compiler's "no such file".
            problems.append("%s: no such file" % where)
            continue
        if source_folder is None:
            if path not in unplaced:
                unplaced.add(path)
                problems.append("%s: %s is in no folder of the layer order (scripts/check-layers.py, LAYERS)"
                                % (where, os.path.dirname(path)))
            continue
        if target_folder is None:
            problems.append("%s: %s is in no folder of the layer order (scripts/check-layers.py, LAYERS)"
                            % (where, os.path.dirname(included)))
            continue
        if source_folder == target_folder:
            continue
        source_layer, target_layer = layers[source_folder], layers[target_folder]
        if target_layer > source_layer:
            problems.append("%s: %s (layer %d) may not use %s (layer %d, above it)"
                            % (where, source_folder, source_layer + 1, target_folder, target_layer + 1))
        elif target_layer == source_layer:
            problems.append("%s: %s and %s share layer %d and may not use each other"
                            % (where, source_folder, target_folder, source_layer + 1))
    return problems


def directory_graph(found):
    """{(from directory, to directory): [(file, line, included), ...]}, between different directories."""
    edges = defaultdict(list)
    for path, number, included in found:
        source, target = os.path.dirname(path), os.path.dirname(included)
        if source != target:
            edges[(source, target)].append((path, number, included))
    return edges


def strongly_connected(nodes, successors):
    """Tarjan's algorithm, iterative: the components of more than one node."""
    index, low, on_stack, stack, components = {}, {}, set(), [], []
    counter = [0]

    def visit(start):
        work = [(start, iter(sorted(successors.get(start, ()))))]
        index[start] = low[start] = counter[0]
        counter[0] += 1
        stack.append(start)
        on_stack.add(start)
        while work:
            node, children = work[-1]
            advanced = False
            for child in children:
                if child not in index:
                    index[child] = low[child] = counter[0]
                    counter[0] += 1
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(successors.get(child, ())))))
                    advanced = True
                    break
                if child in on_stack:
                    low[node] = min(low[node], index[child])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                if len(component) > 1:
                    components.append(sorted(component))

    for node in sorted(nodes):
        if node not in index:
            visit(node)
    return components


def cycle_in(component, successors):
    """One cycle through the component's first directory, as a list of directories."""
    members = set(component)
    start = component[0]
    paths = {start: [start]}
    frontier = [start]
    while frontier:  # breadth first: the shortest way back to start
        following = []
        for node in frontier:
            for child in sorted(successors.get(node, ())):
                if child not in members:
                    continue
                if child == start:
                    return paths[node] + [start]
                if child not in paths:
                    paths[child] = paths[node] + [child]
                    following.append(child)
        frontier = following
    return [start, start]


def cycle_problems(edges):
    successors = defaultdict(set)
    nodes = set()
    for source, target in edges:
        successors[source].add(target)
        nodes.update((source, target))
    problems = []
    for component in strongly_connected(nodes, successors):
        cycle = cycle_in(component, successors)
        steps = []
        for source, target in zip(cycle, cycle[1:]):
            path, number, included = edges[(source, target)][0]
            steps.append("%s:%d includes \"%s\"" % (path, number, included))
        problems.append("cycle between folders %s: %s" % (" -> ".join(cycle), "; ".join(steps)))
    return problems


def print_graph(found):
    edges = directory_graph(found)
    folder_edges = defaultdict(set)
    for (source, target), lines in edges.items():
        a, b = graph_folder(source), graph_folder(target)
        if a != b:
            folder_edges[(a, b)].update(path for path, _, _ in lines)
    for (a, b), files in sorted(folder_edges.items()):
        print("%s -> %s: %d files" % (a, b, len(files)))
    mutual = sorted((a, b) for (a, b) in folder_edges if a < b and (b, a) in folder_edges)
    print("folders that include each other: %d" % len(mutual))
    for a, b in mutual:
        print("  %s <-> %s" % (a, b))
    components = cycle_problems(edges)
    print("directory cycles: %d" % len(components))
    for problem in components:
        print("  " + problem)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."),
                        help="the repository root (default: this script's parent folder)")
    parser.add_argument("--stamp", help="touched when the check passes (the build's output)")
    parser.add_argument("--graph", action="store_true", help="print the folder include graph and its cycles")
    parser.add_argument("--order", action="store_true", help="print the layers, lowest first")
    args = parser.parse_args()

    if args.order:
        for index in range(len(LAYERS)):
            print(layer_name(index))
        return 0
    found = list(includes(args.root))
    if args.graph:
        print_graph(found)
        return 0
    problems = order_problems(args.root, found, layer_of_folder()) + cycle_problems(directory_graph(found))
    for problem in problems:
        print(problem, file=sys.stderr)
    if problems:
        print("check-layers: %d problem(s); scripts/check-layers.py --order lists the layers" % len(problems),
              file=sys.stderr)
        return 1
    if args.stamp:
        with open(args.stamp, "w", encoding="utf-8") as stamp:
            stamp.write("%d includes keep to the layers\n" % len(found))
    return 0


if __name__ == "__main__":
    sys.exit(main())

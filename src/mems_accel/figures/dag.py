"""Draw the workflow's rule graph with matplotlib, from Snakemake's Graphviz text.

Graphviz itself is a system package; the graph is small enough to lay out here: each rule
sits in the column of its longest path from a source, rules in a column stacked evenly.
"""

import re

from matplotlib.patches import FancyBboxPatch

NODE = re.compile(r'^\s*(\d+)\[label = "([^"]+)"', re.M)
EDGE = re.compile(r"^\s*(\d+) -> (\d+)", re.M)
HALF_WIDTH = 1.3  # half the width of a rule's box, in layout units (columns are 3.2 apart)


def parse(dot):
    """Rule names by node id, and edges (from, to), from ``snakemake --rulegraph`` output."""
    nodes = {int(i): name for i, name in NODE.findall(dot)}
    edges = sorted((int(a), int(b)) for a, b in EDGE.findall(dot))
    if not nodes:
        raise ValueError("no rule nodes found in the rule graph")
    return nodes, edges


def layers(nodes, edges):
    """Column of each node: the length of the longest path reaching it."""
    depth = dict.fromkeys(nodes, 0)
    for _ in nodes:  # a DAG settles within len(nodes) passes
        for a, b in edges:
            depth[b] = max(depth[b], depth[a] + 1)
    return depth


def draw(ax, nodes, edges, labels=None):
    """Boxes for rules, arrows for dependencies; `labels` may rename rules for display."""
    labels = labels or {}
    depth = layers(nodes, edges)
    columns = {}
    for node in sorted(nodes, key=lambda n: nodes[n]):
        columns.setdefault(depth[node], []).append(node)
    pos = {}
    for col, members in columns.items():
        for row, node in enumerate(members):
            pos[node] = (col * 3.2, -(row - (len(members) - 1) / 2) * 0.9)
    for a, b in edges:  # from the right edge of one box to the left edge of the next
        (xa, ya), (xb, yb) = pos[a], pos[b]
        ax.annotate("", (xb - HALF_WIDTH, yb), (xa + HALF_WIDTH, ya),
                    arrowprops={"arrowstyle": "->", "color": "0.55", "lw": 0.7, "shrinkA": 0, "shrinkB": 1})
    for node, (x, y) in pos.items():
        ax.add_patch(FancyBboxPatch((x - HALF_WIDTH, y - 0.3), 2 * HALF_WIDTH, 0.6, boxstyle="round,pad=0.02",
                                    facecolor="#e8eef7", edgecolor="#1f4e9c", lw=0.9))
        ax.text(x, y, labels.get(nodes[node], nodes[node]), ha="center", va="center", fontsize=7)
    xs, ys = zip(*pos.values())
    ax.set_xlim(min(xs) - 1.5, max(xs) + 1.5)
    ax.set_ylim(min(ys) - 0.6, max(ys) + 0.6)
    ax.axis("off")
    return pos


def normalise(dot):
    """The same graph with its edges in a fixed order: Snakemake prints them in any order."""
    lines = [line.rstrip() for line in dot.splitlines()]
    edges = sorted(line for line in lines if EDGE.match(line))
    rest = [line for line in lines if not EDGE.match(line)]
    close = len(rest) - 1 - rest[::-1].index("}")
    return "\n".join(rest[:close] + edges + rest[close:]) + "\n"


if __name__ == "__main__":
    import sys

    sys.stdout.write(normalise(sys.stdin.read()))

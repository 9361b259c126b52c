"""The rule graph: parsed from Snakemake's text, laid out in columns, printed in a fixed order."""

from mems_accel.figures import dag

DOT = """digraph snakemake_dag {
    graph[bgcolor=white, margin=0];
\t0[label = "all", color = "0.00 0.6 0.85", style="rounded"];
\t1[label = "report", color = "0.33 0.6 0.85", style="rounded"];
\t2[label = "derive", color = "0.47 0.6 0.85", style="rounded"];
\t3[label = "simulate", color = "0.60 0.6 0.85", style="rounded"];
\t3 -> 1
\t1 -> 0
\t2 -> 3
\t2 -> 1
}
"""


def test_graph_is_parsed_and_layered_by_longest_path():
    nodes, edges = dag.parse(DOT)
    assert nodes == {0: "all", 1: "report", 2: "derive", 3: "simulate"}
    assert dag.layers(nodes, edges) == {2: 0, 3: 1, 1: 2, 0: 3}


def test_normalised_text_does_not_depend_on_edge_order():
    shuffled = DOT.replace("\t3 -> 1\n\t1 -> 0\n", "\t1 -> 0\n\t3 -> 1\n")
    assert dag.normalise(shuffled) == dag.normalise(DOT)
    assert dag.parse(dag.normalise(DOT)) == dag.parse(DOT)
    assert dag.normalise(DOT).rstrip().endswith("}")

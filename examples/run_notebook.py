#!/usr/bin/env python3
"""Executes a notebook with nbclient (a fresh python3 kernel, working folder the notebook's) and
fails on the first cell that raises, so that the notebooks of examples/ cannot rot. The executed
notebook is not written back: the committed one stays without outputs.

    PYTHONPATH=build/python python3 examples/run_notebook.py examples/force_stability_boundary.ipynb
"""

import pathlib
import sys

import nbclient
import nbformat


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    path = pathlib.Path(sys.argv[1]).resolve()
    nb = nbformat.read(path, as_version=4)
    client = nbclient.NotebookClient(nb, timeout=120, kernel_name="python3",
                                     resources={"metadata": {"path": str(path.parent)}})
    try:
        client.execute()
    except nbclient.exceptions.CellExecutionError as e:
        print(f"{path}: a cell failed:\n{e}", file=sys.stderr)
        return 1
    cells = sum(1 for c in nb.cells if c.cell_type == "code")
    print(f"{path.name}: {cells} code cells ran without error")
    return 0


if __name__ == "__main__":
    sys.exit(main())

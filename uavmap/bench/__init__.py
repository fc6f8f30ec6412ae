"""Speed figures of each layer, one module per ``uavmap bench TARGET`` (see :mod:`uavmap.cli.bench`).

Each module has a ``run(args)`` that measures side by side in one run and prints a table, or JSON
with ``--json``; the figures and their targets are in the documentation's Speed page.
"""

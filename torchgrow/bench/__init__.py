"""Speed benchmarks for ``scripts/bench.py``.

* ``speed``: the engine against a Python loop, neat-python and raw MuJoCo;
* ``cluster``: the overhead of scoring over Ray actors.
"""

"""Print a network's module and connection tables: ``python scripts/inspect.py runs/<date>/network.json``.

A thin wrapper around ``torchgrow.cli.inspect.main`` (thesis 6.2, Tables 1 and 2).

This file shares its name with the standard library's ``inspect``.  Python puts
``scripts/`` first on ``sys.path`` for every script run from here, so an
``import inspect`` made by torch (or any library) in ``scripts/grow.py`` or in
this very script finds this file; imported under that name (not as ``__main__``)
it therefore loads the standard library's module and puts it in its place.
"""

import sys

if __name__ == "__main__":
    from torchgrow.cli.inspect import main

    main()
elif __name__ == "inspect":  # found through scripts/ on sys.path: hand over the standard library's module
    import importlib.machinery
    import importlib.util
    import sysconfig

    _spec = importlib.machinery.PathFinder.find_spec(__name__, [sysconfig.get_paths()["stdlib"]])
    if _spec is None or _spec.loader is None:
        raise ImportError(f"cannot find the standard library's {__name__!r} module")
    _module = importlib.util.module_from_spec(_spec)
    sys.modules[__name__] = _module
    _spec.loader.exec_module(_module)

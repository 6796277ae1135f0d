"""Where torchgrow's Hydra config tree is: the copy a wheel installs, or ``conf/`` of a checkout (5.6, E).

The tree lives at the top of the repository (``conf/``, beside ``torchgrow/``), as
the design card draws it.  A wheel carries a copy inside the package
(``torchgrow/conf``, written by ``setup.py``'s ``build_py``), so an installed,
non-editable torchgrow runs from any directory; a checkout or an editable install
reads ``conf/`` itself, and edits to it take effect at once.
"""

from __future__ import annotations

from pathlib import Path

PACKAGED = Path(__file__).resolve().parents[1] / "conf"
"""The copy of ``conf/`` a wheel installs inside the package."""

CHECKOUT = Path(__file__).resolve().parents[2] / "conf"
"""``conf/`` beside the package, in a checkout or an editable install."""


def config_dir() -> Path:
    """The config tree ``scripts/grow.py`` composes: the wheel's copy where installed, else the checkout's."""
    for tree in (PACKAGED, CHECKOUT):
        if (tree / "config.yaml").is_file():
            return tree
    raise FileNotFoundError(
        f"torchgrow's config tree is missing: neither {PACKAGED} (an installed wheel) nor {CHECKOUT} "
        "(a checkout) holds config.yaml; reinstall torchgrow (pip install torchgrow) or run from a checkout"
    )

"""The wheel carries the top-level ``conf/`` tree as ``torchgrow/conf`` (``torchgrow.config.tree``).

Everything else is in ``pyproject.toml``.
"""

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py


class BuildPyWithConf(build_py):
    """``build_py`` that also copies ``conf/`` into the built package (not for editable installs)."""

    def run(self) -> None:
        super().run()
        if self.editable_mode:  # an editable install reads conf/ of the checkout itself
            return
        source = Path(__file__).resolve().parent / "conf"
        target = Path(self.build_lib) / "torchgrow" / "conf"
        shutil.rmtree(target, ignore_errors=True)
        shutil.copytree(source, target, ignore=shutil.ignore_patterns("__pycache__"))


setup(cmdclass={"build_py": BuildPyWithConf})

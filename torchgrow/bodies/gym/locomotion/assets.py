"""The installed gymnasium's model files and registry, located at run time (nothing of gymnasium is copied here)."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

NEEDS = "the batched Gymnasium environments need gymnasium and MuJoCo: pip install 'torchgrow[gym]'"


def model_path(xml_file: str) -> Path:
    """The model file ``xml_file`` names, as gymnasium's ``mujoco_env.expand_model_path`` finds it.

    A path starting with ``.``, ``/`` or ``~`` is taken as it is (``~`` expanded); any other name is a file of
    the installed gymnasium's ``envs/mujoco/assets`` folder.  A missing file is an OSError naming the path.
    """
    if xml_file.startswith((".", "/")):
        path = Path(xml_file)
    elif xml_file.startswith("~"):
        path = Path(xml_file).expanduser()
    else:
        try:
            root = resources.files("gymnasium")
        except ModuleNotFoundError as e:
            raise ImportError(NEEDS) from e
        path = Path(str(root.joinpath("envs", "mujoco", "assets", xml_file)))
    if not path.is_file():
        raise OSError(f"model file {str(path)!r} does not exist")
    return path


def max_episode_steps(env_id: str) -> int | None:
    """``max_episode_steps`` of ``env_id`` in gymnasium's registry (the ``TimeLimit`` that ``make`` adds)."""
    try:
        import gymnasium
    except ModuleNotFoundError as e:
        raise ImportError(NEEDS) from e
    return gymnasium.spec(env_id).max_episode_steps

"""``torchgrow.config.tree``: an installed wheel's copy of conf/ first, else the checkout's (issue 24)."""

from __future__ import annotations

import pytest

from torchgrow.config import tree as config_tree


def _tree(path):
    path.mkdir(parents=True)
    (path / "config.yaml").write_text("defaults: []\n")
    return path


def test_the_checkout_tree_is_used_where_no_wheel_copy_exists():
    assert not (config_tree.PACKAGED / "config.yaml").exists(), "a checkout holds no torchgrow/conf copy"
    assert config_tree.config_dir() == config_tree.CHECKOUT
    assert (config_tree.config_dir() / "body" / "biped.yaml").is_file()


def test_an_installed_copy_is_preferred_and_a_missing_tree_is_named(tmp_path, monkeypatch):
    packaged, checkout = tmp_path / "site" / "torchgrow" / "conf", _tree(tmp_path / "repo" / "conf")
    monkeypatch.setattr(config_tree, "PACKAGED", packaged)
    monkeypatch.setattr(config_tree, "CHECKOUT", checkout)
    assert config_tree.config_dir() == checkout
    _tree(packaged)
    assert config_tree.config_dir() == packaged
    monkeypatch.setattr(config_tree, "PACKAGED", tmp_path / "nowhere")
    monkeypatch.setattr(config_tree, "CHECKOUT", tmp_path / "nowhere_either")
    with pytest.raises(FileNotFoundError, match="nowhere.*config.yaml"):
        config_tree.config_dir()

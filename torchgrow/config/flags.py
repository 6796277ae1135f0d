"""The run's top-level flags (``seed``, ``device``, ``quiet``, ``film``, ``resume``): defaults and checks (5.6).

One place: ``torchgrow.config.schema.TorchgrowSchema`` is derived from ``RunFlags``,
``conf/config.yaml`` repeats none of its defaults, ``torchgrow.config.validation.validate``
builds it from the composed config (its ``ValueError`` made a ``ConfigError``), and
``Settings`` takes its defaults from it.
"""

from __future__ import annotations

from dataclasses import dataclass

from torchgrow.config.checks import boolean, integer


@dataclass(frozen=True)
class RunFlags:
    """The flags of one run, checked (5.6: one generator, one device, what the console and the run dir get)."""

    seed: int = 0
    """Seeds the one ``torch.Generator`` every random draw comes from."""
    device: str = "cpu"
    """cpu or cuda (cuda:N): the same code runs on both."""
    quiet: bool = False
    """True: no per-module lines on the console."""
    film: bool = True
    """Physics bodies: a filmstrip PNG and GIF of the best candidate after each module."""
    resume: str | None = None
    """A run dir: continue that killed run from its newest checkpoint (``scripts/grow.py``)."""

    def __post_init__(self) -> None:
        integer("seed", self.seed, low=0)
        device = self.device
        if not isinstance(device, str) or not (device == "cpu" or device.startswith("cuda")):
            raise ValueError(f"device={device!r}: expected 'cpu' or 'cuda' (or 'cuda:N')")
        if device.startswith("cuda"):
            import torch

            if not torch.cuda.is_available():
                raise ValueError(f"device={device!r}: CUDA is not available on this machine; use device=cpu")
        boolean("quiet", self.quiet)
        boolean("film", self.film, "filmstrips of a physics body's best candidate")
        if self.resume is not None and not isinstance(self.resume, str):
            raise ValueError(f"resume={self.resume!r}: expected a run directory or null")
